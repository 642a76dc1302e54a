// MuJoCo through its C API, the headers and libmujoco.so of the pip wheel (linked with an
// rpath into the venv's mujoco package).
//
// usage: mujoco_timing check|time --model URDF --samples FILE --label LABEL [--quick]
//
// The URDF is loaded from a temporary copy with a <mujoco><compiler .../></mujoco>
// element injected (docs/oracles.md §"MuJoCo quirks", M3/M4: inertiafromgeom="false", so links without
// <inertial> get no mass from geometry; balanceinertia="false"; fusestatic stays at its
// URDF default, which fuses static bodies without changing torques). After loading:
// constraints disabled (M1: URDF limits become jnt_limited), dof_damping,
// dof_frictionloss, dof_armature and jnt_stiffness zeroed (M2), gravity (0, 0, -9.81).
// Chains and trees alike: each of the samples' joints is found by name (mj_name2id),
// its qpos at jnt_qposadr, its velocity, acceleration, force and M row at jnt_dofadr;
// results are printed in the samples' order.
//
// Variant "minimal": only the pipeline stages each quantity needs (M7, M8):
//   rnea              mj_kinematics, mj_comPos, mj_comVel, mj_rne(flg_acc = 1)
//   gravity           mj_kinematics, mj_comPos, mj_rne(flg_acc = 0), qvel = 0 (its own
//                     mjData: cvel and cdof_dot stay zero, so mj_comVel is not needed)
//   mass_matrix       mj_kinematics, mj_comPos, mj_crb, mj_makeM, mj_fullM (dense)
//                     (variant "minimal_sparse": the same without mj_fullM; M stays in
//                     MuJoCo's sparse d->M, expanded by mj_fullM for the check only)
//   forward_dynamics  mj_kinematics, mj_comPos, mj_crb, mj_makeM, mj_factorM, mj_comVel,
//                     mj_rne(0) = bias, mj_solveM on (tau - bias)
// Variant "full": the whole pipeline: rnea and gravity by mj_inverse, forward dynamics
// by mj_forward with qfrc_applied = tau (no full-pipeline mass matrix: mj_fullM of
// mj_forward's M would time the same stages plus unrelated ones).
#include <mujoco/mujoco.h>

#include <unistd.h>

#include "harness.hpp"

using compare::die;

static mjModel *load(const std::string &urdf) {
  std::string xml = compare::read_file(urdf);
  const std::string end = "</robot>";
  const size_t at = xml.rfind(end);
  if (at == std::string::npos) die(urdf + ": no </robot>");
  xml.insert(at,
             "<mujoco><compiler inertiafromgeom=\"false\" discardvisual=\"true\" "
             "balanceinertia=\"false\"/></mujoco>\n");
  char path[] = "/tmp/semdyn-compare-XXXXXX.urdf";
  const int fd = mkstemps(path, 5);
  if (fd < 0) die("cannot create a temporary file");
  if (write(fd, xml.data(), xml.size()) != static_cast<ssize_t>(xml.size())) die("write failed");
  close(fd);
  char error[1000] = "";
  mjModel *m = mj_loadXML(path, nullptr, error, sizeof error);
  unlink(path);
  if (!m) die("MuJoCo refused " + urdf + ": " + error);
  return m;
}

