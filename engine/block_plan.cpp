#include "block_plan.hpp"

#include <algorithm>
#include <stdexcept>

namespace engine {

namespace {

// The narrowest of the widths `width` / 4, / 2 and itself that holds `rest`
// lanes, but never narrower than `narrowest`.
int restWidth(int rest, int width, int narrowest) {
  for (int w : {width / 4, width / 2})
    if (w >= narrowest && rest <= w) return w;
  return width;
}

// Lanes [first, first + count) in blocks of `block`, the rest as above.
void planGroup(int first, int count, int block, int narrowest, BlockPlan& plan) {
  for (int done = 0; done < count;) {
    const int n = std::min(block, count - done);
    const int w = n == block ? block : restWidth(n, block, narrowest);
    for (int l = 0; l < n; ++l) plan.block_of_lane.push_back(static_cast<int>(plan.blocks.size()));
    plan.blocks.push_back({first + done, n, w});
    done += n;
  }
}

// A block's cost in lanes' worth of work: its width and a share that does
// not shrink with it (worm-8, double: 8, 4 and 2 lanes cost 23, 14.5 and
// 10.5 µs a step, 2.06 µs a lane and 6.5 µs besides).
constexpr double kBlockOverheadLanes = 3.0;

// When `threads` threads that take blocks as they come finish them: no
// sooner than the dearest block, nor than the total shared evenly.
double finishTime(const BlockPlan& plan, int threads) {
  double total = 0, dearest = 0;
  for (const PlannedBlock& b : plan.blocks) {
    const double cost = b.width + kBlockOverheadLanes;
    total += cost;
    dearest = std::max(dearest, cost);
  }
  return std::max(dearest, total / threads);
}

}  // namespace

BlockPlan planBlocks(int lanes, int width, int threads, Stepping stepping) {
  if (lanes < 1 || width < 4 || width % 4 != 0 || threads < 1)
    throw std::invalid_argument("planBlocks: needs lanes >= 1, a width that is a multiple of 4, threads >= 1");
  // No lane type narrower than a quarter, and none of one lane (lanes.hpp:
  // one lane would round otherwise).
  const int narrowest = std::max(2, width / 4);
  BlockPlan plan;
  plan.block_of_lane.reserve(lanes);
  if (stepping == Stepping::Sliced) {
    planGroup(0, lanes, width, narrowest, plan);
    for (int block = width / 2; block >= narrowest; block /= 2) {
      BlockPlan narrower;
      narrower.block_of_lane.reserve(lanes);
      planGroup(0, lanes, block, narrowest, narrower);
      if (finishTime(narrower, threads) < finishTime(plan, threads)) plan = std::move(narrower);
    }
    return plan;
  }
  const int groups = lanes >= threads * width ? threads : 1;
  for (int g = 0, first = 0; g < groups; ++g) {
    const int count = lanes / groups + (g < lanes % groups ? 1 : 0);
    planGroup(first, count, width, narrowest, plan);
    first += count;
  }
  return plan;
}

}  // namespace engine
