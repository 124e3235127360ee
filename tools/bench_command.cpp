// ubot bench: options and checks; the run and the report are bench/bench_run.hpp,
// bench/bench_report.hpp and bench/bench_scaling.hpp.
#include "bench_command.hpp"

#include <unistd.h>

#include <iostream>

#include "arguments.hpp"
#include "bench/bench_evolve.hpp"
#include "bench/bench_fidelity.hpp"
#include "bench/bench_report.hpp"
#include "bench/bench_scaling.hpp"
#include "commands.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/precision.hpp"

namespace tools {

namespace {

constexpr int kMaxBatch = 10000, kMaxThreads = 256, kMaxRepetitions = 1000;

void progress(const std::string& what) {
  if (isatty(STDERR_FILENO)) std::cerr << "ubot bench: " << what << "...\n";
}

}  // namespace

void addBenchCommand(CLI::App& app, BenchOptions& o) {
  CLI::App* b = app.add_subcommand(
      "bench", "Robot-steps per second of whole episodes in our engine, and with --peers in MuJoCo and Bullet");
  b->footer(
      "One robot-step is one dt step of one robot. Every engine runs the same robots with the same genes\n"
      "(uniform in the controller's ranges, std::mt19937_64(seed)) from rest in the zero pose, one engine\n"
      "after the other; the figure is the median over the repetitions. Details: docs/performance.md.\n"
      "Example: ubot bench --robot worm-8 --controller two-joint-wave --batch 20 --threads 1 --seconds 10 --peers");
  b->add_option("--robot", o.robot, kRobotHelp)->capture_default_str();
  b->add_option("--controller", o.controller, "independent, wave, two-joint-wave, or an expression 'expr:...' (docs/controllers.md)")->capture_default_str();
  b->add_option("--batch", o.batch, "Robots per episode batch (1 .. 10000)")->capture_default_str();
  b->add_option("--threads", o.threads, "Threads for every engine (1 .. 256)")->capture_default_str();
  b->add_option("--seconds", o.seconds, "Episode length in s (default: the module file's, 10)");
  b->add_option("--repetitions", o.repetitions, "Timed runs of the whole batch (1 .. 1000)")->capture_default_str();
  b->add_option("--seed", o.seed, "Seed of the random genes (std::mt19937_64)")->capture_default_str();
  b->add_flag("--json", o.json, "Print a machine-readable record");
  b->add_flag("--peers", o.peers, "Also run MuJoCo and Bullet (those built in)");
  b->add_option("--mujoco-timeconst", o.mujoco_timeconst,
                "MuJoCo's solref time constant for contacts and joint limits in s (MuJoCo's default: 0.02; "
                "MuJoCo raises any below 2 dt to 2 dt)")
      ->capture_default_str();
  b->add_option("--module", o.module_file, "Module description file (default: ubot/data/ubot-module.json)");
  b->add_flag("--evolve", o.evolve,
              "Measure whole evolution runs instead: OB-PSO with --batch particles, --runs runs of --generations "
              "generations, every generation saved, at 1 thread and then at --threads");
  b->add_option("--runs", o.runs, "With --evolve: runs (1 .. 1000)")->capture_default_str();
  b->add_option("--generations", o.generations, "With --evolve: generations per run (1 .. 1000000)")
      ->capture_default_str();
  b->add_option("--concurrent-runs", o.concurrent_runs,
                "With --evolve: runs evolved at once (default: as ubot evolve's; 1: one run's batch on every thread)");
  b->add_option("--pool-runs", o.pool_runs, "With --evolve: of those, runs evaluated as one batch (default: as ubot evolve's)");
  b->add_option("--against", o.against,
                "Also run this robot (same options) and report each engine's cost per robot-step against it, "
                "e.g. --robot worm-16 --against worm-8");
  b->add_option("--precision", o.precision,
                "Our engine's arithmetic: double, or float (twice the robots per SIMD register)")
      ->capture_default_str();
  b->add_option("--fidelity", o.fidelity,
                "Measure float against double instead: N random controllers (2 .. 100000), whole episodes in "
                "double and float at dt and dt/2, and the agreement of their distances");
}

namespace {

int runEvolveBench(const BenchOptions& o) {
  if (o.peers) throw ubot::InputError("--peers: not with --evolve (the peers run episodes, not evolution)");
  bench::EvolveBenchCase c;
  c.options.robot = o.robot;
  c.options.controller = o.controller;
  c.options.algorithm = "ob-pso";
  c.options.particles = o.batch;
  c.options.runs = o.runs;
  c.options.generations = o.generations;
  c.options.seed = o.seed;
  if (o.seconds) c.options.seconds = *o.seconds;
  c.options.module_file = o.module_file;
  c.options.concurrent_runs = o.concurrent_runs;
  c.options.pool_runs = o.pool_runs;
  c.options.precision = o.precision;
  c.threads = {1};
  if (o.threads > 1) c.threads.push_back(o.threads);
  const bench::EvolveBench b = bench::runEvolveBench(c);
  c.options.controller = ubot::controllerName(ubot::parseController(o.controller));
  if (o.json)
    std::cout << bench::evolveBenchJson(c, b).dump(2) << "\n";
  else
    std::cout << bench::evolveBenchText(c, b);
  return 0;
}

int runFidelityBench(const BenchOptions& o, const ubot::ModuleDescription& d) {
  if (o.peers || o.evolve) throw ubot::InputError("--fidelity: not with --peers or --evolve");
  bench::FidelityCase c;
  c.seconds = episodeSeconds(o.seconds, d.episode_seconds);
  c.controller = ubot::parseController(o.controller);
  c.robot = ubot::buildNamedRobot(d, o.robot);
  ubot::checkControllerFits(c.controller, c.robot);
  c.count = o.fidelity;
  c.seed = o.seed;
  c.threads = o.threads;
  progress("float and double, " + std::to_string(o.fidelity) + " controllers at dt and dt/2");
  const bench::Fidelity f = bench::measureFidelity(c);
  if (o.json)
    std::cout << bench::fidelityJson(c, f).dump(2) << "\n";
  else
    std::cout << bench::fidelityText(c, f);
  return 0;
}

// The episodes of `robot` under the options (genes drawn for that robot).
bench::BenchCase benchCase(const BenchOptions& o, const ubot::ModuleDescription& d, const std::string& robot,
                           engine::Precision precision) {
  bench::BenchCase c;
  c.seconds = episodeSeconds(o.seconds, d.episode_seconds);
  c.controller = ubot::parseController(o.controller);
  c.robot = ubot::buildNamedRobot(d, robot);
  c.robot.model.options.precision = precision;
  ubot::checkControllerFits(c.controller, c.robot);
  c.batch = o.batch;
  c.threads = o.threads;
  c.repetitions = o.repetitions;
  c.seed = o.seed;
  c.mujoco_timeconst = o.mujoco_timeconst;
  c.genes = bench::uniformGenes(c.controller, c.robot, c.batch, c.seed);
  if (const ubot::BodySpec* box = bench::moduleBox(d)) {
    c.box_mass = box->mass;
    c.box_size = box->collision_box;
  }
  return c;
}

}  // namespace

int runBench(const BenchOptions& o) {
  if (o.batch < 1 || o.batch > kMaxBatch)
    throw ubot::InputError("--batch " + std::to_string(o.batch) + ": allowed 1 .. " + std::to_string(kMaxBatch));
  if (o.threads < 1 || o.threads > kMaxThreads)
    throw ubot::InputError("--threads " + std::to_string(o.threads) + ": allowed 1 .. " +
                           std::to_string(kMaxThreads));
  const engine::Precision precision = ubot::parsePrecision(o.precision, "--precision");
  if (!o.against.empty() && (o.evolve || o.fidelity != 0))
    throw ubot::InputError("--against: not with --evolve or --fidelity (it compares episodes of two robots)");
  if (o.evolve) return runEvolveBench(o);
  if (o.repetitions < 1 || o.repetitions > kMaxRepetitions)
    throw ubot::InputError("--repetitions " + std::to_string(o.repetitions) + ": allowed 1 .. " +
                           std::to_string(kMaxRepetitions));
  const ubot::ModuleDescription d =
      ubot::loadModuleDescription(o.module_file.empty() ? ubot::defaultModuleFile() : o.module_file);
  if (o.fidelity != 0) return runFidelityBench(o, d);
  if (!(o.mujoco_timeconst > 0 && o.mujoco_timeconst <= 1))
    throw ubot::InputError("--mujoco-timeconst: allowed 0 < seconds <= 1");
  const bench::BenchCase c = benchCase(o, d, o.robot, precision);
  if (o.against.empty()) {
    const bench::BenchRun run = bench::runBench(c, o.peers, progress);
    std::cout << (o.json ? bench::benchJson(c, run).dump(2) + "\n" : bench::benchText(c, run));
    return 0;
  }
  const bench::BenchCase a = benchCase(o, d, o.against, precision);  // both checked before either runs
  const bench::BenchRun run = bench::runBench(c, o.peers, progress);
  const bench::BenchRun against = bench::runBench(a, o.peers, progress);
  const std::vector<bench::ScalingRow> rows = bench::scalingRows(run, against);
  if (o.json) {
    nlohmann::json j = bench::benchJson(c, run);
    j["against_run"] = bench::benchJson(a, against);
    j["cost_per_robot_step"] = bench::scalingJson(a, rows);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << bench::benchText(c, run) << "\n" << bench::benchText(a, against) << "\n" << bench::scalingText(c, a, rows);
  }
  return 0;
}

}  // namespace tools
