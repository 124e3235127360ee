#pragma once
// One robot's kinematics and dynamics intermediates, sized once from the
// model: for the scalar functions (kinematics.hpp, dynamics.hpp: COG,
// energies, reference dynamics) and a block lane's box-box contacts. The
// step's own scratch is BlockWorkspace. All spatial quantities are in frame L
// (world-aligned, origin at the root origin; docs/engine.md).
#include <vector>

#include "model.hpp"

namespace engine {

struct Workspace {
  explicit Workspace(const Model& m)
      : R(m.numBodies()), p(m.numBodies()), v(m.numBodies()), c(m.numBodies()),
        I(m.numBodies()), IA(m.numBodies()), pA(m.numBodies()), U(m.numBodies()),
        a(m.numBodies()), f_ext(m.numBodies()), D(m.numBodies()), u(m.numBodies()),
        S(m.numJoints()), q(m.numJoints()), qd(m.numJoints()), qdd(m.numJoints()),
        tau(m.numJoints()), implicit(m.numJoints()),
        self_points(8 * m.box_pairs.size()), box_centre(m.numBoxes()),
        implicit_body(m.numBodies(), Mat6::Zero()) {}

  Vec3 origin = Vec3::Zero();   // L's origin in W (the root origin)
  // Per body: pose in L, spatial velocity, velocity-product acceleration
  // v x (S qd), spatial inertia, articulated inertia and bias force, ABA
  // terms, spatial acceleration, and external force (gravity + contacts).
  std::vector<Mat3> R;
  std::vector<Vec3> p;
  std::vector<Vec6> v, c;
  std::vector<Mat6> I, IA;
  std::vector<Vec6> pA, U, a, f_ext;
  std::vector<double> D, u;
  // Per joint: motion subspace in L, and the joint-space state and inputs.
  std::vector<Vec6> S;
  std::vector<double> q, qd, qdd, tau;
  std::vector<double> implicit;  // h*c + h^2*k of springs integrated implicitly (ABA's D += it)
  // This step's box-box contact points (capacity: 8 per collision pair).
  struct SelfPoint {
    int a = 0, b = 0;               // bodies; the normal points from a to b
    Vec3 x = Vec3::Zero(), n = Vec3::Zero();  // point and normal, in L
    double target = 0;              // separation speed aimed for
    double inv_mass = 0;            // (1/m_a + 1/m_b along n, free bodies) * points of the pair
    double impulse = 0;             // normal impulse so far
    Vec3 friction = Vec3::Zero();   // friction impulse (on b)
  };
  std::vector<SelfPoint> self_points;
  int num_self_points = 0;
  std::vector<Vec3> box_centre;     // per box, in L (for the box-box broad phase)
  // Per body: the h*C + h^2*K of the ground contacts integrated implicitly
  // (the ABA adds it to the body's inertia; docs/engine.md).
  std::vector<Mat6> implicit_body;
  Vec6 root_twist = Vec6::Zero();
  Vec6 root_force = Vec6::Zero();  // applied at the root (the ABA's input)
};

}  // namespace engine
