#include "block_workspace.hpp"

namespace engine {

BlockWorkspace::BlockWorkspace(const Model& m)
    : TreeData<lanes::Lanes>(m), f_ground(m.numBodies()), f_other(m.numBodies()), target(m.numJoints()),
      torque_input(m.numJoints()), limit_force(m.numJoints()), anchor(m.numGroundPoints()),
      ground_mode(m.numGroundPoints()), ground_force(m.numGroundPoints()), ground_points(m.numGroundPoints()),
      slipped(m.numBodies(), 0), box_centre(m.numBoxes()), momentum_valid(false), self_contacts(lanes::kLaneWidth, SelfContacts(m)) {
  for (GroundPoint& gp : ground_points) {
    gp.touching = gp.sticking = gp.must_slide = lanes::Mask(false);
    gp.fn = 0.0;
  }
}

}  // namespace engine
