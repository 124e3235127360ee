// Box-box contacts inside the robot, one lane at a time (docs/engine.md,
// "Box-box"): the narrow phase and the velocity-level law.
#include <algorithm>
#include <cmath>

#include "box_box.hpp"
#include "self_contacts.hpp"

namespace engine {

namespace {

using Point = SelfContacts::Point;

// m/s: a slip slower than this has no direction to oppose; it gets no friction.
constexpr double kMinSlip = 1e-12;
// A top-up smaller than this fraction of a point's impulse so far counts as
// reached: not worth another articulated-body pass.
constexpr double kTopUpFraction = 1e-3;

// 1 / (effective mass) of body k of the pair alone, free, at point x along
// unit d (in L): 1/m + (r x d)' I_c^-1 (r x d), r from the centre of mass.
// Zero for a fixed root.
double inverseMassAlong(const Model& m, const PairBodies& pb, int k, const Vec3& x, const Vec3& d) {
  const int i = pb.body[k];
  if (i == 0 && m.options.fixed_base) return 0.0;
  const Vec3 com = pb.R[k] * m.inertia[i].com + pb.p[k];
  const Vec3 rd = (x - com).cross(d);
  const Vec3 body = pb.R[k].transpose() * rd;
  return 1.0 / m.inertia[i].mass + body.dot(m.inertia_com_inverse[i] * body);
}

void addImpulse(SelfContacts& sc, const Point& p, const Vec3& impulse, double h) {
  const Vec6 f = pointForce(p.x, impulse / h);  // on b
  sc.force[p.b] += f;
  sc.force[p.a] -= f;
  sc.touched[p.a] = sc.touched[p.b] = 1;
}

// Coulomb friction up to the impulse that would stop the slip, from the
// relative velocity vrel the point will have.
Vec3 frictionImpulse(const Model& m, const PairBodies& pb, const Point& p, const Vec3& vrel, int points) {
  const Vec3 vt = vrel - p.n.dot(vrel) * p.n;
  const double slip = vt.norm();
  if (!(slip > kMinSlip)) return Vec3::Zero();
  const Vec3 t = vt / slip;
  const double wt = inverseMassAlong(m, pb, 0, p.x, t) + inverseMassAlong(m, pb, 1, p.x, t);
  return -std::min(m.options.contact.self_friction * p.impulse, slip / (wt * points)) * t;
}

}  // namespace

// A velocity-level law: each contact point of the pair gets the normal
// impulse that brings its separation speed to depth / time_constant (at most
// self_max_speed), estimated first with the two bodies' own masses, shared
// among the pair's points. Joints only add effective mass, so the estimate
// never overshoots; correctSelfContacts then tops it up from the actual response
// of the whole robot. Appends the points; returns how many.
int addBoxPairContacts(const Model& m, int pair, const PairBodies& pb, const Vec3& centre_a, const Vec3& centre_b,
                    SelfContacts& sc) {
  const ContactParams& cp = m.options.contact;
  const double h = m.options.dt;
  const auto [ia, ib] = m.box_pairs[pair];
  const Box& A = m.boxes[ia];
  const Box& B = m.boxes[ib];
  const double reach = A.half.norm() + B.half.norm();  // broad phase: bounding spheres
  if ((centre_a - centre_b).squaredNorm() > reach * reach) return 0;
  const BoxGeom ga{pb.R[0] * A.pose.R, centre_a, A.half};
  const BoxGeom gb{pb.R[1] * B.pose.R, centre_b, B.half};
  BoxContact contacts[kMaxBoxContacts];
  const int nc = collideBoxes(ga, gb, contacts);
  int added = 0;
  for (int k = 0; k < nc; ++k) {
    const BoxContact& c = contacts[k];
    Point& p = sc.points[sc.count];
    p.a = A.body;
    p.b = B.body;
    p.x = c.point;
    p.n = c.normal;
    p.target = std::min(c.depth / cp.self_time_constant, cp.self_max_speed);
    p.inv_mass = nc * (inverseMassAlong(m, pb, 0, p.x, p.n) + inverseMassAlong(m, pb, 1, p.x, p.n));
    const Vec3 vrel = pointVelocity(pb.v[1], p.x) - pointVelocity(pb.v[0], p.x);
    p.impulse = std::max(0.0, (p.target - p.n.dot(vrel)) / p.inv_mass);
    p.friction = frictionImpulse(m, pb, p, vrel, nc);
    if (!(p.impulse > 0)) continue;  // separating fast enough: no contact
    addImpulse(sc, p, p.impulse * p.n + p.friction, h);
    ++sc.count;
    ++added;
  }
  return added;
}

// After an ABA: tops up the normal impulse of every point of lane l whose
// separation speed falls short of its target in the robot's actual
// response. Returns how many points were topped up.
int correctSelfContacts(const Model& m, SelfContacts& sc) {
  const double h = m.options.dt;
  int corrected = 0;
  for (int k = 0; k < sc.count; ++k) {
    Point& p = sc.points[k];
    // The relative velocity the point will have after this step's update.
    const Vec3 vrel = pointVelocity(sc.v[p.b] + h * sc.a[p.b], p.x) - pointVelocity(sc.v[p.a] + h * sc.a[p.a], p.x);
    const double more = (p.target - p.n.dot(vrel)) / p.inv_mass;
    if (!(more > kTopUpFraction * p.impulse)) continue;  // reached (or overshot) the target
    addImpulse(sc, p, more * p.n, h);
    p.impulse += more;
    ++corrected;
  }
  return corrected;
}

}  // namespace engine
