// The same inputs give the same bits whatever the thread count, the batch
// size, or which other robots share the batch.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "test_models.hpp"
#include "ubot/episode.hpp"

using namespace testing_models;

namespace {

// Robot k of a batch walks with its own travelling wave; returns the final
// joint angles and root poses of every lane after `steps` steps.
// The batch's blocks are planned for plan_threads (planBlocks).
std::vector<double> run(const ubot::Robot& r, const std::vector<int>& robots, int steps, int plan_threads = 1) {
  const Model& m = r.model;
  BatchState s(m, static_cast<int>(robots.size()), plan_threads);
  for (int l = 0; l < s.lanes; ++l) s.set(m, l, r.rest);
  for (int k = 0; k < steps; ++k) {
    for (int l = 0; l < s.lanes; ++l) {
      const double phase = 0.37 * robots[l], amp = 0.6 + 0.05 * robots[l];
      for (int i = 0; i < r.modules; ++i) {
        s.target(r.j00[i], l) = amp * std::sin(2 * std::numbers::pi * s.time + i * phase);
        s.target(r.j10[i], l) = 0.3 * amp * std::sin(2 * std::numbers::pi * s.time + i * phase + 1.0);
      }
    }
    step(m, s);
  }
  std::vector<double> out;
  for (int l = 0; l < s.lanes; ++l) {
    for (int j = 0; j < m.numJoints(); ++j) out.push_back(s.q(j, l));
    for (int k = 0; k < 3; ++k) out.push_back(s.root_p(k, l));
    for (int k = 0; k < 4; ++k) out.push_back(s.root_quat(k, l));
  }
  return out;
}

std::vector<double> lane(const std::vector<double>& all, int l, int per_lane) {
  return {all.begin() + l * per_lane, all.begin() + (l + 1) * per_lane};
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

class Determinism : public BothPrecisions {};

void expectTheSameBitsWhateverThreadsBatchOrNeighbours(const ubot::Robot& r, Precision p) {
  const int per_lane = r.model.numJoints() + 7, steps = 1500;
  std::vector<int> three_blocks(2 * BatchState::blockWidth(p) + 1);  // the last one a quarter wide
  for (int l = 0; l < static_cast<int>(three_blocks.size()); ++l) three_blocks[l] = l;
  std::vector<double> one_thread, two_threads;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one_thread = run(r, three_blocks, steps);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two_threads = run(r, three_blocks, steps);
  }
  EXPECT_TRUE(sameBits(one_thread, two_threads)) << "1 thread vs 2 threads";
  // Robot 5 alone, and robot 5 as lane 0 of a batch with other robots.
  const std::vector<double> alone = run(r, {5}, steps);
  EXPECT_TRUE(sameBits(lane(two_threads, 5, per_lane), alone)) << "lane 5 of three blocks vs alone";
  const std::vector<double> mixed = run(r, {5, 8, 2}, steps);
  EXPECT_TRUE(sameBits(lane(mixed, 0, per_lane), alone)) << "lane 0 of another batch vs alone";
  // Robot 5 as lane 37 of 64 (the lanes of other blocks, a full batch).
  std::vector<int> many(64);
  for (int l = 0; l < 64; ++l) many[l] = (l * 7) % 11;
  many[37] = 5;
  const std::vector<double> wide = run(r, many, steps);
  EXPECT_TRUE(sameBits(lane(wide, 37, per_lane), alone)) << "lane 37 of 64 vs alone";
  // The paper's swarm of 20 cut three ways: W, W and the rest (1 thread),
  // two groups of W/2 + a short block each (2 threads: 8 + 2, 8 + 2 in
  // double), and by 3 (at least a whole block each: float keeps one group).
  std::vector<int> swarm(20);
  for (int l = 0; l < 20; ++l) swarm[l] = (l * 5) % 13;
  swarm[19] = 5;
  const std::vector<double> swarm1 = run(r, swarm, steps, 1);
  EXPECT_TRUE(sameBits(run(r, swarm, steps, 2), swarm1)) << "20 lanes planned for 2 threads vs 1";
  EXPECT_TRUE(sameBits(run(r, swarm, steps, 3), swarm1)) << "20 lanes planned for 3 threads vs 1";
  EXPECT_TRUE(sameBits(lane(swarm1, 19, per_lane), alone)) << "lane 19 of 20 vs alone";
  swarm.insert(swarm.end(), {1, 2, 3, 4});  // 24: float's 16 and a half block
  EXPECT_TRUE(sameBits(lane(run(r, swarm, steps, 1), 19, per_lane), alone)) << "lane 19 of 24 vs alone";
  // And the lanes really differ: the test would notice a mix-up.
  EXPECT_FALSE(sameBits(lane(two_threads, 4, per_lane), alone));
}

// The plans above do differ: each lane type steps some robot there.
TEST(Determinism, ThePlansAboveUseEveryBlockKind) {
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 2);
  for (const Precision p : {Precision::Double, Precision::Float}) {
    Model m = r.model;
    m.options.precision = p;
    const int w = BatchState::blockWidth(p);
    std::vector<BlockKind> kinds;
    for (const auto& [lanes, threads] : {std::pair{2 * w + 1, 1}, {20, 1}, {20, 2}, {24, 1}, {1, 1}}) {
      const BatchState s(m, lanes, threads);
      for (int b = 0; b < s.blocks(); ++b) kinds.push_back(s.block(b).kind);
    }
    // A 4-lane machine has no double quarter: it would be one lane.
    const int base = p == Precision::Float ? 3 : 0, n_kinds = BatchState::blockWidth(p) >= 8 ? 3 : 2;
    for (int k = base; k < base + n_kinds; ++k)
      EXPECT_NE(std::find(kinds.begin(), kinds.end(), static_cast<BlockKind>(k)), kinds.end()) << k;
  }
}

