// Controller expressions on the command line and in configuration files:
// the two-joint wave typed as an expression simulates and evolves to the
// built-in's bits, a killed experiment resumes to the same files, and a bad
// expression is one line naming its character, exit 2.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_process.hpp"
#include "cli_runner.hpp"
#include "same_files.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;

const std::string kTwoJoint =
    "expr:J00 = p1 + p2*sin(w*t + i*p3); J10 = p1 + p2*sin(w*t + i*p3 + p4); p1 in [-pi/2, pi/2]; "
    "p2 in [0, pi/2]; p3 in [-pi, pi] periodic; p4 in [-pi, pi] periodic";

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string freshDir(const std::string& name) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/expression-tests/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void expectUsageError(const std::string& args, const std::string& message) {
  const cli::Result r = cli::run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_TRUE(contains(r.out, message)) << args << "\n" << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line: " << r.out;
}

nlohmann::json simJson(const std::string& robot, const std::string& controller) {
  const cli::Result r =
      cli::run("sim --robot " + robot + " --controller " + quoted(controller) + " --genes 0.1,1.0,0.8,0.3 --seconds 2 --json");
  EXPECT_EQ(r.code, 0) << r.out;
  return nlohmann::json::parse(r.out);
}

TEST(ExpressionCli, SimGivesTheBuiltInsBitsAndNamesTheExpression) {
  const nlohmann::json a = simJson("worm-4", "two-joint-wave"), b = simJson("worm-4", kTwoJoint);
  EXPECT_EQ(a["cog"], b["cog"]);
  EXPECT_EQ(a["distance"], b["distance"]);
  const std::string name = b["controller"];
  EXPECT_EQ(name.rfind("expr:J00 = p1 + p2*sin(w*t + i*p3); J10 = ", 0), 0u) << name;
  EXPECT_TRUE(contains(name, "p2 in [0, 1.5707963267948966]")) << name;
}

TEST(ExpressionCli, AConfigurationFileMayNameAnExpression) {
  const std::string dir = freshDir("config");
  nlohmann::json c = nlohmann::json::parse(cli::readFile(std::string(UBOT_DATA_DIR) + "/configs/worm-4.json"));
  c["controller"] = {{"type", kTwoJoint}};
  const std::string good = dir + "/worm-4-expr.json";
  std::ofstream(good) << c.dump(2);
  const cli::Result r = cli::run("sim --robot " + good + " --genes 0.1,1.0,0.8,0.3 --seconds 2 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["distance"], simJson("worm-4", "two-joint-wave")["distance"]);

  c["controller"] = {{"type", "expr:p1 + q; p1 in [0, 1]"}};
  const std::string bad = dir + "/worm-4-bad.json";
  std::ofstream(bad) << c.dump(2);
  expectUsageError("sim --robot " + bad + " --genes 0.5", "controller.type");
  expectUsageError("sim --robot " + bad + " --genes 0.5", "character 11: Unexpected token \"q\"");
}

TEST(ExpressionCli, BadExpressionsGetOneLineAndExitCode2) {
  expectUsageError("sim --robot worm-4 --controller " + quoted("expr:p1 + q; p1 in [0, 1]") + " --genes 0.5",
                   "character 11: Unexpected token \"q\"");
  expectUsageError("sim --robot worm-4 --controller " + quoted("expr:J00[4] = p1; p1 in [0, 1]") + " --genes 0.5",
                   "the robot has modules 0 to 3");
  expectUsageError("sim --robot worm-4 --controller " + quoted("expr:p1; p1 in [0, 1]") + " --genes 2",
                   "gene 1 (p1) = 2 is outside its range [0, 1]");
  expectUsageError("evolve --robot worm-4 --controller " + quoted("expr:p1*t") + " --algorithm ob-pso --out " +
                       freshDir("bad-evolve") + "/x",
                   "p1 has no range");
}

// Evolution sees the same genes, ranges and records: every run file is the
// built-in's; only the experiment's record names the controller otherwise.
TEST(ExpressionCli, EvolveWritesTheBuiltInsRunFilesAndResumesAfterAKill) {
  const std::string args = "evolve --seconds 1 --particles 6 --seed 3 --algorithm bsb-pso --behaviour 1 "
                           "--generations 12 --runs 1 ";
  const std::string built_in = freshDir("evolve-built-in") + "/x", whole = freshDir("evolve-whole") + "/x",
                    cut = freshDir("evolve-cut") + "/x";
  ASSERT_EQ(cli::run(args + "--robot worm-2 --controller two-joint-wave --out " + built_in).code, 0);
  // The expression in a configuration file: cli::spawn splits its arguments at spaces.
  nlohmann::json c = nlohmann::json::parse(cli::readFile(std::string(UBOT_DATA_DIR) + "/configs/worm-4.json"));
  c["modules"] = {c["modules"][0], c["modules"][1]};
  c["connections"] = {c["connections"][0]};
  c["name"] = "worm-2";
  c["controller"] = {{"type", kTwoJoint}};
  const std::string file = freshDir("evolve-config") + "/worm-2-expr.json";
  std::ofstream(file) << c.dump(2);
  const std::string typed = args + "--robot " + file;
  ASSERT_EQ(cli::run(typed + " --out " + whole).code, 0);
  const auto a = cli::filesOf(built_in), b = cli::filesOf(whole);
  ASSERT_EQ(a.size(), b.size());
  int same = 0;
  for (const auto& [name, text] : a)
    if (name.rfind("run-", 0) == 0 && name.find("state") == std::string::npos) {
      EXPECT_EQ(text, b.at(name)) << name;
      ++same;
    }
  EXPECT_GE(same, 3);
  const nlohmann::json record = nlohmann::json::parse(b.at("experiment.json"));
  EXPECT_TRUE(contains(record.dump(), "expr:J00 = p1"));

  const pid_t p = cli::spawn(typed + " --out " + cut, cut + ".log");
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (cli::csvRows(cut + "/run-000-generations.csv") < 3 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(p, SIGKILL);
  cli::wait(p);
  ASSERT_LT(cli::csvRows(cut + "/run-000-generations.csv"), 12) << "the kill came too late to test anything";
  const cli::Result r = cli::run("evolve --resume " + cut);
  ASSERT_EQ(r.code, 0) << r.out;
  cli::expectSameFiles(whole, cut);
}

}  // namespace
