#include "step.hpp"

#include <algorithm>
#include <cstdint>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "block_step.hpp"

namespace engine {

namespace {

bool stepBlock(const Model& m, BatchState& s, int block, long step_index, Residency r = {}) {
  switch (s.block(block).kind) {
    case BlockKind::Double: return block_f64::stepBlock(m, s, block, step_index, r);
    case BlockKind::DoubleHalf: return block_f64h::stepBlock(m, s, block, step_index, r);
    case BlockKind::DoubleQuarter: return block_f64q::stepBlock(m, s, block, step_index, r);
    case BlockKind::Float: return block_f32::stepBlock(m, s, block, step_index, r);
    case BlockKind::FloatHalf: return block_f32h::stepBlock(m, s, block, step_index, r);
    case BlockKind::FloatQuarter: return block_f32q::stepBlock(m, s, block, step_index, r);
  }
  return true;
}

}  // namespace

// Blocks of lanes in parallel (oneTBB); blocks share nothing, so the result is
// the same bits whatever the thread count or the block a lane falls in.
void step(const Model& m, BatchState& s) {
  const int blocks = s.blocks();
  if (blocks == 1) {
    stepBlock(m, s, 0, s.steps);
  } else {
    tbb::parallel_for(tbb::blocked_range<int>(0, blocks, 1), [&](const tbb::blocked_range<int>& r) {
      for (int b = r.begin(); b < r.end(); ++b) stepBlock(m, s, b, s.steps);
    });
  }
  s.time += m.options.dt;
  ++s.steps;
}

namespace {

// Steps in a block's next slice: a quarter of what it has left, so that the
// blocks' last slices, which may find a thread idle, are short; 32 .. 1,000.
constexpr long kMinSlice = 32, kMaxSlice = 1000;
long sliceLength(long left) { return std::clamp(left / 4, std::min(left, kMinSlice), kMaxSlice); }

}  // namespace

// Each block's steps are a chain of slices; a thread takes the block that has
// done the fewest steps among those no thread is stepping (the one it just
// stepped on a tie, to keep its cache). So a block may move between threads
// and the threads finish together: 8 + 8 + 4 lanes on 2 threads take
// (8 + 8 + 4) / 2, not 8 + 4. A block's bits do not depend on its thread.
//
// Between the steps after reads and a slice's end, a block's state stays in
// its workspace (Residency): the batch state is written only where someone
// reads it. A lane that fails in between (in the step, or failed by before)
// would lack its last good state, so the block steps again from the last
// store, storing every step, with the failures and contact counts as they
// were there: the bits of stepping step by step.
void runBlocks(const Model& m, BatchState& s, long steps, const BlockHook& before, const BlockHook& after,
               long after_every) {
  const int blocks = s.blocks();
  const double dt = m.options.dt;
  if (after_every < 1) after_every = 1;
  // n steps of block b; its progress written once, at the end (the blocks'
  // progress shares lines).
  auto run = [&](int b, long n) {
    BatchState::Progress& p = s.progress[b];
    const int first = s.block(b).first, count = s.block(b).count;
    // The block's failures at its last store, and that store's step and time.
    std::uint8_t failed[lanes::kFloatWidth];
    long failed_step[lanes::kFloatWidth];
    long stored = p.done;
    double t = p.t, t_stored = p.t;
    const auto keep = [&](long k) {
      stored = k, t_stored = t;
      for (int l = 0; l < count; ++l) failed[l] = s.failed[first + l], failed_step[l] = s.failed_step[first + l];
    };
    const auto newFailure = [&] {
      for (int l = 0; l < count; ++l)
        if (s.failed[first + l] != failed[l]) return true;
      return false;
    };
    // A block with a failed lane steps as step() does, that lane reloaded
    // frozen at every step: left to run away in the workspace it could move
    // its neighbours' bits (SIMD sin and cos choose their range reduction
    // for the whole register).
    const auto anyFailed = [&] {
      for (int l = 0; l < count; ++l)
        if (failed[l]) return true;
      return false;
    };
    keep(p.done);
    for (long k = p.done, end = p.done + n; k < end; ++k) {
      if (before) before(first, count, k, t);
      const bool each_step = anyFailed();
      const bool store = each_step || k + 1 == end || (after && (k + 1) % after_every == 0);
      // (each_step: the last step stored, so this one loads.)
      const bool again = (k > stored && newFailure()) || !stepBlock(m, s, b, s.steps + k, {k == stored, store});
      if (again) {
        for (int l = 0; l < count; ++l) s.failed[first + l] = failed[l], s.failed_step[first + l] = failed_step[l];
        t = t_stored;
        for (long i = stored; i <= k; ++i) {
          if (before) before(first, count, i, t);
          stepBlock(m, s, b, s.steps + i, {true, true, i == stored});
          t += dt;
        }
      } else {
        t += dt;
      }
      if (store || again) keep(k + 1);
      if (after && (k + 1) % after_every == 0) after(first, count, k, t);
    }
    p.t = t;
    p.done += n;
  };
  for (BatchState::Progress& p : s.progress) p = {0, s.time, false};
  const int threads = std::min(tbb::this_task_arena::max_concurrency(),
                               static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
  const int workers = std::min(blocks, threads);
  if (workers == 1) {
    for (int b = 0; b < blocks; ++b) run(b, steps);
  } else {
    std::mutex mutex;
    // Under the lock: the next block for a thread that just stepped `last`
    // (-1 at first), or -1 when none is waiting.
    auto take = [&](int last) {
      if (last >= 0) s.progress[last].running = false;
      int best = -1;
      for (int b = 0; b < blocks; ++b) {
        const BatchState::Progress& p = s.progress[b];
        if (p.running || p.done == steps) continue;
        if (best < 0 || p.done < s.progress[best].done || (p.done == s.progress[best].done && b == last)) best = b;
      }
      if (best >= 0) s.progress[best].running = true;
      return best;
    };
    tbb::parallel_for(
        0, workers,
        [&](int) {
          int b = -1;
          for (;;) {
            long n = 0;
            {
              const std::lock_guard<std::mutex> lock(mutex);
              if ((b = take(b)) < 0) return;
              n = sliceLength(steps - s.progress[b].done);
            }
            run(b, n);
          }
        },
        tbb::simple_partitioner());
  }
  s.time = s.progress[0].t;  // every block's time is the same sum of dt
  s.steps += steps;
}

}  // namespace engine
