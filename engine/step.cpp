#include "step.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "block_step.hpp"

namespace engine {

namespace {

void stepBlock(const Model& m, BatchState& s, int block, long step_index) {
  switch (s.block(block).kind) {
    case BlockKind::Double: return block_f64::stepBlock(m, s, block, step_index);
    case BlockKind::DoubleHalf: return block_f64h::stepBlock(m, s, block, step_index);
    case BlockKind::DoubleQuarter: return block_f64q::stepBlock(m, s, block, step_index);
    case BlockKind::Float: return block_f32::stepBlock(m, s, block, step_index);
    case BlockKind::FloatHalf: return block_f32h::stepBlock(m, s, block, step_index);
    case BlockKind::FloatQuarter: return block_f32q::stepBlock(m, s, block, step_index);
  }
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

void runBlocks(const Model& m, BatchState& s, long steps, const BlockHook& before, const BlockHook& after) {
  const int blocks = s.blocks();
  auto run = [&](int b) {
    const int first = s.block(b).first, count = s.block(b).count;
    double t = s.time;
    for (long k = 0; k < steps; ++k) {
      if (before) before(first, count, k, t);
      stepBlock(m, s, b, s.steps + k);
      t += m.options.dt;
      if (after) after(first, count, k, t);
    }
  };
  if (blocks == 1) {
    run(0);
  } else {
    tbb::parallel_for(tbb::blocked_range<int>(0, blocks, 1), [&](const tbb::blocked_range<int>& r) {
      for (int b = r.begin(); b < r.end(); ++b) run(b);
    });
  }
  for (long k = 0; k < steps; ++k) s.time += m.options.dt;
  s.steps += steps;
}

}  // namespace engine
