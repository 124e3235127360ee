// ubot report and ubot view: self-contained, deterministic pages, and
// one-line errors with exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;
using cli::run;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two runs of worm-4, 3 generations of 4 particles, 2 s episodes.
std::string smallExperiment(const std::string& name) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/report-cli-tests/" + name;
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  const cli::Result r = run("evolve --robot worm-4 --controller wave --particles 4 --generations 3 --runs 2 "
                            "--seconds 2 --seed 3 --threads 1 --algorithm bsb-pso --out " + dir);
  EXPECT_EQ(r.code, 0) << r.out;
  return dir;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(ReportCli, WritesOneSelfContainedPageTheSameTwice) {
  const std::string dir = smallExperiment("twice");
  const cli::Result a = run("report " + dir + " --out " + dir + "-a.html --threshold 0.5");
  ASSERT_EQ(a.code, 0) << a.out;
  ASSERT_EQ(run("report " + dir + " --out " + dir + "-b.html --threshold 0.5").code, 0);
  const std::string html = readFile(dir + "-a.html");
  EXPECT_EQ(html, readFile(dir + "-b.html"));
  EXPECT_TRUE(contains(html, "data-ready=\"false\""));
  EXPECT_TRUE(contains(html, "id=\"ubot-data\""));
  // Nothing fetched: no external scripts, styles or images.
  EXPECT_FALSE(contains(html, "<script src"));
  EXPECT_FALSE(contains(html, "<link"));
  EXPECT_FALSE(contains(html, "<img"));
  EXPECT_FALSE(contains(html, dir)) << "no absolute paths in the page";
}

TEST(ReportCli, PatternsColourTheBehaviourPoints) {
  const std::string dir = smallExperiment("patterns");
  const cli::Result r = run("report " + dir + " --out " + dir + ".html --patterns --pattern-top 2 --points 3");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string html = readFile(dir + ".html");
  const std::string tag = "id=\"ubot-data\">";
  const std::size_t from = html.find(tag) + tag.size();
  const nlohmann::json data = nlohmann::json::parse(html.substr(from, html.find("</script>", from) - from));
  const nlohmann::json& b = data["behaviour"][0];
  ASSERT_EQ(b["pattern"].size(), b["rank"].size());
  for (std::size_t i = 0; i < b["rank"].size(); ++i)
    EXPECT_EQ(b["pattern"][i].is_null(), b["rank"][i].get<int>() >= 2) << "the best 2 of each run are classified";
}

TEST(ViewCli, GenesAndSavedTrajectoryGiveAPage) {
  const std::string base = std::string(UBOT_BINARY_DIR) + "/report-cli-tests/view";
  fs::create_directories(fs::path(base).parent_path());
  const std::string gait = "--robot worm-4 --controller wave --genes -0.3,1.2,0.9 --seconds 2";
  ASSERT_EQ(run("view " + gait + " --out " + base + "-genes.html").code, 0);
  ASSERT_EQ(run("sim " + gait + " --trajectory " + base + ".csv").code, 0);
  const cli::Result r = run("view --robot worm-4 --trajectory " + base + ".csv --out " + base + "-csv.html");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(readFile(base + "-csv.html"), "\"kind\":\"view\""));
}

TEST(ReportCli, BadInputIsOneLineAndExitTwo) {
  const std::string out = std::string(UBOT_BINARY_DIR) + "/report-cli-tests/bad.html";
  fs::create_directories(fs::path(out).parent_path());
  for (const std::string& args : {"report /nonexistent-experiment --out " + out,
                                  "report " + smallExperiment("bad") + " --threshold -1 --out " + out,
                                  "view --robot worm-4 --out " + out,
                                  "view --robot worm-4 --genes 1,2 --out " + out,
                                  "view --robot worm-4 --genes 0,1,0 --trajectory x.csv --out " + out,
                                  "view --robot worm-4 --trajectory /nonexistent.csv --out " + out}) {
    const cli::Result r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_EQ(lines(r.out), 1) << args << "\n" << r.out;
  }
}

TEST(ReportCli, AMissingLibraryNamesItsPackage) {
  const std::string out = std::string(UBOT_BINARY_DIR) + "/report-cli-tests/nolib.html";
  fs::create_directories(fs::path(out).parent_path());
  const std::string cmd = "UBOT_JS_DIR=/nonexistent " + std::string(UBOT_BINARY_DIR) +
                          "/tools/ubot view --robot worm-4 --genes 0,1,0 --seconds 1 --out " + out + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[512];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) text.append(buf, n);
  EXPECT_EQ(WEXITSTATUS(pclose(p)), 2) << text;
  EXPECT_TRUE(contains(text, "libjs-three")) << text;
}

}  // namespace
