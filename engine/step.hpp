#pragma once
// One time step of every lane of a batch (docs/engine.md, "The step"):
// positions -> kinematics -> contacts and gravity -> joint torques ->
// articulated-body pass -> velocities, with the root twist set so that the
// robot's momentum changes exactly by the external impulse. Never allocates.
#include <functional>

#include "batch_state.hpp"

namespace engine {

// Blocks of lanes run in parallel on oneTBB's threads (limit them with
// tbb::global_control); results do not depend on the thread count.
void step(const Model& m, BatchState& s);

// `steps` steps of the whole batch with no synchronisation between blocks:
// each block runs its steps in slices, one thread at a time but not always
// the same one (the threads share the blocks' work evenly), calling
// before(first, count, k, t) ahead of its step k (0-based; t the batch time
// then, accumulated as step() does) and after(first, count, k, t) behind
// every `after_every`-th (k + 1 a multiple of it), for its lanes [first,
// first + count). Each callback must touch only its lanes; before may set
// their inputs and fail them, and must give the same for the same k and t
// (a lane failing between two of after's steps makes its block step again
// from the last, calling before again). The batch state of a block's lanes
// is current only when after is called and at the end. Same bits as
// `steps` calls of step() with the same inputs.
using BlockHook = std::function<void(int first, int count, long k, double t)>;
void runBlocks(const Model& m, BatchState& s, long steps, const BlockHook& before, const BlockHook& after,
               long after_every = 1);

}  // namespace engine
