// The module description file: its figures reach the model without
// recompiling, and a bad file gets an error naming the file and the field.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "test_models.hpp"
#include "ubot/episode.hpp"

using nlohmann::json;

namespace {

json defaultFile() {
  std::ifstream in(ubot::defaultModuleFile());
  return json::parse(in);
}

std::string writeTemp(const json& j, const std::string& name) {
  const std::string path = std::string(UBOT_BINARY_DIR) + "/" + name;
  std::ofstream(path) << j.dump(2);
  return path;
}

void expectError(const json& j, const std::string& message) {
  const std::string path = writeTemp(j, "bad-module.json");
  try {
    ubot::loadModuleDescription(path);
    ADD_FAILURE() << "no error for " << message;
  } catch (const ubot::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(message), std::string::npos) << what;
  }
}

TEST(ModuleFile, TheSpecFiguresAreInTheModel) {
  const ubot::ModuleDescription d = ubot::loadModuleDescription(ubot::defaultModuleFile());
  EXPECT_DOUBLE_EQ(d.servo.kp, 20.0);
  EXPECT_DOUBLE_EQ(d.servo.kd, 0.4);
  EXPECT_DOUBLE_EQ(d.servo.stall_torque, 3.0);
  EXPECT_DOUBLE_EQ(d.servo.no_load_speed, 6.0);
  EXPECT_DOUBLE_EQ(d.options.contact.ground_friction, 0.6);
  EXPECT_DOUBLE_EQ(d.bodies.at("P00").mass, 0.30);
  EXPECT_NEAR(d.joints.at("J00").q_max, std::numbers::pi / 2, 1e-15);
  const ubot::Robot r = ubot::buildWorm(d, 2);
  EXPECT_NEAR(r.model.total_mass, 1.30, 1e-12);
  EXPECT_DOUBLE_EQ(r.model.servo[0].stall_torque, 3.0);
}

TEST(ModuleFile, ChangingAProvisionalFigureNeedsNoRecompiling) {
  json j = defaultFile();
  j["servo"]["stall_torque"] = 1.5;
  j["servo"]["no_load_speed"] = "inf";
  const ubot::ModuleDescription d = ubot::loadModuleDescription(writeTemp(j, "weak-servo.json"));
  EXPECT_DOUBLE_EQ(d.servo.stall_torque, 1.5);
  EXPECT_TRUE(std::isinf(d.servo.no_load_speed));
  const ubot::Robot weak = ubot::buildWorm(d, 4);
  const ubot::Robot ref = ubot::buildWorm(ubot::loadModuleDescription(ubot::defaultModuleFile()), 4);
  const std::vector<double> genes{-0.3, 1.2, 0.9};
  const double a = ubot::distance(ubot::runEpisodes(weak, ubot::ControllerType::Wave, genes, 1, {2.0, 1.0})[0].cog);
  const double b = ubot::distance(ubot::runEpisodes(ref, ubot::ControllerType::Wave, genes, 1, {2.0, 1.0})[0].cog);
  EXPECT_NE(a, b);
}

// The engine's optional numerical settings reach the model's options.
TEST(ModuleFile, OptionalEngineSettingsReachTheOptions) {
  const ubot::ModuleDescription plain = ubot::loadModuleDescription(ubot::defaultModuleFile());
  EXPECT_DOUBLE_EQ(plain.options.contact.stick_speed, engine::ContactParams{}.stick_speed);
  EXPECT_FALSE(plain.options.sliding_friction_this_step);
  json j = defaultFile();
  j["engine"]["stick_speed"] = 0.006;
  j["engine"]["sliding_normal"] = "this-step";
  const ubot::ModuleDescription d = ubot::loadModuleDescription(writeTemp(j, "engine-settings.json"));
  EXPECT_DOUBLE_EQ(d.options.contact.stick_speed, 0.006);
  EXPECT_TRUE(d.options.sliding_friction_this_step);
  EXPECT_FALSE(d.options.sliding_friction_implicit);
  j["engine"]["sliding_normal"] = "implicit";
  const ubot::ModuleDescription im = ubot::loadModuleDescription(writeTemp(j, "engine-implicit.json"));
  EXPECT_FALSE(im.options.sliding_friction_this_step);
  EXPECT_TRUE(im.options.sliding_friction_implicit);
}

