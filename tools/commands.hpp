#pragma once
// The ubot subcommands: each registers its options and runs from them.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace tools {

// The --robot option's help, shared by the commands that take one.
inline constexpr const char* kRobotHelp =
    "Robot: worm-1 .. worm-32, a catalogue name (ubot/data/configs: four-legged, long-cross, short-cross, "
    "snake-like, worm-4, worm-8, worm-16) or a configuration file (docs/configurations.md)";

struct SimOptions {
  std::string robot = "worm-8";
  std::string controller;  // "": the robot's own
  std::string genes;
  std::optional<double> seconds;  // none: the module file's episode length
  std::optional<double> dt;       // none: the module file's time step
  bool json = false;
  std::string trajectory;
  std::string module_file;
  std::string precision = "double";
  std::string engine = "ubot";
};

void addSimCommand(CLI::App& app, SimOptions& o);
int runSim(const SimOptions& o);

struct DrawOptions {
  std::string robot, out, module_file;
};
void addDrawCommand(CLI::App& app, DrawOptions& o);
int runDraw(const DrawOptions& o);

struct ExportOptions {
  std::string robot, format, out, module_file;
};
void addExportCommand(CLI::App& app, ExportOptions& o);
int runExport(const ExportOptions& o);

}  // namespace tools
