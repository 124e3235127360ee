// Box-ground contact against analytic answers: rest, incline, sliding, drops,
// a pushed-in box released; box-box impacts that must not inject energy. Each
// in double and in float lanes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_models.hpp"

using namespace testing_models;

namespace {

constexpr double kG = 9.81;
constexpr double kMu = 0.6;

// Lowest vertex of the box's collision box along the ground normal (signed distance).
double lowestVertex(Sim& sim) {
  const RobotKinematics& ws = sim.kin();
  const Box& b = sim.m.boxes[0];
  double lowest = 1e9;
  for (int k = 0; k < 8; ++k) {
    const Vec3 x = ws.boxPoseW(b) * boxCorner(b.half, k);
    lowest = std::min(lowest, sim.m.options.ground_normal.dot(x) - sim.m.options.ground_offset);
  }
  return lowest;
}

// Kinetic + gravitational + the energy stored in the contact springs.
double totalEnergy(Sim& sim) {
  const RobotKinematics& ws = sim.kin();
  const Box& b = sim.m.boxes[0];
  double spring = 0;
  for (int k = 0; k < 8; ++k) {
    const double d = -(ws.boxPoseW(b) * boxCorner(b.half, k)).z();
    if (d > 0) spring += 0.5 * sim.m.options.contact.stiffness * d * d;
  }
  return ws.kineticEnergy() + ws.potentialEnergy() + spring;
}

RobotState boxAt(const Model& m, const Vec3& p, const Quat& q = Quat::Identity()) {
  RobotState s = restState(m);
  s.p = p;
  s.quat = q;
  return s;
}

class GroundContact : public BothPrecisions {};

TEST_P(GroundContact, RestingPenetrationUnderOneMillimetre) {
  const Model m = freeBox(options());
  Sim sim(m, boxAt(m, Vec3(0, 0, 0.04)));
  for (int k = 0; k < 2000; ++k) sim.step();
  const double penetration = -lowestVertex(sim);
  std::printf("resting penetration: %.4g mm, speed %.3g m/s\n", penetration * 1e3, sim.state().v.norm());
  EXPECT_LT(penetration, 1e-3);
  EXPECT_GT(penetration, 0.0);
  // Static answer of the linear springs: m g / (4 k).
  EXPECT_NEAR(penetration, 0.3 * kG / (4 * m.options.contact.stiffness), 1e-7);
  // At rest in float the position is quantised to ulp(z) = 2 eps z, which
  // four springs of stiffness k turn into a force, h of it into a speed.
  const double k = m.options.contact.stiffness, ulp_z = 2 * kFloatEps * 0.04;
  EXPECT_LT(sim.state().v.norm(), tol(1e-6, 4 * k * ulp_z * m.options.dt / 0.3));
}

// Far from W's origin a box rests as quietly as at it: float's positions
// enter the block relative to the lane's root origin (docs/precision.md), so
// their rounding is that of the 4-cm height, not of 12 m.
TEST_P(GroundContact, RestsAsQuietlyTwelveMetresFromTheOrigin) {
  const Model m = freeBox(options());
  Sim sim(m, boxAt(m, Vec3(10, -7, 0.04)));
  for (int k = 0; k < 2000; ++k) sim.step();
  const double penetration = -lowestVertex(sim);
  std::printf("resting at (10, -7): penetration %.4g mm, speed %.3g m/s\n", penetration * 1e3, sim.state().v.norm());
  EXPECT_NEAR(penetration, 0.3 * kG / (4 * m.options.contact.stiffness), 1e-7);
  const double k = m.options.contact.stiffness, ulp_z = 2 * kFloatEps * 0.04;
  EXPECT_LT(sim.state().v.norm(), tol(1e-6, 4 * k * ulp_z * m.options.dt / 0.3));
  EXPECT_LT((sim.state().p.head<2>() - Eigen::Vector2d(10, -7)).norm(), 1e-6);  // and it stays put
}

TEST_P(GroundContact, StaticFrictionHoldsOnA20DegreeIncline) {
  Options o = options();
  const double a = 20.0 * std::numbers::pi / 180.0;
  const Quat tilt(Eigen::AngleAxisd(a, Vec3::UnitY()));
  o.ground_normal = tilt * Vec3::UnitZ();
  const Model m = freeBox(o);
  Sim sim(m, boxAt(m, 0.04 * o.ground_normal, tilt));
  const Vec3 start = sim.state().p;
  for (int k = 0; k < 2000; ++k) sim.step();
  const Vec3 moved = sim.state().p - start;
  const double creep = (moved - o.ground_normal.dot(moved) * o.ground_normal).norm();
  std::printf("incline 20 deg: creep along the slope in 2 s = %.4g mm\n", creep * 1e3);
  EXPECT_LT(creep, 1e-3);
}

void expectSlidingBoxDeceleratesAtMuG(const Options& o) {
  const Model m = freeBox(o);
  Sim sim(m, boxAt(m, Vec3(0, 0, 0.04)));
  for (int k = 0; k < 300; ++k) sim.step();  // settle
  // Kick it to 1 m/s along x, keeping its contact state.
  sim.s.root_v(0, 0) = 1.0;
  sim.s.momentum_valid(0, 0) = 0.0;  // the momentum changed by hand
  const double x0 = sim.state().p.x();
  std::vector<double> vx;
  for (int k = 0; k < 400; ++k) {
    sim.step();
    vx.push_back(sim.state().v.x());
  }
  // Mean deceleration between 20 ms and 120 ms (fully sliding).
  const double decel = (vx[19] - vx[119]) / 0.1;
  const double stop = sim.state().p.x() - x0;
  std::printf("sliding: deceleration %.4f m/s^2 (mu g = %.4f), stopping distance %.5f m (v^2/2mu g = %.5f)\n", decel,
              kMu * kG, stop, 1.0 / (2 * kMu * kG));
  EXPECT_NEAR(decel / (kMu * kG), 1.0, 0.02);
  EXPECT_NEAR(stop / (1.0 / (2 * kMu * kG)), 1.0, 0.02);
  EXPECT_LT(std::abs(sim.state().v.x()), 1e-3);  // stopped, and stays
}

TEST_P(GroundContact, SlidingBoxDeceleratesAtMuG) { expectSlidingBoxDeceleratesAtMuG(options()); }

TEST_P(GroundContact, SlidingBoxDeceleratesAtMuGUnderTheImplicitLaw) {
  Options o = options();
  o.sliding_friction_implicit = true;
  expectSlidingBoxDeceleratesAtMuG(o);
}

// Grounds 10 and 100 times stiffer than shipped, where h^2 k is above twice a
// vertex's share of the mass (0.075 kg): without the landing switch a vertex
// the pass keeps in the ground touched every other step only, the box rested
// 16 um deep instead of m g / 4k, and it slid with no friction at all.
TEST_P(GroundContact, AStiffGroundHoldsAndBrakesTheBox) {
  for (const double k : {1e6, 1e7}) {
    Options o = options();
    o.contact.stiffness = k;
    const Model m = freeBox(o);
    Sim sim(m, boxAt(m, Vec3(0, 0, 0.04)));
    for (int s = 0; s < 500; ++s) sim.step();
    const double rest = 0.3 * kG / (4 * k), penetration = -lowestVertex(sim);
    // In float the 4-cm height is rounded to ulp(z) = 2 eps z.
    EXPECT_NEAR(penetration, rest, tol(0.01 * rest, 4 * kFloatEps * 0.04)) << "k = " << k;
    sim.s.root_v(0, 0) = 1.0;
    sim.s.momentum_valid(0, 0) = 0.0;  // the momentum changed by hand
    std::vector<double> vx;
    for (int s = 0; s < 200; ++s) {
      sim.step();
      vx.push_back(sim.state().v.x());
    }
    const double decel = (vx[19] - vx[119]) / 0.1;
    std::printf("ground k = %g: resting %.4g um (m g / 4k = %.4g), sliding deceleration %.4f m/s^2\n", k,
                penetration * 1e6, rest * 1e6, decel);
    // In float the rounding of z moves each vertex's normal force by up to
    // k ulp(z), relative to m g / 4: 0.65 % at k = 1e6, 6.5 % at 1e7.
    const double quantised = 4 * k * (2 * kFloatEps * 0.04) / (0.3 * kG);
    EXPECT_NEAR(decel / (kMu * kG), 1.0, tol(0.02, std::max(0.02, quantised))) << "k = " << k;
  }
}

// Options::sliding_friction_this_step and sliding_friction_implicit:
// Coulomb friction is mu times the normal force of the same step. A box
// sliding at 1 m/s is pressed with 4 g from one step on: it must lose
// mu 4 g h of speed a step from that step on. With the last step's normal
// force (the default) the first step brakes with 1 g, so 5 steps lose 15 %
// too little.
enum class SlidingNormal { LastStep, ThisStep, Implicit };
double speedLostWhenPressed(Options o, SlidingNormal law) {
  o.sliding_friction_this_step = law == SlidingNormal::ThisStep;
  o.sliding_friction_implicit = law == SlidingNormal::Implicit;
  Model m = freeBox(o);
  Sim sim(m, boxAt(m, Vec3(0, 0, 0.04)));
  for (int k = 0; k < 300; ++k) sim.step();  // settle
  sim.s.root_v(0, 0) = 1.0;
  sim.s.momentum_valid(0, 0) = 0.0;  // the momentum changed by hand
  for (int k = 0; k < 20; ++k) sim.step();  // sliding
  const double before = sim.state().v.x();
  m.options.gravity = 4.0 * o.gravity;
  for (int k = 0; k < 5; ++k) sim.step();
  return (before - sim.state().v.x()) / (kMu * 4 * kG * 5 * o.dt);
}

TEST_P(GroundContact, SlidingFrictionUsesThisStepsNormalForce) {
  const double now = speedLostWhenPressed(options(), SlidingNormal::ThisStep),
               implicit = speedLostWhenPressed(options(), SlidingNormal::Implicit),
               before = speedLostWhenPressed(options(), SlidingNormal::LastStep);
  std::printf(
      "pressed with 4 g while sliding: speed lost in 5 steps / (mu 4 g 5 h) = %.4f, implicit %.4f (last step's "
      "normal: %.4f)\n",
      now, implicit, before);
  EXPECT_NEAR(now, 1.0, 0.02);
  EXPECT_NEAR(implicit, 1.0, 0.02);
  EXPECT_NEAR(before, 1.0 - 3.0 / 20.0, 0.02);  // the test tells the laws apart
}

// Contact must not add energy: from the last step before the box touches,
// kinetic + potential + contact-spring energy never rises. (Before it, free
// fall under symplectic Euler gains m g^2 h^2 / 2 a step: not the contact's.)
// In float each step's rounded state carries an energy error of about eps
// times the energy: over n steps, n eps E.
void expectDropNeverGainsEnergy(const Options& o, const Quat& q) {
  const Model m = freeBox(o);
  Sim sim(m, boxAt(m, Vec3(0, 0, 0.14), q));  // 0.1 m above the ground (the centre of an upright box)
  double before = 0, worst = -1e9;
  bool touched = false;
  for (int k = 0; k < 2000; ++k) {
    const double e = totalEnergy(sim);
    sim.step();
    bool touching = false;  // any vertex in contact (its mode is not free)
    for (int v = 0; v < m.numGroundPoints(); ++v) touching = touching || sim.s.ground_mode(v, 0) > 0;
    if (touching && !touched) before = e;
    touched = touched || touching;
    if (touched) worst = std::max(worst, totalEnergy(sim) - before);
  }
  std::printf("drop: max energy gain after touching %.3g J (energy before it %.4f J), final speed %.3g\n", worst,
              before, sim.state().v.norm());
  ASSERT_TRUE(touched);
  EXPECT_LT(worst, o.precision == Precision::Float ? 2000 * kFloatEps * before : 1e-9);
  EXPECT_LT(sim.state().v.norm(), 1e-3);
  EXPECT_LT(sim.state().w.norm(), 1e-2);
}

TEST_P(GroundContact, DroppedBoxSettlesWithoutGainingEnergy) { expectDropNeverGainsEnergy(options(), Quat::Identity()); }

TEST_P(GroundContact, DroppedTiltedBoxSettlesWithoutGainingEnergy) {
  expectDropNeverGainsEnergy(options(), Quat(Eigen::AngleAxisd(0.4, Vec3(1, 2, 0.5).normalized())));
}

TEST_P(GroundContact, PushedInBoxLeavesSlowly) {
  const Model m = freeBox(options());
  Sim sim(m, boxAt(m, Vec3(0, 0, 0.04 - 0.005)));
  double fastest = 0;
  for (int k = 0; k < 500; ++k) {
    sim.step();
    fastest = std::max(fastest, sim.state().v.z());
  }
  std::printf("pushed 5 mm in and released: fastest upward speed %.3g m/s\n", fastest);
  EXPECT_LT(fastest, 0.5);
}

UBOT_IN_BOTH_PRECISIONS(GroundContact);

}  // namespace
