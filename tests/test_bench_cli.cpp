// ubot bench: the record is complete and finite, the peers built in run and
// the missing ones are named; bad options get one line and exit code 2. No
// timed assertions: speed is measured by the bench, not tested.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

using cli::contains;
using cli::run;

const char* kSmall = "bench --robot worm-2 --batch 3 --seconds 0.2 --repetitions 1 --json";

void expectFiniteRecord(const nlohmann::json& e, const std::string& engine) {
  SCOPED_TRACE(engine);
  const double rate = e["robot_steps_per_s"]["median"];
  EXPECT_TRUE(std::isfinite(rate) && rate > 0);
  EXPECT_EQ(e["robot_steps_per_repetition"].get<long>(), 3 * 200);
  const double contacts = e["mean_contacts"];
  EXPECT_TRUE(std::isfinite(contacts) && contacts > 0);  // worm-2 lies on the ground
  EXPECT_EQ(e["distances_m"].size(), 3u);
  EXPECT_EQ(e["failed"].get<int>(), 0);
}

TEST(BenchCli, JsonHasFiniteRobotStepsAndContacts) {
  const cli::Result r = run(kSmall);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"], "worm-2");
  EXPECT_EQ(j["steps"].get<long>(), 200);
  ASSERT_EQ(j["genes"].size(), 3u);
  EXPECT_EQ(j["genes"][0].size(), 4u);  // two-joint wave
  ASSERT_TRUE(j["engines"].contains("ours"));
  expectFiniteRecord(j["engines"]["ours"], "ours");
  EXPECT_EQ(j["engines"].size(), 1u);  // no peers without --peers
  // Explicit seed: the same genes and the same distances, run after run.
  const auto again = nlohmann::json::parse(run(kSmall).out);
  EXPECT_EQ(again["genes"], j["genes"]);
  EXPECT_EQ(again["engines"]["ours"]["distances_m"], j["engines"]["ours"]["distances_m"]);
}

TEST(BenchCli, PeersInTheBuildRunAndMissingOnesAreNamed) {
  const cli::Result r = run(std::string(kSmall) + " --peers --threads 2");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  expectFiniteRecord(j["engines"]["ours"], "ours");
  EXPECT_TRUE(j["engines"]["ours"]["penetration"].contains("ground"));
  const std::vector<std::pair<std::string, bool>> peers = {{"mujoco", UBOT_HAVE_MUJOCO}, {"bullet", UBOT_HAVE_BULLET}};
  for (const auto& [name, built] : peers) {
    SCOPED_TRACE(name);
    const auto& missing = j["missing_peers"];
    const bool named = std::any_of(missing.begin(), missing.end(), [&](const auto& m) { return m["engine"] == name; });
    if (built) {
      ASSERT_TRUE(j["engines"].contains(name));
      expectFiniteRecord(j["engines"][name], name);
      EXPECT_GT(j["engines"][name]["ours_over_this"].get<double>(), 0);
      EXPECT_TRUE(j["engines"][name]["penetration"].contains("ground"));
      EXPECT_FALSE(named);
    } else {
      EXPECT_FALSE(j["engines"].contains(name));
      EXPECT_TRUE(named);
    }
  }
  if (UBOT_HAVE_MUJOCO) {
    const double resting = j["engines"]["mujoco"]["penetration"]["resting_box_m"];
    EXPECT_TRUE(resting > 0 && resting < 1e-3) << resting;
  }
}

TEST(BenchCli, TextNamesEveryEngineAndTheRatio) {
  const cli::Result r = run("bench --robot worm-2 --batch 2 --seconds 0.1 --repetitions 1 --peers");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "robot-steps/s"));
  EXPECT_TRUE(contains(r.out, "ours/this"));
  // The version the build found (CMake's mujoco_VERSION), as MuJoCo reports it.
  EXPECT_TRUE(contains(r.out, UBOT_HAVE_MUJOCO ? "MuJoCo " UBOT_MUJOCO_VERSION : "libmujoco-dev"));
  EXPECT_TRUE(contains(r.out, UBOT_HAVE_BULLET ? "Bullet 3" : "libbullet-dev"));
}

// --against: both robots' runs in one record, and each engine's cost per
// robot-step against the other robot's, from those two runs' own rates.
TEST(BenchCli, AgainstReportsEachEnginesCostPerRobotStepFromBothRuns) {
  const cli::Result r = run("bench --robot worm-4 --against worm-2 --batch 2 --seconds 0.1 --repetitions 1 --peers --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"], "worm-4");
  EXPECT_EQ(j["against_run"]["robot"], "worm-2");
  const auto& cost = j["cost_per_robot_step"];
  EXPECT_EQ(cost["against"], "worm-2");
  ASSERT_EQ(cost["engines"].size(), j["engines"].size());
  for (const auto& [name, e] : cost["engines"].items()) {
    SCOPED_TRACE(name);
    const double rate = j["engines"][name]["robot_steps_per_s"]["median"];
    const double against_rate = j["against_run"]["engines"][name]["robot_steps_per_s"]["median"];
    EXPECT_DOUBLE_EQ(e["us_per_robot_step"].get<double>(), 1e6 / rate);
    EXPECT_DOUBLE_EQ(e["against_us_per_robot_step"].get<double>(), 1e6 / against_rate);
    EXPECT_DOUBLE_EQ(e["ratio"].get<double>(), against_rate / rate);
    EXPECT_EQ(e["contacts_per_robot_step"], j["engines"][name]["mean_contacts"]);
    EXPECT_EQ(e["against_contacts_per_robot_step"], j["against_run"]["engines"][name]["mean_contacts"]);
  }
  const cli::Result text = run("bench --robot worm-4 --against worm-2 --batch 2 --seconds 0.1 --repetitions 1");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_TRUE(contains(text.out, "cost per robot-step, worm-4 against worm-2:")) << text.out;
}

