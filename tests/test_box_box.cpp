// Box-box contacts (engine/box_box.cpp) against known answers, FCL, and brute
// force. The figures printed as "[ stats ]" are quoted in docs/box_box.md.
#include "engine/box_box.hpp"
#include "engine/box_cull.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <new>
#include <numbers>
#include <random>
#include <vector>

#include <ccd/ccd.h>
#include <ccd/vec3.h>
#include <fcl/narrowphase/collision.h>

// Count heap allocations, to check that collideBoxes never allocates.
static std::atomic<long> gAllocations{0};
void* operator new(std::size_t n) {
  ++gAllocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// Out of line, so GCC does not pair the inlined free() with a new-expression.
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using engine::BoxContact;
using engine::BoxGeom;
using engine::collideBoxes;
using engine::kMaxBoxContacts;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kEdgeFudgeRatio = 1.05;  // as in box_box.cpp (and ODE, FCL)
constexpr double kPi = std::numbers::pi;

BoxGeom box(const Vector3d& half, const Vector3d& p, const Matrix3d& R = Matrix3d::Identity()) {
  return BoxGeom{R, p, half};
}

struct Result {
  int n = 0;
  BoxContact c[kMaxBoxContacts];
  double maxDepth() const {
    double m = 0;
    for (int i = 0; i < n; ++i) m = std::max(m, c[i].depth);
    return m;
  }
};
Result collide(const BoxGeom& a, const BoxGeom& b) {
  Result r;
  r.n = collideBoxes(a, b, r.c);
  return r;
}

// ---- Independent references: brute force over the 8 vertices -------------

Vector3d vertex(const BoxGeom& g, int i) {
  return g.p + g.R * Vector3d(i & 1 ? g.half.x() : -g.half.x(), i & 2 ? g.half.y() : -g.half.y(),
                              i & 4 ? g.half.z() : -g.half.z());
}
// Support function h(u) = max over the vertices of u . v.
double support(const BoxGeom& g, const Vector3d& u) {
  double m = -1e300;
  for (int i = 0; i < 8; ++i) m = std::max(m, u.dot(vertex(g, i)));
  return m;
}
// Translation of b along +u that separates the boxes: h_a(u) + h_b(-u).
double pushAlong(const BoxGeom& a, const BoxGeom& b, const Vector3d& u) {
  return support(a, u) + support(b, -u);
}
// SAT by brute force: least separating push over the 15 axes, both signs.
struct Sat { double all = 1e300, face = 1e300, edge = 1e300; };
Sat referenceSat(const BoxGeom& a, const BoxGeom& b) {
  Sat s;
  auto test = [&](const Vector3d& u, double& slot) {
    const double d = std::min(pushAlong(a, b, u), pushAlong(a, b, -u));
    slot = std::min(slot, d);
    s.all = std::min(s.all, d);
  };
  for (int k = 0; k < 3; ++k) test(a.R.col(k), s.face), test(b.R.col(k), s.face);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Vector3d L = a.R.col(i).cross(b.R.col(j));
      if (L.norm() > 1e-12) test(L.normalized(), s.edge);
    }
  return s;
}

// Penetration depth sampled over a Fibonacci sphere of directions u: the
// least push h_a(u) + h_b(-u). An upper bound, within R * spacing of the truth.
double sampledDepth(const BoxGeom& a, const BoxGeom& b, int samples) {
  double best = 1e300;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < samples; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / samples, r = std::sqrt(1.0 - z * z);
    best = std::min(best, pushAlong(a, b, Vector3d(r * std::cos(golden * i), r * std::sin(golden * i), z)));
  }
  return best;
}

