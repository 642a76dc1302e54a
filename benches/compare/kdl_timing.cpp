// Orocos KDL (Debian's liborocos-kdl and kdl_parser) and KDL's own solvers. Variant "deb".
// A URDF with one leaf link is a chain from the root link to that leaf: ChainIdSolver_RNE,
// ChainDynParam (gravity, mass matrix) and ChainFdSolver_RNE. A URDF with more leaves is
// a tree: TreeIdSolver_RNE for rnea, and for gravity the same solver at qd = qdd = 0
// (KDL 1.5 has no tree gravity solver). KDL 1.5 has no tree mass matrix and no tree
// forward dynamics either, so on a tree those two are printed as unsupported.
// Either way the DOFs are matched to the samples' joints by name (a tree's q_nr follows
// KDL's segment map, not the URDF).
//
// usage: kdl_timing check|time --model URDF --samples FILE --label LABEL [--quick]
//
// Build: -O3 -march=native -DEIGEN_DONT_VECTORIZE -DEIGEN_MAX_ALIGN_BYTES=16 (docs/oracles.md §"KDL quirks", K5:
// Debian's .so is a generic x86-64 build; a vectorising -march=native TU segfaults in the
// inline ~ChainFdSolver_RNE). kdl_parser drops the root link's inertia with a warning on
// stderr (K1, no effect on joint torques); fixed joints stay Fixed segments (K2).
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <memory>

#include "harness.hpp"

using compare::die;

