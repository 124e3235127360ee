// ubot evolve: the runs of an experiment in parallel, every generation saved
// so that a killed experiment resumes bit-identically (docs/search.md).
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <limits>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "arguments.hpp"
#include "commands.hpp"
#include "evolve_command.hpp"
#include "experiment.hpp"
#include "interrupt.hpp"
#include "oracle_problem.hpp"
#include "progress.hpp"
#include "run_files.hpp"
#include "search/stats.hpp"

namespace tools {

namespace fs = std::filesystem;
namespace search = ubot::search;
using nlohmann::json;

void addEvolveCommand(CLI::App& app, EvolveOptions& o) {
  CLI::App* c = app.add_subcommand("evolve", "Evolve gaits: replicate runs of a PSO algorithm on a robot, resumable");
  o.command = c;
  c->footer(
      "Writes in DIR: experiment.json, and per run run-NNN-generations.csv (per generation: best distance so far,\n"
      "archive, sparseness), run-NNN-results.csv (genes, behaviour, distance, best first) and run-NNN-state.json\n"
      "(the saved state). Every generation is saved: after a crash or Ctrl-C, 'ubot evolve --resume DIR' continues\n"
      "and ends with the same files as an uninterrupted run. Details: docs/search.md.\n"
      "Example: ubot evolve --robot worm-8 --controller wave --algorithm bsb-pso --behaviour 1 --particles 20 "
      "--generations 500 --runs 30 --seed 1 --out bsb-b1");
  c->add_option("--robot", o.robot, kRobotHelp)->capture_default_str();
  c->add_option("--controller", o.controller, "independent, wave or two-joint-wave (default: the robot's)");
  c->add_option("--algorithm", o.algorithm, "ob-pso, bsb-pso, spso or hybrid (required unless --resume)");
  c->add_option("--behaviour", o.behaviour,
                "Behaviour vector for novelty and diversity: 1 centre trajectory, 2 speed projection, "
                "3 end position, 4 distance")
      ->capture_default_str();
  c->add_option("--particles", o.particles, "Swarm size")->capture_default_str();
  c->add_option("--generations", o.generations, "Generations per run (hybrid: both phases)")->capture_default_str();
  c->add_option("--runs", o.runs, "Replicate runs (1 .. 1000); run r is seeded from (seed, r)")->capture_default_str();
  c->add_option("--seed", o.seed, "Experiment seed")->capture_default_str();
  c->add_option("--k", o.k, "bsb-pso, hybrid: nearest neighbours in the sparseness (default 15)");
  c->add_option("--radius", o.radius, "spso: species radius in normalised gene space (default 0.1)");
  c->add_option("--novelty-generations", o.novelty_generations,
                "hybrid: generations of BSB-PSO before OB-PSO takes over (default: half)");
  c->add_option("--seconds", o.seconds, "Episode length in s (default: the module file's, 10)");
  c->add_option("--module", o.module_file, "Module description file (default: ubot/data/ubot-module.json)");
  c->add_option("--out", o.out, "Directory for the results (created; must not hold an experiment)");
  c->add_option("--resume", o.resume, "Continue the experiment in this directory (other options must agree or be left out)");
  c->add_option("--threads", o.threads, "Threads (default: every core); results do not depend on it");
  c->add_option("--concurrent-runs", o.concurrent_runs,
                "Runs evolved at once, each evaluating its swarm as one batch (default: as many as threads; "
                "1: one run at a time, its batch spread over the threads)");
}

namespace {

[[noreturn]] void bad(const std::string& message) { throw ubot::InputError(message); }

json readJsonFile(const std::string& path, const std::string& what) {
  const std::string text = readWholeFile(path, what);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    bad(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

std::vector<std::string> givenOptionNames(const EvolveOptions& o) {
  std::vector<std::string> names;
  if (o.command == nullptr) return names;
  for (const CLI::Option* opt : o.command->get_options())
    if (opt->count() > 0 && !opt->get_lnames().empty()) names.push_back(opt->get_lnames().front());
  return names;
}

// The experiment stored in dir, checked against the options given with --resume.
Experiment experimentToResume(const EvolveOptions& given) {
  const std::string dir = given.resume;
  if (!given.out.empty() && fs::path(given.out).lexically_normal() != fs::path(dir).lexically_normal())
    bad("--out " + given.out + " differs from --resume " + dir + "; give only --resume DIR");
  const std::string file = dir + "/experiment.json";
  if (!fs::exists(file)) bad("--resume " + dir + ": no experiment.json there; not a directory written by ubot evolve");
  const json stored = readJsonFile(file, "--resume");
  if (!stored.is_object() || stored.value("format", "") != kExperimentFormat ||
      stored.value("version", 0) != kExperimentVersion || !stored.contains("options"))
    bad(file + ": not an experiment of this ubot evolve (format '" + std::string(kExperimentFormat) + "', version " +
        std::to_string(kExperimentVersion) + ")");
  // Options given again must agree with the experiment's.
  const json given_values = givenOptionsJson(given);
  const json& stored_values = stored.at("options");
  for (const std::string& name : givenOptionNames(given)) {
    if (!given_values.contains(name)) continue;  // --resume, --out, --threads, --concurrent-runs
    const json& value = given_values.at(name);
    const std::string was = stored_values.is_object() && stored_values.contains(name) ? stored_values.at(name).dump()
                                                                                     : std::string("missing");
    if (was != value.dump())
      bad("--" + name + " " + (value.is_string() ? value.get<std::string>() : value.dump()) +
          " conflicts with the experiment in " + dir + " (" + name + " = " + was +
          "); leave it out to resume, or start a new experiment with --out");
  }
  Experiment e = resolveExperiment(optionsFromJson(stored["options"], file));
  const json now = experimentJson(e);
  for (auto it = stored.begin(); it != stored.end(); ++it)
    if (!now.contains(it.key()) || now[it.key()] != it.value())
      bad(file + ": field '" + it.key() + "' differs from what its options give now (" +
          (now.contains(it.key()) ? now[it.key()].dump() : std::string("missing")) +
          "); was the module or robot file changed? Start a new experiment with --out");
  if (now.size() != stored.size()) bad(file + ": fields differ from what ubot evolve writes");
  return e;
}

// A fresh experiment: dir is created and must not hold one already.
Experiment experimentToStart(const EvolveOptions& given) {
  if (given.out.empty()) bad("--out DIR is required (or --resume DIR)");
  Experiment e = resolveExperiment(given);
  const std::string dir = given.out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    bad("--out " + dir + ": cannot create the directory (" + (ec ? ec.message() : "a file is in the way") + ")");
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == "experiment.json" || name.rfind("run-", 0) == 0)
      bad("--out " + dir + " already holds an experiment (" + name +
          "); continue it with --resume " + dir + " or choose another directory");
  }
  writeFileAtomically(dir + "/experiment.json", experimentJson(e).dump(2) + "\n");
  return e;
}

void removeStaleTemporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".tmp") fs::remove(entry.path(), ec);
}