// Exact penetration depth by brute force, knowing nothing of the 15 axes: the
// distance from the origin to the boundary of the Minkowski difference A - B
// (64 vertex differences) = the least offset over all planes through 3 of
// them that have every one of them on one side.
double hullDepth(const BoxGeom& a, const BoxGeom& b) {
  Vector3d m[64];
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) m[8 * i + j] = vertex(a, i) - vertex(b, j);
  double best = 1e300;
  for (int i = 0; i < 64; ++i)
    for (int j = i + 1; j < 64; ++j)
      for (int k = j + 1; k < 64; ++k) {
        Vector3d n = (m[j] - m[i]).cross(m[k] - m[i]);
        if (n.norm() < 1e-12) continue;  // (nearly) collinear
        n.normalize();
        const double offset = n.dot(m[i]);
        bool above = false, below = false;
        for (int l = 0; l < 64 && !(above && below); ++l) {
          const double s = n.dot(m[l]) - offset;
          above |= s > 1e-13, below |= s < -1e-13;
        }
        if (!above) best = std::min(best, offset);        // outward normal n
        else if (!below) best = std::min(best, -offset);  // outward normal -n
      }
  return best;
}

// ---- Random poses: boxes of 3-12 cm, overlapping or near -----------------

Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}
Vector3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vector3d(g(rng), g(rng), g(rng)).normalized();
}
// Even draws: both orientations uniform, b's centre within the sum of the
// circumradii (edge and vertex contacts are common). Odd draws: b resting on a
// face of a, slightly tilted, penetration in [-1, 4] mm (the usual face case).
std::pair<BoxGeom, BoxGeom> randomPair(std::mt19937_64& rng, int i) {
  std::uniform_real_distribution<double> h(0.015, 0.06), u01(0.0, 1.0);
  BoxGeom a = box(Vector3d(h(rng), h(rng), h(rng)), Vector3d(u01(rng), u01(rng), u01(rng)),
                  randomRotation(rng));
  BoxGeom b = box(Vector3d(h(rng), h(rng), h(rng)), Vector3d::Zero(), randomRotation(rng));
  if (i % 2 == 0) {
    const double reach = a.half.norm() + b.half.norm();
    b.p = a.p + randomUnit(rng) * reach * std::cbrt(u01(rng)) * 1.05;
  } else {
    const double tilt = 0.1 * u01(rng), yaw = 2 * kPi * u01(rng);
    b.R = a.R * AngleAxisd(yaw, Vector3d::UnitZ()) *
          AngleAxisd(tilt, Vector3d(u01(rng) - 0.5, u01(rng) - 0.5, 0).normalized());
    const Vector3d up = a.R.col(2);
    const Vector3d offset = a.R * Vector3d((2 * u01(rng) - 1) * a.half.x(),
                                           (2 * u01(rng) - 1) * a.half.y(), 0);
    const double gap = -0.001 + 0.005 * u01(rng);  // penetration, m
    b.p = a.p + offset + up * (a.half.z() - gap);
    b.p += up * (b.p.dot(up) + support(b, -up));  // lift b's lowest point to the face
  }
  return {a, b};
}

// ---- FCL -------------------------------------------------------------------

fcl::Transform3d pose(const BoxGeom& g) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = g.R;
  t.translation() = g.p;
  return t;
}
std::shared_ptr<fcl::Convexd> convexBox(const Vector3d& half) {
  auto v = std::make_shared<std::vector<fcl::Vector3d>>();
  for (int i = 0; i < 8; ++i)
    v->emplace_back(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                    i & 4 ? half.z() : -half.z());
  auto f = std::make_shared<std::vector<int>>(std::vector<int>{
      4, 0, 4, 6, 2, 4, 1, 3, 7, 5, 4, 0, 1, 5, 4, 4, 2, 6, 7, 3, 4, 0, 2, 3, 1, 4, 4, 5, 7, 6});
  return std::make_shared<fcl::Convexd>(v, 6, f);
}
struct FclResult { bool hit = false, negative = false; int n = 0; double maxDepth = 0; };
FclResult fclCollide(const fcl::CollisionGeometryd& ga, const BoxGeom& a,
                     const fcl::CollisionGeometryd& gb, const BoxGeom& b,
                     fcl::GJKSolverType solver, bool contacts) {
  fcl::CollisionRequestd req(16, contacts);
  req.gjk_solver_type = solver;
  fcl::CollisionResultd res;
  FclResult r;
  r.hit = fcl::collide(&ga, pose(a), &gb, pose(b), req, res) > 0;
  r.n = static_cast<int>(res.numContacts());
  for (int i = 0; contacts && i < r.n; ++i) {
    const double d = res.getContact(i).penetration_depth;
    r.maxDepth = std::max(r.maxDepth, std::abs(d));  // |d|: see the Convexd case below
    r.negative |= d < 0;
  }
  return r;
}

