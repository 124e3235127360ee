#pragma once
// The engine's lane precision by name, as the command line, the
// configuration files and the Python module give it: "double" or "float".
#include <string>

#include "engine/model.hpp"

namespace ubot {

// Throws InputError naming `what` (e.g. "--precision") and the allowed values.
engine::Precision parsePrecision(const std::string& name, const std::string& what = "precision");
std::string precisionName(engine::Precision p);

}  // namespace ubot
