// Pinocchio, header-only, built -O3 -march=native (docs/oracles.md §"Pinocchio quirks", P2-P4): the model is rebuilt
// from the plain-text export that samples.py writes with the pin wheel (the wheel's
// precompiled libraries are SSE2 builds and may not share Model/Data with an AVX-512
// translation unit), so no Pinocchio library is linked.
//
// usage: pinocchio_timing check|time --model URDF --samples FILE --label LABEL [--quick]
//                         [--pinmodel FILE]   (default: FILE with .txt -> .pinmodel.txt)
//
// Variant "native": rnea, computeGeneralizedGravity, crba(LOCAL) and aba(WORLD), the
// fastest convention of each on this machine (P6); variant "aba_local" is
// aba(LOCAL), timed so that the report shows the convention choice. Chains and trees
// alike: the DOFs are matched to the samples' joints by name.
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>

#include "harness.hpp"

namespace pin = pinocchio;
using compare::die;

static pin::Model load_export(const std::string &path, const std::string &urdf, int n) {
  std::istringstream in(compare::read_file(path));
  std::string word, hash;
  int version = 0;
  if (!(in >> word >> version) || word != "pinmodel" || version != 1)
    die(path + ": not a pinmodel 1 file (run benches/compare/samples.py)");
  if (!(in >> word >> hash) || word != "urdf_fnv1a64") die(path + ": no urdf_fnv1a64 line");
  char own[17];
  std::snprintf(own, sizeof own, "%016llx", compare::fnv1a64(compare::read_file(urdf)));
  if (hash != own)
    die(path + " was exported from another URDF than " + urdf + " (rerun samples.py)");
  pin::Model model;
  double gx, gy, gz;
  if (!(in >> word >> gx >> gy >> gz) || word != "gravity") die(path + ": no gravity line");
  model.gravity.linear() << gx, gy, gz;
  int joints = 0;
  if (!(in >> word >> joints) || word != "joints") die(path + ": no joints line");
  std::string line;
  std::getline(in, line);
  int read = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    std::string name, type;
    long parent;
    double axis[3], R[9], p[3], mass, c[3], I[9], armature;
    f >> word >> name >> parent >> type;
    for (double &x : axis) f >> x;
    for (double &x : R) f >> x;
    for (double &x : p) f >> x;
    f >> mass;
    for (double &x : c) f >> x;
    for (double &x : I) f >> x;
    f >> armature;
    if (!f || word != "joint") die(path + ": bad joint line: " + line);
    if (parent < 0 || parent >= static_cast<long>(model.njoints))
      die(path + ": joint " + name + " has an unknown parent");
    Eigen::Matrix3d rot;
    rot << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    const pin::SE3 placement(rot, Eigen::Vector3d(p[0], p[1], p[2]));
    const Eigen::Vector3d ax(axis[0], axis[1], axis[2]);
    pin::JointModel jm;
    if (type == "RX") jm = pin::JointModelRX();
    else if (type == "RY") jm = pin::JointModelRY();
    else if (type == "RZ") jm = pin::JointModelRZ();
    else if (type == "PX") jm = pin::JointModelPX();
    else if (type == "PY") jm = pin::JointModelPY();
    else if (type == "PZ") jm = pin::JointModelPZ();
    else if (type == "RU") jm = pin::JointModelRevoluteUnaligned(ax);
    else if (type == "PU") jm = pin::JointModelPrismaticUnaligned(ax);
    else die(path + ": joint type " + type + " is not supported");
    const pin::JointIndex id =
        model.addJoint(static_cast<pin::JointIndex>(parent), jm, placement, name);
    Eigen::Matrix3d inertia;
    inertia << I[0], I[1], I[2], I[3], I[4], I[5], I[6], I[7], I[8];
    model.appendBodyToJoint(id, pin::Inertia(mass, Eigen::Vector3d(c[0], c[1], c[2]), inertia),
                            pin::SE3::Identity());
    model.armature[model.joints[id].idx_v()] = armature;
    ++read;
  }
  if (read != joints) die(path + ": the joints line announces a different count");
  if (model.nq != n || model.nv != n)
    die(path + ": the model has nv = " + std::to_string(model.nv) + ", the samples n = " +
        std::to_string(n));
  return model;
}

