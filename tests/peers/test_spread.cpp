// Scenario 6 of the cross-check (bench/validation/spread.hpp): its bootstrap
// against a known answer, its columns against scenario 4's, and each peer
// variant as a setting that is really applied.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../cli_runner.hpp"
#include "bench/peers/peer_engines.hpp"
#include "bench/peers/peer_oracle.hpp"
#include "bench/validation/crosscheck.hpp"
#include "bench/validation/spread.hpp"
#include "bench/validation/spread_compare.hpp"
#include "ubot/module_description.hpp"
#include "ubot/robot.hpp"
#include "ubot/episode.hpp"

namespace {

const ubot::Robot& worm2() {
  static const ubot::Robot r = ubot::buildWorm(ubot::loadModuleDescription(ubot::defaultModuleFile()), 2);
  return r;
}

// n rows of bivariate normals: R = x, and R dt/2 and ours correlating with
// x at r_half and r_ours (drawn x, R dt/2, ours for each row in turn).
validation::SpreadResult normals(double r_half, double r_ours, std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z;
  validation::SpreadResult s;
  s.reference = "bullet";
  s.rows.resize(2);
  s.rows[0].name = "Bullet dt/2";
  s.rows[1].name = "ours";
  for (int k = 0; k < n; ++k) {
    const double x = z(rng);
    s.genes.push_back({static_cast<double>(k)});
    s.reference_distance.push_back(x);
    s.rows[0].distance.push_back(r_half * x + std::sqrt(1 - r_half * r_half) * z(rng));
    s.rows[1].distance.push_back(r_ours * x + std::sqrt(1 - r_ours * r_ours) * z(rng));
  }
  return s;
}

TEST(SpreadStats, AnAgreementMinusItselfIsExactlyZero) {
  const std::vector<double> a{0.3, 0.1, 0.7, 0.2, 0.9, 0.5}, b{0.2, 0.3, 0.6, 0.1, 0.8, 0.9};
  const validation::Interval i = validation::spearmanDifference(a, b, a, b, 1000, 3);
  EXPECT_EQ(i.low, 0.0);
  EXPECT_EQ(i.high, 0.0);
}

// Bivariate normals of correlation r have Spearman (6/pi) asin(r/2): the
// interval of two such agreements on the same rows holds their known
// difference, and is narrow at n = 2000.
TEST(SpreadStats, IntervalHoldsTheKnownDifferenceOfTwoBivariateNormals) {
  const int n = 2000;
  const double r1 = 0.8, r2 = 0.4;
  const validation::SpreadResult s = normals(r1, r2, 11, n);
  const std::vector<double>&x = s.reference_distance, &y1 = s.rows[0].distance, &y2 = s.rows[1].distance;
  const auto rho = [](double r) { return 6 / std::numbers::pi * std::asin(r / 2); };
  const double known = rho(r1) - rho(r2);  // 0.402
  const validation::Interval i = validation::spearmanDifference(y1, x, y2, x, 2000, 5);
  EXPECT_LT(i.low, known);
  EXPECT_GT(i.high, known);
  EXPECT_GT(i.low, 0.3);
  EXPECT_LT(i.high - i.low, 0.1);
}

// The spread's columns are scenario 4's to the bit (the same genes, engines
// and episodes), its own rows differ from themselves by exactly 0, and each
// variant of the reference changes the reference's distances.
TEST(Spread, ColumnsAreScenario4sAndEveryVariantChangesTheReference) {
  const ubot::Controller c = ubot::ControllerType::Wave;
  const double dt = worm2().model.options.dt;
  const validation::GaitResult g = validation::compareGaits(worm2(), c, 4, 9, dt, 2.0, 0.01, "bullet");
  const validation::SpreadResult s = validation::measureSpread(worm2(), c, 4, 9, dt, 2.0, 0.01, "bullet", {}, 200);
  const std::vector<bench::PeerVariant>& variants = bench::builtPeer("bullet", "test").variants;
  ASSERT_EQ(s.rows.size(), 3 + variants.size());
  EXPECT_EQ(s.rows[0].name, "Bullet dt/2");
  EXPECT_EQ(s.rows[1].name, "ours");
  EXPECT_EQ(s.rows[2].name, "ours dt/2");
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(s.genes[k], g.runs[k].genes);
    EXPECT_EQ(s.reference_distance[k], g.runs[k].reference) << k;
    EXPECT_EQ(s.rows[0].distance[k], g.runs[k].reference_half) << k;
    EXPECT_EQ(s.rows[1].distance[k], g.runs[k].ours) << k;
    EXPECT_EQ(s.rows[2].distance[k], g.runs[k].ours_half) << k;
  }
  EXPECT_EQ(s.rows[0].minus_half.low, 0.0);
  EXPECT_EQ(s.rows[0].minus_half.high, 0.0);
  EXPECT_EQ(s.rows[1].ours_minus.low, 0.0);
  EXPECT_EQ(s.rows[1].ours_minus.high, 0.0);
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const validation::SpreadRow& row = s.rows[3 + v];
    EXPECT_EQ(row.name, variants[v].name);
    double largest = 0;
    for (int k = 0; k < 4; ++k) largest = std::max(largest, std::abs(row.distance[k] - s.reference_distance[k]));
    EXPECT_GT(largest, 1e-6) << row.name;
  }
}

