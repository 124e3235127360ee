#include "block_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "box_cull.hpp"
#include "self_contacts.hpp"

namespace engine {

using namespace lanes;

namespace {

constexpr double kFree = 0, kSliding = 1, kSticking = 2;

V3 tangential(const Vec3& n, const V3& x) { return x - dot(n, x) * broadcast(n); }
Lanes norm(const V3& a) { return lanes::sqrt(squaredNorm(a)); }

// C += G P G^T with G = [skew(x); 1] and P = a n n^T + b (1 - n n^T).
void addPointImplicit(M6& C, const V3& x, const Vec3& n, const Lanes& a, const Lanes& b) {
  Lanes P[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P[i][j] = (a - b) * (n[i] * n[j]) + (i == j ? b : Lanes(0.0));
  const Lanes zero(0.0);
  const Lanes X[3][3] = {{zero, -x.e[2], x.e[1]}, {x.e[2], zero, -x.e[0]}, {-x.e[1], x.e[0], zero}};
  Lanes XP[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) XP[i][j] = X[i][0] * P[0][j] + X[i][1] * P[1][j] + X[i][2] * P[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      C(i, j) += XP[i][0] * X[j][0] + XP[i][1] * X[j][1] + XP[i][2] * X[j][2];
      C(i, 3 + j) += XP[i][j];
      C(3 + i, j) += XP[j][i];
      C(3 + i, 3 + j) += P[i][j];
    }
}

// C += a G d (G n)^T with G = [skew(x); 1]: the implicit term of a point
// force a d (n . acc), not symmetric.
void addPointImplicitOuter(M6& C, const V3& x, const V3& d, const Vec3& n, const Lanes& a) {
  const V3 nb = broadcast(n);
  const V6 gd = pointForce(x, a * d), gn = pointForce(x, nb);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) C(r, c) += gd.e[r] * gn.e[c];
}

void clearPoint(BlockWorkspace::GroundPoint& gp) {
  gp.touching = Mask(false);
  gp.lands_stuck = Mask(false);
  gp.sticking = Mask(false);
  gp.must_slide = Mask(false);
  gp.redone = Mask(false);
  gp.slipping = Mask(false);
  gp.must_touch = Mask(false);
  gp.lifts = Mask(false);
  gp.depth = -1.0;
  gp.fn = 0.0;
  gp.ft = zero3();
}

// A vertex out of the ground's reach in every lane: this step's point
// cleared and its state committed free (blockFinishGroundContacts does not
// visit it), with no sliding friction under the implicit law.
template <bool kImplicit>
void clearFar(BlockWorkspace& w, int slot) {
  if (w.far_clean[slot]) return;
  clearPoint(w.ground_points[slot]);
  if constexpr (kImplicit) w.ground_slide[slot] = zero3();
  w.ground_mode[slot] = kFree;
  w.ground_force[slot] = 0.0;
  w.far_clean[slot] = 1;
}

// A vertex the law found free in every lane: no force, and its anchor kept.
void clearContact(BlockWorkspace::GroundPoint& gp) {
  gp.touching = Mask(false);
  gp.sticking = Mask(false);
  gp.slipping = Mask(false);
  gp.lands_stuck = Mask(false);
  gp.fn = 0.0;
  gp.ft = zero3();
}

// m: a face axis must separate a pair by more than this in a lane for the
// lane to skip the narrow phase (box_cull.hpp; float's sums round by about
// 1e-8 m here).
constexpr double kCullMargin = std::is_same_v<Real, float> ? 1e-5 : 1e-9;

PairBodies pairBodies(const BlockWorkspace& w, int l, int a, int b) {
  return {{a, b}, {lane(w.R[a], l), lane(w.R[b], l)}, {lane(w.p[a], l), lane(w.p[b], l)},
          {lane(w.v[a], l), lane(w.v[b], l)}};
}

// Adds lane l's box-box forces to f_other and clears them: only the bodies
// an impulse touched.
void addForces(const Model& m, SelfContacts& sc, int l, ApartVector<V6>& f_other) {
  for (int i = 0; i < m.numBodies(); ++i) {
    if (!sc.touched[i]) continue;
    for (int e = 0; e < 6; ++e) f_other[i].e[e][l] += static_cast<Real>(sc.force[i][e]);
    sc.force[i].setZero();
    sc.touched[i] = 0;
  }
}

// The ground law, with the implicit sliding law (kImplicit) or without it: a
// separate instance each, so the default law's code is not burdened by the other's.
template <bool kImplicit>
void groundContacts(const Model& m, BlockWorkspace& w, Lanes& count, bool only_slipped) {
  const Options& o = m.options;
  const ContactParams& cp = o.contact;
  const double h = o.dt;
  const Vec3 n = o.ground_normal;
  const V3 nb = broadcast(n);
  const double imp_n = h * cp.damping + h * h * cp.stiffness;
  const double imp_t = h * cp.tangent_damping + h * h * cp.tangent_stiffness;
  // Sized with the workspace when the model has the law; once here if it was
  // switched on after.
  if constexpr (kImplicit)
    if (w.ground_slide.size() != w.ground_points.size())
      w.ground_slide.assign(w.ground_points.size(), zero3());
  if (!only_slipped) w.near_count = 0;
  for (int i = 0; i < m.numBodies(); ++i) {
    if (only_slipped && !w.slipped[i]) continue;
    w.f_ground[i] = zero6();
    if (w.has_implicit[i]) setZero(w.implicit_body[i]);
    w.has_implicit[i] = 0;
  }
  for (int b = 0; b < m.numBoxes(); ++b) {
    const Box& box = m.boxes[b];
    const int i = box.body;
    if (only_slipped && !w.slipped[i]) continue;
    const V3 centre = mul(w.R[i], box.pose.p) + w.p[i];
    // A vertex touches only if depth - h vn > 0. |vn| is at most the box's
    // fastest point: skip a box none of whose vertices can reach the ground
    // in any lane, then each such vertex (kMargin: conservative under rounding).
    constexpr double kMargin = 1e-9;
    const double radius = box.half.norm();
    const Lanes reach = h * (norm(pointVelocity(w.v[i], centre)) + norm(ang(w.v[i])) * radius) + kMargin;
    const Lanes centre_depth = w.ground_offset - dot(n, centre + w.origin);
    if (stdx::all_of(centre_depth + radius + reach < 0.0)) {
      for (int k = 0; k < 8; ++k) clearFar<kImplicit>(w, 8 * b + k);
      continue;
    }
    const M3 R = mul(w.R[i], box.pose.R);
    // How far each half extent rises along the normal: half_k (R^T n)_k.
    const V3 n_box = mulTransposed(R, nb);
    const V3 rise = {{box.half.x() * n_box.e[0], box.half.y() * n_box.e[1], box.half.z() * n_box.e[2]}};
    for (int k = 0; k < 8; ++k) {
      const int slot = 8 * b + k;
      BlockWorkspace::GroundPoint& gp = w.ground_points[slot];
      const Vec3 sign = cornerSigns(k);
      const Lanes rough_depth = centre_depth - sign.x() * rise.e[0] - sign.y() * rise.e[1] - sign.z() * rise.e[2];
      if (stdx::all_of(rough_depth + reach < 0.0)) {
        clearFar<kImplicit>(w, slot);
        continue;
      }
      if (!only_slipped) w.near_points[w.near_count++] = slot;
      w.far_clean[slot] = 0;
      const V3 x = centre + mul(R, boxCorner(box.half, k));  // in L
      const V3 xw = x + w.origin;
      const Lanes depth = w.ground_offset - dot(n, xw);
      const V3 vel = pointVelocity(w.v[i], x);
      const Lanes vn = dot(n, vel);
      const V3 on_plane = xw + depth * nb;
      // Normal: spring-damper on the depth predicted for the end of the step,
      // pushing only (speculative: a fast vertex is caught before it goes in).
      const Lanes predicted = depth - h * vn;
      const Lanes fn = cp.stiffness * predicted - cp.damping * vn;
      const Mask touching = (predicted > 0.0 && fn > 0.0) || gp.must_touch;
      gp.x = x;
      gp.depth = depth;
      gp.vn = vn;
      gp.on_plane = on_plane;
      if (stdx::none_of(touching)) {  // near but free in every lane: what the law below gives then
        clearContact(gp);
        if constexpr (kImplicit) w.ground_slide[slot] = zero3();
        continue;
      }
      const V3 vt = tangential(n, vel);
      const Lanes& was = w.ground_mode[slot];
      // A landing vertex slides (no normal force known yet); a sliding one
      // sticks when it has (nearly) stopped or its slip reversed against the
      // last friction force (anchor - on_plane).
      const V3 last_friction = tangential(n, w.anchor[slot] - on_plane);
      const Mask stops = norm(vt) < cp.stick_speed || dot(vt, last_friction) > 0.0;
      const Mask lands_stuck = touching && was == kSliding && stops;
      const V3 anchor = select(lands_stuck, on_plane, w.anchor[slot]);
      const Mask sticking = ((touching && was == kSticking) || lands_stuck) && !gp.must_slide;
      const V3 ft_stick = -cp.tangent_stiffness * tangential(n, on_plane - anchor) -
                          Lanes(cp.tangent_damping + h * cp.tangent_stiffness) * vt;
      // Sliding: Coulomb against the slip with the last step's normal force
      // (capped by this step's explicit one as the vertex lifts off), or with
      // this step's once a corrective pass has found it.
      // A vertex switched on by its new velocity has no explicit force to cap it.
      const Lanes n_used = select(gp.redone, gp.n_step,
                                  select(gp.must_touch, w.ground_force[slot], lanes::min(w.ground_force[slot], fn)));
      const Lanes limit = cp.ground_friction * n_used;
      const Lanes speed = norm(vt);
      const Mask moving = touching && speed > 0.0;
      // A vertex whose stick broke in this step slides against the force that
      // broke it (the impending slip), not against its slip velocity, which
      // is round-off for one that was at rest (docs/engine.md, "Friction").
      const Lanes onset = norm(gp.onset);
      const Mask breaks = gp.must_slide && touching && onset > 0.0 && Mask(o.slip_onset_breaking_force);
      const V3 ft_slide = select(breaks, (limit / select(breaks, onset, Lanes(1.0))) * gp.onset,
                                 select(moving, (-limit / select(moving, speed, Lanes(1.0))) * vt, zero3()));
      // Implicit law: mu times the normal force at the step's end, along the
      // same direction: mu d (fn - imp_n n.a), its explicit part here.
      V3 slide = zero3();
      if constexpr (kImplicit) {
        const Mask slides = touching && !sticking && !gp.lifts;
        slide = select(slides && breaks, (cp.ground_friction / select(breaks, onset, Lanes(1.0))) * gp.onset,
                       select(slides && moving, (-cp.ground_friction / select(moving, speed, Lanes(1.0))) * vt, zero3()));
      }
      const V3 ft = select(sticking, ft_stick,
                           select(touching, kImplicit ? onlyWhere(touching, fn) * slide : ft_slide, zero3()));
      gp.touching = touching;
      gp.sticking = sticking;
      gp.lands_stuck = lands_stuck;
      gp.fn = onlyWhere(touching, fn);
      gp.ft = ft;
      if constexpr (kImplicit) w.ground_slide[slot] = slide;
      gp.slipping = touching && !sticking && speed >= cp.stick_speed;
      count += maskToLanes(touching);
      const V6 f = pointForce(x, gp.fn * nb + ft);
      for (int e = 0; e < 6; ++e) w.f_ground[i].e[e] += onlyWhere(touching, f.e[e]);
      addPointImplicit(w.implicit_body[i], x, n, onlyWhere(touching, Lanes(imp_n)), onlyWhere(sticking, Lanes(imp_t)));
      if constexpr (kImplicit) addPointImplicitOuter(w.implicit_body[i], x, slide, n, Lanes(imp_n));
      w.has_implicit[i] = 1;
    }
  }
}

template <bool kImplicit>
GroundCorrections finishGroundContacts(const Model& m, BlockWorkspace& w, bool commit) {
  const Options& o = m.options;
  const ContactParams& cp = o.contact;
  const double h = o.dt;
  const Vec3 n = o.ground_normal;
  const double imp_n = h * cp.damping + h * h * cp.stiffness;
  const double imp_t = h * cp.tangent_damping + h * h * cp.tangent_stiffness;
  const bool this_step = o.sliding_friction_this_step;
  Mask violations(false), normals(false), landings(false);
  if (!commit) std::fill(w.slipped.begin(), w.slipped.end(), 0);
  // Only the points the ground law computed: the rest are free, committed so.
  for (int near = 0; near < w.near_count; ++near) {
    const int slot = w.near_points[near];
    const int i = m.boxes[slot / 8].body;
    BlockWorkspace::GroundPoint& gp = w.ground_points[slot];
    if (!commit) {
      // A vertex in the ground that the step's start judged leaving (its
      // predicted depth or force not positive) but that the step's new
      // velocity keeps in it: switched on, since its spring-damper at the
      // step's end pushes. Without it a stiff ground (h^2 k above about
      // twice a vertex's mass) lets a resting vertex touch every other step
      // only, with no friction (docs/engine.md, "Box-ground").
      const Mask free_in = !gp.touching && gp.depth > 0.0 && Mask(o.landing_by_new_velocity);
      if (stdx::any_of(free_in)) {
        const Lanes vn1 = gp.vn + h * dot(n, pointVelocity(w.a[i], gp.x));
        const Mask lands = free_in && gp.depth - h * vn1 > 0.0 &&
                           cp.stiffness * (gp.depth - h * vn1) - cp.damping * vn1 > 0.0;
        if (stdx::any_of(lands)) {
          w.slipped[i] = 1;
          landings = landings || lands;
          gp.must_touch = gp.must_touch || lands;
        }
      }
    }
    if (stdx::none_of(gp.touching)) {  // free everywhere: its anchor is never read
      if (commit) {
        w.ground_mode[slot] = kFree;
        w.ground_force[slot] = 0.0;
        gp.must_slide = Mask(false);
        gp.redone = Mask(false);
        gp.must_touch = Mask(false);
        gp.lifts = Mask(false);
      }
      continue;
    }
    // The point's share of the body's spatial acceleration gives the
    // implicit part of its forces.
    const V3 acc = pointVelocity(w.a[i], gp.x);
    const Lanes fn_linear = gp.fn - imp_n * dot(n, acc);
    const Lanes fn = onlyWhere(gp.touching, lanes::max(Lanes(0.0), fn_linear));
    if (!commit && kImplicit) {
      const Mask pulls =
          gp.touching && !gp.sticking && !gp.lifts && fn_linear < 0.0 && squaredNorm(w.ground_slide[slot]) > 0.0;
      if (stdx::any_of(pulls)) {  // redone as a slip is: ground law for the body, whole pass
        w.slipped[i] = 1;
        violations = violations || pulls;
        gp.lifts = gp.lifts || pulls;
      }
    }
    V3 ft = select(gp.sticking, gp.ft - imp_t * tangential(n, acc),
                   kImplicit ? fn * w.ground_slide[slot] : gp.ft);
    const Lanes limit = cp.ground_friction * fn;
    const Lanes size = norm(ft);
    // Static friction exceeded: slide, with the force on the cone.
    const Mask beyond = gp.sticking && size > limit;
    violations = violations || beyond;
    if (stdx::any_of(beyond)) w.slipped[i] = 1;
    gp.must_slide = gp.must_slide || beyond;
    ft = select(beyond, (limit / select(beyond, size, Lanes(1.0))) * ft, ft);
    gp.onset = select(beyond, ft, gp.onset);
    const Mask sticks = gp.sticking && !beyond;
    if (!commit && this_step) {
      // Coulomb with this step's normal force: a sliding vertex whose
      // normal force came out off the one its friction used is redone with
      // it, once per step (so no iteration can run away where friction
      // presses a box harder into the ground). Not yet one whose stick
      // broke: its normal force here is that of the stick's far larger
      // friction; the pass that slides it gives the one to use. Nor one
      // slower than stick_speed, which sticks next step: at rest (landing)
      // its slip's direction is round-off's.
      const Mask sliding = gp.slipping && !gp.redone;
      const Lanes n_used = lanes::min(w.ground_force[slot], gp.fn);  // as blockGroundContacts, not yet redone
      const Mask off = sliding && lanes::abs(fn - n_used) > cp.normal_redo * lanes::max(fn, n_used);
      if (stdx::any_of(off)) {
        w.slipped[i] = 1;
        normals = normals || off;
        gp.redone = gp.redone || off;
        gp.n_step = select(off, fn, gp.n_step);
      }
    }
    if (!commit) continue;
    // A sliding anchor remembers the friction's direction.
    const V3 kept = select(gp.lands_stuck, gp.on_plane, w.anchor[slot]);  // as blockGroundContacts took it
    const V3 anchor = select(sticks, kept, gp.on_plane + (1.0 / cp.tangent_stiffness) * ft);
    w.anchor[slot] = select(gp.touching, anchor, w.anchor[slot]);
    w.ground_mode[slot] = select(sticks, Lanes(kSticking), onlyWhere(gp.touching, Lanes(kSliding)));
    w.ground_force[slot] = fn;
    gp.must_slide = Mask(false);
    gp.redone = Mask(false);
    gp.must_touch = Mask(false);
    gp.lifts = Mask(false);
  }
  return {violations, normals, landings};
}

}  // namespace

void blockGroundContacts(const Model& m, BlockWorkspace& w, Lanes& count, bool only_slipped) {
  if (m.options.sliding_friction_implicit)
    groundContacts<true>(m, w, count, only_slipped);
  else
    groundContacts<false>(m, w, count, only_slipped);
}

GroundCorrections blockFinishGroundContacts(const Model& m, BlockWorkspace& w, bool commit) {
  return m.options.sliding_friction_implicit ? finishGroundContacts<true>(m, w, commit)
                                             : finishGroundContacts<false>(m, w, commit);
}

void blockSelfContacts(const Model& m, BlockWorkspace& w, const bool live[], ApartVector<V6>& f_other) {
  for (int l = 0; l < kLaneWidth; ++l) {
    w.contacts[l] = 0;
    w.self_contacts[l].count = 0;
  }
  if (m.box_pairs.empty()) return;
  for (int b = 0; b < m.numBoxes(); ++b) {
    const Box& box = m.boxes[b];
    w.box_centre[b] = mul(w.R[box.body], box.pose.p) + w.p[box.body];
  }
  for (int k = 0; k < static_cast<int>(m.box_pairs.size()); ++k) {
    const auto [ia, ib] = m.box_pairs[k];
    const double reach = m.boxes[ia].half.norm() + m.boxes[ib].half.norm();
    Mask near = squaredNorm(w.box_centre[ia] - w.box_centre[ib]) <= reach * reach;
    if (stdx::none_of(near)) continue;
    const Box& A = m.boxes[ia];
    const Box& B = m.boxes[ib];
    near = near && !separatedOnFaceAxes(mul(w.R[A.body], A.pose.R), A.half, mul(w.R[B.body], B.pose.R), B.half,
                                        w.box_centre[ib] - w.box_centre[ia], kCullMargin);
    if (stdx::none_of(near)) continue;
    for (int l = 0; l < kLaneWidth; ++l) {
      if (!near[l] || !live[l]) continue;
      SelfContacts& sc = w.self_contacts[l];
      const PairBodies pb = pairBodies(w, l, m.boxes[ia].body, m.boxes[ib].body);
      w.contacts[l] += addBoxPairContacts(m, k, pb, lane(w.box_centre[ia], l), lane(w.box_centre[ib], l), sc);
    }
  }
  for (int l = 0; l < kLaneWidth; ++l)
    if (w.contacts[l] != 0) addForces(m, w.self_contacts[l], l, f_other);
}

Mask blockCorrectSelfContacts(const Model& m, BlockWorkspace& w, const bool live[], ApartVector<V6>& f_other) {
  Mask corrected(false);
  for (int l = 0; l < kLaneWidth; ++l) {
    SelfContacts& sc = w.self_contacts[l];
    if (!live[l] || sc.count == 0) continue;
    for (int k = 0; k < sc.count; ++k)  // the bodies the points are on
      for (const int i : {sc.points[k].a, sc.points[k].b}) {
        sc.v[i] = lane(w.v[i], l);
        sc.a[i] = lane(w.a[i], l);
      }
    if (correctSelfContacts(m, sc) == 0) continue;
    corrected[l] = true;
    addForces(m, sc, l, f_other);
  }
  return corrected;
}

}  // namespace engine
