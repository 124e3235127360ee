#pragma once
// How a batch's lanes are cut into blocks (docs/engine.md, "The batch
// state"). A robot's bits do not depend on the block it falls in, so the
// plan is free to serve speed alone.
#include <vector>

namespace engine {

struct PlannedBlock {
  int first = 0, count = 0;  // lanes [first, first + count)
  int width = 0;             // SIMD lanes stepped: count, or more (padding)
};

struct BlockPlan {
  std::vector<PlannedBlock> blocks;
  std::vector<int> block_of_lane;
};

// Lanes in whole blocks of `width` and a rest: up to width/4 lanes in a
// block of a quarter of the width (if that is 2 lanes or more), up to
// width/2 in one of half, more in a whole block whose last lanes are padding. With threads > 1 and at least a
// whole block per thread, the lanes are first cut into that many contiguous
// groups of near-equal size, each planned so: one short block per group,
// so that the threads get equal work (20 robots on 2 threads: 8 + 2 each,
// where 8 + 8 + 4 keeps one thread busy for 8 + 4).
BlockPlan planBlocks(int lanes, int width, int threads);

}  // namespace engine