int main(int argc, char **argv) {
  const compare::Args a = compare::parse_args(argc, argv);
  const compare::Samples s = compare::read_samples(a.samples);
  KDL::Tree tree;
  if (!kdl_parser::treeFromFile(a.model, tree)) die("kdl_parser could not read " + a.model);
  const std::string root = tree.getRootSegment()->first;
  std::vector<std::string> leaves;
  for (const auto &seg : tree.getSegments())
    if (seg.first != root && GetTreeElementChildren(seg.second).empty())
      leaves.push_back(seg.first);
  if (leaves.empty()) die(a.model + ": no link below the root link " + root);
  const int n = s.n, count = s.count;
  if (static_cast<int>(tree.getNrOfJoints()) != n)
    die(a.model + ": KDL's tree has " + std::to_string(tree.getNrOfJoints()) +
        " moving joints, the samples n = " + std::to_string(n));
  const bool is_chain = leaves.size() == 1;

  // Each moving joint's DOF index in KDL's order.
  KDL::Chain chain;
  std::map<std::string, int> own;
  std::string shape;
  if (is_chain) {
    if (!tree.getChain(root, leaves[0], chain)) die("no chain from " + root + " to " + leaves[0]);
    if (chain.getNrOfJoints() != tree.getNrOfJoints())
      die(a.model + ": the chain " + root + " -> " + leaves[0] + " leaves out moving joints");
    int q = 0;
    for (unsigned i = 0; i < chain.getNrOfSegments(); ++i) {
      const KDL::Joint &j = chain.getSegment(i).getJoint();
      if (j.getType() != KDL::Joint::Fixed) own[j.getName()] = q++;
    }
    shape = "chain " + root + " -> " + leaves[0] + ", " +
            std::to_string(chain.getNrOfSegments()) + " segments";
  } else {
    for (const auto &seg : tree.getSegments()) {
      const KDL::Joint &j = GetTreeElementSegment(seg.second).getJoint();
      if (j.getType() == KDL::Joint::Fixed) continue;
      if (own.count(j.getName())) die(a.model + ": two KDL segments move by joint " + j.getName());
      own[j.getName()] = static_cast<int>(GetTreeElementQNr(seg.second));
    }
    shape = "tree from " + root + ", " + std::to_string(leaves.size()) + " leaves, " +
            std::to_string(tree.getNrOfSegments()) + " segments";
  }
  const std::vector<int> at = compare::dof_order(s, own, "KDL's " + shape + " of " + a.model);

  auto jnt = [&](const std::vector<double> &x) {
    const std::vector<double> y = compare::to_own(at, x, n);
    KDL::JntArray j(n);
    for (int i = 0; i < n; ++i) j(i) = y[i];
    return j;
  };
  std::vector<KDL::JntArray> Q, V, A, T;
  for (int k = 0; k < count; ++k) {
    Q.push_back(jnt(s.q[k]));
    V.push_back(jnt(s.qd[k]));
    A.push_back(jnt(s.qdd[k]));
    T.push_back(jnt(s.tau[k]));
  }
  const KDL::Vector gravity(0.0, 0.0, -9.81);  // K4
  // Chain solvers on a chain, tree solvers on a tree; one instance per algorithm.
  std::unique_ptr<KDL::ChainIdSolver_RNE> chain_id;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainFdSolver_RNE> fd;
  std::unique_ptr<KDL::TreeIdSolver_RNE> tree_id, tree_g;
  if (is_chain) {
    chain_id = std::make_unique<KDL::ChainIdSolver_RNE>(chain, gravity);
    dyn = std::make_unique<KDL::ChainDynParam>(chain, gravity);
    fd = std::make_unique<KDL::ChainFdSolver_RNE>(chain, gravity);
  } else {
    tree_id = std::make_unique<KDL::TreeIdSolver_RNE>(tree, gravity);
    tree_g = std::make_unique<KDL::TreeIdSolver_RNE>(tree, gravity);
  }
  const KDL::Wrenches no_wrench(chain.getNrOfSegments(), KDL::Wrench::Zero());
  const KDL::WrenchMap no_wrench_map;
  const KDL::JntArray zero(n);
  KDL::JntArray tau(n), g(n), qdd(n);
  KDL::JntSpaceInertiaMatrix M(n);

  auto chain_rnea = [&](int k) {
    if (chain_id->CartToJnt(Q[k], V[k], A[k], no_wrench, tau) < 0) die("ChainIdSolver_RNE failed");
  };
  auto tree_rnea = [&](int k) {
    if (tree_id->CartToJnt(Q[k], V[k], A[k], no_wrench_map, tau) < 0)
      die("TreeIdSolver_RNE failed");
  };
  auto chain_grav = [&](int k) {
    if (dyn->JntToGravity(Q[k], g) < 0) die("JntToGravity failed");
  };
  auto tree_grav = [&](int k) {
    if (tree_g->CartToJnt(Q[k], zero, zero, no_wrench_map, g) < 0)
      die("TreeIdSolver_RNE (gravity) failed");
  };
  auto mass = [&](int k) {  // chains only
    if (dyn->JntToMass(Q[k], M) < 0) die("JntToMass failed");
  };
  auto fwd = [&](int k) {  // chains only
    if (fd->CartToJnt(Q[k], V[k], T[k], no_wrench, qdd) < 0) die("ChainFdSolver_RNE failed");
  };

  const char *lib = "kdl";
  auto detail = [&](const std::string &call, const std::string &note = "") {
    return call + " (" + (note.empty() ? "" : note + "; ") + shape + ")";
  };
  const std::string d_rnea = detail(is_chain ? "ChainIdSolver_RNE::CartToJnt"
                                             : "TreeIdSolver_RNE::CartToJnt");
  const std::string d_g = is_chain ? detail("ChainDynParam::JntToGravity")
                                   : detail("TreeIdSolver_RNE::CartToJnt at qd = qdd = 0",
                                            "KDL has no tree gravity solver");
  const std::string d_m = detail("ChainDynParam::JntToMass"),
                    d_fd = detail("ChainFdSolver_RNE::CartToJnt"),
                    no_m = detail("KDL: no tree solver", "KDL 1.5 has no tree mass matrix"),
                    no_fd = detail("KDL: no tree solver", "KDL 1.5 has no tree forward dynamics");
  // Instantiated once for the chain solvers and once for the tree's, so that the timed
  // calls do not branch on the shape.
  auto run = [&](auto rnea, auto grav) {
    if (a.mode == "check") {
      auto collect = [&](auto f, const KDL::JntArray &out) {
        std::vector<std::vector<double>> v;
        for (int k = 0; k < count; ++k) {
          f(k);
          v.push_back(compare::to_samples(at, out.data.data()));
        }
        return v;
      };
      compare::print_check(lib, "deb", a, "rnea", d_rnea, collect(rnea, tau));
      compare::print_check(lib, "deb", a, "gravity", d_g, collect(grav, g));
      if (!is_chain) {
        compare::print_unsupported(lib, "deb", a, "mass_matrix", no_m);
        compare::print_unsupported(lib, "deb", a, "forward_dynamics", no_fd);
        return;
      }
      std::vector<std::vector<double>> m;
      for (int k = 0; k < count; ++k) {
        mass(k);
        m.push_back(compare::matrix_to_samples(at, [&](int i, int j) { return M(i, j); }));
      }
      compare::print_check(lib, "deb", a, "mass_matrix", d_m, m);
      compare::print_check(lib, "deb", a, "forward_dynamics", d_fd, collect(fwd, qdd));
      return;
    }
    const int last = n - 1;
    compare::time_algo(lib, "deb", a, "rnea", d_rnea, count, [&](int k) {
      rnea(k);
      return tau(0) + tau(last);
    });
    compare::time_algo(lib, "deb", a, "gravity", d_g, count, [&](int k) {
      grav(k);
      return g(0) + g(last);
    });
    if (!is_chain) {
      compare::print_unsupported(lib, "deb", a, "mass_matrix", no_m);
      compare::print_unsupported(lib, "deb", a, "forward_dynamics", no_fd);
      return;
    }
    compare::time_algo(lib, "deb", a, "mass_matrix", d_m, count, [&](int k) {
      mass(k);
      return M(0, 0) + M(0, last) + M(last, last);
    });
    compare::time_algo(lib, "deb", a, "forward_dynamics", d_fd, count, [&](int k) {
      fwd(k);
      return qdd(0) + qdd(last);
    });
  };
  if (is_chain)
    run(chain_rnea, chain_grav);
  else
    run(tree_rnea, tree_grav);
  return 0;
}
