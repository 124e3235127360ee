#pragma once
// ubot bench: robot-steps per second of whole episodes in our engine and,
// with --peers, in MuJoCo and Bullet (docs/performance.md).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace tools {

struct BenchOptions {
  std::string robot = "worm-8";
  std::string controller = "two-joint-wave";
  int batch = 20;
  int threads = 1;
  std::optional<double> seconds;  // none: the module file's episode length
  int repetitions = 7;
  std::uint64_t seed = 1;
  bool json = false;
  bool peers = false;
  double mujoco_timeconst = 0.004;  // s
  std::string module_file;
  bool evolve = false;  // whole evolution runs instead of episodes
  long runs = 4;
  long generations = 5;
  int concurrent_runs = 0;  // 0: as many as threads
  int pool_runs = 0;        // 0: 1
  std::string precision = "double";  // of our engine's lanes
  std::string against;      // another robot: each engine's cost per robot-step against it
  int fidelity = 0;         // > 0: float against double on this many random controllers instead
};

void addBenchCommand(CLI::App& app, BenchOptions& o);
int runBench(const BenchOptions& o);

}  // namespace tools