// One run: its problem (which the SearchRun points to) and the run itself.
struct RunSlot {
  std::unique_ptr<OracleProblem> problem;
  std::optional<search::SearchRun> run;
  RunFiles files;
};

RunSlot prepareRun(const Experiment& e, const std::string& dir, std::size_t r) {
  RunSlot slot;
  slot.problem = std::make_unique<OracleProblem>(*e.oracle, e.behaviour);
  slot.files = runFiles(dir, r);
  const search::Config config = e.runConfig(r);
  if (!fs::exists(slot.files.state)) {
    slot.run.emplace(config, *slot.problem);
    return slot;
  }
  const json state = readJsonFile(slot.files.state, "state");
  if (!state.is_object() || !state.contains("config") || state["config"] != search::config_to_json(config))
    bad(slot.files.state + ": saved by another experiment (its search configuration differs from experiment.json)");
  try {
    slot.run.emplace(search::SearchRun::restore(state, *slot.problem));
  } catch (const std::invalid_argument& err) {
    bad(slot.files.state + ": " + err.what());
  }
  // The tables are made from the state: rewrite them, in case the kill came
  // between writing the state and writing them.
  writeTables(slot.files, *slot.run, e.oracle->geneRanges(), e.behaviour_dim);
  return slot;
}

void printSummary(const Experiment& e, const std::vector<RunSlot>& slots, const std::string& dir) {
  std::vector<double> best;
  std::size_t complete = 0;
  for (const RunSlot& s : slots) {
    if (!s.run->done()) continue;
    ++complete;
    best.push_back(s.run->best().objective);
  }
  std::cout << std::fixed << std::setprecision(4);
  std::cout << e.options.algorithm << " on " << e.oracle->robot().name << " (" << e.options.controller
            << "), behaviour " << e.behaviour << ": " << complete << " of " << slots.size() << " runs complete";
  if (!best.empty()) {
    std::cout << "; best distance mean " << search::stats::mean(best);
    if (best.size() >= 2) std::cout << " ± " << search::stats::sd(best);
    std::cout << " m, median " << search::stats::median(best) << " m, max "
              << *std::max_element(best.begin(), best.end()) << " m";
  }
  std::cout << "\nwrote " << dir << "\n";
}

}  // namespace

