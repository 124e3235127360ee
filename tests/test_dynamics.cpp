// The articulated-body algorithm (the one the step runs, here on one robot)
// against two independent algorithms: the composite-rigid-body mass matrix
// (H qdd + C = tau) and RNEA (inverse dynamics).
#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/Cholesky>

#include "engine/reference_dynamics.hpp"
#include "ubot/catalogue.hpp"
#include "test_models.hpp"

using namespace testing_models;
using engine::algebra::toEigen;

namespace {

struct DynCase {
  Model m;
  TreeData<double> t;
  RobotState state;
  explicit DynCase(Model model) : m(std::move(model)), t(m) {}

  // Kinematics, gravity plus random external forces on every body (the
  // root's is its applied force), random joint torques.
  void randomize(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    state = randomState(m, rng);
    setState(t, state);
    computePositions(m, t);
    computeVelocities(m, t);
    gravityForces(m, t, t.f_ext);
    for (auto& f : t.f_ext)
      for (double& x : f.e) x += u(rng);
    for (double& tau : t.tau) tau = u(rng);
    for (double& d : t.implicit) d = 0.0;
    for (auto& C : t.implicit_body) algebra::setZero(C);
  }
  // (root force, joint torques): the root is pushed only through f_ext[0].
  Eigen::VectorXd generalizedForce() const {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(6 + m.numJoints());
    for (int j = 0; j < m.numJoints(); ++j) tau[6 + j] = t.tau[j];
    return tau;
  }
  Eigen::VectorXd abaAccel() {
    articulatedBodyForward(m, t);
    Eigen::VectorXd a(6 + m.numJoints());
    a.head<6>() = toEigen(t.a[0]);
    for (int j = 0; j < m.numJoints(); ++j) a[6 + j] = t.qdd[j];
    return a;
  }
  // Bias forces C: RNEA with zero acceleration.
  Eigen::VectorXd bias() const {
    RobotAccel zero;
    zero.qdd.assign(m.numJoints(), 0.0);
    Vec6 root;
    std::vector<double> tau;
    recursiveNewtonEuler(m, t, zero, root, tau);
    Eigen::VectorXd c(6 + m.numJoints());
    c.head<6>() = root;
    for (int j = 0; j < m.numJoints(); ++j) c[6 + j] = tau[j];
    return c;
  }
};

double relErr(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

class WormDynamics : public ::testing::TestWithParam<int> {};

TEST_P(WormDynamics, AbaEqualsCrbaSolve) {
  DynCase c(ubot::buildWorm(moduleDescription(), GetParam()).model);
  std::mt19937_64 rng(42 + GetParam());
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    c.randomize(rng);
    const Eigen::VectorXd tau = c.generalizedForce();
    const Eigen::VectorXd qdd = c.abaAccel();
    const Eigen::MatrixXd H = compositeRigidBodyMassMatrix(c.m, c.t);
    const Eigen::VectorXd qdd_crba = H.ldlt().solve(tau - c.bias());
    worst = std::max(worst, relErr(qdd, qdd_crba));
  }
  RecordProperty("max_relative_error", std::to_string(worst));
  EXPECT_LT(worst, 1e-9);
}

TEST_P(WormDynamics, RneaOfAbaReturnsTau) {
  DynCase c(ubot::buildWorm(moduleDescription(), GetParam()).model);
  std::mt19937_64 rng(7 + GetParam());
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    c.randomize(rng);
    const Eigen::VectorXd tau = c.generalizedForce();
    const Eigen::VectorXd a = c.abaAccel();
    RobotAccel acc;
    acc.root = a.head<6>();
    acc.qdd.assign(a.data() + 6, a.data() + a.size());
    Vec6 root;
    std::vector<double> t;
    recursiveNewtonEuler(c.m, c.t, acc, root, t);
    Eigen::VectorXd back(tau.size());
    back.head<6>() = root;
    for (int j = 0; j < c.m.numJoints(); ++j) back[6 + j] = t[j];
    worst = std::max(worst, relErr(back, tau));
  }
  EXPECT_LT(worst, 1e-9);
}

// Implicit terms act as a body force -C a (and a joint torque -k qdd), so
// RNEA on the ABA's accelerations with those forces added gives back tau.
// C not symmetric (the implicit sliding law's terms): the general pass
// (W = IA^T S, an LU root solve) holds to round-off, the symmetric one not.
double implicitResidual(DynCase& c, bool general) {
  c.m.options.sliding_friction_implicit = general;
  const Eigen::VectorXd tau = c.generalizedForce();
  const Eigen::VectorXd a = c.abaAccel();
  RobotAccel acc;
  acc.root = a.head<6>();
  acc.qdd.assign(a.data() + 6, a.data() + a.size());
  TreeData<double> with_implicit = c.t;
  for (int i = 0; i < c.m.numBodies(); ++i) with_implicit.f_ext[i] -= algebra::mul(c.t.implicit_body[i], c.t.a[i]);
  Vec6 root;
  std::vector<double> back;
  recursiveNewtonEuler(c.m, with_implicit, acc, root, back);
  Eigen::VectorXd expected = tau, got(tau.size());
  got.head<6>() = root;
  for (int j = 0; j < c.m.numJoints(); ++j) {
    got[6 + j] = back[j];
    expected[6 + j] -= c.t.implicit[j] * c.t.qdd[j];
  }
  return relErr(got, expected);
}

