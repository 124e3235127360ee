// ubot patterns --clusters: over a tiny experiment, the clusters hold every
// classified result once, the rule-class output is unchanged beside them,
// and bad --kmax is a one-line error with exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;
using cli::run;

constexpr int kTop = 5;

std::string tinyExperiment() {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/pattern-clusters-tests/tiny";
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  const cli::Result r = run("evolve --robot worm-2 --controller wave --seconds 1 --particles 6 --generations 2 "
                            "--runs 2 --seed 4 --algorithm bsb-pso --out " + dir);
  EXPECT_EQ(r.code, 0) << r.out;
  return dir;
}

TEST(PatternClustersCli, EveryResultInOneClusterBesideTheUnchangedClasses) {
  const std::string dir = tinyExperiment();
  const std::string top = " --top " + std::to_string(kTop);
  const cli::Result plain = run("patterns " + dir + top + " --json");
  const cli::Result r = run("patterns " + dir + top + " --json --clusters --kmax 4");
  ASSERT_EQ(plain.code, 0) << plain.out;
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["experiments"], nlohmann::json::parse(plain.out));
  int results = 0;
  for (const auto& run : j["experiments"][0]["runs"]) results += static_cast<int>(run["results"].size());
  ASSERT_GE(results, 3) << "too few results to cluster; give the experiment more particles";
  const auto& c = j["clusters"];
  EXPECT_EQ(c["results"], results);
  EXPECT_EQ(c["gaits"].size(), static_cast<std::size_t>(results));
  const std::size_t ks = std::min<std::size_t>(4, results - 1) - 1;  // k = 2 .. min(kmax, n - 1)
  EXPECT_EQ(c["silhouette"].size(), ks);
  const int k = c["k"];
  ASSERT_EQ(c["clusters"].size(), static_cast<std::size_t>(k));
  int in_clusters = 0;
  for (const auto& x : c["clusters"]) {
    int classes = 0;
    for (const auto& [name, n] : x["classes"].items()) classes += n.get<int>();
    EXPECT_EQ(classes, x["size"].get<int>());
    in_clusters += x["size"].get<int>();
    EXPECT_EQ(x["medoid"]["dir"], dir);
    EXPECT_LE(x["distinctive"].size(), 3u);
  }
  EXPECT_EQ(in_clusters, results);
  for (const auto& [name, n] : j["experiments"][0]["frequency"].items()) {
    int over_clusters = 0;  // the rule classes split over the clusters, none lost
    for (const auto& x : c["clusters"]) over_clusters += x["classes"].value(name, 0);
    EXPECT_EQ(over_clusters, n.get<int>()) << name;
  }
  for (const auto& g : c["gaits"]) {
    EXPECT_GE(g["cluster"].get<int>(), 1);
    EXPECT_LE(g["cluster"].get<int>(), k);
  }
  const cli::Result text = run("patterns " + dir + top + " --clusters");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_TRUE(contains(text.out, "runs with 0 / 1 / 2 / 3 / >3 patterns:"));
  EXPECT_TRUE(contains(text.out, "chosen k = " + std::to_string(k)));
  EXPECT_TRUE(contains(text.out, "mean silhouette per k:"));
  EXPECT_FALSE(contains(run("patterns " + dir + top).out, "silhouette"));
}

TEST(PatternClustersCli, BadKmaxIsOneLineAndExitTwo) {
  for (const std::string args : {"patterns . --clusters --kmax 1", "patterns . --kmax 3"}) {
    const cli::Result r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
  }
}

}  // namespace