TEST_P(Determinism, OneOrTwoThreadsAndAnyBatchOrNeighboursGiveTheSameBits) {
  ubot::Robot r = ubot::buildWorm(moduleDescription(), 8);
  r.model = inPrecision(r.model);
  expectTheSameBitsWhateverThreadsBatchOrNeighbours(r, GetParam());
}

// The implicit sliding law's non-symmetric terms and LU root solve too.
TEST_P(Determinism, TheImplicitSlidingLawGivesTheSameBitsWhateverThreadsBatchOrNeighbours) {
  ubot::Robot r = ubot::buildWorm(moduleDescription(), 8);
  r.model = inPrecision(r.model);
  r.model.options.sliding_friction_implicit = true;
  expectTheSameBitsWhateverThreadsBatchOrNeighbours(r, GetParam());
}

UBOT_IN_BOTH_PRECISIONS(Determinism);

}  // namespace

namespace {

// Episodes run block by block (engine::runBlocks, no per-step join) give the
// bits of the same episodes stepped one batch step at a time (engine::step,
// the path taken with an observer), at 1 and 2 threads.
TEST(Determinism, BlockByBlockEpisodesEqualStepByStepEpisodes) {
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 4);
  const int count = 11;  // two blocks and a part, whatever the lane width
  std::vector<double> genes;
  for (int l = 0; l < count; ++l) genes.insert(genes.end(), {0.1 * (l % 5) - 0.2, 0.4 + 0.07 * l, 0.3 * l - 1.5});
  const ubot::EpisodeSettings set{1.5, 0.5};
  int observed = 0;
  const auto stepwise = ubot::runEpisodes(r, ubot::ControllerType::Wave, genes, count, set,
                                          [&](const BatchState&) { ++observed; });
  EXPECT_EQ(observed, 1501);
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const auto blockwise = ubot::runEpisodes(r, ubot::ControllerType::Wave, genes, count, set);
    for (int l = 0; l < count; ++l) {
      ASSERT_EQ(blockwise[l].cog.size(), 3u);
      ASSERT_EQ(stepwise[l].cog.size(), 3u);
      EXPECT_EQ(std::memcmp(blockwise[l].cog.data(), stepwise[l].cog.data(), 3 * sizeof(ubot::CogSample)), 0)
          << "lane " << l << ", " << threads << " threads";
      EXPECT_EQ(blockwise[l].mean_contacts, stepwise[l].mean_contacts);
    }
  }
  EXPECT_NE(stepwise[0].cog.back().x, stepwise[1].cog.back().x);  // the lanes differ
}

}  // namespace