// ---- 1. Known answers --------------------------------------------------------

TEST(BoxBox, FaceFaceAxisAligned) {
  const Vector3d h(0.5, 0.5, 0.5);
  const Result r = collide(box(h, Vector3d::Zero()), box(h, Vector3d(0.99, 0, 0)));
  ASSERT_EQ(r.n, 4);
  for (int i = 0; i < r.n; ++i) {
    EXPECT_NEAR((r.c[i].normal - Vector3d::UnitX()).norm(), 0, 1e-15);
    EXPECT_NEAR(r.c[i].depth, 0.01, 1e-14);
    EXPECT_NEAR(r.c[i].point.x(), 0.495, 1e-14);  // midway between x = 0.49 and 0.5
    EXPECT_NEAR(std::abs(r.c[i].point.y()), 0.5, 1e-14);
    EXPECT_NEAR(std::abs(r.c[i].point.z()), 0.5, 1e-14);
  }
}

TEST(BoxBox, RotatedSquareOnLargerBoxGivesOctagon) {
  // Cube of half side 0.5 turned 45 deg about z, 2 mm into the 1.2 x 1.2 top
  // face of the base: its corners stick out, the footprint is an octagon with
  // vertices at (+-0.6, +-(0.5 sqrt2 - 0.6)) and (+-(0.5 sqrt2 - 0.6), +-0.6).
  const BoxGeom base = box(Vector3d(0.6, 0.6, 0.5), Vector3d::Zero());
  const Matrix3d R = AngleAxisd(kPi / 4, Vector3d::UnitZ()).toRotationMatrix();
  const Result r = collide(base, box(Vector3d(0.5, 0.5, 0.5), Vector3d(0, 0, 0.998), R));
  ASSERT_EQ(r.n, 8);
  const double s = 0.5 * std::sqrt(2.0) - 0.6;
  for (int i = 0; i < r.n; ++i) {
    const Vector3d& q = r.c[i].point;
    EXPECT_NEAR((r.c[i].normal - Vector3d::UnitZ()).norm(), 0, 1e-15);
    EXPECT_NEAR(r.c[i].depth, 0.002, 1e-14);
    EXPECT_NEAR(q.z(), 0.499, 1e-14);
    const double big = std::max(std::abs(q.x()), std::abs(q.y()));
    const double small = std::min(std::abs(q.x()), std::abs(q.y()));
    EXPECT_NEAR(big, 0.6, 1e-14);
    EXPECT_NEAR(small, s, 1e-14);
  }
  // A smaller cube (half 0.3) turned 45 deg lies inside the face: 4 corners.
  const Result r4 = collide(base, box(Vector3d(0.3, 0.3, 0.3), Vector3d(0, 0, 0.798), R));
  ASSERT_EQ(r4.n, 4);
  for (int i = 0; i < r4.n; ++i) {
    EXPECT_NEAR(r4.c[i].depth, 0.002, 1e-14);
    EXPECT_NEAR(r4.c[i].point.head<2>().norm(), 0.3 * std::sqrt(2.0), 1e-14);
  }
}

TEST(BoxBox, Separated) {
  const Vector3d h(0.5, 0.5, 0.5);
  EXPECT_EQ(collide(box(h, Vector3d::Zero()), box(h, Vector3d(1.001, 0, 0))).n, 0);
  EXPECT_EQ(collide(box(h, Vector3d::Zero()), box(h, Vector3d(0.7, 0.7, 1.2))).n, 0);
}