TEST(ModuleFile, BadFilesNameTheFieldAndTheAllowedValues) {
  json j = defaultFile();
  j["module"]["bodies"]["P00"].erase("mass");
  expectError(j, "field 'module.bodies.P00.mass' is missing");

  j = defaultFile();
  j["module"]["bodies"]["P10"]["mass"] = -1;
  expectError(j, "field 'module.bodies.P10.mass': expected a number > 0");

  j = defaultFile();
  j["module"]["joints"]["J00"]["axis"] = {0, 1};
  expectError(j, "field 'module.joints.J00.axis': expected an array of 3 numbers");

  j = defaultFile();
  j["module"]["bodies"]["P20"] = j["module"]["bodies"]["P00"];
  expectError(j, "field 'module.bodies.P20': unknown body; allowed: P00, axis, P10");

  j = defaultFile();
  j["servo"]["kp"] = "stiff";
  expectError(j, "field 'servo.kp': expected a number");

  j = defaultFile();
  j["module"]["joints"]["J10"]["range_deg"] = {90, -90};
  expectError(j, "field 'module.joints.J10.range_deg': expected min < max");

  j = defaultFile();
  j["world"]["dt"] = 1.0;
  expectError(j, "field 'world.dt': expected 0 < x <= 0.01 s, got 1");

  j = defaultFile();
  j["world"]["sample_period"] = 20;
  expectError(j, "field 'world.sample_period': expected 0 < x <= 10 s (the episode's length), got 20");

  j = defaultFile();
  j["world"]["episode_seconds"] = 1e6;
  expectError(j, "field 'world.episode_seconds': expected 0 < x <= 3600 s");

  j = defaultFile();
  j["engine"]["stick_speed"] = 0;
  expectError(j, "field 'engine.stick_speed': expected a number > 0");

  const std::string path = std::string(UBOT_BINARY_DIR) + "/not-json.json";
  std::ofstream(path) << "{ this is not json";
  EXPECT_THROW(ubot::loadModuleDescription(path), ubot::InputError);
}

// engine.sliding_normal = implicit: a sliding vertex whose step-end normal
// force the linear solve makes pulling (its damper at the new speed, as it
// leaves) slides without friction for the step, since mu times a pulling
// force would speed the slip up. Four random worm-8 wave gaits (seed 7 of
// docs/agreement.md's stability count) diverged within 1 s without it.
// world.self_collision = false removes every box pair (for a study of what
// box-box contacts decide), and nothing else: a worm curled into itself
// then passes through itself.
TEST(ModuleFile, WithoutSelfCollisionTheWormHasNoBoxPairsAndCurlsThroughItself) {
  const ubot::ModuleDescription shipped = ubot::loadModuleDescription(ubot::defaultModuleFile());
  EXPECT_TRUE(shipped.self_collision);
  json j = defaultFile();
  j["world"]["self_collision"] = false;
  const ubot::ModuleDescription off = ubot::loadModuleDescription(writeTemp(j, "no-self-collision.json"));
  EXPECT_FALSE(off.self_collision);
  const ubot::Robot with = ubot::buildWorm(shipped, 8), without = ubot::buildWorm(off, 8);
  EXPECT_GT(with.model.box_pairs.size(), 0u);
  EXPECT_TRUE(without.model.box_pairs.empty());
  EXPECT_EQ(without.model.numBoxes(), with.model.numBoxes());
  EXPECT_EQ(without.model.numJoints(), with.model.numJoints());
  // Every joint driven to +86 deg: the yaw joints alone would curl eight
  // modules in the plane through more than a whole turn.
  const std::vector<double> curl{1.5, 0.0, 0.0, 0.0};
  const auto run = [&](const ubot::Robot& r) {
    return ubot::runEpisodes(r, ubot::ControllerType::TwoJointWave, curl, 1, {3.0, 1.0})[0];
  };
  const ubot::EpisodeResult a = run(with), b = run(without);
  ASSERT_FALSE(a.failed);
  ASSERT_FALSE(b.failed);
  EXPECT_NE(a.mean_contacts, b.mean_contacts);
  EXPECT_NE(a.cog.back().x, b.cog.back().x);
  j["world"]["self_collision"] = "no";
  expectError(j, "world.self_collision': expected true or false");
}

TEST(ModuleFile, ImplicitSlidingGaitsThatDivergedWithPullingFrictionRun) {
  json j = defaultFile();
  j["engine"]["sliding_normal"] = "implicit";
  const ubot::Robot r = ubot::buildWorm(ubot::loadModuleDescription(writeTemp(j, "implicit-sliding.json")), 8);
  const std::vector<double> genes{0.308454344237747,  0.09307226215288203, -0.7060302162553027,
                                  0.7041135527135811, 1.0900086775719349,  -0.4960503093359625,
                                  0.7451969020613824, 1.0659723851495946,  3.124172824340749,
                                  0.41850582389229185, 0.15777525081321472, -2.1629043846488094};
  for (const ubot::EpisodeResult& e : ubot::runEpisodes(r, ubot::ControllerType::Wave, genes, 4, {1.0, 0.1}))
    EXPECT_FALSE(e.failed) << "failed at " << e.failed_time << " s";
}

}  // namespace
