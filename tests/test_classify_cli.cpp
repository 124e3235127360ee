// ubot classify: the pattern and every feature, as text and as JSON, and
// one-line errors with exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

using cli::contains;
using cli::run;

constexpr double kPrinted = 1e-9;  // m: two commands' printed distances of the same episode
const char* kGait = "classify --robot worm-4 --controller wave --genes -0.3,1.2,0.9 --seconds 3";

TEST(ClassifyCli, PrintsThePatternAndFeatures) {
  const cli::Result r = run(kGait);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "pattern: "));
  EXPECT_TRUE(contains(r.out, "roll_turns"));
  EXPECT_TRUE(contains(r.out, "turning_radius"));
}

TEST(ClassifyCli, JsonHasPatternAndFeatures) {
  const cli::Result r = run(std::string(kGait) + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const std::vector<std::string> names = {"none",     "caterpillar", "rolling-loop", "lateral-rolling",
                                          "sidewinding", "circling", "undulating",   "other"};
  EXPECT_NE(std::find(names.begin(), names.end(), j["pattern"].get<std::string>()), names.end());
  ASSERT_TRUE(j["features"].is_object());
  EXPECT_EQ(j["features"].size(), 25u);
  for (const auto& [name, value] : j["features"].items()) EXPECT_TRUE(std::isfinite(value.get<double>())) << name;
  // The distance is sim's distance.
  const auto sim = nlohmann::json::parse(run("sim --robot worm-4 --controller wave --genes -0.3,1.2,0.9 --seconds 3 --json").out);
  EXPECT_NEAR(j["features"]["distance"].get<double>(), sim["distance"].get<double>(), kPrinted);
}

void expectUsageError(const std::string& args, const std::string& message) {
  const cli::Result r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_TRUE(contains(r.out, message)) << args << "\n" << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line: " << r.out;
}

TEST(ClassifyCli, BadInputIsOneLineAndExitTwo) {
  expectUsageError("classify --robot worm-4 --controller wave --genes 0,9,0", "p2");
  expectUsageError("classify --robot worm-4 --controller wave --genes 0,1", "genes");
  expectUsageError("classify --robot no-such-robot --genes 0,1,0", "no-such-robot");
  expectUsageError("classify --robot worm-4 --controller sideways --genes 0,1,0", "sideways");
  expectUsageError("classify --robot worm-4 --genes 0,1,0 --seconds 0", "--seconds");
}

}  // namespace
