#pragma once
// Cost per robot-step of one robot against another's, engine by engine, from
// two `ubot bench` runs of one invocation (--against): how each engine's
// cost grows with the robot (docs/performance.md, "Cost per robot-step
// against modules").
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_run.hpp"

namespace bench {

struct ScalingRow {
  std::string engine;              // as in EngineResult
  double us = 0, us_against = 0;   // µs per robot-step (median rate): the robot, the one it is set against
  double contacts = 0, contacts_against = 0;  // contact points per robot-step
  double ratio() const { return us_against > 0 ? us / us_against : 0.0; }
};

// One row per engine that ran for both robots, ours first.
std::vector<ScalingRow> scalingRows(const BenchRun& run, const BenchRun& against);
std::string scalingText(const BenchCase& c, const BenchCase& against, const std::vector<ScalingRow>& rows);
nlohmann::json scalingJson(const BenchCase& against, const std::vector<ScalingRow>& rows);

}  // namespace bench