int main(int argc, char **argv) {
  const compare::Args a = compare::parse_args(argc, argv);
  const compare::Samples s = compare::read_samples(a.samples);
  mjModel *m = load(a.model);
  const int n = s.n, count = s.count;
  if (m->nv != n || m->nq != n || m->njnt != n)
    die(a.model + ": MuJoCo has nq = " + std::to_string(m->nq) + ", nv = " +
        std::to_string(m->nv) + ", njnt = " + std::to_string(m->njnt) +
        ", the samples n = " + std::to_string(n));
  // MuJoCo's body order need not be the samples' (on a tree it is not): each of the
  // samples' joints is looked up by name. With njnt = n and names unique, that is all of
  // MuJoCo's joints, each once.
  std::vector<int> at_q, at;  // samples' DOF i -> its qpos address, its dof address
  for (const auto &name : s.joints) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0)
      die("joint " + name + " of the samples is not a joint in MuJoCo's model of " + a.model);
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
      die("joint " + name + " is not a hinge or slide in MuJoCo");
    at_q.push_back(m->jnt_qposadr[j]);
    at.push_back(m->jnt_dofadr[j]);
  }
  m->opt.disableflags |= mjDSBL_CONSTRAINT;  // M1
  for (int i = 0; i < m->nv; ++i) {          // M2
    m->dof_damping[i] = 0;
    m->dof_frictionloss[i] = 0;
    m->dof_armature[i] = 0;
  }
  for (int j = 0; j < m->njnt; ++j) m->jnt_stiffness[j] = 0;
  m->opt.gravity[0] = 0;
  m->opt.gravity[1] = 0;
  m->opt.gravity[2] = -9.81;

  // One mjData per path, so that no path starts from another's leftovers.
  mjData *d_rnea = mj_makeData(m), *d_g = mj_makeData(m), *d_m = mj_makeData(m),
         *d_fd = mj_makeData(m), *d_inv = mj_makeData(m), *d_ginv = mj_makeData(m),
         *d_fwd = mj_makeData(m), *d_ms = mj_makeData(m);
  mju_zero(d_g->qvel, n);
  mju_zero(d_g->cvel, 6 * m->nbody);
  mju_zero(d_g->cdof_dot, 6 * m->nv);
  mju_zero(d_ginv->qvel, n);
  mju_zero(d_ginv->qacc, n);
  std::vector<double> tau(n), g(n), M(n * n), qacc(n), bias(n), rhs(n);
  // The samples in MuJoCo's order: qpos by qpos address, the rest by dof address.
  std::vector<std::vector<double>> Qpos, Qvel, Qacc, Tau;
  for (int k = 0; k < count; ++k) {
    Qpos.push_back(compare::to_own(at_q, s.q[k], m->nq));
    Qvel.push_back(compare::to_own(at, s.qd[k], n));
    Qacc.push_back(compare::to_own(at, s.qdd[k], n));
    Tau.push_back(compare::to_own(at, s.tau[k], n));
  }

  auto rnea = [&](int k) {
    mju_copy(d_rnea->qpos, Qpos[k].data(), m->nq);
    mju_copy(d_rnea->qvel, Qvel[k].data(), n);
    mju_copy(d_rnea->qacc, Qacc[k].data(), n);
    mj_kinematics(m, d_rnea);
    mj_comPos(m, d_rnea);
    mj_comVel(m, d_rnea);
    mj_rne(m, d_rnea, 1, tau.data());
  };
  auto grav = [&](int k) {
    mju_copy(d_g->qpos, Qpos[k].data(), m->nq);
    mj_kinematics(m, d_g);
    mj_comPos(m, d_g);
    mj_rne(m, d_g, 0, g.data());
  };
  auto mass = [&](int k) {
    mju_copy(d_m->qpos, Qpos[k].data(), m->nq);
    mj_kinematics(m, d_m);
    mj_comPos(m, d_m);
    mj_crb(m, d_m);
    mj_makeM(m, d_m);
    mj_fullM(m, d_m, M.data());
  };
  auto mass_sparse = [&](int k) {
    mju_copy(d_ms->qpos, Qpos[k].data(), m->nq);
    mj_kinematics(m, d_ms);
    mj_comPos(m, d_ms);
    mj_crb(m, d_ms);
    mj_makeM(m, d_ms);
  };
  auto fwd = [&](int k) {
    mju_copy(d_fd->qpos, Qpos[k].data(), m->nq);
    mju_copy(d_fd->qvel, Qvel[k].data(), n);
    mj_kinematics(m, d_fd);
    mj_comPos(m, d_fd);
    mj_crb(m, d_fd);
    mj_makeM(m, d_fd);
    mj_factorM(m, d_fd);
    mj_comVel(m, d_fd);
    mj_rne(m, d_fd, 0, bias.data());
    mju_sub(rhs.data(), Tau[k].data(), bias.data(), n);
    mj_solveM(m, d_fd, qacc.data(), rhs.data(), 1);
  };
  auto inverse = [&](int k) {
    mju_copy(d_inv->qpos, Qpos[k].data(), m->nq);
    mju_copy(d_inv->qvel, Qvel[k].data(), n);
    mju_copy(d_inv->qacc, Qacc[k].data(), n);
    mj_inverse(m, d_inv);
  };
  auto grav_inverse = [&](int k) {
    mju_copy(d_ginv->qpos, Qpos[k].data(), m->nq);
    mj_inverse(m, d_ginv);
  };
  auto forward = [&](int k) {
    mju_copy(d_fwd->qpos, Qpos[k].data(), m->nq);
    mju_copy(d_fwd->qvel, Qvel[k].data(), n);
    mju_copy(d_fwd->qfrc_applied, Tau[k].data(), n);
    mj_forward(m, d_fwd);
  };

  const char *lib = "mujoco";
  const std::string d_rnea_s = "mj_kinematics+mj_comPos+mj_comVel+mj_rne(1)",
                    d_g_s = "mj_kinematics+mj_comPos+mj_rne(0), qvel = 0",
                    d_m_s = "mj_kinematics+mj_comPos+mj_crb+mj_makeM+mj_fullM",
                    d_ms_s = "mj_kinematics+mj_comPos+mj_crb+mj_makeM (sparse M, no mj_fullM)",
                    d_fd_s = "kinematics+comPos+crb+makeM+factorM+comVel+rne(0)+solveM(tau-bias)",
                    d_inv_s = "mj_inverse (constraints disabled)",
                    d_ginv_s = "mj_inverse, qvel = qacc = 0 (constraints disabled)",
                    d_fwd_s = "mj_forward, qfrc_applied = tau (constraints disabled)";
  if (a.mode == "check") {
    // Results back in the samples' order (a dense M's rows and columns too).
    auto collect = [&](auto f, const double *out) {
      std::vector<std::vector<double>> v;
      for (int k = 0; k < count; ++k) {
        f(k);
        v.push_back(compare::to_samples(at, out));
      }
      return v;
    };
    auto collect_m = [&](auto f, const double *out) {
      std::vector<std::vector<double>> v;
      for (int k = 0; k < count; ++k) {
        f(k);
        v.push_back(compare::matrix_to_samples(at, [&](int i, int j) { return out[i * n + j]; }));
      }
      return v;
    };
    compare::print_check(lib, "minimal", a, "rnea", d_rnea_s, collect(rnea, tau.data()));
    compare::print_check(lib, "minimal", a, "gravity", d_g_s, collect(grav, g.data()));
    compare::print_check(lib, "minimal", a, "mass_matrix", d_m_s, collect_m(mass, M.data()));
    std::vector<double> dense(n * n);
    auto sparse_then_dense = [&](int k) {
      mass_sparse(k);
      mj_fullM(m, d_ms, dense.data());  // for the check only
    };
    compare::print_check(lib, "minimal_sparse", a, "mass_matrix", d_ms_s,
                         collect_m(sparse_then_dense, dense.data()));
    compare::print_check(lib, "minimal", a, "forward_dynamics", d_fd_s,
                         collect(fwd, qacc.data()));
    compare::print_check(lib, "full", a, "rnea", d_inv_s, collect(inverse, d_inv->qfrc_inverse));
    compare::print_check(lib, "full", a, "gravity", d_ginv_s,
                         collect(grav_inverse, d_ginv->qfrc_inverse));
    compare::print_check(lib, "full", a, "forward_dynamics", d_fwd_s,
                         collect(forward, d_fwd->qacc));
    return 0;
  }
  const int last = n - 1;
  compare::time_algo(lib, "minimal", a, "rnea", d_rnea_s, count, [&](int k) {
    rnea(k);
    return tau[0] + tau[last];
  });
  compare::time_algo(lib, "minimal", a, "gravity", d_g_s, count, [&](int k) {
    grav(k);
    return g[0] + g[last];
  });
  compare::time_algo(lib, "minimal", a, "mass_matrix", d_m_s, count, [&](int k) {
    mass(k);
    return M[0] + M[last] + M[n * n - 1];
  });
  const mjtSize nC = m->nC;
  compare::time_algo(lib, "minimal_sparse", a, "mass_matrix", d_ms_s, count, [&](int k) {
    mass_sparse(k);
    return d_ms->M[0] + d_ms->M[nC - 1];
  });
  compare::time_algo(lib, "minimal", a, "forward_dynamics", d_fd_s, count, [&](int k) {
    fwd(k);
    return qacc[0] + qacc[last];
  });
  compare::time_algo(lib, "full", a, "rnea", d_inv_s, count, [&](int k) {
    inverse(k);
    return d_inv->qfrc_inverse[0] + d_inv->qfrc_inverse[last];
  });
  compare::time_algo(lib, "full", a, "gravity", d_ginv_s, count, [&](int k) {
    grav_inverse(k);
    return d_ginv->qfrc_inverse[0] + d_ginv->qfrc_inverse[last];
  });
  compare::time_algo(lib, "full", a, "forward_dynamics", d_fwd_s, count, [&](int k) {
    forward(k);
    return d_fwd->qacc[0] + d_fwd->qacc[last];
  });
  for (mjData *d : {d_rnea, d_g, d_m, d_ms, d_fd, d_inv, d_ginv, d_fwd}) mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
