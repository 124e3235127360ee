#pragma once
// ubot report and ubot view: self-contained HTML pages of an evolution study
// and of one gait (ubot/html_report.hpp, ubot/gait_view.hpp do the work).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tools {

struct ReportOptions {
  std::vector<std::string> dirs;
  std::string out;
  double threshold = 3.0;  // m
  int top = 20;
  int points = 50;         // results per run in the behaviour-space plot
  bool patterns = false;
  int pattern_top = 10;
};

void addReportCommand(CLI::App& app, ReportOptions& o);
int runReport(const ReportOptions& o);

struct ViewOptions {
  std::string robot = "worm-8";
  std::string controller;  // "": the robot's own
  std::string genes;
  std::string trajectory;  // ubot sim --trajectory CSV to replay instead of simulating genes
  std::optional<double> seconds;  // none: the module file's episode length
  std::string module_file;
  std::string out;
};

void addViewCommand(CLI::App& app, ViewOptions& o);
int runView(const ViewOptions& o);

}  // namespace tools
