#include <algorithm>
#include <cmath>

#include "contacts.hpp"

namespace engine {
namespace {

enum Mode { kFree = 0, kSliding = 1, kSticking = 2 };

// Adds G P G^T to the body's implicit term, G = [skew(x); 1] mapping a point
// force at x to a spatial force (and G^T a twist to the point's velocity).
void addPointImplicit(Mat6& C, const Vec3& x, const Mat3& P) {
  const Mat3 X = skew(x);
  const Mat3 XP = X * P;
  C.topLeftCorner<3, 3>() += XP * X.transpose();
  C.topRightCorner<3, 3>() += XP;
  C.bottomLeftCorner<3, 3>() += XP.transpose();
  C.bottomRightCorner<3, 3>() += P;
}

Vec3 loadVec(const std::vector<double>& a, int slot) { return Vec3(a[3 * slot], a[3 * slot + 1], a[3 * slot + 2]); }
void storeVec(std::vector<double>& a, int slot, const Vec3& v) {
  a[3 * slot] = v.x();
  a[3 * slot + 1] = v.y();
  a[3 * slot + 2] = v.z();
}

}  // namespace

// Implicit laws: with the point's velocity after the step v1 = v + h a, a
// spring-damper f = -k (s + h v1) - c v1 splits into an explicit part
// -k s - (c + h k) v and -(h c + h^2 k) a, which the ABA takes as extra
// inertia of the body (docs/engine.md).
int applyGroundContacts(const Model& m, Workspace& ws) {
  const Options& o = m.options;
  const ContactParams& cp = o.contact;
  const double h = o.dt;
  const Vec3 n = o.ground_normal;
  const Mat3 nn = n * n.transpose();
  const Mat3 tangent = Mat3::Identity() - nn;
  const double imp_n = h * cp.damping + h * h * cp.stiffness;
  const double imp_t = h * cp.tangent_damping + h * h * cp.tangent_stiffness;
  for (int i = 0; i < m.numBodies(); ++i) {
    ws.f_ground[i].setZero();
    ws.implicit_body[i].setZero();
  }
  int active = 0;
  for (int b = 0; b < m.numBoxes(); ++b) {
    const Box& box = m.boxes[b];
    const int i = box.body;
    const Vec3 centre = ws.R[i] * box.pose.p + ws.p[i];
    // A vertex touches only if depth - h vn > 0: bound |vn| by the box's
    // fastest point, and skip a box none of whose vertices can reach the
    // ground this step (a box in the air: a leg, a raised end), and then
    // each vertex that cannot. kMargin keeps the test conservative under
    // rounding.
    constexpr double kMargin = 1e-9;
    const double radius = box.half.norm();
    const double reach = h * (pointVelocity(ws.v[i], centre).norm() + ang(ws.v[i]).norm() * radius) + kMargin;
    if (o.ground_offset - n.dot(centre + ws.origin) + radius + reach < 0) {
      for (int k = 0; k < 8; ++k) ws.ground_points[8 * b + k] = Workspace::GroundPoint{};
      continue;
    }
    const Mat3 R = ws.R[i] * box.pose.R;
    // Each vertex's depth is the centre's minus +-half_j (n . axis_j): three
    // dot products rule out the vertices that cannot touch.
    const double centre_depth = o.ground_offset - n.dot(centre + ws.origin);
    const Vec3 rise = box.half.cwiseProduct(R.transpose() * n);
    for (int k = 0; k < 8; ++k) {
      const int slot = 8 * b + k;
      Workspace::GroundPoint& gp = ws.ground_points[slot];
      const Vec3 corner((k & 1) ? box.half.x() : -box.half.x(), (k & 2) ? box.half.y() : -box.half.y(),
                        (k & 4) ? box.half.z() : -box.half.z());
      const double rough_depth = centre_depth - ((k & 1) ? rise.x() : -rise.x()) - ((k & 2) ? rise.y() : -rise.y()) -
                                 ((k & 4) ? rise.z() : -rise.z());
      if (rough_depth + reach < 0) {
        gp = Workspace::GroundPoint{};
        continue;
      }
      const Vec3 x = centre + R * corner;  // in L
      const Vec3 xw = x + ws.origin;       // in W
      const double depth = o.ground_offset - n.dot(xw);
      const Vec3 vel = pointVelocity(ws.v[i], x);
      const double vn = n.dot(vel);
      const Vec3 vt = tangent * vel;
      const Vec3 on_plane = xw + depth * n;
      // Normal: spring-damper on the depth predicted for the end of the step,
      // pushing only; a fast vertex is caught before it goes in (speculative).
      const double predicted = depth - h * vn;
      const double fn = cp.stiffness * predicted - cp.damping * vn;
      const bool touching = predicted > 0 && fn > 0;
      const int was = static_cast<int>(ws.ground_mode[slot]);
      Vec3 anchor = loadVec(ws.anchor, slot);
      // A vertex that lands slides (no normal force known yet, so no friction
      // this step); a sliding one sticks when it has (nearly) stopped or its
      // slip reversed against the last friction force (anchor - on_plane).
      bool sticking = touching && was == kSticking;
      if (touching && was == kSliding) {
        const Vec3 last_friction = tangent * (anchor - on_plane);
        sticking = vt.norm() < cp.stick_speed || vt.dot(last_friction) > 0;
        if (sticking) anchor = on_plane;
      }
      sticking = sticking && !gp.must_slide;
      Vec3 ft = Vec3::Zero();
      if (sticking) {
        ft = -cp.tangent_stiffness * (tangent * (on_plane - anchor)) - (cp.tangent_damping + h * cp.tangent_stiffness) * vt;
      } else if (touching) {
        // Sliding: Coulomb against the slip with the last step's normal force
        // (capped by this step's explicit one as the vertex lifts off).
        const double limit = cp.ground_friction * std::min(ws.ground_force[slot], fn);
        const double speed = vt.norm();
        if (speed > 0) ft = -limit / speed * vt;
      }
      gp.touching = touching;
      gp.sticking = sticking;
      gp.x = x;
      gp.on_plane = on_plane;
      gp.anchor = anchor;
      gp.fn = touching ? fn : 0.0;
      gp.ft = ft;
      if (!touching) continue;
      ++active;
      ws.f_ground[i] += pointForce(x, fn * n + ft);
      addPointImplicit(ws.implicit_body[i], x, imp_n * nn + (sticking ? imp_t : 0.0) * tangent);
    }
  }
  return active;
}

int finishGroundContacts(const Model& m, Workspace& ws, bool commit) {
  const Options& o = m.options;
  const ContactParams& cp = o.contact;
  const double h = o.dt;
  const Vec3 n = o.ground_normal;
  const Mat3 tangent = Mat3::Identity() - n * n.transpose();
  const double imp_n = h * cp.damping + h * h * cp.stiffness;
  const double imp_t = h * cp.tangent_damping + h * h * cp.tangent_stiffness;
  int violations = 0;
  for (int b = 0; b < m.numBoxes(); ++b) {
    const int i = m.boxes[b].body;
    for (int k = 0; k < 8; ++k) {
      const int slot = 8 * b + k;
      Workspace::GroundPoint& gp = ws.ground_points[slot];
      if (!gp.touching) {  // free: its anchor is never read
        if (commit) {
          ws.ground_mode[slot] = kFree;
          ws.ground_force[slot] = 0;
          gp.must_slide = false;
        }
        continue;
      }
      Vec3 anchor = gp.on_plane;
      int mode = kFree;
      double fn = 0;
      if (gp.touching) {
        // The point's share of the body's spatial acceleration, and with it
        // the implicit part of its forces.
        const Vec3 acc = pointVelocity(ws.a[i], gp.x);
        fn = std::max(0.0, gp.fn - imp_n * n.dot(acc));
        Vec3 ft = gp.ft;
        mode = kSliding;
        if (gp.sticking) {
          ft -= imp_t * (tangent * acc);
          const double limit = cp.ground_friction * fn;
          if (ft.norm() > limit) {
            // Static friction exceeded: slide, with the force on the cone.
            ++violations;
            gp.must_slide = true;
            ft *= limit / ft.norm();
          } else {
            mode = kSticking;
          }
        }
        // A sliding anchor remembers the friction's direction.
        anchor = mode == kSticking ? gp.anchor : Vec3(gp.on_plane + ft / cp.tangent_stiffness);
      }
      if (!commit) continue;
      storeVec(ws.anchor, slot, anchor);
      ws.ground_mode[slot] = mode;
      ws.ground_force[slot] = fn;
      gp.must_slide = false;
    }
  }
  return violations;
}

}  // namespace engine
