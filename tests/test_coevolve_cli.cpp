// ubot coevolve end to end on tiny budgets: the files, the best
// configuration replaying its recorded distance in ubot sim, the same files
// at 1 and 2 threads, after kill -9 then --resume and after --time-limit then
// --resume, and one-line errors with exit code 2.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_process.hpp"
#include "cli_runner.hpp"
#include "same_files.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;

const std::string kBudget = "coevolve --population 3 --particles 4 --inner-generations 2 ";
const std::string kTiny = kBudget + "--seconds 1 --offspring 3 --min-modules 2 --max-modules 5 --seed 2 ";

std::string freshDir(const std::string& name) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/coevolve-tests/" + name;
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  return dir;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
  return out;
}

// The CSV's lines, header first.
std::vector<std::string> lines(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream in(cli::readFile(path));
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

void expectUsageError(const std::string& args, const std::string& message) {
  const cli::Result r = cli::run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_TRUE(contains(r.out, message)) << args << "\n" << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line: " << r.out;
}

TEST(CoevolveCli, WritesTablesConfigurationsAndState) {
  const std::string dir = freshDir("files");
  const cli::Result r = cli::run(kTiny + "--generations 3 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"coevolution.json", "state.json", "generations.csv", "best.csv", "best-001.json",
                        "best-003.json", "generation-000.csv", "generation-003.csv"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(dir + "/best-004.json"));
  const std::vector<std::string> gen0 = lines(dir + "/generation-000.csv");
  EXPECT_EQ(gen0[0], "generation,id,parent,operator,modules,locomotive_joints,distance,kept,code,p1,p2,p3");
  EXPECT_EQ(gen0.size(), 4u) << "the initial population: 3";
  EXPECT_EQ(cells(gen0[1])[3], "random");
  const std::vector<std::string> summary = lines(dir + "/generations.csv");
  ASSERT_EQ(summary.size(), 5u);
  EXPECT_EQ(summary[0],
            "generation,evaluated,rejected,episodes,best_id,best_distance,best_modules,best_locomotive_joints,"
            "best_code");
  EXPECT_EQ(cells(summary[4])[3], std::to_string((3 + 3 * 3) * 4 * 2)) << "episodes: candidates x particles x generations";
  for (std::size_t g = 1; g <= 3; ++g) {
    const std::vector<std::string> rows = lines(dir + "/generation-00" + std::to_string(g) + ".csv");
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const auto c = cells(rows[i]);
      EXPECT_NE(c[2], "0") << "a child has a parent";
      const int modules = std::stoi(c[4]);
      EXPECT_GE(modules, 2);
      EXPECT_LE(modules, 5);
    }
  }
  const auto record = nlohmann::json::parse(cli::readFile(dir + "/coevolution.json"));
  EXPECT_EQ(record["format"], "ubot-coevolve");
  EXPECT_EQ(record["options"]["max-modules"], 5);
  EXPECT_TRUE(contains(r.out, "wrote " + dir)) << r.out;
}

TEST(CoevolveCli, BestConfigurationReplaysItsDistanceInSimDrawAndExport) {
  const std::string dir = freshDir("replay");
  ASSERT_EQ(cli::run(kTiny + "--generations 2 --controller two-joint-wave --out " + dir).code, 0);
  const std::vector<std::string> best = lines(dir + "/best.csv");
  ASSERT_EQ(cells(best[0]).size(), 12u) << best[0];  // 8 fields and 4 genes
  for (std::size_t rank = 1; rank < best.size(); ++rank) {
    const auto c = cells(best[rank]);
    const std::string genes = c[8] + "," + c[9] + "," + c[10] + "," + c[11];
    const cli::Result sim = cli::run("sim --robot " + dir + "/" + c[3] + " --genes " + genes + " --seconds 1 --json");
    ASSERT_EQ(sim.code, 0) << sim.out;
    const auto j = nlohmann::json::parse(sim.out);
    EXPECT_EQ(j["distance"].get<double>(), std::stod(c[6])) << c[3] << ": the recorded distance, exactly";
    EXPECT_EQ(j["controller"], "two-joint-wave") << sim.out;
  }
  const std::string file = dir + "/best-001.json";
  const auto first = cells(best[1]);
  const std::string genes = first[8] + "," + first[9] + "," + first[10] + "," + first[11];
  EXPECT_EQ(cli::run("draw --robot " + file + " --out " + dir + "-best.svg").code, 0);
  EXPECT_EQ(cli::run("export --robot " + file + " --format urdf --out " + dir + "-best.urdf").code, 0);
  const cli::Result view = cli::run("view --robot " + file + " --genes " + genes + " --seconds 1 --out " + dir + "-best.html");
  EXPECT_EQ(view.code, 0) << view.out;
  EXPECT_TRUE(fs::exists(dir + "-best.html"));
}

