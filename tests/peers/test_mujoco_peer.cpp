// The MuJoCo peer of the benchmarks (bench/peers/mujoco_model.hpp): its
// contact settings hold a box within micrometres, where MuJoCo's defaults
// let it sink much deeper; our servo law reaches the joints through
// qfrc_applied with MuJoCo's actuators off; a robot at rest stays at rest.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/peers/mujoco_model.hpp"
#include "engine/actuation.hpp"
#include "ubot/catalogue.hpp"

namespace {

const ubot::ModuleDescription& desc() {
  static const ubot::ModuleDescription d = ubot::loadModuleDescription(ubot::defaultModuleFile());
  return d;
}

TEST(MujocoPeer, RestingBoxSinksMicrometresNotMillimetres) {
  const engine::Vec3 size(0.08, 0.08, 0.08);
  const double ours = peers::mujocoRestingBoxDepth(desc().options, 0.3, size, peers::MujocoSettings{});
  const double defaults = peers::mujocoRestingBoxDepth(desc().options, 0.3, size, peers::mujocoDefaults());
  std::printf("MuJoCo resting penetration of an 80-mm 0.3-kg box: %.2f um (bench settings), %.2f um (defaults)\n",
              1e6 * ours, 1e6 * defaults);
  EXPECT_GT(ours, 0.0);
  EXPECT_LT(ours, 50e-6);
  // The depth scales with the time constant squared: 0.02 s / 0.004 s = 5, so 25x.
  EXPECT_NEAR(defaults / ours, 25.0, 2.5);
}

TEST(MujocoPeer, OurServoLawDrivesTheJointsWithActuatorsOff) {
  const ubot::Robot r = ubot::buildWorm(desc(), 2);
  const peers::MujocoModel model(r);
  EXPECT_TRUE(model.get()->opt.disableflags & mjDSBL_ACTUATION);
  EXPECT_DOUBLE_EQ(model.get()->opt.timestep, r.model.options.dt);
  peers::MujocoRobot robot(model);
  std::vector<double> targets(r.model.numJoints(), 0.4);
  targets[0] = 5.0;  // beyond the limit: clamped, as in our step
  const mjData* d = robot.data();
  std::vector<double> q(r.model.numJoints()), qd(r.model.numJoints());
  for (int k = 0; k < 20; ++k) {
    for (int j = 0; j < r.model.numJoints(); ++j) {
      q[j] = d->qpos[model.qposOf(j)];
      qd[j] = d->qvel[model.dofOf(j)];
    }
    robot.step(targets.data());
    for (int j = 0; j < r.model.numJoints(); ++j) {
      const double target = std::min(targets[j], r.model.q_max[j]);
      EXPECT_DOUBLE_EQ(d->qfrc_applied[model.dofOf(j)], engine::servoTorque(r.model.servo[j], target, q[j], qd[j]));
      EXPECT_EQ(d->qfrc_actuator[model.dofOf(j)], 0.0);
    }
  }
  EXPECT_TRUE(robot.healthy());
  EXPECT_GT(d->qpos[model.qposOf(1)], 0.0);  // moving towards its target
}

TEST(MujocoPeer, Worm4AtRestStaysAtRest) {
  const ubot::Robot r = ubot::buildWorm(desc(), 4);
  const peers::MujocoModel model(r);
  peers::MujocoRobot robot(model);
  const engine::Vec3 cog0 = robot.centerOfMass();
  const std::vector<double> zero(r.model.numJoints(), 0.0);
  for (int k = 0; k < 1000; ++k) robot.step(zero.data());
  EXPECT_TRUE(robot.healthy());
  EXPECT_LT((robot.centerOfMass() - cog0).norm(), 1e-4);
  EXPECT_GT(robot.data()->ncon, 0);
}

}  // namespace
