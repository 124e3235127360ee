#pragma once
// One step of one block of a batch, in each lane type: block_step.cpp is
// compiled once per BlockKind (UBOT_BLOCK_KIND, lanes.hpp), each into a
// namespace of its own; step.cpp runs the one the block's kind asks for.
#include "batch_state.hpp"

namespace engine {

// What a step moves between the batch state and the block's workspace.
// runBlocks keeps a double block's state in its workspace between the steps
// whose state a hook reads: load, the state from the batch (else only the
// inputs, target and torque, and the workspace's own state goes on); store,
// the state back; restore, with load: the contact counts as they were at
// the last load or store (a replay). A float block that does not load
// re-bases its positions on each lane's new root origin in its workspace,
// with the double operations a store and a load would do.
struct Residency {
  bool load = true, store = true, restore = false;
};

// One step; false when a lane failed in a step that did not store. The
// batch then lacks that lane's last good state, and nothing of the step was
// written: the caller steps again from the last store, storing every step.
#define UBOT_DECLARE_STEP_BLOCK(ns) \
  namespace ns {                    \
  bool stepBlock(const Model& m, BatchState& s, int block, long step_index, Residency r); \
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