TEST(CoevolveCli, SameFilesAtOneAndTwoThreads) {
  const std::string one = freshDir("threads-1"), two = freshDir("threads-2");
  ASSERT_EQ(cli::run(kTiny + "--generations 3 --threads 1 --out " + one).code, 0);
  ASSERT_EQ(cli::run(kTiny + "--generations 3 --threads 2 --out " + two).code, 0);
  cli::expectSameFiles(one, two);
  // A negative control: another seed gives other files.
  const std::string other = freshDir("threads-seed");
  ASSERT_EQ(cli::run(kBudget + "--seconds 1 --offspring 3 --min-modules 2 --max-modules 5 --generations 3 --seed 5 --out " + other).code, 0);
  EXPECT_NE(cli::readFile(one + "/generations.csv"), cli::readFile(other + "/generations.csv"));
}

bool waitForGenerations(pid_t pid, const std::string& dir, int rows) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (cli::csvRows(dir + "/generations.csv") < rows) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

TEST(CoevolveCli, KilledThenResumedGivesTheFilesOfAnUninterruptedRun) {
  const std::string whole = freshDir("kill-whole"), cut = freshDir("kill-cut");
  const std::string args = kTiny + "--generations 10 ";
  ASSERT_EQ(cli::run(args + "--out " + whole).code, 0);
  const pid_t pid = cli::spawn(args + "--out " + cut, cut + ".log");
  ASSERT_TRUE(waitForGenerations(pid, cut, 2)) << "finished before it could be killed";
  kill(pid, SIGKILL);
  const cli::Ended ended = cli::wait(pid);
  ASSERT_FALSE(ended.exited);
  ASSERT_LT(cli::csvRows(cut + "/generations.csv"), 11) << "the kill came too late to test anything";
  const cli::Result r = cli::run("coevolve --resume " + cut + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "resuming with")) << r.out;
  cli::expectSameFiles(whole, cut);
  // Resuming a finished run changes nothing.
  const auto before = cli::filesOf(cut);
  ASSERT_EQ(cli::run("coevolve --resume " + cut).code, 0);
  EXPECT_TRUE(before == cli::filesOf(cut));
}

TEST(CoevolveCli, CtrlCStopsWithExitCode130AndResumeFinishes) {
  const std::string whole = freshDir("int-whole"), cut = freshDir("int-cut");
  const std::string args = kTiny + "--generations 10 ";
  ASSERT_EQ(cli::run(args + "--out " + whole).code, 0);
  const pid_t pid = cli::spawn(args + "--out " + cut, cut + ".log");
  ASSERT_TRUE(waitForGenerations(pid, cut, 1)) << "finished before it could be stopped";
  kill(pid, SIGINT);
  const cli::Ended ended = cli::wait(pid);
  ASSERT_TRUE(ended.exited) << "killed by signal " << ended.code << " instead of stopping";
  EXPECT_EQ(ended.code, 130) << cli::readFile(cut + ".log");
  EXPECT_TRUE(contains(cli::readFile(cut + ".log"), "stopped by SIGINT")) << cli::readFile(cut + ".log");
  ASSERT_EQ(cli::run("coevolve --resume " + cut).code, 0);
  cli::expectSameFiles(whole, cut);
}

TEST(CoevolveCli, TimeLimitStopsWithEverythingSavedAndResumeFinishes) {
  const std::string whole = freshDir("time-whole"), cut = freshDir("time-cut");
  const std::string args = kTiny + "--generations 4 ";
  ASSERT_EQ(cli::run(args + "--out " + whole).code, 0);
  const cli::Result stopped = cli::run(args + "--time-limit 0.001 --out " + cut);
  ASSERT_EQ(stopped.code, 0) << stopped.out;
  EXPECT_TRUE(contains(stopped.out, "stopped at --time-limit with 1 generations saved")) << stopped.out;
  EXPECT_EQ(cli::csvRows(cut + "/generations.csv"), 1);
  ASSERT_EQ(cli::run("coevolve --resume " + cut).code, 0);
  cli::expectSameFiles(whole, cut);
}

