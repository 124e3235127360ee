#include "block_workspace.hpp"

namespace engine {

BlockWorkspace::BlockWorkspace(const Model& m)
    : R(m.numBodies()), p(m.numBodies()), v(m.numBodies()), c(m.numBodies()), pA(m.numBodies()),
      U(m.numBodies()), a(m.numBodies()), f_ext(m.numBodies()), f_ground(m.numBodies()), I(m.numBodies()),
      IA(m.numBodies()), implicit_body(m.numBodies()), f_other(m.numBodies()), D(m.numBodies()), u(m.numBodies()),
      S(m.numJoints()), q(m.numJoints()), qd(m.numJoints()), qdd(m.numJoints()), tau(m.numJoints()),
      implicit(m.numJoints()), target(m.numJoints()), torque_input(m.numJoints()), limit_force(m.numJoints()),
      anchor(m.numGroundPoints()), ground_mode(m.numGroundPoints()), ground_force(m.numGroundPoints()),
      ground_points(m.numGroundPoints()), box_centre(m.numBoxes()), momentum_valid(false) {
  for (GroundPoint& gp : ground_points) {
    gp.touching = gp.sticking = gp.must_slide = lanes::Mask(false);
    gp.fn = 0.0;
  }
  for (int l = 0; l < lanes::kLaneWidth; ++l) lane.emplace_back(m);
}

}  // namespace engine
