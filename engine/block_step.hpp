#pragma once
// One step of one block of a batch, in each lane type: block_step.cpp is
// compiled once per BlockKind (UBOT_BLOCK_KIND, lanes.hpp), each into a
// namespace of its own; step.cpp runs the one the block's kind asks for.
#include "batch_state.hpp"

namespace engine {

#define UBOT_DECLARE_STEP_BLOCK(ns) \
  namespace ns {                    \
  void stepBlock(const Model& m, BatchState& s, int block, long step_index); \
  }
UBOT_DECLARE_STEP_BLOCK(block_f64)
UBOT_DECLARE_STEP_BLOCK(block_f64h)
UBOT_DECLARE_STEP_BLOCK(block_f64q)
UBOT_DECLARE_STEP_BLOCK(block_f32)
UBOT_DECLARE_STEP_BLOCK(block_f32h)
UBOT_DECLARE_STEP_BLOCK(block_f32q)
#undef UBOT_DECLARE_STEP_BLOCK

#define UBOT_BLOCK_STEP_CAT2(a, b) a##b
#define UBOT_BLOCK_STEP_CAT(a, b) UBOT_BLOCK_STEP_CAT2(a, b)
#define UBOT_BLOCK_STEP_NS UBOT_BLOCK_STEP_CAT(block_, UBOT_LANES_NS)

}  // namespace engine
