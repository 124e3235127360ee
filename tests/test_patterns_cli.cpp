// ubot patterns: over a tiny experiment written by ubot evolve, every run's
// results classified and the counts adding up; one-line errors, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;
using cli::run;

constexpr int kRuns = 2, kTop = 3;

std::string tinyExperiment() {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/patterns-tests/tiny";
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  const cli::Result r = run("evolve --robot worm-2 --controller wave --seconds 1 --particles 4 --generations 2 --runs " +
                            std::to_string(kRuns) + " --seed 3 --algorithm bsb-pso --out " + dir);
  EXPECT_EQ(r.code, 0) << r.out;
  return dir;
}

// The objective column of a run's results table at a rank (from 1).
double objective(const std::string& dir, int run, int rank) {
  char name[32];
  std::snprintf(name, sizeof name, "/run-%03d-results.csv", run);
  std::ifstream in(dir + name);
  std::string line;
  for (int row = 0; row <= rank; ++row) std::getline(in, line);  // the header, then rank rows
  std::istringstream cells(line);
  std::string cell;
  for (int column = 0; column < 4; ++column) std::getline(cells, cell, ',');  // rank,id,generation,objective
  return std::stod(cell);
}

TEST(PatternsCli, CountsAddUp) {
  const std::string dir = tinyExperiment();
  const cli::Result r = run("patterns " + dir + " --top " + std::to_string(kTop) + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  const auto& e = j[0];
  EXPECT_EQ(e["algorithm"], "bsb-pso");
  ASSERT_EQ(e["runs"].size(), static_cast<std::size_t>(kRuns));
  int runs = 0, results = 0;
  for (const auto& [bin, n] : e["runs_with"].items()) runs += n.get<int>();
  for (const auto& [name, n] : e["frequency"].items()) results += n.get<int>();
  EXPECT_EQ(runs, kRuns);
  int listed = 0;  // a run's results list may hold fewer than --top
  for (const auto& run : e["runs"]) {
    EXPECT_GE(run["results"].size(), 1u);
    EXPECT_LE(run["results"].size(), static_cast<std::size_t>(kTop));
    listed += static_cast<int>(run["results"].size());
    for (const auto& p : run["patterns"]) EXPECT_NE(p.get<std::string>(), "none");
  }
  EXPECT_EQ(results, listed);
  // The distances per class: one entry per class with results, its count that
  // class's frequency, the longest within the class's spread.
  for (const auto& [name, d] : e["distances"].items()) {
    EXPECT_EQ(d["results"], e["frequency"][name]) << name;
    EXPECT_GE(d["max"].get<double>(), d["mean"].get<double>()) << name;
    EXPECT_GE(d["max_rank"].get<int>(), 1) << name;
    EXPECT_LE(d["max_rank"].get<int>(), kTop) << name;
    EXPECT_DOUBLE_EQ(d["max"].get<double>(), objective(dir, d["max_run"], d["max_rank"])) << name;
  }
  for (const auto& [name, n] : e["frequency"].items()) EXPECT_EQ(e["distances"].contains(name), n.get<int>() > 0) << name;
  const cli::Result text = cli::run("patterns " + dir + " --top " + std::to_string(kTop));
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_TRUE(contains(text.out, "runs with 0 / 1 / 2 / 3 / >3 patterns:"));
}

TEST(PatternsCli, BadInputIsOneLineAndExitTwo) {
  for (const std::string args : {"patterns /no/such/experiment", "patterns . --top 0"}) {
    const cli::Result r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
  }
}

}  // namespace
