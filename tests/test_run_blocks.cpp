// engine::runBlocks: a batch's blocks stepped in slices that move between
// threads. Each block must still see its own steps in order, at the times
// step() would give, with the bits of stepping the whole batch step by step.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <set>
#include <thread>

#include "test_models.hpp"

using namespace testing_models;

namespace {

// Three blocks (two whole ones and a half) of a worm-4 batch.
constexpr int kLanes = 2 * engine::lanes::kDoubleWidth + engine::lanes::kDoubleWidth / 2;

void setTargets(const ubot::Robot& r, BatchState& s, int first, int count, double t) {
  for (int l = first; l < first + count; ++l)
    for (int i = 0; i < r.modules; ++i) {
      s.target(r.j00[i], l) = (0.5 + 0.03 * l) * std::sin(2 * std::numbers::pi * t + i * 0.4 * l);
      s.target(r.j10[i], l) = 0.2 * std::sin(2 * std::numbers::pi * t + i + 0.1 * l);
    }
}

std::vector<double> finalState(const Model& m, const BatchState& s) {
  std::vector<double> out;
  for (int l = 0; l < s.lanes; ++l) {
    for (int j = 0; j < m.numJoints(); ++j) out.push_back(s.q(j, l)), out.push_back(s.qd(j, l));
    for (int k = 0; k < 3; ++k) out.push_back(s.root_p(k, l)), out.push_back(s.root_v(k, l));
    for (int k = 0; k < 4; ++k) out.push_back(s.root_quat(k, l));
  }
  return out;
}

struct Call {
  long k;
  double t;
  std::thread::id thread;
};

TEST(RunBlocks, EachBlockSeesItsStepsInOrderWithTheBitsOfStepByStep) {
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 4);
  const Model& m = r.model;
  const long steps = 400;

  // Step by step: the whole batch in lockstep.
  BatchState ref(m, kLanes);
  for (int l = 0; l < kLanes; ++l) ref.set(m, l, r.rest);
  for (long k = 0; k < steps; ++k) {
    setTargets(r, ref, 0, kLanes, ref.time);
    step(m, ref);
  }

  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  // One run of the batch through runBlocks: every block's calls and bits
  // checked; returns how many blocks were stepped on more than one thread
  // and how many threads took part.
  auto attempt = [&]() -> std::pair<int, std::size_t> {
    BatchState s(m, kLanes);
    EXPECT_EQ(s.blocks(), 3);
    if (s.blocks() != 3) return {0, 0};
    for (int l = 0; l < kLanes; ++l) s.set(m, l, r.rest);
    std::vector<std::vector<Call>> before(3), after(3);
    for (auto& v : before) v.reserve(steps);
    for (auto& v : after) v.reserve(steps);
    std::atomic<long> block2_steps{0};
    const engine::BlockHook on_before = [&](int first, int count, long k, double t) {
      const int b = s.blockOfLane(first);
      // Block 0's first step holds its thread until the other thread has
      // stepped block 2 (it steps 1 and 2 by turns): one of them is then
      // waiting when block 0's thread is free again, and moves to it. (At
      // most 2 s, for a pool of one thread.)
      if (b == 0 && k == 0 && s.steps == 0)
        for (int i = 0; i < 2000 && block2_steps.load() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      before[b].push_back({k, t, std::this_thread::get_id()});
      setTargets(r, s, first, count, t);
    };
    const engine::BlockHook on_after = [&](int first, int, long k, double t) {
      const int b = s.blockOfLane(first);
      after[b].push_back({k, t, std::this_thread::get_id()});
      if (b == 2) ++block2_steps;
    };
    // In two calls: the second goes on from the first's time and step count.
    runBlocks(m, s, steps / 2, on_before, on_after);
    EXPECT_EQ(s.steps, steps / 2);
    runBlocks(m, s, steps - steps / 2, on_before, on_after);
    EXPECT_EQ(s.steps, steps);
    EXPECT_EQ(s.time, ref.time);

    std::set<std::thread::id> threads;
    int moved = 0;
    for (int b = 0; b < 3; ++b) {
      EXPECT_EQ(before[b].size(), static_cast<std::size_t>(steps)) << "block " << b;
      EXPECT_EQ(after[b].size(), static_cast<std::size_t>(steps)) << "block " << b;
      if (before[b].size() != static_cast<std::size_t>(steps) || after[b].size() != before[b].size()) return {0, 0};
      double t = 0;  // the batch time as step() accumulates it
      std::set<std::thread::id> mine;
      for (long i = 0; i < steps; ++i) {
        const long k = i % (steps / 2);  // k restarts at each call
        EXPECT_EQ(before[b][i].k, k) << "block " << b << ", step " << i;
        EXPECT_EQ(before[b][i].t, t) << "block " << b << ", step " << i;
        t += m.options.dt;
        EXPECT_EQ(after[b][i].k, k) << "block " << b << ", step " << i;
        EXPECT_EQ(after[b][i].t, t) << "block " << b << ", step " << i;
        mine.insert(before[b][i].thread);
        threads.insert(before[b][i].thread);
      }
      moved += mine.size() > 1 ? 1 : 0;
    }
    const std::vector<double> a = finalState(m, s), b = finalState(m, ref);
    EXPECT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), std::min(a.size(), b.size()) * sizeof(double)), 0);
    for (int l = 0; l < kLanes; ++l) EXPECT_EQ(s.contactPoints(l), ref.contactPoints(l)) << "lane " << l;
    return {moved, threads.size()};
  };
  // Two threads take part (the pool has 2 once a machine has 2 cores), so
  // some block is stepped on both. Which one moves is the scheduler's: on a
  // loaded machine a run can keep every block on one thread, so up to five
  // runs, each checked in full, must show one move.
  if (tbb::this_task_arena::max_concurrency() >= 2) {
    std::pair<int, std::size_t> seen{0, 0};
    for (int k = 0; k < 5 && seen.first == 0; ++k) seen = attempt();
    EXPECT_EQ(seen.second, 2u);
    EXPECT_GE(seen.first, 1);
  } else {
    attempt();
  }
}