int main(int argc, char **argv) {
  const compare::Args a = compare::parse_args(argc, argv, {"pinmodel"});
  const compare::Samples s = compare::read_samples(a.samples);
  std::string exported = a.extra.count("pinmodel") ? a.extra.at("pinmodel") : "";
  if (exported.empty()) {
    exported = a.samples;
    const std::string ext = ".txt";
    if (exported.size() > ext.size() &&
        exported.compare(exported.size() - ext.size(), ext.size(), ext) == 0)
      exported.resize(exported.size() - ext.size());
    exported += ".pinmodel.txt";
  }
  const pin::Model model = load_export(exported, a.model, s.n);
  const int n = s.n, count = s.count;
  // samples.py writes Pinocchio's DOF order, but the names are matched all the same.
  std::map<std::string, int> own;
  for (pin::JointIndex i = 1; i < static_cast<pin::JointIndex>(model.njoints); ++i)
    own[model.names[i]] = model.joints[i].idx_v();
  const std::vector<int> at = compare::dof_order(s, own, "Pinocchio's model " + exported);
  auto vec = [&](const std::vector<double> &x) {
    const std::vector<double> y = compare::to_own(at, x, n);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(y.data(), n));
  };
  std::vector<Eigen::VectorXd> Q, V, A, T;
  for (int k = 0; k < count; ++k) {
    Q.push_back(vec(s.q[k]));
    V.push_back(vec(s.qd[k]));
    A.push_back(vec(s.qdd[k]));
    T.push_back(vec(s.tau[k]));
  }
  // One Data per algorithm, so that no algorithm starts from another's leftovers.
  pin::Data d_rnea(model), d_g(model), d_m(model), d_fd(model), d_fdl(model);

  auto rnea = [&](int k) { pin::rnea(model, d_rnea, Q[k], V[k], A[k]); };
  auto gravity = [&](int k) { pin::computeGeneralizedGravity(model, d_g, Q[k]); };
  auto crba = [&](int k) { pin::crba(model, d_m, Q[k], pin::Convention::LOCAL); };
  auto aba_world = [&](int k) { pin::aba(model, d_fd, Q[k], V[k], T[k], pin::Convention::WORLD); };
  auto aba_local = [&](int k) { pin::aba(model, d_fdl, Q[k], V[k], T[k], pin::Convention::LOCAL); };

  const char *lib = "pinocchio";
  const std::string d_rnea_s = "rnea", d_g_s = "computeGeneralizedGravity",
                    d_m_s = "crba(LOCAL), upper triangle (mirrored for the check only, P6)",
                    d_fd_s = "aba(WORLD)", d_fdl_s = "aba(LOCAL)";
  if (a.mode == "check") {
    auto collect = [&](auto f, const Eigen::VectorXd &out) {
      std::vector<std::vector<double>> v;
      for (int k = 0; k < count; ++k) {
        f(k);
        v.push_back(compare::to_samples(at, out.data()));
      }
      return v;
    };
    compare::print_check(lib, "native", a, "rnea", d_rnea_s, collect(rnea, d_rnea.tau));
    compare::print_check(lib, "native", a, "gravity", d_g_s, collect(gravity, d_g.g));
    std::vector<std::vector<double>> m;
    for (int k = 0; k < count; ++k) {
      crba(k);
      m.push_back(compare::matrix_to_samples(
          at, [&](int i, int j) { return i <= j ? d_m.M(i, j) : d_m.M(j, i); }));
    }
    compare::print_check(lib, "native", a, "mass_matrix", d_m_s, m);
    compare::print_check(lib, "native", a, "forward_dynamics", d_fd_s, collect(aba_world, d_fd.ddq));
    compare::print_check(lib, "aba_local", a, "forward_dynamics", d_fdl_s, collect(aba_local, d_fdl.ddq));
    return 0;
  }
  const int last = n - 1;
  compare::time_algo(lib, "native", a, "rnea", d_rnea_s, count, [&](int k) {
    rnea(k);
    return d_rnea.tau[0] + d_rnea.tau[last];
  });
  compare::time_algo(lib, "native", a, "gravity", d_g_s, count, [&](int k) {
    gravity(k);
    return d_g.g[0] + d_g.g[last];
  });
  compare::time_algo(lib, "native", a, "mass_matrix", d_m_s, count, [&](int k) {
    crba(k);
    return d_m.M(0, 0) + d_m.M(0, last) + d_m.M(last, last);
  });
  compare::time_algo(lib, "native", a, "forward_dynamics", d_fd_s, count, [&](int k) {
    aba_world(k);
    return d_fd.ddq[0] + d_fd.ddq[last];
  });
  compare::time_algo(lib, "aba_local", a, "forward_dynamics", d_fdl_s, count, [&](int k) {
    aba_local(k);
    return d_fdl.ddq[0] + d_fdl.ddq[last];
  });
  return 0;
}