TEST(CoevolveCli, BadArgumentsGetOneLineNamingTheOptionAndExitCode2) {
  const std::string dir = freshDir("bad");
  expectUsageError(kTiny + "--controller independent --out " + dir, "--controller independent: allowed wave, two-joint-wave");
  expectUsageError(kBudget + "--min-modules 0 --out " + dir, "--min-modules 0: allowed 1 .. 64");
  expectUsageError(kBudget + "--max-modules 65 --out " + dir, "--max-modules 65: allowed 4 .. 64");
  expectUsageError(kBudget + "--offspring 0 --out " + dir, "--offspring 0: allowed 1 .. 1000");
  expectUsageError(kTiny + "--threads 0 --out " + dir, "--threads 0: allowed 1 .. 1024");
  expectUsageError(kTiny + "--time-limit 0 --out " + dir, "--time-limit 0.000000: allowed > 0");
  expectUsageError(kBudget + "--seconds -1 --out " + dir, "--seconds -1.000000: allowed 1.000000");
  expectUsageError(kBudget + "--seconds nan --out " + dir, "--seconds nan: allowed");
  expectUsageError(kTiny + "--time-limit nan --out " + dir, "--time-limit nan: allowed > 0");
  expectUsageError(kTiny, "--out DIR is required");
  expectUsageError(kTiny + "--engine bogus --out " + dir, "--engine 'bogus': allowed ubot");
  EXPECT_FALSE(fs::exists(dir)) << "nothing written for bad arguments";
  ASSERT_EQ(cli::run(kTiny + "--generations 1 --out " + dir).code, 0);
  const auto before = cli::filesOf(dir);
  expectUsageError(kTiny + "--generations 1 --out " + dir, "already holds a run");
  expectUsageError("coevolve --resume " + dir + " --particles 7", "--particles 7 conflicts with the run in " + dir);
  expectUsageError("coevolve --resume " + dir + "-none", "no coevolution.json there");
  EXPECT_TRUE(before == cli::filesOf(dir)) << "a refused command must not touch the run";
  // A damaged state is named, not resumed from.
  auto state = nlohmann::json::parse(cli::readFile(dir + "/state.json"));
  state["population"][0]["code"] = "1 0:P10.end>P00.end@0/1 0:P10.end>P00.end@0/1";
  std::ofstream(dir + "/state.json") << state.dump();
  expectUsageError("coevolve --resume " + dir, "state.json: candidate " + state["population"][0]["id"].dump() +
                                                   " breaks this run's rule: candidate: field 'connections[1].a_face': face P10.end of module 0 is "
                                                   "already used");
  std::ofstream(dir + "/state.json") << "{";
  expectUsageError("coevolve --resume " + dir, "state.json");
}

// A co-evolution records the engine laws that are on, like an experiment; a
// record without one (made before it) resumes with it off, so its runs keep
// the bits they began with.
TEST(CoevolveCli, ARecordFromBeforeTheLandingSwitchResumesWithItOff) {
  const std::string now = freshDir("law-now"), before = freshDir("law-before"), old = freshDir("law-old");
  const std::string args = kTiny + "--generations 2 ";
  nlohmann::json m = nlohmann::json::parse(cli::readFile(std::string(UBOT_DATA_DIR) + "/ubot-module.json"));
  m["engine"]["landing"] = "start-of-step";
  const std::string module = before + "-module.json";
  std::ofstream(module) << m.dump(2);
  ASSERT_EQ(cli::run(args + "--out " + now).code, 0);
  ASSERT_EQ(cli::run(args + "--module " + module + " --out " + before).code, 0);
  const auto record = [](const std::string& dir) {
    return nlohmann::json::parse(cli::readFile(dir + "/coevolution.json"));
  };
  EXPECT_EQ(record(now)["episode"]["landing"], "new-velocity");
  EXPECT_FALSE(record(before)["episode"].contains("landing"));
  EXPECT_NE(cli::readFile(now + "/best.csv"), cli::readFile(before + "/best.csv"));
  // An old record: a new run's with the key taken out, nothing saved yet.
  ASSERT_EQ(cli::run(args + "--out " + old).code, 0);
  nlohmann::json r = record(old);
  r["episode"].erase("landing");
  for (const auto& f : fs::directory_iterator(old)) fs::remove(f.path());
  std::ofstream(old + "/coevolution.json") << r.dump(2);
  const cli::Result resumed = cli::run("coevolve --resume " + old);
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(cli::readFile(old + "/best.csv"), cli::readFile(before + "/best.csv"));
  EXPECT_EQ(cli::readFile(old + "/generations.csv"), cli::readFile(before + "/generations.csv"));
}

}  // namespace