TEST_P(WormDynamics, AbaWithNonSymmetricImplicitTermsSatisfiesRnea) {
  DynCase c(ubot::buildWorm(moduleDescription(), GetParam()).model);
  std::mt19937_64 rng(23 + GetParam());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double general = 0, symmetric = 1e9;
  for (int trial = 0; trial < 20; ++trial) {
    c.randomize(rng);
    for (double& d : c.t.implicit) d = u(rng) > 0 ? 0.01 * (1 + u(rng)) : 0.0;
    for (auto& C : c.t.implicit_body)
      for (int r = 0; r < 6; ++r)
        for (int k = 0; k < 6; ++k) C(r, k) = r == k ? 0.1 * (1.5 + u(rng)) : 0.01 * u(rng);
    general = std::max(general, implicitResidual(c, true));
    symmetric = std::min(symmetric, implicitResidual(c, false));
  }
  std::printf("worm-%d: residual %.3g (general pass), %.3g at least (symmetric pass)\n", GetParam(), general, symmetric);
  EXPECT_LT(general, 1e-9);
  EXPECT_GT(symmetric, 1e-6);  // the test tells the two passes apart
}

TEST_P(WormDynamics, MassMatrixIsSymmetricPositiveDefinite) {
  DynCase c(ubot::buildWorm(moduleDescription(), GetParam()).model);
  std::mt19937_64 rng(3);
  c.randomize(rng);
  const Eigen::MatrixXd H = compositeRigidBodyMassMatrix(c.m, c.t);
  EXPECT_LT((H - H.transpose()).norm(), 1e-12 * H.norm());
  EXPECT_EQ(H.llt().info(), Eigen::Success);
  // Kinetic energy two ways: 1/2 qd' H qd and the sum over bodies.
  Eigen::VectorXd nu(6 + c.m.numJoints());
  nu.head<6>() = toEigen(c.t.root_twist);
  for (int j = 0; j < c.m.numJoints(); ++j) nu[6 + j] = c.t.qd[j];
  RobotKinematics kin(c.m);
  const double ke = kin.compute(c.state).kineticEnergy();
  EXPECT_NEAR(0.5 * nu.dot(H * nu), ke, 1e-12 * (1 + ke));
}

// The step's cheap corrective pass: after a change of forces and torques
// alone, articulatedForces on the last pass's inertias gives the bits of a
// whole pass (with implicit terms, as the step has them).
TEST_P(WormDynamics, ForcesHalfAfterNewForcesEqualsAWholePass) {
  DynCase c(ubot::buildWorm(moduleDescription(), GetParam()).model);
  std::mt19937_64 rng(19 + GetParam());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    c.randomize(rng);
    for (double& d : c.t.implicit) d = u(rng) > 0 ? 0.01 * (1 + u(rng)) : 0.0;
    for (auto& C : c.t.implicit_body)
      for (int k = 0; k < 6; ++k) C(k, k) = 0.1 * (1 + u(rng));
    articulatedBodyForward(c.m, c.t);
    for (auto& f : c.t.f_ext)
      for (double& x : f.e) x += u(rng);
    for (double& tau : c.t.tau) tau += u(rng);
    TreeData<double> whole = c.t;
    articulatedBodyForward(c.m, whole);
    articulatedForces(c.m, c.t);
    for (int i = 0; i < c.m.numBodies(); ++i)
      for (int k = 0; k < 6; ++k) ASSERT_EQ(c.t.a[i].e[k], whole.a[i].e[k]) << "body " << i;
    for (int j = 0; j < c.m.numJoints(); ++j) ASSERT_EQ(c.t.qdd[j], whole.qdd[j]) << "joint " << j;
  }
}