// Cube a turned 45 deg about x (top edge along x at z = h sqrt2), cube b
// turned 45 deg about y (bottom edge along y), b above a at height D: the only
// separating axis is x cross y = z, and the depth is 2 h sqrt2 - D.
TEST(BoxBox, EdgeOnEdgeCrossing) {
  const double h = 0.04, top = h * std::sqrt(2.0);
  const Matrix3d Ra = AngleAxisd(kPi / 4, Vector3d::UnitX()).toRotationMatrix();
  const Matrix3d Rb = AngleAxisd(kPi / 4, Vector3d::UnitY()).toRotationMatrix();
  const BoxGeom a = box(Vector3d(h, h, h), Vector3d::Zero(), Ra);
  for (double depth : {1e-6, 1e-3, 5e-3}) {
    const Result r = collide(a, box(Vector3d(h, h, h), Vector3d(0, 0, 2 * top - depth), Rb));
    ASSERT_EQ(r.n, 1);
    EXPECT_NEAR(r.c[0].depth, depth, 1e-15);
    EXPECT_NEAR((r.c[0].normal - Vector3d::UnitZ()).norm(), 0, 1e-15);
    EXPECT_NEAR((r.c[0].point - Vector3d(0, 0, top - depth / 2)).norm(), 0, 1e-15);
  }
  // Only the edge axis separates these (all 6 face axes overlap).
  const BoxGeom b = box(Vector3d(h, h, h), Vector3d(0, 0, 2 * top + 1e-6), Rb);
  EXPECT_GT(referenceSat(a, b).face, 0.01);
  EXPECT_EQ(collide(a, b).n, 0);
}

TEST(BoxBox, EdgeRestingOnFaceGivesTwoContacts) {
  // b tilted 0.3 rad about x: its lowest edge (along x) is 1 mm into a's top.
  // The edge axis y x x' is parallel to z and ties with the face axis; the
  // face wins and the edge is clipped to a's face: 2 contacts.
  const Vector3d h(0.04, 0.04, 0.04);
  const Matrix3d R = AngleAxisd(0.3, Vector3d::UnitX()).toRotationMatrix();
  BoxGeom b = box(h, Vector3d(0.05, 0.01, 0), R);
  b.p.z() = 0.04 - 0.001 + (b.p.z() + support(b, -Vector3d::UnitZ()));
  const Result r = collide(box(h, Vector3d::Zero()), b);
  ASSERT_EQ(r.n, 2);
  for (int i = 0; i < r.n; ++i) {
    EXPECT_NEAR(r.c[i].depth, 0.001, 1e-15);
    EXPECT_NEAR(r.c[i].normal.z(), 1.0, 1e-15);
  }
  // b's edge spans x in [0.01, 0.09]; a's face ends at x = 0.04.
  EXPECT_NEAR(std::min(r.c[0].point.x(), r.c[1].point.x()), 0.01, 1e-15);
  EXPECT_NEAR(std::max(r.c[0].point.x(), r.c[1].point.x()), 0.04, 1e-15);
}

TEST(BoxBox, NearlyParallelEdgesStayFaceContacts) {
  // Tiny rotations make the edge cross products (near) zero.
  const Vector3d h(0.04, 0.04, 0.04);
  for (double angle : {0.0, 1e-15, 1e-12, 1e-9, 1e-6}) {
    const Matrix3d R = AngleAxisd(angle, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Result r = collide(box(h, Vector3d::Zero()), box(h, Vector3d(0.01, 0.02, 0.079), R));
    ASSERT_EQ(r.n, 4) << angle;
    EXPECT_NEAR(r.maxDepth(), 0.001, 1e-7) << angle;
    EXPECT_NEAR(r.c[0].normal.z(), 1.0, 1e-12) << angle;
  }
}

TEST(BoxBox, NoAllocationAndDeterministic) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const auto [a, b] = randomPair(rng, i);
    BoxContact c1[kMaxBoxContacts], c2[kMaxBoxContacts];
    const long before = gAllocations.load();
    const int n1 = collideBoxes(a, b, c1), n2 = collideBoxes(a, b, c2);
    EXPECT_EQ(gAllocations.load(), before);
    ASSERT_EQ(n1, n2);
    for (int k = 0; k < n1; ++k) {
      EXPECT_EQ(c1[k].point, c2[k].point);
      EXPECT_EQ(c1[k].normal, c2[k].normal);
      EXPECT_EQ(c1[k].depth, c2[k].depth);
    }
  }
}