// Blocks kept in their workspaces between the steps whose state a hook
// reads (after_every): the hook sees the state step() would give there, and
// lanes that fail in between, one diverging (a huge torque from step 137)
// and one failed by before (step 253, as an episode fails a target that is
// not a number), are frozen at their last good state, at the same step, with
// the same contact counts, as when stepping step by step.
class RunBlocksKept : public ::testing::TestWithParam<engine::Precision> {};

TEST_P(RunBlocksKept, BetweenHookStepsGiveTheBitsAndFailuresOfStepByStep) {
  ubot::Robot r = ubot::buildWorm(moduleDescription(), 4);
  r.model.options.precision = GetParam();  // float: its positions re-based in the workspace
  const Model& m = r.model;
  const long steps = 400, every = 10;
  const int diverging = 3, failed_by_hook = engine::lanes::kDoubleWidth + 1;
  const auto inputs = [&](BatchState& s, int first, int count, long k, double t) {
    setTargets(r, s, first, count, t);
    for (int l = first; l < first + count; ++l) {
      if (l == diverging) s.torque(0, l) = k >= 137 ? 1e30 : 0.0;
      if (l == failed_by_hook && k == 253 && !s.failed[l]) s.failed[l] = 1, s.failed_step[l] = k - 1;
    }
  };
  const auto lanesState = [&](const BatchState& s, int first, int count) {
    std::vector<double> out;
    for (int l = first; l < first + count; ++l)
      for (int j = 0; j < m.numJoints(); ++j) out.push_back(s.q(j, l)), out.push_back(s.qd(j, l));
    return out;
  };

  BatchState ref(m, kLanes);
  for (int l = 0; l < kLanes; ++l) ref.set(m, l, r.rest);
  std::vector<std::vector<double>> ref_seen;  // the whole batch after each every-th step
  for (long k = 0; k < steps; ++k) {
    inputs(ref, 0, kLanes, k, ref.time);
    step(m, ref);
    if ((k + 1) % every == 0) ref_seen.push_back(lanesState(ref, 0, kLanes));
  }
  ASSERT_TRUE(ref.failed[diverging]);
  ASSERT_EQ(ref.failed_step[failed_by_hook], 252);

  for (const int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    BatchState s(m, kLanes);
    for (int l = 0; l < kLanes; ++l) s.set(m, l, r.rest);
    std::vector<std::vector<long>> seen_k(s.blocks());
    long mismatches = 0;
    const engine::BlockHook before = [&](int first, int count, long k, double t) { inputs(s, first, count, k, t); };
    const engine::BlockHook after = [&](int first, int count, long k, double) {
      const int b = s.blockOfLane(first);
      seen_k[b].push_back(k);
      const std::vector<double> mine = lanesState(s, first, count), all = ref_seen[k / every];
      if (std::memcmp(mine.data(), all.data() + 2 * m.numJoints() * first, mine.size() * sizeof(double)) != 0)
        ++mismatches;
    };
    runBlocks(m, s, steps, before, after, every);
    EXPECT_EQ(mismatches, 0);
    for (int b = 0; b < s.blocks(); ++b) {
      ASSERT_EQ(seen_k[b].size(), static_cast<std::size_t>(steps / every)) << "block " << b;
      for (std::size_t i = 0; i < seen_k[b].size(); ++i) EXPECT_EQ(seen_k[b][i], static_cast<long>(every * (i + 1) - 1));
    }
    const std::vector<double> a = finalState(m, s), b = finalState(m, ref);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
    for (int l = 0; l < kLanes; ++l) {
      EXPECT_EQ(s.failed[l], ref.failed[l]) << "lane " << l;
      EXPECT_EQ(s.failed_step[l], ref.failed_step[l]) << "lane " << l;
      EXPECT_EQ(s.contactPoints(l), ref.contactPoints(l)) << "lane " << l;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Precisions, RunBlocksKept, ::testing::Values(engine::Precision::Double, engine::Precision::Float),
                         [](const auto& info) { return info.param == engine::Precision::Double ? "Double" : "Float"; });

}  // namespace
