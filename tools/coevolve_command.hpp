#pragma once
// ubot coevolve: co-evolution of configuration and control, resumable after
// a crash (ubot/coevolution.hpp does the work).
#include <CLI/CLI.hpp>

#include "ubot/coevolution.hpp"

namespace tools {

struct CoevolveArguments {
  ubot::CoevolveOptions options;
  double time_limit = -1;        // wall-clock s; < 0: none
  CLI::App* command = nullptr;   // to tell which options were given
};

void addCoevolveCommand(CLI::App& app, CoevolveArguments& a);
// 0 when the run is done or stopped at --time-limit (every generation saved),
// 130 after SIGINT, 143 after SIGTERM.
int runCoevolve(CoevolveArguments& a);

}  // namespace tools
