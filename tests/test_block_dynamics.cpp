// The SIMD block's kinematics, momentum and articulated-body pass against the
// scalar ones (which test_dynamics holds to CRBA and RNEA), lane by lane, on
// a different random state, force set and implicit terms in every lane.
#include <gtest/gtest.h>

#include "engine/block_dynamics.hpp"
#include "engine/dynamics.hpp"
#include "test_models.hpp"

using namespace testing_models;
using engine::lanes::kLaneWidth;
using engine::lanes::lane;

namespace {

double relErr(const Vec6& a, const Vec6& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

struct Lanewise {
  const Model& m;
  BlockWorkspace block;
  std::vector<Workspace> scalar;
  explicit Lanewise(const Model& model) : m(model), block(model), scalar(kLaneWidth, Workspace(model)) {}

  // Random state, forces, torques and implicit terms, the same in lane l of the
  // block and in scalar[l].
  void randomize(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    for (int l = 0; l < kLaneWidth; ++l) {
      const RobotState s = randomState(m, rng);
      Workspace& ws = scalar[l];
      for (int j = 0; j < m.numJoints(); ++j) {
        ws.q[j] = s.q[j];
        ws.qd[j] = s.qd[j];
        block.q[j][l] = s.q[j];
        block.qd[j][l] = s.qd[j];
      }
      for (int k = 0; k < 3; ++k) {
        block.root_p.e[k][l] = s.p[k];
        block.root_twist.e[k][l] = s.w[k];
        block.root_twist.e[3 + k][l] = s.v[k];
      }
      const double quat[4] = {s.quat.w(), s.quat.x(), s.quat.y(), s.quat.z()};
      for (int k = 0; k < 4; ++k) block.root_quat[k][l] = quat[k];
      computeKinematics(m, s.p, s.quat, spatial(s.w, s.v), ws);
      for (int i = 0; i < m.numBodies(); ++i) {
        Vec6 f;
        for (int k = 0; k < 6; ++k) f[k] = u(rng);
        // An implicit contact term as the ground adds it: G P G^T, P >= 0.
        const Vec3 x(u(rng), u(rng), u(rng));
        const Mat3 G = skew(x), P = pos(rng) * Mat3::Identity();
        Mat6 C;
        C << G * P * G.transpose(), G * P, (G * P).transpose(), P;
        ws.f_ext[i] = f;
        ws.implicit_body[i] = C;
        for (int k = 0; k < 6; ++k) block.f_ext[i].e[k][l] = f[k];
        for (int k = 0; k < 36; ++k) block.implicit_body[i].e[k][l] = C(k / 6, k % 6);
      }
      for (int j = 0; j < m.numJoints(); ++j) {
        ws.tau[j] = u(rng);
        ws.implicit[j] = pos(rng) < 0.3 ? pos(rng) : 0.0;  // some limits on
        block.tau[j][l] = ws.tau[j];
        block.implicit[j][l] = ws.implicit[j];
      }
      ws.root_force.setZero();  // the block's root is never pushed directly
    }
    engine::blockPositions(m, block);
    engine::blockVelocities(m, block);
  }
};

class BlockDynamics : public ::testing::TestWithParam<int> {};

TEST_P(BlockDynamics, KinematicsMomentumAndAbaMatchTheScalarOnesInEveryLane) {
  const Model m = ubot::buildWorm(moduleDescription(), GetParam()).model;
  Lanewise c(m);
  std::mt19937_64 rng(7);
  double kin = 0, inertia = 0, momentum = 0, accel = 0;
  for (int trial = 0; trial < 10; ++trial) {
    c.randomize(rng);
    engine::articulatedBodyForward(m, c.block);
    const engine::lanes::V6 h = engine::blockMomentumW(m, c.block);
    for (int l = 0; l < kLaneWidth; ++l) {
      Workspace& ws = c.scalar[l];
      for (int i = 0; i < m.numBodies(); ++i) {
        kin = std::max(kin, (lane(c.block.R[i], l) - ws.R[i]).norm());
        kin = std::max(kin, (lane(c.block.p[i], l) - ws.p[i]).norm());
        kin = std::max(kin, relErr(lane(c.block.v[i], l), ws.v[i]));
        kin = std::max(kin, relErr(lane(c.block.c[i], l), ws.c[i]));
        Mat6 I;
        for (int k = 0; k < 36; ++k) I(k / 6, k % 6) = c.block.I[i].e[k][l];
        inertia = std::max(inertia, (I - ws.I[i]).norm() / ws.I[i].norm());
      }
      momentum = std::max(momentum, relErr(lane(h, l), spatialMomentumW(m, ws)));
      articulatedBodyForward(m, ws);
      accel = std::max(accel, relErr(lane(c.block.a[0], l), ws.a[0]));
      for (int j = 0; j < m.numJoints(); ++j)
        accel = std::max(accel, std::abs(c.block.qdd[j][l] - ws.qdd[j]) / std::max(1.0, std::abs(ws.qdd[j])));
    }
  }
  EXPECT_LT(kin, 1e-12);
  EXPECT_LT(inertia, 1e-12);
  EXPECT_LT(momentum, 1e-12);
  EXPECT_LT(accel, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Worms, BlockDynamics, ::testing::Values(1, 4, 8));

}  // namespace
