// Closed-form answers: free fall, a pendulum's period, a double pendulum's
// energy, momentum in free flight; each in double and in float lanes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_models.hpp"
#include "ubot/controller.hpp"

using namespace testing_models;

namespace {

class FreeFall : public BothPrecisions {};
class Pendulum : public BothPrecisions {};
class DoublePendulum : public BothPrecisions {};
class FreeFlight : public BothPrecisions {};

TEST_P(FreeFall, MatchesSemiImplicitEulerAndTheParabola) {
  Options o = options();
  o.ground = false;
  const Model m = freeBox(o);
  RobotState x0 = restState(m);
  x0.p = Vec3(0, 0, 1);
  x0.v = Vec3(1, 0, 0);
  x0.w = Vec3(1, 2, 3);  // spin must not disturb the centre of mass
  Sim sim(m, x0);
  const double g = 9.81, h = m.options.dt;
  const int n = 1000;
  for (int k = 0; k < n; ++k) sim.step();
  const RobotState x = sim.state();
  const double t = n * h;
  // Symplectic Euler's (positions first) exact discrete answer, and the
  // parabola within h g t / 2. Float rounds each step's state: at most n
  // roundings of the largest value (|p| <= 1 m, |v| <= 10 m/s, |w| < 4 rad/s).
  const double p_tol = tol(1e-12, n * kFloatEps * 1.0), v_tol = tol(1e-12, n * kFloatEps * 10.0);
  EXPECT_NEAR(x.p.z(), 1.0 - g * h * h * n * (n - 1) / 2.0, p_tol);
  EXPECT_NEAR(x.p.z(), 1.0 - 0.5 * g * t * t, 0.5 * g * h * t + p_tol);
  EXPECT_NEAR(x.p.x(), t, p_tol);
  EXPECT_NEAR(x.v.z(), -g * t, v_tol);
  // Torque-free symmetric top (a cube): the angular velocity is constant. In
  // float, to n roundings of |w| < 4 rad/s: float carries the momentum about
  // the root origin, so no orbital term m p x v (0.3 here, against the spin's
  // 1e-3) rounds onto the spin (docs/precision.md).
  std::printf("free fall 1 s: |w - w0| = %.3g rad/s\n", (x.w - Vec3(1, 2, 3)).norm());
  EXPECT_LT((x.w - Vec3(1, 2, 3)).norm(), tol(1e-9, n * kFloatEps * 4.0));
}

TEST_P(Pendulum, SmallAnglePeriod) {
  const double L = 0.5, mass = 1.0, theta0 = 0.05;
  const Model m = pendulumChain(1, L, mass, options());
  RobotState x0 = restState(m);
  x0.q[0] = theta0;
  Sim sim(m, x0);
  // Upward zero crossings of q, linearly interpolated.
  std::vector<double> crossings;
  double prev = theta0;
  for (int k = 1; k <= 10000; ++k) {
    sim.step();
    const double q = sim.s.q(0, 0);
    if (prev < 0 && q >= 0) crossings.push_back((k - 1 + prev / (prev - q)) * m.options.dt);
    prev = q;
  }
  ASSERT_GE(crossings.size(), 5u);
  const double T = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double I_pivot = mass * (0.01 * 0.01 * 2) / 12.0 + mass * L * L;
  // Finite amplitude stretches the period by theta0^2/16 (to second order).
  const double T_exact = 2 * std::numbers::pi * std::sqrt(I_pivot / (mass * 9.81 * L)) * (1 + theta0 * theta0 / 16);
  EXPECT_NEAR(T / T_exact, 1.0, 1e-4) << "T = " << T << ", analytic " << T_exact;  // both precisions
}

// Largest |E(t) - E(0)| of a passive double pendulum released at (1, -0.5) rad.
double doublePendulumDrift(Options o, double dt, double seconds) {
  o.dt = dt;
  const Model m = pendulumChain(2, 0.3, 0.5, o);
  RobotState x0 = restState(m);
  x0.q = {1.0, -0.5};
  Sim sim(m, x0);
  const double e0 = sim.energy();
  double worst = 0;
  for (long k = 0; k < std::lround(seconds / dt); ++k) {
    sim.step();
    worst = std::max(worst, std::abs(sim.energy() - e0));
  }
  return worst;
}

// Over 10 s the energy error stays within 2 % of the energy swing and is of
// first order in the step: halving dt halves it. (It grows slowly and
// linearly with time: docs/engine.md, "Integrator".) Float's roundings, about
// 1e4 x 6e-8 of the energy over the run, are far below the drift: the same
// bounds.
TEST_P(DoublePendulum, EnergyDriftIsBoundedAndFirstOrder) {
  const double scale = 9.81 * (0.5 * 0.3 + 0.5 * 0.6);  // m g L summed: the energy swing
  const double d10 = doublePendulumDrift(options(), 1e-3, 10), half = doublePendulumDrift(options(), 0.5e-3, 10);
  std::printf("double pendulum max |E - E0| over 10 s: %.3g J = %.3g of m g L; at dt/2: %.3g\n", d10, d10 / scale,
              half / scale);
  EXPECT_LT(d10 / scale, 0.02);
  EXPECT_GT(d10 / half, 1.7);
  EXPECT_LT(d10 / half, 2.3);
}

// Free flight without gravity: a worm whose servos drive a wave. Only internal
// forces act, so linear and angular momentum stay at their start values. In
// float the carried momentum is rounded once per step: n roundings.
TEST_P(FreeFlight, MomentumConserved) {
  auto d = moduleDescription();
  d.options.gravity = Vec3::Zero();
  ubot::Robot r = ubot::buildWorm(d, 4);
  Model m = inPrecision(r.model);
  m.options.ground = false;
  RobotState x0 = r.rest;
  x0.p = Vec3(0.3, -0.2, 1.0);
  x0.v = Vec3(0.2, 0.1, -0.1);
  x0.w = Vec3(0.3, -0.5, 0.4);
  Sim sim(m, x0);
  const Vec6 h0 = sim.kin().spatialMomentumW();
  const double genes[] = {0.2, 1.0, 0.8};
  std::vector<double> targets(m.numJoints());
  double worst_lin = 0, worst_ang = 0;
  for (int k = 0; k < 1000; ++k) {
    ubot::controllerTargets(ubot::ControllerType::Wave, r, genes, sim.s.time, targets.data());
    for (int j = 0; j < m.numJoints(); ++j) sim.s.target(j, 0) = targets[j];
    sim.step();
    const Vec6 h = sim.kin().spatialMomentumW();
    worst_lin = std::max(worst_lin, (lin(h) - lin(h0)).norm() / lin(h0).norm());
    worst_ang = std::max(worst_ang, (ang(h) - ang(h0)).norm() / ang(h0).norm());
  }
  std::printf("free flight 1 s: relative momentum drift linear %.3g, angular %.3g\n", worst_lin, worst_ang);
  EXPECT_LT(worst_lin, tol(1e-9, 1000 * kFloatEps));
  EXPECT_LT(worst_ang, tol(1e-9, 1000 * kFloatEps));
}

// Released at rest under gravity, servos driving a wave, no ground: the
// continuous robot keeps zero momentum about its COM. The COM-following
// root step keeps it to round-off; the plain step put (c' - c - h P / M) x P
// of spin on it every step (measured 1.8e-2 kg m^2/s in 1 s for worm-8).
TEST_P(FreeFlight, SpinAboutTheComStaysZeroUnderGravity) {
  for (const bool follows : {true, false}) {
    ubot::Robot r = ubot::buildWorm(moduleDescription(), 4);
    Model m = inPrecision(r.model);
    m.options.ground = false;
    m.options.com_follows_momentum = follows;
    Sim sim(m, r.rest);
    const double genes[] = {0.2, 1.0, 0.8};
    std::vector<double> targets(m.numJoints());
    double worst = 0;
    for (int k = 0; k < 1000; ++k) {
      ubot::controllerTargets(ubot::ControllerType::Wave, r, genes, sim.s.time, targets.data());
      for (int j = 0; j < m.numJoints(); ++j) sim.s.target(j, 0) = targets[j];
      sim.step();
      const Vec6 h = sim.kin().spatialMomentumW();
      worst = std::max(worst, (ang(h) - sim.kin().centerOfMass().cross(lin(h))).norm());
    }
    std::printf("free fall 1 s, %s root step: |L about the COM| up to %.3g kg m^2/s\n",
                follows ? "COM-following" : "plain", worst);
    if (follows)
      // 1,000 roundings of the carried moment: n eps |c||P| about W in double (5 m, 12 kg m/s),
      // n eps |c - root||P| about the root origin in float (0.25 m): 7e-12 and 2e-4.
      EXPECT_LT(worst, tol(1e-10, 2e-4));
    else
      EXPECT_GT(worst, 1e-4);  // the defect it fixes
  }
}

UBOT_IN_BOTH_PRECISIONS(FreeFall);
UBOT_IN_BOTH_PRECISIONS(Pendulum);
UBOT_IN_BOTH_PRECISIONS(DoublePendulum);
UBOT_IN_BOTH_PRECISIONS(FreeFlight);

}  // namespace
