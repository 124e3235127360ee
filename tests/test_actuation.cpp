// The servo law of the spec, the servo's step response against an independent
// integration, and joint limits as hard limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/actuation.hpp"
#include "test_models.hpp"

using namespace testing_models;

namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

ServoParams specServo() { return {true, 20.0, 0.4, 3.0, 6.0}; }

TEST(Servo, TorqueSpeedEnvelope) {
  const ServoParams s = specServo();
  EXPECT_DOUBLE_EQ(servoTorque(s, 0.1, 0.0, 0.0), 2.0);     // PD inside the envelope
  EXPECT_DOUBLE_EQ(servoTorque(s, 1.0, 0.0, 0.0), 3.0);     // stall torque
  EXPECT_DOUBLE_EQ(servoTorque(s, -1.0, 0.0, 0.0), -3.0);
  EXPECT_DOUBLE_EQ(servoTorque(s, 1.0, 0.0, 3.0), 1.5);     // half the no-load speed: half the torque
  EXPECT_DOUBLE_EQ(servoTorque(s, 1.0, 0.0, 6.0), 0.0);     // no torque forward at the no-load speed
  EXPECT_DOUBLE_EQ(servoTorque(s, 1.0, 0.0, 9.0), 0.0);     // nor beyond it
  EXPECT_DOUBLE_EQ(servoTorque(s, -1.0, 0.0, 9.0), -3.0);   // braking: the full stall torque
  EXPECT_DOUBLE_EQ(servoTorque(s, -1.0, 0.0, -3.0), -1.5);
  ServoParams flat = s;
  flat.no_load_speed = INFINITY;
  EXPECT_DOUBLE_EQ(servoTorque(flat, 10.0, 0.0, 100.0), 3.0);    // infinite w0: a flat clamp at ts
  EXPECT_DOUBLE_EQ(servoTorque(flat, -10.0, 0.0, -100.0), -3.0);
}

// A fixed-base rotor: one body turning about the vertical axis (gravity exerts
// no torque), inertia I about the axis, driven by the spec's servo.
Model rotor(Options o, double I, double q_min = -kHalfPi, double q_max = kHalfPi, ServoParams servo = specServo()) {
  o.fixed_base = true;
  o.ground = false;
  ModelBuilder b;
  b.options() = o;
  const int base = b.addBody("base", boxInertia(1.0, Vec3(0.1, 0.1, 0.1)));
  const int arm = b.addBody("arm", {1.0, Vec3::Zero(), Vec3(I, I, I).asDiagonal()});
  const int j = b.addRevolute("j", base, arm, Pose{}, Pose{}, Vec3::UnitZ(), q_min, q_max);
  b.setServo(j, servo);
  return b.build();
}

class ServoStep : public BothPrecisions {};
class JointLimit : public BothPrecisions {};

TEST_P(ServoStep, MatchesAnIndependentIntegration) {
  const double I = 2e-3, target = 0.5;
  const Model m = rotor(options(), I);
  Sim sim(m, restState(m));
  // Reference: I qdd = servoTorque(q, qd), RK4 with 100 substeps per ms.
  double q = 0, qd = 0, worst = 0, peak_speed = 0;
  const ServoParams s = specServo();
  auto f = [&](double x, double v) { return servoTorque(s, target, x, v) / I; };
  for (int k = 0; k < 1000; ++k) {
    sim.s.target(0, 0) = target;
    sim.step();
    for (int sub = 0; sub < 100; ++sub) {
      const double h = 1e-5;
      const double k1x = qd, k1v = f(q, qd);
      const double k2x = qd + 0.5 * h * k1v, k2v = f(q + 0.5 * h * k1x, qd + 0.5 * h * k1v);
      const double k3x = qd + 0.5 * h * k2v, k3v = f(q + 0.5 * h * k2x, qd + 0.5 * h * k2v);
      const double k4x = qd + h * k3v, k4v = f(q + h * k3x, qd + h * k3v);
      q += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      qd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    worst = std::max(worst, std::abs(sim.s.q(0, 0) - q));
    peak_speed = std::max(peak_speed, sim.s.qd(0, 0));
  }
  std::printf("servo step 0 -> 0.5 rad: max |engine - RK4| = %.3g rad, peak speed %.4f rad/s\n", worst, peak_speed);
  EXPECT_LT(worst, 5e-3);                        // first order in dt = 1 ms
  EXPECT_NEAR(sim.s.q(0, 0), target, 1e-6);      // settled on the target
  EXPECT_LE(peak_speed, 6.0 + tol(1e-9, 2 * 6.0 * kFloatEps));  // never beyond the no-load speed (float: 2 ulps)
  EXPECT_GT(peak_speed, 5.0);                    // ...but the motor does reach near it
}

// The servo pushes into the upper limit with its full stall torque, plus an
// outside load of the same size, after arriving at the motor's top speed.
double worstViolation(const Options& o, double I) {
  const Model m = rotor(o, I);
  RobotState x0 = restState(m);
  x0.q[0] = 1.2;
  x0.qd[0] = 6.0;
  Sim sim(m, x0);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    sim.s.target(0, 0) = 10.0;  // clamped to the limit by the engine
    sim.s.torque(0, 0) = 3.0;
    sim.step();
    worst = std::max(worst, sim.s.q(0, 0) - kHalfPi);
  }
  return worst;
}

TEST_P(JointLimit, ViolationStaysUnderOneDegree) {
  for (double I : {1e-3, 1e-2, 1.0}) {
    const double v = worstViolation(options(), I);
    std::printf("joint limit, inertia %.0e kg m^2: worst violation %.4f deg\n", I, v * 180 / std::numbers::pi);
    EXPECT_LT(v, std::numbers::pi / 180) << "inertia " << I;
  }
}

TEST_P(JointLimit, HoldsBothWaysAndReleases) {
  const Model m = rotor(options(), 1e-3, -0.3, 0.4);
  Sim sim(m, restState(m));
  for (int k = 0; k < 500; ++k) {
    sim.s.torque(0, 0) = -3.0;
    sim.step();
  }
  EXPECT_NEAR(sim.s.q(0, 0), -0.3, 1e-3);
  for (int k = 0; k < 500; ++k) {
    sim.s.torque(0, 0) = 0.0;
    sim.s.target(0, 0) = 0.1;
    sim.step();
  }
  EXPECT_NEAR(sim.s.q(0, 0), 0.1, 1e-4);  // the limit lets go: no stickiness
}

UBOT_IN_BOTH_PRECISIONS(ServoStep);
UBOT_IN_BOTH_PRECISIONS(JointLimit);

}  // namespace
