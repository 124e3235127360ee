// `ubot reproduce` as a user runs it: a small grid evolved, resumed after
// SIGINT to the bytes of an uninterrupted study, run again without change,
// and its verdicts' figures the same as `ubot stats` computes on its own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "cli_process.hpp"
#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return cli::freshTempDir("ubot-reproduce-" + name); }


const char* kClaims = R"(
  {"id": "b1-better", "source": "s", "statement": "t", "paper": "p", "test": "better", "a": "b1", "b": "ob", "alpha": 0.05, "baseline": "rs"},
  {"id": "b1-same", "source": "s", "statement": "t", "paper": "p", "test": "no_difference", "a": "b1", "b": "ob"},
  {"id": "b1-sooner", "source": "s", "statement": "t", "paper": "p", "test": "sooner", "a": "b1", "b": "ob"},
  {"id": "ob-reach", "source": "s", "statement": "t", "paper": "p", "test": "reach", "a": "ob", "paper_mean": 500, "more_than": true},
  {"id": "b1-diverse", "source": "s", "statement": "t", "paper": "p", "test": "more_diverse", "a": "b1", "b": "ob"},
  {"id": "b1-patterns", "source": "s", "statement": "t", "paper": "p", "test": "more_pattern_runs", "a": "b1", "b": "ob"},
  {"id": "rolls", "source": "s", "statement": "t", "paper": "p", "test": "rolling", "experiments": ["ob", "b1"]})";

// worm-4 wave, 1-s episodes: ob-pso, bsb-pso behaviour 1, random search.
std::string gridFile(const fs::path& dir, int generations) {
  fs::create_directories(dir);
  const fs::path file = dir / "grid.json";
  std::ofstream(file) << R"({"format": "ubot-reproduction-grid", "version": 1, "title": "small",
    "threshold": 0.05, "top": 3,
    "defaults": {"particles": 4, "runs": 3, "generations": )"
                      << generations << R"(, "seed": 9, "seconds": 1},
    "modules": {"slippery": {"set": {"world.ground_friction": 0.3}}},
    "experiments": [
      {"name": "ob", "robot": "worm-4", "controller": "wave", "algorithm": "ob-pso"},
      {"name": "b1", "robot": "worm-4", "controller": "wave", "algorithm": "bsb-pso", "behaviour": 1},
      {"name": "rs", "robot": "worm-4", "controller": "wave", "algorithm": "random", "module_variant": "slippery"}],
    "claims": [)" << kClaims
                      << R"(],
    "random_fraction": [{"robot": "worm-4", "controller": "wave", "samples": 16}]})";
  return file.string();
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field), field.clear();
    } else if (c == '\n') {
      row.push_back(field), field.clear();
      rows.push_back(row), row.clear();
    } else {
      field += c;
    }
  }
  return rows;
}

TEST(ReproduceCli, RunsTheGridAndDecidesEveryClaim) {
  const fs::path base = scratch("run");
  const std::string grid = gridFile(base, 3);
  const fs::path out = base / "study";
  const cli::Result r = cli::run("reproduce " + grid + " --out " + out.string() + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(cli::contains(r.out, "3 experiments (0 complete, 0 part-way, 3 not begun)")) << r.out;
  for (const char* e : {"ob", "b1", "rs"})
    for (const char* f : {"run-000-results.csv", "run-002-results.csv", "experiment.json"})
      EXPECT_TRUE(fs::exists(out / e / f)) << e << "/" << f;
  // The variant is a real module file, named by the experiment that uses it.
  ASSERT_TRUE(fs::exists(out / "modules" / "slippery.json"));
  EXPECT_TRUE(cli::contains(cli::readFile(out / "modules" / "slippery.json"), "\"ground_friction\": 0.3"));
  EXPECT_TRUE(cli::contains(cli::readFile(out / "rs" / "experiment.json"), (out / "modules" / "slippery.json").string()));

  const auto rows = csvRows(cli::readFile(out / "verdicts.csv"));
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(rows[0][0], "claim");
  EXPECT_EQ(rows[0][10], "verdict");
  std::map<std::string, std::vector<std::string>> by_id;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << rows[i][0];
    const std::string& v = rows[i][10];
    EXPECT_TRUE(v == "reproduced" || v == "not reproduced" || v == "inconclusive") << rows[i][0] << ": " << v;
    by_id[rows[i][0]] = rows[i];
  }
  // The baseline's figures stand beside the claim.
  EXPECT_TRUE(cli::contains(by_id["b1-better"][8], "random")) << by_id["b1-better"][8];
  // On a 3-generation budget the lower bound on the mean is at most 3, never
  // above 500: "more than 500" is refuted or left open, never reproduced.
  EXPECT_NE(by_id["ob-reach"][10], "reproduced");
  const std::string md = cli::readFile(out / "verdicts.md");
  for (const auto& [id, row] : by_id) EXPECT_TRUE(cli::contains(md, "| " + id + " |")) << id;
  EXPECT_TRUE(cli::contains(md, "## Random controllers past 0.05 m")) << md;
  EXPECT_TRUE(fs::exists(out / "experiments.csv"));
}

