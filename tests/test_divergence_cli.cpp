// Robots whose simulation diverges (a module file made unstable on purpose:
// a stiff servo at a coarse time step) are flagged in every output, no file
// holds NaN or an infinity, and the search never lets one into its results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_process.hpp"
#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;

const std::string kDir = std::string(UBOT_BINARY_DIR) + "/divergence-tests";

// The reference module with the servo `kp` times stiffer and dt = 0.01 s.
std::string unstableModule(const std::string& name, double kp) {
  nlohmann::json m = nlohmann::json::parse(cli::readFile(std::string(UBOT_DATA_DIR) + "/ubot-module.json"));
  m["servo"]["kp"] = kp;
  m["servo"]["stall_torque"] = 1e4;
  m["servo"]["no_load_speed"] = 1e3;
  m["world"]["dt"] = 0.01;
  if (kp > 1e6)
    for (auto& [body, spec] : m["module"]["bodies"].items()) spec["mass"] = 1e-4;
  fs::create_directories(kDir);
  const std::string path = kDir + "/" + name + ".json";
  std::ofstream(path) << m.dump(1);
  return path;
}

// "nan", "inf" (also inside "-inf", "Infinity") anywhere in the text.
bool holdsNonFinite(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return contains(text, "nan") || contains(text, "inf");
}

void expectNoNonFiniteIn(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_FALSE(holdsNonFinite(cli::readFile(e.path()))) << e.path();
}

TEST(Divergence, ADivergedSimulationIsFlaggedWithoutNumbers) {
  const std::string module = unstableModule("all-diverge", 1e7);
  const std::string trajectory = kDir + "/trajectory.csv";
  const std::string args = "sim --module " + module + " --robot worm-4 --genes 0.9,0.5,0.3 --seconds 2 ";
  const cli::Result text = cli::run(args + "--trajectory " + trajectory);
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_TRUE(contains(text.out, "FAILED: the simulation diverged")) << text.out;
  EXPECT_TRUE(contains(text.out, "distance: n/a (diverged)")) << text.out;
  EXPECT_FALSE(holdsNonFinite(text.out)) << text.out;
  EXPECT_FALSE(holdsNonFinite(cli::readFile(trajectory)));
  const cli::Result json = cli::run(args + "--json");
  ASSERT_EQ(json.code, 0) << json.out;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_TRUE(j["failed"].get<bool>());
  EXPECT_TRUE(j["distance"].is_null());
  EXPECT_TRUE(j["behaviours"]["1"].is_null());
}

TEST(Divergence, AnExperimentOfDivergedRobotsSaysSoAndWritesNoNonFiniteNumber) {
  const std::string module = unstableModule("all-diverge", 1e7);
  const std::string dir = kDir + "/all-failed";
  fs::remove_all(dir);
  const cli::Result r = cli::run("evolve --module " + module +
                                 " --robot worm-4 --controller wave --algorithm bsb-pso --behaviour 1 --particles 6 "
                                 "--generations 3 --runs 2 --seconds 1 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "2 run(s) with every evaluation failed (diverged)")) << r.out;
  EXPECT_FALSE(holdsNonFinite(r.out)) << r.out;
  EXPECT_EQ(cli::csvRows(dir + "/run-000-results.csv"), 0) << "a failed robot is never a result";
  EXPECT_TRUE(contains(cli::readFile(dir + "/run-000-generations.csv"), "\n2,18,,0,,0,0,6\n"))
      << "every evaluation failed, no best: " << cli::readFile(dir + "/run-000-generations.csv");
  expectNoNonFiniteIn(dir);
  const std::string csv = kDir + "/all-failed-stats.csv";
  const cli::Result s = cli::run("stats " + dir + " --csv " + csv);
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_FALSE(holdsNonFinite(s.out)) << s.out;
  EXPECT_FALSE(holdsNonFinite(cli::readFile(csv)));
  // It resumes like any other experiment (nothing to do, nothing changed).
  const auto before = cli::filesOf(dir);
  ASSERT_EQ(cli::run("evolve --resume " + dir).code, 0);
  EXPECT_TRUE(before == cli::filesOf(dir));
}

TEST(Divergence, TheSearchKeepsDivergedRobotsOutOfItsResults) {
  // Stiff enough that some controllers diverge and others do not.
  const std::string module = unstableModule("some-diverge", 2000);
  const std::string dir = kDir + "/some-failed";
  fs::remove_all(dir);
  const cli::Result r = cli::run("evolve --module " + module +
                                 " --robot worm-4 --controller wave --algorithm ob-pso --particles 8 --generations 4 "
                                 "--runs 1 --seconds 2 --seed 2 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  expectNoNonFiniteIn(dir);
  // Some evaluations failed, some did not.
  std::ifstream gens(dir + "/run-000-generations.csv");
  std::string line;
  std::getline(gens, line);
  int failed = 0;
  while (std::getline(gens, line)) failed += std::stoi(line.substr(line.rfind(',') + 1));
  ASSERT_GT(failed, 0) << "no robot diverged: the test tests nothing";
  ASSERT_LT(failed, 32) << "every robot diverged";
  // Every result, simulated again on its own, stays stable.
  std::ifstream results(dir + "/run-000-results.csv");
  std::getline(results, line);
  int checked = 0;
  while (std::getline(results, line) && checked < 5) {
    std::vector<std::string> cells;
    std::stringstream cut(line);
    for (std::string c; std::getline(cut, c, ',');) cells.push_back(c);
    const std::string genes = cells[4] + "," + cells[5] + "," + cells[6];
    const cli::Result sim =
        cli::run("sim --module " + module + " --robot worm-4 --controller wave --seconds 2 --genes " + genes);
    EXPECT_FALSE(contains(sim.out, "FAILED")) << "result " << cells[0] << " diverges: " << sim.out;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