// ---- 2. Against FCL (and libccd's own EPA) -------------------------------------

// libccd's GJK + EPA on the two vertex sets: an independent penetration depth.
void ccdSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const BoxGeom& g = *static_cast<const BoxGeom*>(obj);
  const Vector3d local = g.R.transpose() * Vector3d(ccdVec3X(dir), ccdVec3Y(dir), ccdVec3Z(dir));
  const Vector3d v = g.p + g.R * local.cwiseSign().cwiseProduct(g.half);
  ccdVec3Set(out, v.x(), v.y(), v.z());
}
bool ccdDepth(const BoxGeom& a, const BoxGeom& b, double* depth) {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = ccdSupport;
  ccd.support2 = ccdSupport;
  ccd.max_iterations = 1000;
  ccd.epa_tolerance = 1e-12;
  ccd_vec3_t dir, pos;
  return ccdGJKPenetration(&a, &b, &ccd, depth, &dir, &pos) == 0;
}

TEST(BoxBox, AgainstFcl) {
  std::mt19937_64 rng(20261214);
  const int kPoses = 4000;
  int overlapping = 0, separated = 0, touching = 0, boolMismatch = 0, edgeCases = 0;
  int fclDeeper = 0, ccdFailed = 0, epaNegative = 0, epaOff = 0, epaMissed = 0;
  double devFcl = 0, oursOverFcl = -1, devSolvers = 0, fclOver = 0, fclRatio = 1, ccdDev = 0, oursOverCcd = -1;
  double epaOver = 0, epaUnder = 0, mprOver = 0, mprUnder = 0;
  for (int i = 0; i < kPoses; ++i) {
    const auto [a, b] = randomPair(rng, i);
    const Sat sat = referenceSat(a, b);
    const Result ours = collide(a, b);
    if (std::abs(sat.all) < 1e-9) { ++touching; continue; }  // within the margin of touching
    const bool hit = sat.all > 0;
    hit ? ++overlapping : ++separated;
    EXPECT_EQ(ours.n > 0, hit) << i;
    const fcl::Boxd ga(2 * a.half), gb(2 * b.half);
    for (auto solver : {fcl::GST_LIBCCD, fcl::GST_INDEP})
      if (fclCollide(ga, a, gb, b, solver, false).hit != hit) ++boolMismatch;
    if (!hit) continue;

    // Our depths never exceed the minimum depth; libccd's EPA agrees with it.
    const double ourMax = ours.maxDepth();
    EXPECT_LE(ourMax, sat.all + 1e-12) << i;
    if (ours.n == 1) ++edgeCases;
    double ccd = 0;
    if (!ccdDepth(a, b, &ccd)) {
      ++ccdFailed;
    } else {
      ccdDev = std::max(ccdDev, std::abs(ccd - sat.all));
      oursOverCcd = std::max(oursOverCcd, ourMax - ccd);
    }

    // fcl::Boxd with contacts: both solvers run the same ODE-derived boxBox2,
    // whose face-case depths are not capped at the minimum depth.
    const FclResult fc = fclCollide(ga, a, gb, b, fcl::GST_LIBCCD, true);
    const FclResult fi = fclCollide(ga, a, gb, b, fcl::GST_INDEP, true);
    devSolvers = std::max(devSolvers, std::abs(fc.maxDepth - fi.maxDepth));
    fclOver = std::max(fclOver, fc.maxDepth - sat.all);
    fclRatio = std::max(fclRatio, fc.maxDepth / sat.all);
    if (fc.maxDepth > sat.all + 1e-9) ++fclDeeper;
    devFcl = std::max(devFcl, std::abs(ourMax - std::min(fc.maxDepth, sat.all)));
    oursOverFcl = std::max(oursOverFcl, ourMax - fc.maxDepth);

    // Boxes as fcl::Convexd take the generic paths: FCL's own GJK + EPA
    // (GST_INDEP) and libccd's MPR (GST_LIBCCD). Measured, not trusted.
    const auto ca = convexBox(a.half), cb = convexBox(b.half);
    const FclResult epa = fclCollide(*ca, a, *cb, b, fcl::GST_INDEP, true);
    const FclResult mpr = fclCollide(*ca, a, *cb, b, fcl::GST_LIBCCD, true);
    if (epa.n == 0) {
      ++epaMissed;
    } else {
      if (epa.negative) ++epaNegative;
      epaOver = std::max(epaOver, epa.maxDepth - sat.all);
      epaUnder = std::max(epaUnder, sat.all - epa.maxDepth);
      if (std::abs(epa.maxDepth - sat.all) > 1e-6) ++epaOff;
    }
    if (mpr.n > 0) {
      mprOver = std::max(mprOver, mpr.maxDepth - sat.all);
      mprUnder = std::max(mprUnder, sat.all - mpr.maxDepth);
    }
  }
  std::printf("[ stats ] %d poses: overlapping %d (one-contact edge results %d), separated %d, "
              "within 1e-9 of touching %d\n", kPoses, overlapping, edgeCases, separated, touching);
  std::printf("[ stats ] fcl::collide yes/no mismatches (Boxd, LIBCCD and INDEP): %d\n",
              boolMismatch);
  std::printf("[ stats ] libccd EPA: max |ccd - SAT| %.3g m, ours - ccd <= %.3g m, failed %d\n",
              ccdDev, oursOverCcd, ccdFailed);
  std::printf("[ stats ] Boxd: LIBCCD vs INDEP max |diff| %.3g; max |ours - min(fcl, SAT)| %.3g m;"
              " ours - fcl <= %.3g m; fcl deeper than SAT by > 1e-9 m in %d poses, by up to %.3g m"
              " (x%.4f)\n", devSolvers, devFcl, oursOverFcl, fclDeeper, fclOver, fclRatio);
  std::printf("[ stats ] Convexd INDEP (EPA): no contact %d, depth < 0 in %d, |depth| off SAT by"
              " > 1e-6 in %d, |depth| - SAT in [%.3g, %.3g] m\n", epaMissed, epaNegative, epaOff,
              -epaUnder, epaOver);
  std::printf("[ stats ] Convexd LIBCCD (MPR): depth - SAT in [%.3g, %.3g] m\n", -mprUnder,
              mprOver);
  EXPECT_EQ(boolMismatch, 0);
  EXPECT_EQ(ccdFailed, 0);
  EXPECT_LT(ccdDev, 1e-6);
  EXPECT_LT(oursOverCcd, 1e-6);
  EXPECT_LT(devFcl, 1e-12);
  EXPECT_LT(oursOverFcl, 1e-12);
  EXPECT_LE(fclRatio, kEdgeFudgeRatio + 1e-9);  // FCL overshoots only through the 5% fudge
}

