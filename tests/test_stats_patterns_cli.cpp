// ubot stats --patterns: the pattern count per run agrees with ubot patterns,
// its CSV rows add up, and without the option the output has none of it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;
using cli::run;

constexpr int kRuns = 3, kTop = 4;

std::string smallExperiment() {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/stats-count-tests/small";
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  // worm-8 for 5 s travels far enough that some runs have a pattern (seed 5: 0, 1, 1).
  const cli::Result r = run("evolve --robot worm-8 --controller wave --seconds 5 --particles 4 --generations 2 --runs " +
                            std::to_string(kRuns) + " --seed 5 --algorithm bsb-pso --out " + dir);
  EXPECT_EQ(r.code, 0) << r.out;
  return dir;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// statistic (with ",run" appended for per-run rows) -> value, for one experiment's rows.
std::map<std::string, std::string> csvRows(const std::string& csv) {
  std::map<std::string, std::string> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
    if (f.size() == 5 && f[1].empty()) rows[f[3] + (f[2].empty() ? "" : "," + f[2])] = f[4];
  }
  return rows;
}

TEST(StatsPatternsCli, CountsAgreeWithPatternsAndAddUpInTheCsv) {
  const std::string dir = smallExperiment();
  const std::string top = " --top " + std::to_string(kTop);
  const std::string csv = dir + "-stats.csv";
  const cli::Result r = run("stats " + dir + top + " --patterns --csv " + csv);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "patterns: distinct rule classes ('none' not counted) among each run's top 4 results"));
  const cli::Result p = run("patterns " + dir + top + " --json");
  ASSERT_EQ(p.code, 0) << p.out;
  const auto e = nlohmann::json::parse(p.out)[0];
  const std::map<std::string, std::string> rows = csvRows(readFile(csv));
  double total = 0;
  for (const auto& run : e["runs"]) {
    const std::size_t n = run["patterns"].size();
    total += static_cast<double>(n);
    EXPECT_EQ(rows.at("patterns," + std::to_string(run["run"].get<int>())), std::to_string(n));
  }
  EXPECT_GT(total, 0) << "no run with a pattern: the agreement below would only be of zeros";
  EXPECT_DOUBLE_EQ(std::stod(rows.at("patterns_mean")), total / kRuns);
  int runs = 0;
  for (const char* bin : {"0", "1", "2", "3", "more_than_3"}) {
    const std::string name = std::string("runs_with_") + bin + "_patterns";
    runs += std::stoi(rows.at(name));
  }
  EXPECT_EQ(runs, kRuns);
  EXPECT_EQ(std::stoi(rows.at("runs_with_1_patterns")), e["runs_with"]["1"].get<int>());

  const std::string plain_csv = dir + "-plain.csv";
  const cli::Result plain = run("stats " + dir + top + " --csv " + plain_csv);
  ASSERT_EQ(plain.code, 0) << plain.out;
  EXPECT_FALSE(contains(plain.out, "patterns"));
  EXPECT_FALSE(contains(readFile(plain_csv), "patterns"));
}

}  // namespace
