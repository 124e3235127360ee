#include "block_workspace.hpp"

namespace engine {

template <class L>
BlockWorkspaceT<L>::BlockWorkspaceT(const Model& m)
    : TreeData<L>(m), f_ground(m.numBodies()), f_other(m.numBodies()), target(m.numJoints()),
      torque_input(m.numJoints()), limit_force(m.numJoints()),
      limit_switched(m.numJoints(), 0), rebuild(m.numBodies(), 0), anchor(m.numGroundPoints()),
      ground_mode(m.numGroundPoints()), ground_force(m.numGroundPoints()), ground_points(m.numGroundPoints()),
      near_points(m.numGroundPoints(), 0), far_clean(m.numGroundPoints(), 0),
      slipped(m.numBodies(), 0), box_centre(m.numBoxes()), momentum_valid(false), self_contacts(kWidth, SelfContacts(m)) {
  for (GroundPoint& gp : ground_points) {
    gp.touching = gp.sticking = gp.must_slide = Mask(false);
    gp.fn = 0.0;
    for (int k = 0; k < 3; ++k) gp.onset.e[k] = 0.0;
  }
  if (m.options.sliding_friction_implicit) ground_slide.assign(m.numGroundPoints(), algebra::zero3<L>());
}

#define UBOT_BLOCK_WORKSPACE(L) template struct BlockWorkspaceT<L>;
UBOT_FOR_EACH_LANES(UBOT_BLOCK_WORKSPACE)
#undef UBOT_BLOCK_WORKSPACE

}  // namespace engine
