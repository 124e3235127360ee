#pragma once
// Every intermediate of one block's step: a register's worth of robots in
// lockstep, one SIMD lane each, in double (L = LanesD) or float (LanesF). Sized once from the model, so a step never allocates. All
// spatial quantities are in each lane's frame L (world-aligned, origin at its
// root origin; docs/engine.md).
#include <vector>

#include "model.hpp"
#include "tree.hpp"

namespace engine {

// One lane's box-box contact points of a step (docs/engine.md, "Box-box"),
// and the forces they put on the bodies. Contacts are sparse and branchy, so
// they are found and pushed lane by lane, on doubles.
struct SelfContacts {
  explicit SelfContacts(const Model& m)
      : points(8 * m.box_pairs.size()), force(m.numBodies(), Vec6::Zero()), touched(m.numBodies(), 0),
        v(m.numBodies(), Vec6::Zero()), a(m.numBodies(), Vec6::Zero()) {}
  struct Point {
    int a = 0, b = 0;                         // bodies; the normal points from a to b
    Vec3 x = Vec3::Zero(), n = Vec3::Zero();  // point and normal, in L
    double target = 0;                        // separation speed aimed for
    double inv_mass = 0;                      // (1/m_a + 1/m_b along n, free bodies) * points of the pair
    double impulse = 0;                       // normal impulse so far
    Vec3 friction = Vec3::Zero();             // friction impulse (on b)
  };
  ApartVector<Point> points;  // capacity: 8 per collision pair
  int count = 0;
  ApartVector<Vec6> force;    // per body, in L; zero where touched is 0
  ApartVector<unsigned char> touched;  // per body: force got an impulse since it was last handed on
  ApartVector<Vec6> v, a;     // per body, in L: the lane's velocities and accelerations, for the top-up
};

// Running counts of a block's steps and of its articulated-body passes, with
// why each corrective pass ran (a pass can have several reasons) and how many
// of the block's lanes needed it: what lockstep costs, for the benchmarks.
struct PassCounts {
  long steps = 0, passes = 0, slips = 0, limits = 0, pushes = 0, normals = 0, landings = 0, lanes_needing = 0;
};

// Aligned, and each of its arrays apart (apart.hpp): the blocks of a batch
// are stepped on different threads, each writing its workspace throughout.
template <class L>
struct alignas(kApartBytes) BlockWorkspaceT : TreeData<L> {
  using Mask = typename L::mask_type;
  using V3 = algebra::V3<L>;
  using V6 = algebra::V6<L>;
  static constexpr int kWidth = static_cast<int>(L::size());
  explicit BlockWorkspaceT(const Model& m);

  // Per body: the ground's share of the external force and the rest
  // (gravity and box-box contacts): f_ext = f_other + f_ground.
  ApartVector<V6> f_ground, f_other;
  // Per joint: servo target and given torque (inputs), and the limit
  // switched on by a later pass (+1 upper, -1 lower, 0).
  ApartVector<L> target, torque_input, limit_force;
  // Per joint: 1 when the last blockMissedLimits switched its limit on in
  // any lane; per body: articulatedInertiasChanged's scratch.
  ApartVector<unsigned char> limit_switched, rebuild;
  // Per box vertex: the persistent contact state (the anchor, in W or, in
  // float, from the lane's root origin; mode 0 free / 1 sliding / 2
  // sticking; the last normal force) and this step's contact.
  struct GroundPoint {
    Mask touching, sticking, must_slide;
    V3 x, on_plane, ft;  // point in L; its projection on the ground; explicit friction
    Mask lands_stuck;    // a sliding vertex that stopped: its anchor is on_plane, not the kept one
    V3 onset;                    // the friction on the cone when its stick broke (blockFinishGroundContacts)
    L fn;                       // explicit normal force
    L n_step;                   // this step's actual normal force, once its friction is redone
    Mask redone;                // its friction was redone with n_step in this step
    Mask slipping;              // sliding at stick_speed or faster (a slower one sticks next step)
    // A vertex in the ground that the step's start judged leaving, but whose
    // new velocity keeps it in: switched on by blockFinishGroundContacts.
    Mask must_touch;
    // Under the implicit sliding law: a sliding vertex whose implicit normal
    // force came out pulling, so its friction (mu times it) would push along
    // the slip; it slides without friction for the step.
    Mask lifts;
    L depth, vn;  // depth and normal speed at the step's start (depth < 0 where not computed)
  };
  ApartVector<V3> anchor;
  // The ground plane's offset along its normal, in the frame the block's
  // positions (root position, anchors) are given in: W in double, W moved to
  // each lane's root origin in float (block_step.cpp).
  L ground_offset;
  ApartVector<L> ground_mode, ground_force;
  ApartVector<GroundPoint> ground_points;
  // The ground points the step's ground law computed (in slot order; the
  // rest are out of reach in every lane, free, their force 0): the ones
  // blockFinishGroundContacts visits.
  ApartVector<int> near_points;
  int near_count = 0;
  // Per ground point: 1 while it has stayed out of reach since it was last
  // cleared and committed free (nothing to write again); 0 after a load.
  ApartVector<unsigned char> far_clean;
  // Per ground point, only under Options::sliding_friction_implicit (else
  // empty, so the default law's points stay small): the friction per newton
  // of normal force of a sliding vertex (0 elsewhere).
  ApartVector<V3> ground_slide;
  // Per body: 1 when one of its vertices was found beyond the friction cone
  // by the last blockFinishGroundContacts without commit, in any lane.
  ApartVector<unsigned char> slipped;
  ApartVector<V3> box_centre;  // per box, in L
  // The momentum the integrator conserves, about W's origin.
  V6 momentum;
  Mask momentum_valid;
  V3 cog_offset;  // the COM in L at the block's positions (BatchState::cog_offset)
  // Per lane: its box-box contacts, and how many points they had.
  ApartVector<SelfContacts> self_contacts;
  int contacts[kWidth] = {};
  double contact_points[kWidth] = {};  // per lane: ground + box-box contact points so far
  PassCounts pass_counts;
  // Float: each lane's root origin in W, in double, that the block's
  // positions are taken from (block_step.cpp), kept for a step that does not load.
  alignas(64) double lane_origin[3][kWidth] = {};
  // Both as of the block's last load or store (block_step.hpp, Residency).
  double contact_points_stored[kWidth] = {};
  PassCounts pass_counts_stored;
};

#ifdef UBOT_FLOAT_LANES
inline namespace f32 {
#else
inline namespace f64 {
#endif
// This build's block workspace.
using BlockWorkspace = BlockWorkspaceT<lanes::Lanes>;
}  // namespace f32 / f64

}  // namespace engine
