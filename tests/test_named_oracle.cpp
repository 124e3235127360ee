// Oracles from names: a catalogue name and its file give the same oracle,
// the defaults are the robot's controller and the module file's episode, and
// a bad choice is an InputError that names it.
#include <gtest/gtest.h>

#include <string>

#include "test_models.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/named_oracle.hpp"

namespace {

ubot::OracleChoice choice(const std::string& robot, const std::string& controller = "") {
  ubot::OracleChoice c;
  c.robot = robot;
  c.controller = controller;
  return c;
}

std::string errorOf(const ubot::OracleChoice& c) {
  try {
    (void)ubot::makeOracle(c);
  } catch (const ubot::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(NamedOracle, DefaultsAreTheRobotsControllerAndTheModuleFilesEpisode) {
  const ubot::ModuleDescription d = testing_models::moduleDescription();
  const ubot::FitnessOracle o = ubot::makeOracle(choice("four-legged"));
  EXPECT_EQ(o.controller(), ubot::buildNamedRobot(d, "four-legged").config.controller);
  EXPECT_EQ(o.settings().seconds, d.episode_seconds);
  EXPECT_EQ(o.settings().sample_period, d.sample_period);
  ubot::OracleChoice c = choice("worm-4", "two-joint-wave");
  c.seconds = 2.5;
  const ubot::FitnessOracle w = ubot::makeOracle(c);
  EXPECT_EQ(w.controller(), ubot::ControllerType::TwoJointWave);
  EXPECT_EQ(w.settings().seconds, 2.5);
}

TEST(NamedOracle, ANameAndItsFileGiveTheSameBits) {
  const ubot::FitnessOracle by_name = ubot::makeOracle(choice("snake-like", "wave"));
  const ubot::FitnessOracle by_file = ubot::makeOracle(choice(ubot::catalogueDirectory() + "/snake-like.json", "wave"));
  const std::vector<double> genes = {-0.3, 1.2, 0.9};
  const ubot::BehaviourRecord a = by_name.evaluate(genes, 1).front();
  const ubot::BehaviourRecord b = by_file.evaluate(genes, 1).front();
  ASSERT_EQ(a.cog.size(), b.cog.size());
  for (std::size_t k = 0; k < a.cog.size(); ++k) {
    EXPECT_EQ(a.cog[k].x, b.cog[k].x);
    EXPECT_EQ(a.cog[k].y, b.cog[k].y);
  }
}

TEST(NamedOracle, ABadChoiceNamesWhatIsWrong) {
  EXPECT_NE(errorOf(choice("no-such-robot")).find("unknown robot 'no-such-robot'"), std::string::npos);
  EXPECT_NE(errorOf(choice("worm-8", "crawl")).find("crawl"), std::string::npos);
  ubot::OracleChoice c = choice("worm-8");
  c.seconds = 0;
  EXPECT_EQ(errorOf(c), "seconds 0: allowed 0 < seconds <= 3600");
  c.seconds = 4000;
  EXPECT_EQ(errorOf(c), "seconds 4000: allowed 0 < seconds <= 3600");
  c.seconds.reset();
  c.module_file = "/nonexistent/module.json";
  EXPECT_NE(errorOf(c).find("/nonexistent/module.json"), std::string::npos);
}

}  // namespace
