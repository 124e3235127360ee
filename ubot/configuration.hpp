#pragma once
// A UBot configuration: modules, the connections between their faces, which
// joints are locomotive and which controller drives the robot. Read from a
// configuration file (format: docs/configurations.md) or generated (worm-N),
// and checked completely before anything is built from it.
#include <string>
#include <vector>

#include "controller_type.hpp"
#include "engine/spatial.hpp"
#include "module_description.hpp"

namespace ubot {

constexpr int kMaxModules = 64;

struct ConfigModule {
  bool loco00 = false, loco10 = false;  // J00 / J10 locomotive (J10 only with J00)
};

// Module a's face a_face docks to module b's face b_face, turned by turn_deg
// (0, 90, 180, 270) about a_face's normal.
struct Connection {
  int a = 0, b = 0;
  std::string a_face, b_face;
  int turn_deg = 0;
};

struct Configuration {
  std::string name;
  std::string file;  // where it was read from; "" when generated
  std::vector<ConfigModule> modules;
  std::vector<Connection> connections;
  Controller controller = ControllerType::Wave;
  std::vector<int> gene_modules;  // eq. 4: modules with their own 3 genes, in gene order
  std::vector<int> wave_index;    // eqs. 5, 10: i of every module
  std::vector<engine::Pose> module_pose;  // zero pose, in module 0's frame (filled by the check)
};

// Parses and checks a configuration file; throws InputError naming the file,
// the field and the allowed values.
Configuration loadConfiguration(const ModuleDescription& d, const std::string& path);
Configuration parseConfiguration(const ModuleDescription& d, const std::string& json_text,
                                 const std::string& file);

// worm-N: N modules in a row, module i's P10.end docked to module i+1's
// P00.end, both joints locomotive, wave controller. 1 <= n <= 32.
Configuration wormConfiguration(const ModuleDescription& d, int n);

// The geometric and topological checks (configuration_check.cpp): faces used
// once, no closed loop, one piece, no overlapping boxes in the zero pose, and
// a controller that fits. Fills c.module_pose.
void checkConfiguration(const ModuleDescription& d, Configuration& c);

// Whether controller `type` can drive configuration c: "" if it can, else why
// not and which controllers would.
std::string controllerMismatch(const Configuration& c, const Controller& type);

}  // namespace ubot
