#pragma once
// Engine laws that came after experiments were first recorded. A record
// (ubot evolve's experiment.json, ubot coevolve's coevolution.json) names
// each in its episode (key: value) when it is on, so a record without one
// was made with that law off and resumes, and is re-simulated, with it off:
// its runs keep the bits they began with.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model.hpp"

namespace ubot {

// Writes the laws that are on in `o` into `episode`.
void recordEngineLaws(const engine::Options& o, nlohmann::json& episode);
// The keys of the laws a record's episode does not name.
std::vector<std::string> lawsNotRecorded(const nlohmann::json& record);
// Switches off the laws with these keys.
void switchLawsOff(engine::Options& o, const std::vector<std::string>& keys);

}  // namespace ubot
