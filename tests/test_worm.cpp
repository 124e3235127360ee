// The UBot worm end to end: it stands still at rest, random gaits never blow
// up, joints stay within their limits, and runs are deterministic.
#include <gtest/gtest.h>

#include <cstring>
#include <numbers>
#include <random>

#include "test_models.hpp"
#include "ubot/episode.hpp"

using namespace testing_models;

namespace {

std::vector<double> randomGenes(ubot::ControllerType c, const ubot::Robot& robot, int count, std::uint64_t seed) {
  const auto ranges = ubot::geneRanges(c, robot);
  std::mt19937_64 rng(seed);
  std::vector<double> g;
  for (int l = 0; l < count; ++l)
    for (const auto& r : ranges) g.push_back(std::uniform_real_distribution<double>(r.lo, r.hi)(rng));
  return g;
}

TEST(Worm, ModelMatchesTheSpec) {
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 8);
  EXPECT_EQ(r.model.numBodies(), 17);  // 8 axes + 9 rigid boxes (P10 of i welded to P00 of i+1)
  EXPECT_EQ(r.model.numJoints(), 16);
  EXPECT_EQ(r.model.numBoxes(), 16);
  EXPECT_NEAR(r.model.total_mass, 8 * 0.65, 1e-12);
  // Pairs: all box pairs but the 8 welded (P10[i], P00[i+1]) and the 8 of one module.
  EXPECT_EQ(static_cast<int>(r.model.box_pairs.size()), 16 * 15 / 2 - 7 - 8);
  // The zero pose: module i's frame at x = 0.170 i, z = 0.040.
  RobotKinematics ws(r.model);
  ws.compute(r.rest);
  for (int i = 0; i < 8; ++i) {
    const Pose X = ws.bodyPoseW(3 * i + 1);  // axis[i] sits at the module frame
    EXPECT_LT((X.p - Vec3(0.170 * i, 0, 0.040)).norm(), 1e-12);
  }
  EXPECT_LT((ws.centerOfMass() - Vec3(0.170 * 3.5, 0, 0.040)).norm(), 1e-12);
}

TEST(Worm, StandsStillAtRestFor10s) {
  for (int n : {1, 4, 8, 16}) {
    const ubot::Robot r = ubot::buildWorm(moduleDescription(), n);
    const std::vector<double> zero(3, 0.0);  // wave with no offset and no amplitude
    const auto res = ubot::runEpisodes(r, ubot::ControllerType::Wave, zero, 1, {10.0, 1.0}).front();
    ASSERT_FALSE(res.failed);
    EXPECT_LT(ubot::distance(res.cog), 1e-4) << "worm-" << n;
  }
}

TEST(Worm, WaveGaitMoves) {
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 8);
  const auto res = ubot::runEpisodes(r, ubot::ControllerType::Wave, {-0.3, 1.2, 0.9}, 1, {10.0, 1.0}).front();
  ASSERT_FALSE(res.failed);
  EXPECT_GT(ubot::distance(res.cog), 0.3);
}

// Random controllers of worm-8 for 10 s: none may fail, and every joint must
// stay within 1 degree of its range. Returns the worst violation (rad).
double randomControllersSweep(ubot::ControllerType c, int count, std::uint64_t seed) {
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 8);
  const std::vector<double> genes = randomGenes(c, r, count, seed);
  double worst = 0;
  double max_speed = 0;
  const auto observe = [&](const BatchState& s) {
    for (int j = 0; j < r.model.numJoints(); ++j)
      for (int l = 0; l < s.lanes; ++l) {
        worst = std::max({worst, s.q(j, l) - r.model.q_max[j], r.model.q_min[j] - s.q(j, l)});
        max_speed = std::max(max_speed, std::abs(s.qd(j, l)));
      }
  };
  const auto res = ubot::runEpisodes(r, c, genes, count, {10.0, 1.0}, observe);
  int failed = 0;
  double farthest = 0;
  for (const auto& e : res) {
    failed += e.failed;
    for (const auto& s : e.cog) EXPECT_TRUE(std::isfinite(s.x) && std::isfinite(s.y));
    farthest = std::max(farthest, ubot::distance(e.cog));
  }
  std::printf("%d random %s controllers of worm-8: %d failed, farthest %.3f m, worst limit violation %.4f deg, "
              "fastest joint %.2f rad/s\n",
              count, ubot::controllerName(c).c_str(), failed, farthest, worst * 180 / std::numbers::pi, max_speed);
  EXPECT_EQ(failed, 0);
  EXPECT_LT(farthest, 20.0);  // no runaway: a worm-8 gait covers a few metres in 10 s
  return worst;
}

TEST(Worm, RandomWaveControllersStayFiniteAndWithinLimits) {
  EXPECT_LT(randomControllersSweep(ubot::ControllerType::Wave, 40, 1), std::numbers::pi / 180);
}
TEST(Worm, RandomTwoJointWaveControllersStayFiniteAndWithinLimits) {
  EXPECT_LT(randomControllersSweep(ubot::ControllerType::TwoJointWave, 40, 2), std::numbers::pi / 180);
}
TEST(Worm, LongThousandRandomControllersOfEachKind) {
  EXPECT_LT(randomControllersSweep(ubot::ControllerType::Wave, 1000, 11), std::numbers::pi / 180);
  EXPECT_LT(randomControllersSweep(ubot::ControllerType::TwoJointWave, 1000, 12), std::numbers::pi / 180);
}

bool sameBits(const ubot::EpisodeResult& a, const ubot::EpisodeResult& b) {
  if (a.cog.size() != b.cog.size() || a.failed != b.failed) return false;
  return std::memcmp(a.cog.data(), b.cog.data(), a.cog.size() * sizeof(ubot::CogSample)) == 0;
}

class Determinism : public BothPrecisions {};

TEST_P(Determinism, SameInputsSameBitsWhateverTheBatch) {
  ubot::Robot r = ubot::buildWorm(moduleDescription(), 8);
  r.model = inPrecision(r.model);
  const auto c = ubot::ControllerType::TwoJointWave;
  const std::vector<double> genes = randomGenes(c, r, 3, 99);
  const auto batch = ubot::runEpisodes(r, c, genes, 3, {3.0, 1.0});
  const auto again = ubot::runEpisodes(r, c, genes, 3, {3.0, 1.0});
  for (int l = 0; l < 3; ++l) {
    EXPECT_TRUE(sameBits(batch[l], again[l])) << "run after run, lane " << l;
    const std::vector<double> one(genes.begin() + 4 * l, genes.begin() + 4 * (l + 1));
    const auto alone = ubot::runEpisodes(r, c, one, 1, {3.0, 1.0}).front();
    EXPECT_TRUE(sameBits(batch[l], alone)) << "alone vs in a batch of 3, lane " << l;
  }
}

UBOT_IN_BOTH_PRECISIONS(Determinism);

}  // namespace