// The command: --scenarios 6 alone, its JSON with a row per column.
TEST(Spread, CommandPrintsTheColumnsAsJson) {
  const cli::Result r = cli::run("crosscheck --robot worm-2 --controller wave --count 3 --seconds 1 --scenarios 6 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.contains("gaits"));
  const auto& rows = j.at("spread").at("rows");
  ASSERT_EQ(rows.size(), 3 + bench::builtPeer("bullet", "test").variants.size());
  EXPECT_EQ(rows[0].at("name"), "Bullet dt/2");
  for (const auto& row : rows) EXPECT_EQ(row.at("distance").size(), 3u) << row.at("name");
  EXPECT_EQ(j.at("spread").at("genes").size(), 3u);
}

// Two scenario-6 results of bivariate normals against R = x: in A, R dt/2
// and ours correlate with x at 0.9 and 0.5; in B at 0.9 and 0.8. The gap
// G = rho(R dt/2, R) - rho(ours, R) then falls by the known
// (6/pi)(asin 0.4 - asin 0.25) = 0.275 from A to B, and ours' column rises by it.
TEST(SpreadCompare, GapIntervalHoldsTheKnownDifferenceOfBivariateNormals) {
  const auto rho = [](double r) { return 6 / std::numbers::pi * std::asin(r / 2); };
  const double known = rho(0.8) - rho(0.5);
  const validation::SpreadComparison c = validation::compareSpreads(normals(0.9, 0.5, 3, 1500), normals(0.9, 0.8, 4, 1500), 1000);
  EXPECT_EQ(c.rows, 1500);
  EXPECT_LT(c.gap_a_minus_b.low, known);
  EXPECT_GT(c.gap_a_minus_b.high, known);
  EXPECT_GT(c.gap_a_minus_b.low, 0.2);
  ASSERT_EQ(c.columns.size(), 2u);
  EXPECT_EQ(c.columns[1].name, "ours");
  EXPECT_LT(c.columns[1].a_minus_b.low, -known);
  EXPECT_GT(c.columns[1].a_minus_b.high, -known);
  // R dt/2 correlates alike in both: its interval holds 0.
  EXPECT_LT(c.columns[0].a_minus_b.low, 0.0);
  EXPECT_GT(c.columns[0].a_minus_b.high, 0.0);
}

TEST(SpreadCompare, ARunAgainstItsOwnPrefixDiffersByExactlyZeroAndOtherGenesAreAnError) {
  const validation::SpreadResult a = normals(0.9, 0.5, 3, 50), head = normals(0.9, 0.5, 3, 20);
  const validation::SpreadComparison c = validation::compareSpreads(a, head, 500);
  EXPECT_EQ(c.rows, 20);
  EXPECT_EQ(c.gap_a_minus_b.low, 0.0);
  EXPECT_EQ(c.gap_a_minus_b.high, 0.0);
  for (const validation::ColumnComparison& x : c.columns) EXPECT_EQ(x.a, x.b) << x.name;
  EXPECT_EQ(c.b_against_a[0].second, 1.0);  // B's R against A's R, the same rows
  // B's reference is A's: it meets the goal by 1 - rho(R dt/2, R), ours misses it by G.
  EXPECT_NEAR(c.b_reference_goal, 1.0 - c.columns[0].a, 1e-15);
  EXPECT_NEAR(c.ours_goal, -c.gap_a, 1e-15);
  EXPECT_GT(c.b_reference_goal_interval.low, 0.0);  // rho(R, R) = 1 in every resample
  EXPECT_LT(c.ours_goal_interval.low, c.ours_goal);
  EXPECT_GT(c.ours_goal_interval.high, c.ours_goal);
  EXPECT_LT(c.ours_minus_b_reference.high, 0.0);  // rho(ours, R) against rho(R, R) = 1
  validation::SpreadResult other = head;
  other.genes[7][0] += 1e-12;
  EXPECT_THROW(validation::compareSpreads(a, other, 500), ubot::InputError);
}

// The command: two --json reports in, the comparison out; a file that is not
// a scenario-6 report is an error naming it, exit 2.
TEST(SpreadCompare, CommandComparesTwoReportsAndRefusesOthers) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/";
  const std::string a = dir + "spread-a.json", notspread = dir + "spread-not.json";
  const cli::Result r = cli::run("crosscheck --robot worm-2 --controller wave --count 3 --seconds 1 --scenarios 6 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ofstream(a) << r.out;
  std::ofstream(notspread) << R"({"model": {}})";
  const cli::Result c = cli::run("crosscheck --compare " + a + " " + a + " --json");
  ASSERT_EQ(c.code, 0) << c.out;
  const auto j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j.at("rows"), 3);
  EXPECT_EQ(j.at("columns").size(), 3 + bench::builtPeer("bullet", "test").variants.size());
  EXPECT_EQ(j.at("gap").at("a_minus_b_interval"), nlohmann::json::array({0.0, 0.0}));
  const cli::Result text = cli::run("crosscheck --compare " + a + " " + a);
  EXPECT_TRUE(cli::contains(text.out, "G = rho(R dt/2, R) - rho(ours, R)")) << text.out;
  const cli::Result bad = cli::run("crosscheck --compare " + a + " " + notspread);
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(cli::contains(bad.out, notspread)) << bad.out;
}

