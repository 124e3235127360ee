#pragma once
// What the Google Benchmarks share: worm-N from the module file, two-joint-wave
// genes drawn as `ubot bench` draws them (seed 1), and states warmed up into
// the gait, so that contacts and joint motion are those of a walking robot.
#include <vector>

#include "engine/batch_state.hpp"
#include "ubot/robot.hpp"

namespace bench {

inline constexpr double kWarmSeconds = 0.3;  // from rest into the first strokes

const ubot::Robot& worm(int modules);  // built once per process
std::vector<double> wormGenes(const ubot::Robot& r, int batch);

// The controller's targets at the batch's time, into its target rows.
void setTargets(const ubot::Robot& r, const std::vector<double>& genes, engine::BatchState& s);

// A batch from rest in the zero pose, stepped for `seconds`.
engine::BatchState warmBatch(const ubot::Robot& r, const std::vector<double>& genes, int batch, double seconds,
                             int threads = 1);

}  // namespace bench
