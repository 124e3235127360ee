#include "block_step.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <type_traits>

#include "block_contacts.hpp"
#include "block_dynamics.hpp"
#include "tree.hpp"

namespace engine {

using namespace lanes;

namespace {


// Float carries the momentum about each lane's root origin, not W's: about
// W's origin its orbital part m p x v, rounded by eps m |p| |v|, would land on
// the robot's own spin (docs/precision.md). Double keeps W's, and its bits.
constexpr bool kMomentumAboutRoot = std::is_same_v<Real, float>;

// Float keeps its positions small: the root position and the ground anchors
// enter the block relative to the lane's root origin at the start of the
// step, a double kept beside it (LaneOrigin), and the ground plane is moved
// to match; absolute positions rounded to float would carry ulp(|x|) of
// noise into the stiff ground springs (docs/precision.md). Double works in W.
constexpr bool kRelativePositions = std::is_same_v<Real, float>;
using Wide = lanes::DoubleLanes<kLaneWidth>;
struct LaneOrigin {
  Wide e[3];
};

// rad: below this rotation angle sin(theta/2)/theta is taken from its series
// 1/2 - theta^2/48 (its next term, theta^4/3840, is below 1e-27 there).
constexpr double kSeriesAngle = 1e-6;

// exp of the rotation vector r as a unit quaternion, times q, normalized:
// sin(theta/2)/theta with its series near zero.
void rotateQuat(const V3& r, Lanes q[4]) {
  const Lanes theta = lanes::sqrt(squaredNorm(r));
  const Lanes half = 0.5 * theta;
  const Mask big = theta > kSeriesAngle;
  const Lanes k = select(big, lanes::sin(half) / select(big, theta, Lanes(1.0)), 0.5 - theta * theta / 48.0);
  const Lanes dw = lanes::cos(half), dx = k * r.e[0], dy = k * r.e[1], dz = k * r.e[2];
  const Lanes w = dw * q[0] - dx * q[1] - dy * q[2] - dz * q[3];
  const Lanes x = dw * q[1] + dx * q[0] + dy * q[3] - dz * q[2];
  const Lanes y = dw * q[2] - dx * q[3] + dy * q[0] + dz * q[1];
  const Lanes z = dw * q[3] + dx * q[2] - dy * q[1] + dz * q[0];
  const Lanes inv = 1.0 / lanes::sqrt(w * w + x * x + y * y + z * z);
  q[0] = w * inv;
  q[1] = x * inv;
  q[2] = y * inv;
  q[3] = z * inv;
}

#if UBOT_BLOCK_KIND >= 3  // float lanes
Lanes narrow(const Wide& x) { return stdx::static_simd_cast<Lanes::Base>(x); }
Wide widen(const Lanes& x) { return stdx::static_simd_cast<Wide>(x.base()); }
#else
Lanes narrow(const Wide& x) { return x; }
Wide widen(const Lanes& x) { return x; }
#endif

// A block's inputs, targets and torques: all a step that does not load the
// state (Residency) takes from the batch.
void gatherInputs(const Model& m, const BatchState& s, int block, BlockWorkspace& w) {
  const int count = s.block(block).count;
  const Soa::RowsOf<const double> target = s.target.block(block), torque = s.torque.block(block);
  for (int j = 0; j < m.numJoints(); ++j) {
    w.target[j] = Soa::load<Lanes>(target.row(j), count);
    w.torque_input[j] = Soa::load<Lanes>(torque.row(j), count);
  }
}

// Float: the ground plane's offset in the frame of each lane's root origin.
Lanes groundOffset(const Model& m, const LaneOrigin& origin) {
  const Vec3& n = m.options.ground_normal;
  return narrow(m.options.ground_offset - (n.x() * origin.e[0] + n.y() * origin.e[1] + n.z() * origin.e[2]));
}

// Moves a block of the batch into lanes (BatchState::read, Soa::load) and
// back. The padding lanes of the last block repeat its first lane; they are
// stepped and thrown away.
void gather(const Model& m, const BatchState& s, int block, BlockWorkspace& w, LaneOrigin& origin) {
  const int first = s.block(block).first, count = s.block(block).count;
  s.read(first, count, w);
  using Rows = Soa::RowsOf<const double>;
  const auto load = [&]<class T = Lanes>(const Rows& a, int row) { return Soa::load<T>(a.row(row), count); };
  w.ground_offset = m.options.ground_offset;
  const Rows root_p = s.root_p.block(block);
  if constexpr (kRelativePositions) {
    for (int k = 0; k < 3; ++k) {
      origin.e[k] = load.operator()<Wide>(root_p, k);
      w.root_p.e[k] = 0.0;
    }
    w.ground_offset = groundOffset(m, origin);
  }
  // A position from W (float: less the lane's origin, in double).
  const auto position = [&](const Rows& a, int row, int k) {
    if constexpr (kRelativePositions)
      return narrow(load.operator()<Wide>(a, row) - origin.e[k]);
    else
      return load(a, row);
  };
  const Rows momentum = s.momentum.block(block), cog_offset = s.cog_offset.block(block);
  for (int k = 0; k < 6; ++k) w.momentum.e[k] = load(momentum, k);
  w.momentum_valid = load(s.momentum_valid.block(block), 0) > 0.0;
  for (int k = 0; k < 3; ++k) w.cog_offset.e[k] = load(cog_offset, k);
  gatherInputs(m, s, block, w);
  const Rows anchor = s.anchor.block(block), mode = s.ground_mode.block(block), force = s.ground_force.block(block);
  for (int r = 0; r < m.numGroundPoints(); ++r) {
    for (int k = 0; k < 3; ++k) w.anchor[r].e[k] = position(anchor, 3 * r + k, k);
    w.ground_mode[r] = load(mode, r);
    w.ground_force[r] = load(force, r);
  }
  std::fill(w.far_clean.begin(), w.far_clean.end(), 0);
}

// A float step that does not load (Residency): the positions re-based on
// each lane's new root origin as a scatter and a gather would do it, in the
// same double operations (so with the same bits), without the batch state.
void rebase(const Model& m, BlockWorkspace& w, LaneOrigin& origin) {
  LaneOrigin last;
  for (int k = 0; k < 3; ++k) {
    last.e[k].copy_from(w.lane_origin[k], stdx::element_aligned);
    origin.e[k] = last.e[k] + widen(w.root_p.e[k]);
    w.root_p.e[k] = 0.0;
  }
  w.ground_offset = groundOffset(m, origin);
  for (int r = 0; r < m.numGroundPoints(); ++r)
    for (int k = 0; k < 3; ++k) w.anchor[r].e[k] = narrow(Wide(last.e[k] + widen(w.anchor[r].e[k])) - origin.e[k]);
}

// A masked store: a full block writes its kept lanes in one instruction (an
// unmasked one when every lane is kept: float lanes then convert in
// registers, not element by element); the last, short block lane by lane.
enum class Stored { AllLanes, KeptLanes, LaneByLane };
template <class X>
void storeRow(const Soa::RowsOf<double>& a, int row, const typename X::mask_type& keep, Stored how, const X& x) {
  double* p = a.row(row);
  if (how == Stored::AllLanes) {
    x.copy_to(p, stdx::element_aligned);
    return;
  }
  if (how == Stored::KeptLanes) {
    stdx::where(keep, x).copy_to(p, stdx::element_aligned);
    return;
  }
  for (int l = 0; l < kLaneWidth; ++l)
    if (keep[l]) p[l] = x[l];
}

void scatter(const Model& m, const BlockWorkspace& w, int block, const bool keep[], const LaneOrigin& origin,
             BatchState& s) {
  Mask keep_mask(false);
  Wide::mask_type keep_wide(false);
  for (int l = 0; l < kLaneWidth; ++l) keep_mask[l] = keep_wide[l] = keep[l];
  const Stored how = s.block(block).count != kLaneWidth ? Stored::LaneByLane
                     : stdx::all_of(keep_mask)          ? Stored::AllLanes
                                                        : Stored::KeptLanes;
  using Rows = Soa::RowsOf<double>;
  const auto store = [&](const Rows& a, int row, const Lanes& x) { storeRow(a, row, keep_mask, how, x); };
  // A position, back in W (float: plus the lane's origin, in double).
  const auto storePosition = [&](const Rows& a, int row, const Lanes& x, int k) {
    if constexpr (kRelativePositions)
      storeRow(a, row, keep_wide, how, Wide(origin.e[k] + widen(x)));
    else
      store(a, row, x);
  };
  const Rows root_p = s.root_p.block(block), root_w = s.root_w.block(block), root_v = s.root_v.block(block);
  for (int k = 0; k < 3; ++k) {
    storePosition(root_p, k, w.root_p.e[k], k);
    store(root_w, k, w.root_twist.e[k]);
    store(root_v, k, w.root_twist.e[3 + k]);
  }
  const Rows root_quat = s.root_quat.block(block), momentum = s.momentum.block(block);
  for (int k = 0; k < 4; ++k) store(root_quat, k, w.root_quat[k]);
  for (int k = 0; k < 6; ++k) store(momentum, k, w.momentum.e[k]);
  store(s.momentum_valid.block(block), 0, maskToLanes(w.momentum_valid));
  const Rows cog_offset = s.cog_offset.block(block), q = s.q.block(block), qd = s.qd.block(block);
  for (int k = 0; k < 3; ++k) store(cog_offset, k, w.cog_offset.e[k]);
  for (int j = 0; j < m.numJoints(); ++j) {
    store(q, j, w.q[j]);
    store(qd, j, w.qd[j]);
  }
  const Rows anchor = s.anchor.block(block), mode = s.ground_mode.block(block), force = s.ground_force.block(block);
  for (int r = 0; r < m.numGroundPoints(); ++r) {
    for (int k = 0; k < 3; ++k) storePosition(anchor, 3 * r + k, w.anchor[r].e[k], k);
    store(mode, r, w.ground_mode[r]);
    store(force, r, w.ground_force[r]);
  }
}

// A lane is healthy while everything is finite and no speed runs away.
Mask healthy(const Model& m, const BlockWorkspace& w) {
  const double vmax = m.options.max_speed;
  const Lanes vmax2(vmax * vmax);
  Mask ok = squaredNorm(ang(w.root_twist)) < vmax2 && squaredNorm(lin(w.root_twist)) < vmax2;
  for (int k = 0; k < 3; ++k) ok = ok && lanes::isfinite(w.root_p.e[k]);
  for (int k = 0; k < 4; ++k) ok = ok && lanes::isfinite(w.root_quat[k]);
  for (int j = 0; j < m.numJoints(); ++j) ok = ok && lanes::isfinite(w.q[j]) && lanes::abs(w.qd[j]) < vmax;
  return ok;
}

void sumForces(const Model& m, BlockWorkspace& w, const ApartVector<V6>& f_other) {
  for (int i = 0; i < m.numBodies(); ++i)
    w.f_ext[i] = m.options.ground ? f_other[i] + w.f_ground[i] : f_other[i];
}

// The contact counts as of this load or store (Residency), for a replay.
void keepCounts(BlockWorkspace& w) {
  std::copy(std::begin(w.contact_points), std::end(w.contact_points), w.contact_points_stored);
  w.pass_counts_stored = w.pass_counts;
}
void restoreCounts(BlockWorkspace& w) {
  std::copy(std::begin(w.contact_points_stored), std::end(w.contact_points_stored), w.contact_points);
  w.pass_counts = w.pass_counts_stored;
}

}  // namespace

// One step of the block's lanes, all in lockstep (docs/engine.md, "The step").
bool UBOT_BLOCK_STEP_NS::stepBlock(const Model& m, BatchState& s, int block, long step_index, Residency r) {
  const BatchState::Block& b = s.block(block);
  BlockWorkspace& w = s.workspaces<Lanes>()[b.index];
  const int first = b.first, count = b.count;
  bool live[kLaneWidth];
  for (int l = 0; l < kLaneWidth; ++l) live[l] = l < count && !s.failed[first + l];
  LaneOrigin origin;
  if (r.load) {
    gather(m, s, block, w, origin);
    if (r.restore)
      restoreCounts(w);
    else
      keepCounts(w);
  } else {
    if constexpr (kRelativePositions) rebase(m, w, origin);
    gatherInputs(m, s, block, w);
  }
  if constexpr (kRelativePositions)
    for (int k = 0; k < 3; ++k) origin.e[k].copy_to(w.lane_origin[k], stdx::element_aligned);
  const double h = m.options.dt;
  const bool floating = !m.options.fixed_base;
  ApartVector<V6>& f_other = w.f_other;

  if (floating && !stdx::all_of(w.momentum_valid)) {  // a lane's first step: momentum from the state
    computePositions(m, w);
    computeVelocities(m, w);
    const V6 h0 = kMomentumAboutRoot ? spatialMomentumL(m, w) : spatialMomentumW(m, w);
    const V3 d0 = centerOfMassL(m, w);
    for (int k = 0; k < 6; ++k) w.momentum.e[k] = select(w.momentum_valid, w.momentum.e[k], h0.e[k]);
    for (int k = 0; k < 3; ++k) w.cog_offset.e[k] = select(w.momentum_valid, w.cog_offset.e[k], d0.e[k]);
  }
  // Symplectic Euler, positions first: q1 = q0 + h qd0, then qd1 = qd0 + h qdd(q1, qd0).
  // The root twist is (w; v_O), O the root origin, so v_O is the origin's velocity.
  const V3 step_p = Lanes(h) * lin(w.root_twist);
  w.root_p = w.root_p + step_p;
  rotateQuat(Lanes(h) * ang(w.root_twist), w.root_quat);
  for (int j = 0; j < m.numJoints(); ++j) w.q[j] += h * w.qd[j];
  computePositions(m, w);
  computeVelocities(m, w);
  // To the new root origin, n' = n - d x f, by the step the integrator took
  // (d = h v_O), not by the rounded difference of the positions: rounding
  // the origin to float moves the robot, not its momentum about itself.
  if constexpr (kMomentumAboutRoot)
    w.momentum = spatial(ang(w.momentum) - cross(step_p, lin(w.momentum)), lin(w.momentum));
  // The step moved the COM by c' - c, which is h P / M only to first order
  // (the links turn on arcs). Move the root by the rest, so that the COM
  // moves by exactly h P / M: then the momentum about W's origin changes by
  // the external impulse's moment alone and the momentum about the COM by the
  // external torque about it alone, as in the continuous problem; taken about
  // W alone, gravity's moment at the new COM put (c' - c - h P / M) x P of
  // spin on a free-falling robot each step (docs/engine.md, "Momentum").
  if (floating && m.options.com_follows_momentum) {
    const V3 P = lin(w.momentum);
    const V3 d = centerOfMassL(m, w);
    const V3 shift = Lanes(h / m.total_mass) * P - (step_p + d - w.cog_offset);
    w.root_p = w.root_p + shift;
    w.origin = w.origin + shift;
    if constexpr (kMomentumAboutRoot) w.momentum = spatial(ang(w.momentum) - cross(shift, P), P);
    w.cog_offset = d;
  }

  gravityForces(m, w, f_other);
  blockSelfContacts(m, w, live, f_other);
  for (int j = 0; j < m.numJoints(); ++j) w.limit_force[j] = 0.0;
  blockJointTorques(m, w);
  Lanes ground_points(0.0);
  if (m.options.ground) blockGroundContacts(m, w, ground_points);
  sumForces(m, w, f_other);
  articulatedBodyForward(m, w);
  PassCounts& pc = w.pass_counts;
  ++pc.steps;
  ++pc.passes;
  // More passes while some lane got a contact or limit state wrong: a vertex
  // that stuck but needed more friction than the cone allows slides, a limit
  // the new velocity would cross is switched on, a box-box point short of its
  // separation speed gets more impulse. A lane with nothing to correct gets
  // the same bits from a pass again (same inputs), so its result does not
  // depend on its neighbours. kMaxPasses bounds the work.
  constexpr int kMaxPasses = 4;
  for (int pass = 1; pass < kMaxPasses; ++pass) {
    const GroundCorrections ground =
        m.options.ground ? blockFinishGroundContacts(m, w, false) : GroundCorrections{};
    const Mask slips = ground.slips, normals = ground.normals, landings = ground.landings;
    const Mask limits = blockMissedLimits(m, w);
    const Mask pushes = blockCorrectSelfContacts(m, w, live, f_other);
    if (stdx::none_of(slips || normals || landings || limits || pushes)) break;
    ++pc.passes;
    pc.slips += stdx::any_of(slips);
    pc.normals += stdx::any_of(normals);
    pc.landings += stdx::any_of(landings);
    pc.limits += stdx::any_of(limits);
    pc.pushes += stdx::any_of(pushes);
    pc.lanes_needing += stdx::popcount(slips || normals || landings || limits || pushes);
    if (stdx::any_of(slips || normals || landings)) {
      Lanes unused(0.0);
      blockGroundContacts(m, w, unused, true);
    }
    if (stdx::any_of(limits)) blockJointTorques(m, w);
    sumForces(m, w, f_other);
    // A slip, a landing or a limit changes the implicit terms of the bodies
    // whose ground law was redone (slipped) or of the switched joints, so
    // their inertias and their ancestors'; a box-box top-up or a sliding
    // vertex's new normal force changes forces alone.
    if (stdx::any_of(slips || landings || limits))
      articulatedInertiasChanged(m, w, w.slipped.data(), w.limit_switched.data(), w.rebuild.data());
    articulatedForces(m, w);
  }
  if (m.options.ground) blockFinishGroundContacts(m, w, true);

  // Velocities. The root origin's classical acceleration is a_O + w x v_O.
  const V3 om = ang(w.root_twist), vo = lin(w.root_twist);
  w.root_twist = spatial(om + Lanes(h) * ang(w.a[0]), vo + Lanes(h) * (lin(w.a[0]) + cross(om, vo)));
  for (int j = 0; j < m.numJoints(); ++j) w.qd[j] += h * w.qdd[j];
  if (floating) {
    // dH/dt = external force, with the implicit part of the contact forces:
    // the momentum the new velocities must carry.
    for (int i = 0; i < m.numBodies(); ++i)
      if (w.has_implicit[i]) w.f_ext[i] -= mul(w.implicit_body[i], w.a[i]);
    w.momentum += Lanes(h) * (kMomentumAboutRoot ? externalForceL(m, w) : externalForceW(m, w));
    computeVelocities(m, w);
    if constexpr (kMomentumAboutRoot)
      conserveMomentumL(m, w, w.momentum);
    else
      conserveMomentum(m, w, w.momentum);
  }
  w.momentum_valid = Mask(floating);

  const Mask ok = healthy(m, w);
  if (!r.store) {  // a failed lane's last good state is not in the batch: the caller steps again
    for (int l = 0; l < kLaneWidth; ++l)
      if (live[l] && !ok[l]) return false;
    for (int l = 0; l < kLaneWidth; ++l)
      if (live[l]) w.contact_points[l] += ground_points[l] + w.contacts[l];
    return true;
  }
  bool keep[kLaneWidth];
  for (int l = 0; l < kLaneWidth; ++l) {
    keep[l] = live[l] && ok[l];
    if (!live[l]) continue;
    if (!ok[l]) {  // frozen at its last good state
      s.failed[first + l] = 1;
      s.failed_step[first + l] = step_index;
      continue;
    }
    w.contact_points[l] += ground_points[l] + w.contacts[l];
  }
  scatter(m, w, block, keep, origin, s);
  keepCounts(w);
  return true;
}

}  // namespace engine