void expectUsageError(const std::string& args, const std::string& message) {
  const cli::Result r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_TRUE(contains(r.out, message)) << args << "\n" << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line: " << r.out;
}

TEST(BenchCli, BadOptionsGetOneLineAndExitCode2) {
  expectUsageError("bench --batch 0", "--batch 0: allowed 1 .. 10000");
  expectUsageError("bench --threads 0", "--threads 0: allowed 1 .. 256");
  expectUsageError("bench --repetitions 0", "--repetitions 0: allowed 1 .. 1000");
  expectUsageError("bench --seconds 0", "--seconds 0: allowed 0 < seconds <= 3600");
  expectUsageError("bench --robot snail", "unknown robot 'snail'; allowed: worm-1 .. worm-32");
  expectUsageError("bench --controller hop", "allowed: independent, wave, two-joint-wave");
  expectUsageError("bench --batch many", "--batch");
  expectUsageError("bench --module /nonexistent.json", "/nonexistent.json: cannot open");
  expectUsageError("bench --against snail", "unknown robot 'snail'; allowed: worm-1 .. worm-32");
  expectUsageError("bench --against worm-2 --evolve", "--against: not with --evolve or --fidelity");
}

// --precision float: our engine in float lanes, twice the robots per block.
TEST(BenchCli, FloatLanesRunAndSayTheirWidth) {
  const cli::Result r = run(std::string(kSmall) + " --precision float");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  expectFiniteRecord(j["engines"]["ours"], "ours");
  EXPECT_TRUE(contains(j["engines"]["ours"]["settings"].get<std::string>(), "float lanes (")) << r.out;
  expectUsageError("bench --precision half", "--precision half: allowed double, float");
}

// --fidelity: float against double on random controllers. Over half a second
// (chaos has little time to grow) float's rounding moves worm-2's distances
// less than halving the time step does; the verdict follows its stated rule.
TEST(BenchCli, FidelityComparesFloatWithDoubleAndEachWithItselfAtHalfTheStep) {
  const cli::Result r = run("bench --fidelity 8 --robot worm-2 --controller wave --seconds 0.5 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["runs"][2]["precision"], "float");
  EXPECT_DOUBLE_EQ(j["runs"][1]["dt"].get<double>(), 0.5 * j["runs"][0]["dt"].get<double>());
  for (const auto& run : j["runs"]) EXPECT_EQ(run["failed"].get<int>(), 0);
  const double fd = j["float_vs_double"]["spearman"], half = j["double_half_vs_double"]["spearman"];
  for (const char* diff : {"median_abs_diff_m", "max_abs_diff_m"})
    EXPECT_LT(j["float_vs_double"][diff].get<double>(), j["double_half_vs_double"][diff].get<double>()) << diff;
  EXPECT_GT(fd, 0.9);
  EXPECT_EQ(j["good_enough"].get<bool>(), fd >= half && j["failed_only_in_float"].get<int>() == 0);
  const cli::Result text = run("bench --fidelity 3 --robot worm-2 --seconds 0.2");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_TRUE(contains(text.out, "float vs double (dt)")) << text.out;
  expectUsageError("bench --fidelity 1", "--fidelity 1: allowed 2 .. 100000");
  expectUsageError("bench --fidelity 5 --peers", "--fidelity: not with --peers or --evolve");
}

// --evolve: whole OB-PSO runs at 1 thread and at --threads, in a scratch
// directory that is gone afterwards.
TEST(BenchCli, EvolveMeasuresWholeRunsAtOneThreadAndMore) {
  namespace fs = std::filesystem;
  const auto scratch = [] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
      n += e.path().filename().string().rfind("ubot-bench-evolve-", 0) == 0;
    return n;
  };
  const int before = scratch();
  const cli::Result r =
      run("bench --evolve --robot worm-2 --batch 3 --runs 2 --generations 2 --seconds 1 --threads 2 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["episodes"].get<long>(), 2 * 2 * 3);
  EXPECT_EQ(j["algorithm"], "ob-pso");
  EXPECT_EQ(j["controller"], "two-joint-wave");
  ASSERT_EQ(j["rows"].size(), 2u);
  // Blocks are whole: 3 robots pay for one block of lanes.
  const double lanes = j["rows"][0]["lanes_per_episode"];
  EXPECT_GE(lanes, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(lanes * 3, std::round(lanes * 3));
  EXPECT_EQ(j["rows"][0]["threads"].get<int>(), 1);
  EXPECT_EQ(j["rows"][0]["concurrent_runs"].get<int>(), 1);
  EXPECT_EQ(j["rows"][1]["threads"].get<int>(), 2);
  EXPECT_EQ(j["rows"][1]["concurrent_runs"].get<int>(), 2);
  for (const auto& row : j["rows"]) {
    const double rate = row["episodes_per_s"], wall = row["wall_s"];
    EXPECT_TRUE(std::isfinite(rate) && rate > 0);
    EXPECT_NEAR(rate * wall, 12.0, 1e-6);
  }
  EXPECT_EQ(scratch(), before);
  const cli::Result text = run("bench --evolve --robot worm-2 --batch 3 --runs 1 --generations 1 --seconds 1");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_TRUE(contains(text.out, "episodes/s"));
  EXPECT_TRUE(contains(text.out, "lanes/episode"));
}

TEST(BenchCli, EvolveBadOptionsGetOneLineAndExitCode2) {
  expectUsageError("bench --evolve --runs 0", "--runs 0: allowed 1 .. 1000");
  expectUsageError("bench --evolve --generations 0", "--generations 0");
  expectUsageError("bench --evolve --peers", "--peers: not with --evolve");
}

}  // namespace
