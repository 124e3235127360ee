// How a batch's lanes are cut into blocks (engine::planBlocks): known cuts,
// every lane exactly once, blocks on cache lines of their own.
#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/block_plan.hpp"

namespace {

using engine::planBlocks;

// first:count/width of every block.
std::string cuts(const engine::BlockPlan& p) {
  std::string s;
  for (const engine::PlannedBlock& b : p.blocks)
    s.append(s.empty() ? "" : " ")
        .append(std::to_string(b.first))
        .append(":")
        .append(std::to_string(b.count))
        .append("/")
        .append(std::to_string(b.width));
  return s;
}

TEST(BlockPlan, KnownCuts) {
  EXPECT_EQ(cuts(planBlocks(20, 8, 1)), "0:8/8 8:8/8 16:4/4");
  EXPECT_EQ(cuts(planBlocks(20, 8, 2)), "0:8/8 8:2/2 10:8/8 18:2/2");
  EXPECT_EQ(cuts(planBlocks(21, 8, 2)), "0:8/8 8:3/4 11:8/8 19:2/2");
  EXPECT_EQ(cuts(planBlocks(64, 8, 2)), "0:8/8 8:8/8 16:8/8 24:8/8 32:8/8 40:8/8 48:8/8 56:8/8");
  EXPECT_EQ(cuts(planBlocks(12, 8, 2)), "0:8/8 8:4/4");  // less than a whole block per thread: one group
  EXPECT_EQ(cuts(planBlocks(7, 8, 1)), "0:7/8");
  EXPECT_EQ(cuts(planBlocks(1, 8, 4)), "0:1/2");
  EXPECT_EQ(cuts(planBlocks(20, 16, 2)), "0:16/16 16:4/4");
  EXPECT_EQ(cuts(planBlocks(3, 4, 1)), "0:3/4");
  EXPECT_EQ(cuts(planBlocks(2, 4, 1)), "0:2/2");
  EXPECT_EQ(cuts(planBlocks(1, 4, 1)), "0:1/2");  // never one lane: it would round otherwise
}

TEST(BlockPlan, EveryLaneOnceInOrderAndInTheBlockThatHoldsIt) {
  for (const int width : {4, 8, 16})
    for (int threads = 1; threads <= 5; ++threads)
      for (int lanes = 1; lanes <= 100; ++lanes) {
        const engine::BlockPlan p = planBlocks(lanes, width, threads);
        ASSERT_EQ(static_cast<int>(p.block_of_lane.size()), lanes);
        int next = 0, shorts = 0;
        for (int b = 0; b < static_cast<int>(p.blocks.size()); ++b) {
          const engine::PlannedBlock& k = p.blocks[b];
          EXPECT_EQ(k.first, next);
          EXPECT_GE(k.width, k.count);
          const int narrowest = width / 4 >= 2 ? width / 4 : width / 2;
          if (k.width > narrowest) {
            EXPECT_GT(k.count, k.width / 2) << "a narrower block would hold it";
          }
          EXPECT_TRUE(k.width == width || k.width == width / 2 || k.width == narrowest) << k.width;
          for (int l = 0; l < k.count; ++l) EXPECT_EQ(p.block_of_lane[k.first + l], b);
          shorts += k.count < width ? 1 : 0;
          next += k.count;
        }
        EXPECT_EQ(next, lanes);
        EXPECT_LE(shorts, threads);  // one short block per group at most
      }
}

// Sliced blocks (engine::runBlocks) need no equal groups, only enough blocks
// to keep the threads busy.
TEST(BlockPlan, SlicedKnownCuts) {
  using engine::Stepping;
  EXPECT_EQ(cuts(planBlocks(20, 8, 2, Stepping::Sliced)), "0:8/8 8:8/8 16:4/4");  // no cut: fewer lanes
  EXPECT_EQ(cuts(planBlocks(16, 8, 2, Stepping::Sliced)), "0:8/8 8:8/8");
  EXPECT_EQ(cuts(planBlocks(8, 8, 2, Stepping::Sliced)), "0:4/4 4:4/4");  // one block would idle a thread
  EXPECT_EQ(cuts(planBlocks(10, 8, 2, Stepping::Sliced)), "0:4/4 4:4/4 8:2/2");
  EXPECT_EQ(cuts(planBlocks(4, 8, 2, Stepping::Sliced)), "0:2/2 2:2/2");
  EXPECT_EQ(cuts(planBlocks(20, 16, 2, Stepping::Sliced)), "0:8/8 8:8/8 16:4/4");  // float: not 16 + 4
  EXPECT_EQ(cuts(planBlocks(2, 8, 2, Stepping::Sliced)), "0:2/2");
  EXPECT_EQ(cuts(planBlocks(8, 4, 2, Stepping::Sliced)), "0:4/4 4:4/4");
  // One thread: the fewest blocks, but for a rest that would pad a whole
  // float block by more lanes than a second block costs.
  EXPECT_EQ(cuts(planBlocks(9, 16, 1, Stepping::Sliced)), "0:8/8 8:1/4");
  EXPECT_EQ(cuts(planBlocks(13, 16, 1, Stepping::Sliced)), "0:13/16");
  for (const int width : {4, 8})
    for (int lanes = 1; lanes <= 100; ++lanes)
      EXPECT_EQ(cuts(planBlocks(lanes, width, 1, Stepping::Sliced)), cuts(planBlocks(lanes, width, 1)))
          << lanes << " lanes of " << width;
}

TEST(BlockPlan, SlicedEveryLaneOnceInBlocksOfTheThreeWidths) {
  for (const int width : {4, 8, 16})
    for (int threads = 1; threads <= 5; ++threads)
      for (int lanes = 1; lanes <= 100; ++lanes) {
        const engine::BlockPlan p = planBlocks(lanes, width, threads, engine::Stepping::Sliced);
        ASSERT_EQ(static_cast<int>(p.block_of_lane.size()), lanes);
        const int narrowest = width / 4 >= 2 ? width / 4 : width / 2;
        int next = 0;
        for (int b = 0; b < static_cast<int>(p.blocks.size()); ++b) {
          const engine::PlannedBlock& k = p.blocks[b];
          EXPECT_EQ(k.first, next);
          EXPECT_GE(k.width, k.count);
          EXPECT_TRUE(k.width == width || k.width == width / 2 || k.width == narrowest) << k.width;
          if (k.width > narrowest) {
            EXPECT_GT(k.count, k.width / 2) << "a narrower block would hold it";
          }
          for (int l = 0; l < k.count; ++l) EXPECT_EQ(p.block_of_lane[k.first + l], b);
          next += k.count;
        }
        EXPECT_EQ(next, lanes);
      }
}

TEST(BlockPlan, RefusesWhatCannotBeCut) {
  EXPECT_THROW(planBlocks(0, 8, 1), std::invalid_argument);
  EXPECT_THROW(planBlocks(8, 6, 1), std::invalid_argument);
  EXPECT_THROW(planBlocks(8, 8, 0), std::invalid_argument);
}

}  // namespace
