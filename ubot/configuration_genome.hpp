#pragma once
// A configuration as co-evolution changes it: a tree of modules grown from
// module 0, each later module docked by one of its faces to a face of an
// earlier one (its parent), so that the connections can never close a loop
// or leave a piece apart; and which of each module's joints are locomotive.
// Its code is one line of text (no commas: it sits in a CSV cell) that reads
// back to the same genome (docs/coevolution.md, "Genome").
#include <string>
#include <vector>

#include "configuration.hpp"
#include "controller_type.hpp"

namespace ubot {

// Locomotive joints of a module: none, J00, or J00 and J10 (J10 only with J00).
enum class Locomotion { none = 0, j00 = 1, both = 2 };

struct GenomeModule {
  int parent = -1;                 // an earlier module; -1 for module 0
  std::string parent_face, face;   // the parent's face docked to this module's face
  int turn_deg = 0;                // 0, 90, 180, 270
  Locomotion locomotion = Locomotion::none;
};

struct ConfigurationGenome {
  std::vector<GenomeModule> modules;
  bool operator==(const ConfigurationGenome&) const;
};

bool operator==(const GenomeModule& a, const GenomeModule& b);

// Connection m - 1 docks module m to its parent; wave_index and gene_modules
// are the configuration file's defaults (the module's number; every module
// with a locomotive J00). Not checked: checkConfiguration does that.
Configuration toConfiguration(const ConfigurationGenome& g, ControllerType controller, const std::string& name);

int locomotiveJoints(const ConfigurationGenome& g);

// "L p:FACE>FACE@T/L ...": module 0's locomotion (0, 1, 2), then per later
// module its parent, the parent's face, its own face, the turn and its
// locomotion, separated by spaces.
std::string genomeCode(const ConfigurationGenome& g);
// InputError naming `where` when the code is not one genomeCode writes.
ConfigurationGenome genomeFromCode(const std::string& code, const std::string& where);

}  // namespace ubot
