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

// How the blocks will be stepped: all of them one step at a time, the
// threads joining at every step (engine::step), or each in slices that free
// threads take (engine::runBlocks).
enum class Stepping { Lockstep, Sliced };

// Lanes in whole blocks of `width` and a rest: up to width/4 lanes in a
// block of a quarter of the width (if that is 2 lanes or more), up to
// width/2 in one of half, more in a whole block whose last lanes are
// padding.
// - Lockstep, threads > 1 and at least a whole block per thread: the lanes
//   are first cut into that many contiguous groups of near-equal size, each
//   planned so, so that every step gives the threads equal work (20 robots
//   on 2 threads: 8 + 2 each, where 8 + 8 + 4 keeps one thread busy for
//   8 + 4).
// - Sliced: blocks of the width, of half or of a quarter of it, whichever
//   the threads finish soonest by a cost of (lanes + 3) per block (a fit to
//   measured block costs): sliced blocks share the threads evenly, but no
//   block is split, so a batch of one block leaves the other threads idle
//   (8 robots on 2 threads: 4 + 4; 20 stay 8 + 8 + 4).
BlockPlan planBlocks(int lanes, int width, int threads, Stepping stepping = Stepping::Lockstep);

}  // namespace engine
