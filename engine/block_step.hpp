#pragma once
// One step of one block of a batch, in each precision: block_step.cpp is
// compiled once with double lanes (block_f64) and once with float lanes
// (block_f32, UBOT_FLOAT_LANES); step.cpp runs the one the batch's
// precision asks for.
#include "batch_state.hpp"

namespace engine {

namespace block_f64 {
void stepBlock(const Model& m, BatchState& s, int block, long step_index);
}
namespace block_f32 {
void stepBlock(const Model& m, BatchState& s, int block, long step_index);
}

#ifdef UBOT_FLOAT_LANES
#define UBOT_BLOCK_STEP_NS block_f32
#else
#define UBOT_BLOCK_STEP_NS block_f64
#endif

}  // namespace engine