// ---- 3. Brute force ------------------------------------------------------------

// Distance by which q lies outside box g (0 inside).
double outside(const BoxGeom& g, const Vector3d& q) {
  return ((g.R.transpose() * (q - g.p)).cwiseAbs() - g.half).cwiseMax(0.0).norm();
}

TEST(BoxBox, BruteForceContactsAndMinimumTranslation) {
  std::mt19937_64 rng(42);
  const int kPoses = 2000, kSampled = 300, kDirections = 3000;
  int poses = 0, notSeparated = 0;
  double worstResidual = 0, worstShort = 1, sampleGap = 0, sampleRatio = 0, below = 0;
  double hullDev = 0;
  for (int i = 0; poses < kPoses; ++i) {
    const auto [a, b] = randomPair(rng, i);
    const Sat sat = referenceSat(a, b);
    if (sat.all < 1e-9) continue;
    ++poses;
    const Result r = collide(a, b);
    ASSERT_GE(r.n, 1) << i;
    const Vector3d n = r.c[0].normal;
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    for (int k = 0; k < r.n; ++k) {
      const BoxContact& c = r.c[k];
      EXPECT_LT((c.normal - n).norm(), 1e-15);
      EXPECT_GE(c.depth, 0.0);
      EXPECT_LE(c.depth, sat.all + 1e-12);
      EXPECT_LE(outside(a, c.point), 1e-9 + c.depth) << i;
      EXPECT_LE(outside(b, c.point), 1e-9 + c.depth) << i;
    }
    // Push b out along the normal by the deepest contact depth.
    const double dmax = r.maxDepth();
    BoxGeom moved = b;
    moved.p += (dmax + 1e-9) * n;
    const Result after = collide(a, moved);
    const double residual = after.n ? after.maxDepth() : 0.0;
    if (residual >= 1e-8) {
      // Allowed only where a face axis beat a smaller edge axis through the 5%
      // fudge: the depth is then capped at the (edge) minimum depth, short of
      // the push needed along the face normal.
      ++notSeparated;
      worstResidual = std::max(worstResidual, residual);
      EXPECT_LT(sat.edge, sat.face) << i;
      EXPECT_NEAR(dmax, sat.edge, 1e-12) << i;
      const double needed = pushAlong(a, b, n);
      EXPECT_LE(needed, kEdgeFudgeRatio * sat.edge + 1e-12) << i;
      worstShort = std::min(worstShort, dmax / needed);
    }
    // Minimum depth by sampling directions (never below SAT, within the
    // resolution above it) and by the exact hull brute force.
    if (poses <= kSampled) {
      const double sampled = sampledDepth(a, b, kDirections);
      const double R = (b.p - a.p).norm() + a.half.norm() + b.half.norm();
      below = std::max(below, sat.all - sampled);
      sampleGap = std::max(sampleGap, sampled - sat.all);
      sampleRatio = std::max(sampleRatio, (sampled - sat.all) / (R * std::sqrt(4 * kPi / kDirections)));
      hullDev = std::max(hullDev, std::abs(hullDepth(a, b) - sat.all));
    }
  }
  std::printf("[ stats ] brute force, %d overlapping poses: pushing b by depth_max along n left "
              "an overlap >= 1e-8 m in %d (all fudge cases; depth_max >= %.4f of the push needed "
              "along n; worst residual %.3g m)\n", poses, notSeparated, worstShort, worstResidual);
  std::printf("[ stats ] %d poses: sampled (%d directions) - SAT depth in [%.3g, %.3g] m (up "
              "to %.2f of the resolution R*sqrt(4pi/N)); max |hull brute force - SAT| %.3g m\n",
              kSampled, kDirections, -below, sampleGap, sampleRatio, hullDev);
  EXPECT_LE(below, 1e-12);  // no direction needs a smaller push than SAT says
  EXPECT_LE(sampleRatio, 1.0);
  EXPECT_LE(hullDev, 1e-12);
  EXPECT_LE(notSeparated, poses / 5);
}