// The split by whether ours is the same in both runs: rows of B whose ours
// moved go to the second subset, and each subset's rho is that subset's.
TEST(SpreadCompare, SplitsTheControllersByWhetherOursIsTheSameInBoth) {
  const validation::SpreadResult a = normals(0.9, 0.5, 3, 200);
  validation::SpreadResult b = a;
  for (int k = 0; k < 60; ++k) b.rows[1].distance[3 * k] *= -1.0;  // their order reversed
  const validation::SpreadComparison c = validation::compareSpreads(a, b, 200);
  EXPECT_EQ(c.ours_unchanged.rows, 140);
  EXPECT_EQ(c.ours_changed.rows, 60);
  std::vector<std::size_t> moved;
  for (int k = 0; k < 60; ++k) moved.push_back(3 * k);
  const std::vector<double> R = validation::atRows(a.reference_distance, moved);
  EXPECT_EQ(c.ours_changed.ours_b, validation::spearman(validation::atRows(b.rows[1].distance, moved), R));
  EXPECT_EQ(c.ours_changed.half_a, c.ours_changed.half_b);  // R dt/2 untouched
  EXPECT_NEAR(c.ours_changed.ours_b, -c.ours_changed.ours_a, 1e-12);
  EXPECT_EQ(c.ours_unchanged.ours_a, c.ours_unchanged.ours_b);
  const validation::SpreadComparison same = validation::compareSpreads(a, a, 200);
  EXPECT_EQ(same.ours_changed.rows, 0);
  EXPECT_TRUE(std::isnan(same.ours_changed.ours_a));
}

// A scenario-4 report reads as scenario 6's first three columns: against a
// scenario-6 run of the same controllers (the same episodes, the same bits;
// --no-variants: those columns alone) every column and the gap agree exactly.
TEST(SpreadCompare, AScenario4ReportComparesWithScenario6OnesBitForBit) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/";
  const std::string four = dir + "gaits-4.json", six = dir + "spread-6.json";
  const std::string common = "crosscheck --robot worm-2 --controller wave --count 4 --seconds 1 --json --scenarios ";
  const cli::Result r4 = cli::run(common + "4"), r6 = cli::run(common + "6 --no-variants");
  ASSERT_EQ(r4.code, 0) << r4.out;
  ASSERT_EQ(r6.code, 0) << r6.out;
  std::ofstream(four) << r4.out;
  std::ofstream(six) << r6.out;
  const validation::SpreadResult g = validation::readSpreadReport(four);
  ASSERT_EQ(g.rows.size(), 3u);
  EXPECT_EQ(g.rows[0].name, "Bullet dt/2");
  const validation::SpreadResult s6 = validation::readSpreadReport(six);
  ASSERT_EQ(s6.rows.size(), 3u);
  const validation::SpreadComparison c = validation::compareSpreads(g, s6, 300);
  EXPECT_EQ(c.rows, 4);
  ASSERT_EQ(c.columns.size(), 3u);
  for (const validation::ColumnComparison& x : c.columns) EXPECT_EQ(x.a, x.b) << x.name;
  EXPECT_EQ(c.gap_a, c.gap_b);
  EXPECT_EQ(c.ours_unchanged.rows, 4);
  EXPECT_EQ(c.b_against_a[0].second, 1.0);
}