int runEvolve(const EvolveOptions& given) {
  if (given.threads < 0 || given.threads > 1024) bad("--threads " + std::to_string(given.threads) + ": allowed 1 .. 1024");
  if (given.concurrent_runs < 0 || given.concurrent_runs > kMaxRuns)
    bad("--concurrent-runs " + std::to_string(given.concurrent_runs) + ": allowed 1 .. " + std::to_string(kMaxRuns));
  for (const std::string& name : givenOptionNames(given))
    if ((name == "threads" && given.threads == 0) || (name == "concurrent-runs" && given.concurrent_runs == 0))
      bad("--" + name + " 0: allowed 1 .. " + std::to_string(name == "threads" ? 1024 : kMaxRuns));
  const bool resuming = !given.resume.empty();
  const Experiment e = resuming ? experimentToResume(given) : experimentToStart(given);
  const std::string dir = resuming ? given.resume : given.out;
  if (resuming) removeStaleTemporaries(dir);

  const int threads = given.threads > 0 ? given.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  const std::size_t runs = static_cast<std::size_t>(e.options.runs);
  std::vector<RunSlot> slots;
  std::size_t done = 0;
  std::vector<double> best(runs, -std::numeric_limits<double>::infinity());
  for (std::size_t r = 0; r < runs; ++r) {
    slots.push_back(prepareRun(e, dir, r));
    done += slots.back().run->generation();
    if (!slots.back().run->best().empty()) best[r] = slots.back().run->best().objective;
  }
  // As many runs at once as threads by default: each run's batch then keeps
  // to its own thread, with no per-step join across threads (docs/search.md,
  // "Parallelism"). Idle threads still help the runs that are left.
  const int concurrent = std::min<int>(given.concurrent_runs > 0 ? given.concurrent_runs : threads,
                                       static_cast<int>(runs));
  std::cerr << "evolve: " << e.options.algorithm << " on " << e.oracle->robot().name << " (" << e.options.controller
            << " controller), behaviour " << e.behaviour << ", " << runs << " runs x " << e.totalGenerations()
            << " generations x " << e.options.particles << " particles, " << e.options.seconds << " s episodes; "
            << threads << " threads, " << concurrent << " run(s) at a time -> " << dir << "\n";
  if (done > 0) std::cerr << "evolve: resuming with " << done << " generations already saved\n";

  InterruptGuard guard;
  Progress progress(runs * e.totalGenerations(), done, best);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const std::vector<ubot::GeneRange>& genes = e.oracle->geneRanges();
  // `concurrent` workers, each taking the next unfinished run.
  tbb::parallel_for(
      tbb::blocked_range<int>(0, concurrent, 1),
      [&](const tbb::blocked_range<int>& workers) {
        for (int w = workers.begin(); w != workers.end(); ++w) {
          try {
            for (std::size_t r = next++; r < runs; r = next++) {
              search::SearchRun& run = *slots[r].run;
              while (!run.done() && !stop && !InterruptGuard::requested()) {
                run.step();
                saveRun(slots[r].files, run, genes, e.behaviour_dim);
                progress.generationDone(r, run.best().objective);
              }
            }
          } catch (...) {
            stop = true;
            const std::lock_guard<std::mutex> lock(failure_mutex);
            if (!failure) failure = std::current_exception();
          }
        }
      },
      tbb::simple_partitioner());
  progress.finish();
  if (failure) std::rethrow_exception(failure);
  if (InterruptGuard::requested()) {
    const int sig = InterruptGuard::signal();
    std::cerr << "evolve: stopped by " << (sig == SIGINT ? "SIGINT" : "SIGTERM")
              << " with every run's last generation saved; continue with: ubot evolve --resume " << dir << "\n";
    printSummary(e, slots, dir);
    return 128 + sig;
  }
  printSummary(e, slots, dir);
  return 0;
}

}  // namespace tools