// Long (on demand): a million poses of plates and rods (half extents 1 mm to
// 10 cm, log-uniform), checking the contact properties above.
TEST(BoxBox, LongStressExtremeShapes) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> logh(std::log(1e-3), std::log(0.1)), u01(0.0, 1.0);
  auto half = [&] { return Vector3d(std::exp(logh(rng)), std::exp(logh(rng)), std::exp(logh(rng))); };
  int overlapping = 0, empty = 0, tooDeep = 0, outsideBox = 0;
  for (int i = 0; i < 1000000; ++i) {
    BoxGeom a = box(half(), Vector3d::Zero(), randomRotation(rng));
    BoxGeom b = box(half(), Vector3d::Zero(), randomRotation(rng));
    b.p = randomUnit(rng) * (a.half.norm() + b.half.norm()) * std::cbrt(u01(rng));
    const Sat sat = referenceSat(a, b);
    if (sat.all < 1e-12) continue;
    ++overlapping;
    const Result r = collide(a, b);
    if (r.n == 0) { ++empty; continue; }
    for (int k = 0; k < r.n; ++k) {
      const BoxContact& c = r.c[k];
      if (c.depth > sat.all + 1e-12) ++tooDeep;
      if (outside(a, c.point) > 1e-9 + c.depth || outside(b, c.point) > 1e-9 + c.depth) ++outsideBox;
    }
  }
  std::printf("[ stats ] long stress: %d overlapping, no contact %d, too deep %d, outside %d\n",
              overlapping, empty, tooDeep, outsideBox);
  EXPECT_EQ(empty, 0);
  EXPECT_EQ(tooDeep, 0);
  EXPECT_EQ(outsideBox, 0);
}

