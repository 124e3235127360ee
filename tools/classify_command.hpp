#pragma once
// ubot classify: the locomotion pattern and motion features of one gait
// (ubot/patterns.hpp does the work; docs/patterns.md).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace tools {

struct ClassifyOptions {
  std::string robot = "worm-8";
  std::string controller;  // "": the robot's own
  std::string genes;
  std::optional<double> seconds;  // none: the module file's episode length
  bool json = false;
  std::string module_file;
  std::string strip;       // SVG file for the gait's snapshot strip; "": none
  int strip_frames = 10;
};

void addClassifyCommand(CLI::App& app, ClassifyOptions& o);
int runClassify(const ClassifyOptions& o);

}  // namespace tools