// The step's corrective pass after a slip or a limit: the inertias rebuilt
// only for the bodies whose implicit terms changed and their ancestors give
// the bits of a whole pass, under the symmetric law and the general one
// (sliding friction tied to the implicit normal force), for a chain and for
// a tree with branches.
void expectChangedInertiasEqualAWholePass(DynCase& c, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int nb = c.m.numBodies(), nj = c.m.numJoints();
  std::vector<unsigned char> body_changed(nb), joint_changed(nj), rebuild(nb);
  int rebuilt = 0;
  for (int trial = 0; trial < 30; ++trial) {
    c.randomize(rng);
    const auto contact = [&](int i) {  // a random implicit term, zero for some bodies
      c.t.has_implicit[i] = u(rng) > 0;
      algebra::setZero(c.t.implicit_body[i]);
      if (c.t.has_implicit[i])
        for (int k = 0; k < 36; ++k)
          c.t.implicit_body[i].e[k] = (k % 7 == 0 ? 0.2 : 0.0) + (c.m.options.sliding_friction_implicit ? 0.01 * u(rng) : 0.0);
    };
    for (int i = 0; i < nb; ++i) contact(i);
    for (double& d : c.t.implicit) d = u(rng) > 0 ? 0.01 * (1 + u(rng)) : 0.0;
    articulatedBodyForward(c.m, c.t);
    // A few bodies and joints change, as a slip or a limit changes them.
    for (int i = 0; i < nb; ++i)
      if ((body_changed[i] = u(rng) > 0.8)) contact(i);
    for (int j = 0; j < nj; ++j)
      if ((joint_changed[j] = u(rng) > 0.8)) c.t.implicit[j] = c.t.implicit[j] > 0 ? 0.0 : 0.02;
    TreeData<double> whole = c.t;
    articulatedBodyForward(c.m, whole);
    articulatedInertiasChanged(c.m, c.t, body_changed.data(), joint_changed.data(), rebuild.data());
    articulatedForces(c.m, c.t);
    for (int i = 0; i < nb; ++i) {
      rebuilt += rebuild[i];
      for (int k = 0; k < 6; ++k) ASSERT_EQ(c.t.a[i].e[k], whole.a[i].e[k]) << "trial " << trial << ", body " << i;
      for (int k = 0; k < 36; ++k) ASSERT_EQ(c.t.IA[i].e[k], whole.IA[i].e[k]) << "trial " << trial << ", body " << i;
    }
    for (int j = 0; j < nj; ++j) ASSERT_EQ(c.t.qdd[j], whole.qdd[j]) << "trial " << trial << ", joint " << j;
  }
  // Not every body every time: else this is articulatedInertias again.
  if (nb > 2) {
    EXPECT_LT(rebuilt, 30 * nb);
  }
  EXPECT_GT(rebuilt, 0);
}

TEST_P(WormDynamics, ChangedInertiasEqualAWholePass) {
  for (const bool general : {false, true}) {
    Model m = ubot::buildWorm(moduleDescription(), GetParam()).model;
    m.options.sliding_friction_implicit = general;
    DynCase c(m);
    expectChangedInertiasEqualAWholePass(c, 23 + GetParam());
  }
}

TEST(TreeDynamics, ChangedInertiasEqualAWholePassOnABranchedRobot) {
  for (const bool general : {false, true}) {
    Model m = ubot::buildNamedRobot(moduleDescription(), "four-legged").model;
    m.options.sliding_friction_implicit = general;
    int branches = 0;  // bodies with two children or more: the order of the shares matters
    for (int i = 0; i < m.numBodies(); ++i)
      branches += std::count(m.parent.begin() + 1, m.parent.end(), i) > 1;
    ASSERT_GT(branches, 0);
    DynCase c(m);
    expectChangedInertiasEqualAWholePass(c, 29);
  }
}

INSTANTIATE_TEST_SUITE_P(Worms, WormDynamics, ::testing::Values(1, 8, 16));

// In free flight without gravity the rate of the spatial momentum is the sum
// of external forces: zero. Checks the ABA's accelerations independently of
// RNEA: sum over bodies of I a + v x* I v.
TEST(Momentum, RateIsZeroWithoutExternalForces) {
  const Model m = ubot::buildWorm(moduleDescription(), 8).model;
  TreeData<double> t(m);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    setState(t, randomState(m, rng));
    computePositions(m, t);
    computeVelocities(m, t);
    for (auto& f : t.f_ext) f = algebra::zero6<double>();
    for (double& tau : t.tau) tau = 3 * u(rng);  // internal: the joint torques
    for (double& d : t.implicit) d = 0;
    for (auto& C : t.implicit_body) algebra::setZero(C);
    articulatedBodyForward(m, t);
    Vec6 rate = Vec6::Zero(), scale = Vec6::Zero();
    for (int i = 0; i < m.numBodies(); ++i) {
      const Mat6 I = toEigen(t.I[i]);
      const Vec6 v = toEigen(t.v[i]);
      const Vec6 term = I * toEigen(t.a[i]) + crossForce(v, I * v);
      rate += term;
      scale += term.cwiseAbs();
    }
    worst = std::max(worst, rate.norm() / scale.norm());
  }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
