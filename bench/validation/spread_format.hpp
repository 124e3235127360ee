#pragma once
// Scenario 6's result as text (a table, a row per column) and as JSON (with
// every controller's genes and distances, for re-analysis).
#include <string>

#include <nlohmann/json.hpp>

#include "spread.hpp"

namespace validation {

std::string spreadText(const SpreadResult& s, double wall_seconds);
nlohmann::json spreadJson(const SpreadResult& s);

// A number as JSON, null where it is not finite; an interval as [low, high].
nlohmann::json finiteJson(double x);
nlohmann::json intervalJson(const Interval& i);

}  // namespace validation
