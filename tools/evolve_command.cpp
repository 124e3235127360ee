// ubot evolve: the runs of an experiment in parallel, every generation saved
// so that a killed experiment resumes bit-identically (docs/experiments.md).
#include <algorithm>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>

#include "commands.hpp"
#include "search/file_io.hpp"
#include "evolve_command.hpp"
#include "interrupt.hpp"
#include "progress.hpp"
#include "search/stats.hpp"
#include "ubot/evolution.hpp"

namespace tools {

namespace search = ubot::search;

void addEvolveCommand(CLI::App& app, EvolveArguments& a) {
  ubot::EvolveOptions& o = a.options;
  CLI::App* c = app.add_subcommand(
      "evolve", "Evolve gaits: replicate runs of a PSO algorithm or MAP-Elites on a robot, resumable");
  a.command = c;
  c->footer(
      "Writes in DIR: experiment.json, and per run run-NNN-generations.csv (per generation: best distance so far,\n"
      "archive, sparseness; map-elites: filled cells, coverage, QD-score), run-NNN-archive.csv (bsb-pso, hybrid:\n"
      "the novelty archive; map-elites: every elite that entered the grid, with its cell), run-NNN-state.json (the\n"
      "saved state) and, when the run ends, run-NNN-results.csv (genes, behaviour, distance, best first). Every generation is saved: after a crash or Ctrl-C, 'ubot evolve --resume DIR' continues\n"
      "and ends with the same files as an uninterrupted run. Details: docs/experiments.md.\n"
      "Example: ubot evolve --robot worm-8 --controller wave --algorithm bsb-pso --behaviour 1 --particles 20 "
      "--generations 500 --runs 30 --seed 1 --out bsb-b1");
  c->add_option("--robot", o.robot, kRobotHelp)->capture_default_str();
  c->add_option("--controller", o.controller,
                "independent, wave, two-joint-wave, or an expression 'expr:FORMULA; p1 in [lo, hi]; ...' "
                "(docs/controllers.md) (default: the robot's)");
  c->add_option("--algorithm", o.algorithm,
                "ob-pso, bsb-pso, spso, hybrid, random (random search, the baseline) or map-elites (required unless "
                "--resume)");
  c->add_option("--behaviour", o.behaviour,
                "Behaviour vector for novelty, diversity and map-elites' grid: 1 centre trajectory, 2 speed "
                "projection, 3 end position, 4 distance")
      ->capture_default_str();
  c->add_option("--particles", o.particles, "Swarm size (map-elites: children per generation)")->capture_default_str();
  c->add_option("--generations", o.generations, "Generations per run (hybrid: both phases)")->capture_default_str();
  c->add_option("--runs", o.runs, "Replicate runs (1 .. 1000); run r is seeded from (seed, r)")->capture_default_str();
  c->add_option("--seed", o.seed, "Experiment seed")->capture_default_str();
  c->add_option("--k", o.k, "bsb-pso, hybrid: nearest neighbours in the sparseness (default 15)");
  c->add_option("--radius", o.radius, "spso: species radius in normalised gene space (default 0: 0.1 × √genes, a tenth of its diameter)");
  c->add_option("--novelty-generations", o.novelty_generations,
                "hybrid: generations of BSB-PSO before OB-PSO takes over (default: half)");
  c->add_option("--grid", o.grid,
                "map-elites: cells per behaviour dimension, N1xN2... (default 20 per dimension; at most 1000000 "
                "cells)");
  c->add_option("--grid-bounds", o.grid_bounds,
                "map-elites: the behaviour's range per dimension, lo:hi,lo:hi... (required; outside it: the edge "
                "cells)");
  c->add_option("--iso-sigma", o.iso_sigma, "map-elites: isotropic mutation, a fraction of each gene's range (default 0.01)");
  c->add_option("--line-sigma", o.line_sigma,
                "map-elites: spread along the line to a second elite (default 0.2; 0: isotropic mutation only)");
  c->add_option("--seconds", o.seconds, "Episode length in s (default: the module file's, 10)");
  c->add_option("--module", o.module_file, "Module description file (default: ubot/data/ubot-module.json)");
  c->add_option("--precision", o.precision,
                "The engine's arithmetic: double, or float (twice the robots per SIMD register; its fidelity: "
                "ubot bench --fidelity)")
      ->capture_default_str();
  c->add_option("--engine", o.engine,
                "The simulator: ubot, or a reference engine built in (mujoco, bullet), slower, to re-run an "
                "experiment with another oracle")
      ->capture_default_str();
  c->add_option("--out", o.out, "Directory for the results (created; must not hold an experiment)");
  c->add_option("--resume", o.resume, "Continue the experiment in this directory (other options must agree or be left out)");
  c->add_option("--threads", o.threads, "Threads (default: every core); results do not depend on it");
  c->add_option("--concurrent-runs", o.concurrent_runs,
                "Runs evolved at once (default: threads x --pool-runs; 1: one run at a time, its batch spread "
                "over the threads)");
  c->add_option("--pool-runs", o.pool_runs,
                "Of the runs evolved at once, how many evaluate their swarms as one batch (default: the fewest "
                "whose swarms fill whole SIMD blocks, up to 8; then threads x that many runs at once); results "
                "do not depend on it");
}

namespace {

std::vector<std::string> givenOptionNames(const CLI::App* command) {
  std::vector<std::string> names;
  if (command == nullptr) return names;
  for (const CLI::Option* opt : command->get_options())
    if (opt->count() > 0 && !opt->get_lnames().empty()) names.push_back(opt->get_lnames().front());
  return names;
}

void printSummary(const ubot::Evolution& evolution) {
  const ubot::Experiment& e = evolution.experiment();
  std::vector<double> best;
  std::size_t complete = 0, all_failed = 0;
  for (const search::RunOutcome& r : evolution.outcomes()) {
    if (!r.done) continue;
    ++complete;
    if (r.best && std::isfinite(*r.best))
      best.push_back(*r.best);
    else
      ++all_failed;  // every evaluation diverged (or failed otherwise): no distance to report
  }
  std::cout << std::fixed << std::setprecision(4);
  std::cout << e.options.algorithm << " on " << e.oracle->robot().name << " (" << e.options.controller
            << "), behaviour " << e.behaviour << ": " << complete << " of " << e.plan.runs << " runs complete";
  if (!best.empty()) {
    std::cout << "; best distance mean " << search::stats::mean(best);
    if (best.size() >= 2) std::cout << " ± " << search::stats::sd(best);
    std::cout << " m, median " << search::stats::median(best) << " m, max "
              << *std::max_element(best.begin(), best.end()) << " m";
  }
  if (all_failed > 0) std::cout << "; " << all_failed << " run(s) with every evaluation failed (diverged)";
  std::cout << "\nwrote " << evolution.dir() << "\n";
}

// This rank's part of the experiment: rank 0 opens (and may start) it first,
// the others resume it after, each with its share of the runs.
std::unique_ptr<ubot::Evolution> openShare(const ubot::EvolveOptions& options, const MpiRanks& ranks) {
  std::unique_ptr<ubot::Evolution> mine;
  if (ranks.rank() == 0) mine = std::make_unique<ubot::Evolution>(options, ranks.share());
  ranks.barrier();
  if (ranks.rank() != 0) {
    ubot::EvolveOptions o = options;
    if (o.resume.empty()) o.resume = o.out;  // rank 0 has started it
    mine = std::make_unique<ubot::Evolution>(o, ranks.share());
  }
  return mine;
}

}  // namespace

int runEvolve(EvolveArguments& a, const MpiRanks& ranks) {
  a.options.given = givenOptionNames(a.command);
  const std::unique_ptr<ubot::Evolution> opened = openShare(a.options, ranks);
  ubot::Evolution& evolution = *opened;
  const bool speaks = ranks.rank() == 0;  // the other ranks print nothing but errors
  const ubot::Experiment& e = evolution.experiment();
  if (speaks) {
    std::cerr << "evolve: " << e.options.algorithm << " on " << e.oracle->robot().name << " (" << e.options.controller
              << " controller), behaviour " << e.behaviour << ", " << e.plan.runs << " runs x "
              << e.plan.totalGenerations() << " generations x " << e.options.particles << " particles, "
              << e.options.seconds << " s episodes"
              << (e.oracle->engineName() != ubot::kOwnEngine ? " in " + e.oracle->engineName() : std::string()) << "; "
              << evolution.threads() << " threads, "
              << evolution.concurrentRuns() << " run(s) at a time";
    if (evolution.pooledRuns() > 1) std::cerr << ", " << evolution.pooledRuns() << " per batch";
    if (ranks.shared()) std::cerr << " on each of " << ranks.ranks() << " ranks (the progress: rank 0's runs)";
    std::cerr << " -> " << evolution.dir() << "\n";
  }
  const std::size_t done = evolution.generationsDone();
  if (done > 0 && speaks) std::cerr << "evolve: resuming with " << done << " generations already saved\n";

  std::vector<double> best;
  for (const search::RunOutcome& r : evolution.outcomes())
    best.push_back(r.best.value_or(-std::numeric_limits<double>::infinity()));
  InterruptGuard guard;
  Progress progress(evolution.totalGenerations(), done, best);
  if (!speaks) progress.silence();
  search::ExperimentHooks hooks;
  hooks.generation_saved = [&](std::size_t run, double objective) { progress.generationDone(run, objective); };
  hooks.stop_requested = [] { return InterruptGuard::requested(); };
  try {
    evolution.evolve(hooks);
  } catch (const search::WriteError&) {
    progress.finish();
    std::cerr << "evolve: a save failed; every run keeps its last complete generation. Once the disk takes writes "
                 "again, continue with: ubot evolve --resume "
              << evolution.dir() << "\n";
    throw;
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
  ranks.barrier();  // every rank's runs saved
  if (!speaks) return InterruptGuard::requested() ? 128 + InterruptGuard::signal() : 0;
  // The summary of every run, read back from the files all ranks wrote.
  std::unique_ptr<ubot::Evolution> all;
  if (ranks.shared()) {
    ubot::EvolveOptions o = a.options;
    o.resume = evolution.dir();
    all = std::make_unique<ubot::Evolution>(o);
  }
  const ubot::Evolution& whole = all ? *all : evolution;
  if (InterruptGuard::requested()) {
    const int sig = InterruptGuard::signal();
    std::cerr << "evolve: stopped by " << (sig == SIGINT ? "SIGINT" : "SIGTERM")
              << " with every run's last generation saved; continue with: ubot evolve --resume " << whole.dir()
              << "\n";
    printSummary(whole);
    return 128 + sig;
  }
  printSummary(whole);
  return 0;
}

}  // namespace tools