// ---- 4. Symmetry ---------------------------------------------------------------

TEST(BoxBox, SwapGivesSameDepthOppositeNormal) {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 2000; ++i) {
    const auto [a, b] = randomPair(rng, i);
    const Result ab = collide(a, b), ba = collide(b, a);
    ASSERT_EQ(ab.n, ba.n) << i;
    if (ab.n == 0) continue;
    EXPECT_NEAR(ab.maxDepth(), ba.maxDepth(), 1e-12) << i;
    EXPECT_LT((ab.c[0].normal + ba.c[0].normal).norm(), 1e-12) << i;
  }
}

// The cull before the narrow phase (engine/box_cull.hpp): a lane it calls
// apart is one collideBoxes finds no contact in, for random pairs from deep
// overlap to a few centimetres apart, and for face-to-face pairs at gaps
// near zero; it culls a good share of the separated ones.
TEST(BoxCull, LanesCalledApartHaveNoContactInTheNarrowPhase) {
  using engine::lanes::Lanes;
  constexpr int W = engine::lanes::kLaneWidth;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3d ha(0.04, 0.04, 0.04), hb(0.03, 0.05, 0.02);
  int culled = 0, separated = 0, touching = 0;
  const auto check = [&](const Matrix3d* ra, const Matrix3d* rb, const Vector3d* pa, const Vector3d* pb) {
    engine::algebra::M3<Lanes> RA, RB;
    engine::algebra::V3<Lanes> d;
    for (int l = 0; l < W; ++l) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) RA(r, c)[l] = ra[l](r, c), RB(r, c)[l] = rb[l](r, c);
      for (int k = 0; k < 3; ++k) d.e[k][l] = pb[l][k] - pa[l][k];
    }
    const auto apart = engine::separatedOnFaceAxes(RA, ha, RB, hb, d, 1e-9);
    for (int l = 0; l < W; ++l) {
      const int n = collide(box(ha, pa[l], ra[l]), box(hb, pb[l], rb[l])).n;
      if (apart[l]) EXPECT_EQ(n, 0) << "lane " << l;
      culled += apart[l];
      separated += n == 0;
      touching += n > 0;
    }
  };
  Matrix3d ra[W], rb[W];
  Vector3d pa[W], pb[W];
  for (int trial = 0; trial < 400; ++trial) {
    for (int l = 0; l < W; ++l) {
      ra[l] = randomRotation(rng), rb[l] = randomRotation(rng);
      pa[l] = 0.01 * Vector3d(u(rng), u(rng), u(rng));
      pb[l] = pa[l] + (0.02 + 0.1 * (1 + u(rng)) / 2) * Vector3d(u(rng), u(rng), u(rng)).normalized();
    }
    check(ra, rb, pa, pb);
  }
  // Face to face along x, gaps from -2e-9 to +2e-9 m (a rotation of the pair
  // as a whole, so the axes are not exactly the frame's).
  for (int trial = 0; trial < 50; ++trial) {
    const Matrix3d q = randomRotation(rng);
    for (int l = 0; l < W; ++l) {
      const double gap = 2e-9 * (2.0 * l / (W - 1) - 1.0);
      ra[l] = rb[l] = q;
      pa[l] = Vector3d::Zero();
      pb[l] = q * Vector3d(ha.x() + hb.x() + gap, 0.3 * hb.y() * u(rng), 0.3 * hb.z() * u(rng));
    }
    check(ra, rb, pa, pb);
  }
  EXPECT_GT(touching, 100);
  EXPECT_GT(culled, separated / 2) << culled << " culled of " << separated << " separated";
}

}  // namespace
