#include "block_plan.hpp"

#include <algorithm>
#include <stdexcept>

namespace engine {

namespace {

// The rest of a group past its whole blocks: the narrowest width that holds
// it, but 2 lanes at least (lanes.hpp: one lane would round otherwise).
int restWidth(int rest, int width) {
  if (width / 4 >= 2 && rest <= width / 4) return width / 4;
  if (rest <= width / 2) return width / 2;
  return width;
}

void planGroup(int first, int count, int width, BlockPlan& plan) {
  for (int done = 0; done < count;) {
    const int n = std::min(width, count - done);
    const int w = n == width ? width : restWidth(n, width);
    for (int l = 0; l < n; ++l) plan.block_of_lane.push_back(static_cast<int>(plan.blocks.size()));
    plan.blocks.push_back({first + done, n, w});
    done += n;
  }
}

}  // namespace

BlockPlan planBlocks(int lanes, int width, int threads) {
  if (lanes < 1 || width < 4 || width % 4 != 0 || threads < 1)
    throw std::invalid_argument("planBlocks: needs lanes >= 1, a width that is a multiple of 4, threads >= 1");
  const int groups = lanes >= threads * width ? threads : 1;
  BlockPlan plan;
  plan.block_of_lane.reserve(lanes);
  for (int g = 0, first = 0; g < groups; ++g) {
    const int count = lanes / groups + (g < lanes % groups ? 1 : 0);
    planGroup(first, count, width, plan);
    first += count;
  }
  return plan;
}

}  // namespace engine
