#pragma once
// A configuration written as a configuration file (docs/configurations.md)
// that parseConfiguration reads back to an equal configuration: every field
// explicit (gene_modules and wave_index too), no defaults left to the reader.
#include <string>

#include "configuration.hpp"
#include "module_description.hpp"

namespace ubot {

// `about`: the file's free-text field ("" leaves it out).
std::string configurationJson(const ModuleDescription& d, const Configuration& c, const std::string& about = "");

// Whether two configurations describe the same robot: modules, connections,
// controller, genes and phases (not the name, the file or the computed poses).
bool sameConfiguration(const Configuration& a, const Configuration& b);

}  // namespace ubot
