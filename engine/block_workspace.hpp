#pragma once
// Every intermediate of one block's step: kLaneWidth robots in lockstep, one
// SIMD lane each. Sized once from the model, so a step never allocates. All
// spatial quantities are in each lane's frame L (world-aligned, origin at its
// root origin; docs/engine.md).
#include <vector>

#include "lanes.hpp"
#include "model.hpp"
#include "workspace.hpp"

namespace engine {

struct BlockWorkspace {
  explicit BlockWorkspace(const Model& m);

  // Per body: pose in L, velocity, velocity product, inertia, articulated
  // inertia and bias, ABA terms, acceleration, external force, the ground's
  // share of it and the implicit contact term h C + h^2 K.
  std::vector<lanes::M3> R;
  std::vector<lanes::V3> p;
  std::vector<lanes::V6> v, c, pA, U, a, f_ext, f_ground;
  std::vector<lanes::M6> I, IA, implicit_body;
  std::vector<lanes::V6> f_other;  // gravity and box-box contacts (f_ext = f_other + f_ground)
  std::vector<lanes::Lanes> D, u;
  // Per joint: motion subspace in L, state, inputs, torque, implicit limit
  // term, and the limit switched on by a later pass (+1 upper, -1 lower, 0).
  std::vector<lanes::V6> S;
  std::vector<lanes::Lanes> q, qd, qdd, tau, implicit, target, torque_input, limit_force;
  // Per box vertex: the persistent contact state (anchor in W, mode 0 free /
  // 1 sliding / 2 sticking, last normal force) and this step's contact.
  struct GroundPoint {
    lanes::Mask touching, sticking, must_slide;
    lanes::V3 x, on_plane, anchor, ft;  // point in L; projection, anchor in W; explicit friction
    lanes::Lanes fn;                    // explicit normal force
  };
  std::vector<lanes::V3> anchor;
  std::vector<lanes::Lanes> ground_mode, ground_force;
  std::vector<GroundPoint> ground_points;
  std::vector<lanes::V3> box_centre;  // per box, in L
  // Root state and the momentum the integrator conserves.
  lanes::V3 origin, root_p;
  lanes::Lanes root_quat[4];  // w, x, y, z
  lanes::V6 root_twist, momentum;
  lanes::Mask momentum_valid;
  // Box-box contacts are sparse and branchy: each lane keeps its own points
  // in a scalar workspace (only R, p, v, a of the two bodies are copied in).
  std::vector<Workspace> lane;
  int contacts[lanes::kLaneWidth] = {};
};

}  // namespace engine