TEST(ReproduceCli, ItsPValueIsTheOneUbotStatsComputes) {
  const fs::path base = scratch("stats");
  const fs::path out = base / "study";
  ASSERT_EQ(cli::run("reproduce " + gridFile(base, 3) + " --out " + out.string()).code, 0);
  const fs::path csv = base / "stats.csv";
  const cli::Result s = cli::run("stats " + (out / "b1").string() + " " + (out / "ob").string() +
                                 " --threshold 0.05 --top 3 --csv " + csv.string());
  ASSERT_EQ(s.code, 0) << s.out;
  std::string student_p;
  for (const auto& row : csvRows(cli::readFile(csv)))
    if (row.size() == 5 && row[3] == "student_p") student_p = row[4];
  ASSERT_FALSE(student_p.empty());
  for (const auto& row : csvRows(cli::readFile(out / "verdicts.csv")))
    if (row[0] == "b1-better" || row[0] == "b1-same") {
      EXPECT_EQ(row[9], student_p) << row[0];
    }
}

TEST(ReproduceCli, StoppedByCtrlCAndRunAgainPooledGivesTheFilesOfAnUninterruptedStudy) {
  const fs::path base = scratch("resume");
  const std::string grid = gridFile(base, 6);
  const fs::path whole = base / "whole", cut = base / "cut";
  ASSERT_EQ(cli::run("reproduce " + grid + " --out " + whole.string()).code, 0);
  // SIGINT part-way (or after the end on a fast machine: both must end the same).
  const cli::Result first = cli::runCommand("timeout --preserve-status -s INT 0.4 " + std::string(UBOT_BINARY_DIR) +
                                            "/tools/ubot reproduce " + grid + " --out " + cut.string() +
                                            " --pool-runs 2");
  // (A SIGINT before the evolution starts or while the verdicts are computed
  // ends the program at once: nothing is lost, since files are written whole.)
  ASSERT_TRUE(first.code == 130 || first.code == 0) << first.out;
  // Resumed with its runs pooled otherwise: runs evaluated together or alone
  // give the same files.
  const cli::Result again = cli::run("reproduce " + grid + " --out " + cut.string() + " --threads 1 --pool-runs 3");
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_EQ(cli::treeOf(cut), cli::treeOf(whole));
  // Once more: every experiment is complete and nothing changes.
  const cli::Result third = cli::run("reproduce " + grid + " --out " + cut.string());
  ASSERT_EQ(third.code, 0) << third.out;
  EXPECT_TRUE(cli::contains(third.out, "3 experiments (3 complete")) << third.out;
  EXPECT_EQ(cli::treeOf(cut), cli::treeOf(whole));
}

TEST(ReproduceCli, AnotherScaleOnAStartedStudyIsRefusedNamingTheOption) {
  const fs::path base = scratch("scale");
  const std::string grid = gridFile(base, 2);
  const fs::path out = base / "study";
  ASSERT_EQ(cli::run("reproduce " + grid + " --out " + out.string()).code, 0);
  const auto before = cli::treeOf(out);
  const cli::Result r = cli::run("reproduce " + grid + " --out " + out.string() + " --runs 4");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(cli::contains(r.out, "experiment 'ob'")) << r.out;
  EXPECT_TRUE(cli::contains(r.out, "--runs 4 conflicts")) << r.out;
  EXPECT_EQ(cli::treeOf(out), before);
}

TEST(ReproduceCli, ABadGridIsRefusedBeforeAnythingIsWritten) {
  const fs::path base = scratch("bad");
  fs::create_directories(base);
  std::ofstream(base / "grid.json") << R"({"format": "ubot-reproduction-grid", "version": 1,
      "experiments": [{"name": "x", "robot": "worm-99", "algorithm": "random"}]})";
  const cli::Result r = cli::run("reproduce " + (base / "grid.json").string() + " --out " + (base / "study").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(cli::contains(r.out, "grid.json: experiments[0] 'x'")) << r.out;
  EXPECT_FALSE(fs::exists(base / "study"));
}

}  // namespace
