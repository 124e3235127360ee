#pragma once
// ubot crosscheck: our engine against a reference engine (docs/validation.md).
// Without Bullet the command is still registered and says how to get it.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "bench/validation/crosscheck_options.hpp"

namespace tools {

struct CrosscheckOptions {
  validation::CrosscheckOptions run;  // all but the scenarios, which come from:
  std::string scenarios;              // "": 1,2,3,4 with Bullet, 4 with MuJoCo
  bool json = false;
  std::vector<std::string> compare;  // two scenario-6 reports: compare them, run nothing
};

void addCrosscheckCommand(CLI::App& app, CrosscheckOptions& o);
int runCrosscheck(const CrosscheckOptions& o);

}  // namespace tools
