// Scenario 6 of the cross-check (bench/validation/spread.hpp): its bootstrap
// against a known answer, its columns against scenario 4's, and each peer
// variant as a setting that is really applied.
#include <gtest/gtest.h>

#include <cmath>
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
#include "ubot/module_description.hpp"
#include "ubot/robot.hpp"
#include "ubot/episode.hpp"

namespace {

const ubot::Robot& worm2() {
  static const ubot::Robot r = ubot::buildWorm(ubot::loadModuleDescription(ubot::defaultModuleFile()), 2);
  return r;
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
  std::mt19937_64 rng(11);
  std::normal_distribution<double> z;
  std::vector<double> x(n), y1(n), y2(n);
  for (int k = 0; k < n; ++k) {
    x[k] = z(rng);
    y1[k] = r1 * x[k] + std::sqrt(1 - r1 * r1) * z(rng);
    y2[k] = r2 * x[k] + std::sqrt(1 - r2 * r2) * z(rng);
  }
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
