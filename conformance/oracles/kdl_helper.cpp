// The Orocos KDL oracle: kdl_parser reads the URDF into a KDL::Tree, getChain takes
// root -> tip, and KDL's own solvers compute. Written for semdyn's conformance suite.
//
// usage: kdl_helper URDF ROOT TIP WRENCH_SEGMENT < states > results
// stdin, one line per state: "q..., qd..., qdd..., tau..., fext" as 4·n + 6 numbers
// separated by spaces, the wrench (force, torque) on segment WRENCH_SEGMENT in its
// tip frame. stdout: "joints" and "segment" lines first, then per state the lines
// "tau", "tau_ext", "g", "c", "m" (row-major), "fd".
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

static void print(const char *what, const KDL::JntArray &v) {
  std::printf("%s", what);
  for (unsigned i = 0; i < v.rows(); ++i) std::printf(" %.17g", v(i));
  std::printf("\n");
}

int main(int argc, char **argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: kdl_helper URDF ROOT TIP WRENCH_SEGMENT < states\n");
    return 2;
  }
  KDL::Tree tree;
  if (!kdl_parser::treeFromFile(argv[1], tree)) {
    std::fprintf(stderr, "kdl_parser could not read %s\n", argv[1]);
    return 1;
  }
  KDL::Chain chain;
  if (!tree.getChain(argv[2], argv[3], chain)) {
    std::fprintf(stderr, "no chain from %s to %s\n", argv[2], argv[3]);
    return 1;
  }
  const unsigned n = chain.getNrOfJoints();
  const unsigned ns = chain.getNrOfSegments();
  unsigned pushed_segment = ns;
  for (unsigned s = 0; s < ns; ++s)
    if (chain.getSegment(s).getName() == argv[4]) pushed_segment = s;
  if (pushed_segment == ns) {
    std::fprintf(stderr, "no segment %s in the chain\n", argv[4]);
    return 1;
  }
  std::printf("joints");
  for (unsigned s = 0; s < ns; ++s) {
    const KDL::Segment &seg = chain.getSegment(s);
    if (seg.getJoint().getType() != KDL::Joint::Fixed)
      std::printf(" %s", seg.getJoint().getName().c_str());
  }
  std::printf("\n");
  // Each segment's inertia as KDL holds it: mass, CoG and the rotational inertia
  // about the tip origin, in tip axes (RigidBodyInertia::getRotationalInertia).
  for (unsigned s = 0; s < ns; ++s) {
    const KDL::Segment &seg = chain.getSegment(s);
    const KDL::RigidBodyInertia &I = seg.getInertia();
    const KDL::Vector c = I.getCOG();
    const KDL::RotationalInertia R = I.getRotationalInertia();
    std::printf("segment %s %.17g %.17g %.17g %.17g", seg.getName().c_str(), I.getMass(),
                c.x(), c.y(), c.z());
    for (int k = 0; k < 9; ++k) std::printf(" %.17g", R.data[k]);
    std::printf("\n");
  }
  const KDL::Vector gravity(0.0, 0.0, -9.81);
  KDL::ChainIdSolver_RNE id(chain, gravity);
  KDL::ChainDynParam dyn(chain, gravity);
  KDL::ChainFdSolver_RNE fd(chain, gravity);
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::vector<double> x;
    double v;
    while (in >> v) x.push_back(v);
    if (x.size() != 4 * n + 6) {
      std::fprintf(stderr, "a state line has %zu numbers, expected %u\n", x.size(), 4 * n + 6);
      return 1;
    }
    KDL::JntArray q(n), qd(n), qdd(n), tau_in(n), out(n);
    for (unsigned i = 0; i < n; ++i) {
      q(i) = x[i];
      qd(i) = x[n + i];
      qdd(i) = x[2 * n + i];
      tau_in(i) = x[3 * n + i];
    }
    KDL::Wrenches none(ns, KDL::Wrench::Zero());
    if (id.CartToJnt(q, qd, qdd, none, out) < 0) return 1;
    print("tau", out);
    KDL::Wrenches pushed(ns, KDL::Wrench::Zero());
    pushed[pushed_segment] = KDL::Wrench(KDL::Vector(x[4 * n], x[4 * n + 1], x[4 * n + 2]),
                                 KDL::Vector(x[4 * n + 3], x[4 * n + 4], x[4 * n + 5]));
    if (id.CartToJnt(q, qd, qdd, pushed, out) < 0) return 1;
    print("tau_ext", out);
    if (dyn.JntToGravity(q, out) < 0) return 1;
    print("g", out);
    if (dyn.JntToCoriolis(q, qd, out) < 0) return 1;
    print("c", out);
    KDL::JntSpaceInertiaMatrix m(n);
    if (dyn.JntToMass(q, m) < 0) return 1;
    std::printf("m");
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j) std::printf(" %.17g", m(i, j));
    std::printf("\n");
    if (fd.CartToJnt(q, qd, tau_in, none, out) < 0) return 1;
    print("fd", out);
  }
  return 0;
}