// --rescore: a stored report with ours re-run. With the report's own module
// file it gives the report back; at half its step ours is the stored ours
// dt/2 to the bit; with another module file ours is that module's episodes
// (ubot::runEpisodes on its own), the reference's columns untouched.
TEST(SpreadRescore, GivesTheReportBackAndOursUnderAnotherModuleOrStep) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/";
  const std::string report = dir + "rescore-a.json", module = dir + "rescore-module.json";
  const cli::Result r = cli::run("crosscheck --robot worm-2 --controller wave --count 4 --seconds 1 --scenarios 6 "
                                 "--no-variants --json");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ofstream(report) << r.out;
  const nlohmann::json a = nlohmann::json::parse(r.out).at("spread");
  auto rescored = [&](const std::string& options) {
    const cli::Result x = cli::run("crosscheck --rescore " + report + " --json " + options);
    EXPECT_EQ(x.code, 0) << x.out;
    return nlohmann::json::parse(x.out).at("spread");
  };
  auto column = [](const nlohmann::json& s, const std::string& name) {
    for (const auto& row : s.at("rows"))
      if (row.at("name") == name) return row.at("distance").get<std::vector<double>>();
    ADD_FAILURE() << "no column " << name;
    return std::vector<double>();
  };

  nlohmann::json same = rescored("");
  EXPECT_EQ(same.at("ours_rescored").at("dt"), a.at("dt"));
  same.erase("ours_rescored");
  EXPECT_EQ(same, a);

  const nlohmann::json half = rescored("--dt " + std::to_string(0.5 * a.at("dt").get<double>()));
  EXPECT_EQ(column(half, "ours"), column(a, "ours dt/2"));
  EXPECT_EQ(half.at("reference_distance"), a.at("reference_distance"));

  nlohmann::json m = nlohmann::json::parse(std::ifstream(ubot::defaultModuleFile()), nullptr, true, true);
  m["engine"]["ground_damping"] = 3 * m["engine"]["ground_damping"].get<double>();
  std::ofstream(module) << m.dump();
  const nlohmann::json other = rescored("--module " + module);
  EXPECT_EQ(other.at("reference_distance"), a.at("reference_distance"));
  EXPECT_EQ(column(other, "Bullet dt/2"), column(a, "Bullet dt/2"));
  const ubot::ModuleDescription d = ubot::loadModuleDescription(module);
  const ubot::Robot w = ubot::buildWorm(d, 2);
  std::vector<double> genes;
  for (const auto& g : a.at("genes"))
    for (double x : g) genes.push_back(x);
  std::vector<double> want;
  for (const ubot::EpisodeResult& e : ubot::runEpisodes(w, ubot::ControllerType::Wave, genes, 4, {1.0, d.sample_period}))
    want.push_back(ubot::distance(e.cog));
  EXPECT_EQ(column(other, "ours"), want);
  EXPECT_NE(column(other, "ours"), column(a, "ours"));

  EXPECT_EQ(cli::run("crosscheck --rescore " + report + " --count 5").code, 2);
  EXPECT_EQ(cli::run("crosscheck --rescore " + report + " --compare " + report + " " + report).code, 2);
}

#if UBOT_HAVE_MUJOCO
// Each MuJoCo variant says what it changed and moves a 1-s worm-2 gait.
TEST(Spread, EveryMujocoVariantIsAppliedAndSaysSo) {
  const ubot::Controller c = ubot::ControllerType::Wave;
  const std::vector<double> genes{0.4, 0.9, 0.3};
  const ubot::EpisodeSettings es{1.0, 0.01};
  const bench::PeerEngine& mujoco = bench::builtPeer("mujoco", "test");
  const std::string benched = mujoco.setup(worm2()).settings;
  const double base = ubot::distance(bench::peerEpisodeEngine(mujoco, worm2())->run(worm2(), c, genes, 1, es)[0].cog);
  ASSERT_EQ(mujoco.variants.size(), 6u);
  for (const bench::PeerVariant& v : mujoco.variants) {
    const bench::PeerSetup setup = v.setup(worm2());
    EXPECT_NE(setup.settings, benched) << v.name;
    const double d = ubot::distance(bench::peerEpisodeEngine(setup)->run(worm2(), c, genes, 1, es)[0].cog);
    EXPECT_GT(std::abs(d - base), 1e-7) << v.name << ": " << d << " against " << base;
  }
}
#endif

}  // namespace
