#pragma once
// What `ubot crosscheck` runs (crosscheck_run.hpp). Plain values only: the
// command line fills it in builds with or without Bullet.
#include <cstdint>
#include <set>
#include <string>

namespace validation {

// What to run. runCrosscheck checks every field and throws ubot::InputError
// naming the command line's option (--dt, --count, ...) when one is out of range.
struct CrosscheckOptions {
  // The reference engine: "bullet" (every scenario) or "mujoco" (scenario 4,
  // through the same episodes as `ubot sim --engine mujoco`).
  std::string reference = "bullet";
  std::string robot = "worm-8";     // a catalogue name or a configuration file
  std::string controller;           // "": the robot's own
  int count = 50;                   // random controllers of scenario 4, 2 .. 100000
  std::uint64_t seed = 1;           // of the random genes and states
  double dt = -1;                   // s, 0 < dt <= 0.01; < 0: the module file's
  double seconds = -1;              // s, scenario 4's episodes, 0 .. 3600; < 0: the module file's
  std::set<int> scenarios = {1, 2, 3, 4};  // and 5 (divergence), 6 (the reference's own spread), when asked for
  bool variants = true;             // scenario 6 runs the reference's variants; false: R dt/2 and ours only
  int worst = 5;                    // scenario 4's worst-agreeing controllers to pick out, >= 0
  std::string module_file;          // "": ubot::defaultModuleFile()
  // A scenario-6 or scenario-4 --json report: instead of a run, ours and ours
  // dt/2 re-run on its controllers (module_file, dt), its reference kept.
  std::string rescore;
};

}  // namespace validation
