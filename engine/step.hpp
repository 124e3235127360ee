#pragma once
// One time step of every lane of a batch (docs/engine.md, "The step"):
// positions -> kinematics -> contacts and gravity -> joint torques ->
// articulated-body pass -> velocities, with the root twist set so that the
// robot's momentum changes exactly by the external impulse. Never allocates.
#include "batch_state.hpp"

namespace engine {

// Blocks of lanes run in parallel on oneTBB's threads (limit them with
// tbb::global_control); results do not depend on the thread count.
void step(const Model& m, BatchState& s);

}  // namespace engine
