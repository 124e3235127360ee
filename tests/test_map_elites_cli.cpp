// ubot evolve --algorithm map-elites end to end on tiny budgets: its grid
// options recorded, the elite log and the generations' QD columns checked
// against a grid rebuilt here from the log, the same files at 1 and 2
// threads and pooled, kill -9 then --resume giving the files of an
// uninterrupted run, ubot stats reporting coverage and QD-score, and bad grid
// options refused with exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "cli_process.hpp"
#include "cli_runner.hpp"
#include "same_files.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;

// worm-2, 1 s episodes (one COG sample): end positions within a few cm.
const std::string kTiny =
    "evolve --robot worm-2 --controller wave --seconds 1 --particles 6 --seed 3 --algorithm map-elites "
    "--behaviour 3 ";
const std::string kGrid = "--grid 8x2 --grid-bounds -0.2:0.2,-0.01:0.01 ";

std::string freshDir(const std::string& name) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/map-elites-tests/" + name;
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  return dir;
}

void expectUsageError(const std::string& args, const std::string& message) {
  const cli::Result r = cli::run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_TRUE(contains(r.out, message)) << args << "\n" << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line: " << r.out;
}

std::vector<std::vector<std::string>> cellsOf(const std::string& path) {
  std::istringstream in(cli::readFile(path));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(MapElitesCli, TheEliteLogRebuildsTheGridItsTablesReport) {
  const std::string dir = freshDir("files");
  const cli::Result r = cli::run(kTiny + kGrid + "--generations 8 --runs 2 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto e = nlohmann::json::parse(cli::readFile(dir + "/experiment.json"));
  EXPECT_EQ(e["options"]["grid"], "8x2");
  EXPECT_EQ(e["options"]["grid-bounds"], "-0.2:0.2,-0.01:0.01");
  EXPECT_EQ(e["options"]["iso-sigma"], 0.01);
  EXPECT_EQ(e["options"]["line-sigma"], 0.2);
  EXPECT_EQ(e["search"]["map_elites"]["grid"], nlohmann::json({8, 2}));
  EXPECT_EQ(e["runs"][0]["archive"], "run-000-archive.csv");

  // The grid rebuilt here from the log: the last row of each cell is its
  // elite, each row's cell follows from its behaviour (b1, b2), each row
  // beats the cell's earlier elite.
  const auto log = cellsOf(dir + "/run-000-archive.csv");
  ASSERT_GE(log.size(), 2u);
  EXPECT_EQ(log[0][0], "cell");
  EXPECT_EQ(log[0][3], "p1");
  std::map<long, double> elite;
  const double lo[] = {-0.2, -0.01}, hi[] = {0.2, 0.01};
  const long n[] = {8, 2};
  for (std::size_t i = 1; i < log.size(); ++i) {
    long cell = 0;
    for (int d = 0; d < 2; ++d) {
      const double b = std::stod(log[i][6 + d]);  // cell,id,objective,p1,p2,p3,b1,b2
      long c = static_cast<long>(std::floor((b - lo[d]) / (hi[d] - lo[d]) * static_cast<double>(n[d])));
      c = std::clamp(c, 0L, n[d] - 1);
      cell = cell * n[d] + c;
    }
    EXPECT_EQ(std::stol(log[i][0]), cell) << "row " << i;
    const double objective = std::stod(log[i][2]);
    if (elite.count(cell)) {
      EXPECT_GT(objective, elite[cell]) << "row " << i;
    }
    elite[cell] = objective;
  }
  double qd = 0.0;
  for (const auto& [cell, objective] : elite) qd += objective;
  const auto gens = cellsOf(dir + "/run-000-generations.csv");
  ASSERT_EQ(gens.size(), 9u);
  EXPECT_EQ(gens[0].back(), "qd_score");
  const std::vector<std::string>& last = gens.back();
  EXPECT_EQ(std::stoul(last[8]), elite.size());                       // filled
  EXPECT_DOUBLE_EQ(std::stod(last[9]), static_cast<double>(elite.size()) / 16.0);  // coverage
  EXPECT_NEAR(std::stod(last[10]), qd, 1e-12);                         // the QD-score, offset 0
  EXPECT_EQ(std::stoul(last[3]), log.size() - 1);                     // archive_size: the log's rows
  // The results are the grid's elites, best first.
  EXPECT_EQ(cli::csvRows(dir + "/run-000-results.csv"), static_cast<int>(elite.size()));

  const cli::Result s = cli::run("stats " + dir + " --threshold 0.01");
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_TRUE(contains(s.out, "quality diversity (map-elites)")) << s.out;
  EXPECT_TRUE(contains(s.out, "coverage ")) << s.out;
}

TEST(MapElitesCli, SameFilesAtOneAndTwoThreadsAndPooled) {
  const std::string one = freshDir("one"), two = freshDir("two"), pooled = freshDir("pooled");
  const std::string args = kTiny + kGrid + "--generations 5 --runs 3 ";
  ASSERT_EQ(cli::run(args + "--threads 1 --out " + one).code, 0);
  ASSERT_EQ(cli::run(args + "--threads 2 --out " + two).code, 0);
  ASSERT_EQ(cli::run(args + "--threads 2 --pool-runs 3 --out " + pooled).code, 0);
  cli::expectSameFiles(one, two);
  cli::expectSameFiles(one, pooled);
}

bool waitForGenerations(pid_t pid, const std::string& dir, int rows) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (cli::csvRows(dir + "/run-000-generations.csv") < rows) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

TEST(MapElitesCli, KilledThenResumedGivesTheFilesOfAnUninterruptedRun) {
  const std::string whole = freshDir("kill-whole"), cut = freshDir("kill-cut");
  const std::string args = kTiny + kGrid + "--generations 30 --runs 2 --threads 1 ";
  ASSERT_EQ(cli::run(args + "--out " + whole).code, 0);
  const pid_t first = cli::spawn(args + "--out " + cut, cut + ".log");
  ASSERT_TRUE(waitForGenerations(first, cut, 4)) << "finished before it could be killed";
  kill(first, SIGKILL);
  EXPECT_FALSE(cli::wait(first).exited);
  ASSERT_LT(cli::csvRows(cut + "/run-001-generations.csv"), 30) << "the kill came too late to test anything";
  const cli::Result r = cli::run("evolve --resume " + cut);
  ASSERT_EQ(r.code, 0) << r.out;
  cli::expectSameFiles(whole, cut);
}

TEST(MapElitesCli, BadGridOptionsGetOneLineNamingTheOptionAndExitCode2) {
  const std::string dir = freshDir("bad");
  const std::string bounds = "--grid-bounds -1:1,-1:1 --out " + dir;
  expectUsageError(kTiny + "--grid 6 " + bounds, "--grid 6: 1 dimension(s), but behaviour 3 has 2 dimensions");
  expectUsageError(kTiny + "--grid 0x5 " + bounds, "--grid 0x5: '0' is not a count of cells 1 .. 1000000");
  expectUsageError(kTiny + "--grid 5xfive " + bounds, "--grid 5xfive: 'five' is not a count of cells");
  expectUsageError(kTiny + "--grid 2000x1000 " + bounds, "--grid 2000x1000: more than 1000000 cells");
  expectUsageError(kTiny + "--out " + dir, "--grid-bounds is required for --algorithm map-elites");
  expectUsageError(kTiny + "--grid-bounds 1:0,0:1 --out " + dir, "--grid-bounds 1:0,0:1: '1:0' is not lo:hi");
  expectUsageError(kTiny + "--grid-bounds -1:1 --out " + dir, "--grid-bounds -1:1: 1 range(s), but behaviour 3 has 2");
  expectUsageError(kTiny + "--grid-bounds -1:1,nan:1 --out " + dir, "'nan:1' is not lo:hi with finite lo < hi");
  expectUsageError(kTiny + "--iso-sigma -0.5 " + bounds, "--iso-sigma -0.500000: allowed 0 .. 10");
  expectUsageError(kTiny + "--line-sigma 11 " + bounds, "--line-sigma 11.000000: allowed 0 .. 10");
  expectUsageError("evolve --robot worm-2 --algorithm ob-pso --grid 5x5 --out " + dir,
                   "--grid: only for --algorithm map-elites");
  expectUsageError("evolve --robot worm-2 --algorithm bsb-pso --line-sigma 0.1 --out " + dir,
                   "--line-sigma: only for --algorithm map-elites");
  ASSERT_FALSE(fs::exists(dir + "/experiment.json"));
  ASSERT_EQ(cli::run(kTiny + kGrid + "--generations 2 --runs 1 --out " + dir).code, 0);
  expectUsageError("evolve --resume " + dir + " --grid 5x5", "--grid 5x5 conflicts with the experiment in " + dir);
  EXPECT_EQ(cli::run("evolve --resume " + dir + " --grid 8x2").code, 0) << "the same grid again resumes";
}

}  // namespace
