// ubot coevolve: parses the options, runs ubot::Coevolution, prints progress
// and the best configurations (docs/coevolution.md).
#include "coevolve_command.hpp"

#include <chrono>
#include <csignal>
#include <iomanip>
#include <iostream>

#include "interrupt.hpp"
#include "progress.hpp"

namespace tools {

void addCoevolveCommand(CLI::App& app, CoevolveArguments& a) {
  ubot::CoevolveOptions& o = a.options;
  CLI::App* c = app.add_subcommand(
      "coevolve", "Co-evolve configurations and their controllers: (mu + lambda) over configurations, OB-PSO inside");
  a.command = c;
  c->footer(
      "Writes in DIR: coevolution.json, generation-NNN.csv (every configuration evaluated), generations.csv,\n"
      "best.csv and best-NNN.json (the population, best first: configuration files for ubot sim --robot, draw,\n"
      "view, export; their genes in best.csv), state.json. Every generation is saved: after a crash or Ctrl-C,\n"
      "'ubot coevolve --resume DIR' ends with the files of an uninterrupted run. Details: docs/coevolution.md.\n"
      "Example: ubot coevolve --generations 30 --min-modules 4 --max-modules 12 --seconds 10 --seed 1 --out co-1");
  c->add_option("--generations", o.generations, "Generations of offspring after the initial population")
      ->capture_default_str();
  c->add_option("--population", o.population, "mu: configurations kept (the initial ones drawn at random)")
      ->capture_default_str();
  c->add_option("--offspring", o.offspring, "lambda: children per generation, each one mutation of a parent")
      ->capture_default_str();
  c->add_option("--particles", o.particles, "Inner OB-PSO: swarm size per configuration")->capture_default_str();
  c->add_option("--inner-generations", o.inner_generations, "Inner OB-PSO: generations per configuration")
      ->capture_default_str();
  c->add_option("--min-modules", o.min_modules, "Fewest modules of a configuration")->capture_default_str();
  c->add_option("--max-modules", o.max_modules, "Most modules of a configuration (at most 64)")->capture_default_str();
  c->add_option("--controller", o.controller, "wave (eq. 5, 3 genes) or two-joint-wave (eq. 10, 4 genes)")
      ->capture_default_str();
  c->add_option("--seconds", o.seconds, "Episode length in s (default: the module file's, 10)");
  c->add_option("--seed", o.seed, "Seed")->capture_default_str();
  c->add_option("--module", o.module_file, "Module description file (default: ubot/data/ubot-module.json)");
  c->add_option("--engine", o.engine,
                "The simulator: ubot, or a reference engine built in (mujoco, bullet), slower; replay the results "
                "with ubot sim --engine the same")
      ->capture_default_str();
  c->add_option("--out", o.out, "Directory for the results (created; must not hold a run)");
  c->add_option("--resume", o.resume, "Continue the run in this directory (other options must agree or be left out)");
  c->add_option("--threads", o.threads, "Threads (default: every core); results do not depend on it");
  c->add_option("--time-limit", a.time_limit,
                "Wall-clock seconds: stop after the generation in progress once they have passed, everything "
                "saved (--resume continues); not part of the results");
}

namespace {

std::vector<std::string> givenOptionNames(const CLI::App* command) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : command->get_options())
    if (opt->count() > 0 && !opt->get_lnames().empty()) names.push_back(opt->get_lnames().front());
  return names;
}

void printPopulation(const ubot::Coevolution& co) {
  std::cout << std::fixed << std::setprecision(4);
  std::cout << "coevolve: " << co.generationsDone() << " of " << co.totalGenerations() << " generations, "
            << (co.history().empty() ? 0 : co.history().back().episodes) << " episodes\n";
  for (std::size_t r = 0; r < co.population().size() && r < 5; ++r) {
    const ubot::Candidate& c = co.population()[r];
    std::cout << "  " << r + 1 << ". candidate " << c.id << " (generation " << c.generation << "): "
              << c.genome.modules.size() << " modules, " << ubot::locomotiveJoints(c.genome)
              << " locomotive joints, distance " << c.distance << " m\n";
  }
  std::cout << "wrote " << co.dir() << "\n";
}

}  // namespace

int runCoevolve(CoevolveArguments& a) {
  a.options.given = givenOptionNames(a.command);
  if (a.command->count("--time-limit") > 0 && !(a.time_limit > 0))
    throw ubot::InputError("--time-limit " + std::to_string(a.time_limit) + ": allowed > 0 (wall-clock seconds)");
  ubot::Coevolution co(a.options);
  const ubot::CoevolveOptions& o = co.options();
  std::cerr << "coevolve: " << o.controller << " controller, " << o.min_modules << " .. " << o.max_modules
            << " modules, (" << o.population << " + " << o.offspring << ") x " << o.generations
            << " generations, inner OB-PSO " << o.particles << " particles x " << o.inner_generations
            << " generations, " << o.seconds << " s episodes in " << o.engine << "; " << co.threads() << " threads -> " << co.dir() << "\n";
  if (co.generationsDone() > 0) std::cerr << "coevolve: resuming with " << co.generationsDone() << " generations saved\n";

  const auto start = std::chrono::steady_clock::now();
  const auto overTime = [&] {
    return a.time_limit > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= a.time_limit;
  };
  InterruptGuard guard;
  Progress progress(co.totalGenerations(), co.generationsDone(),
                    {co.history().empty() ? -INFINITY : co.history().back().best.distance}, "coevolve");
  co.evolve([&] { return InterruptGuard::requested() || overTime(); },
            [&](const ubot::CoevolutionGeneration& g) { progress.generationDone(0, g.best.distance); });
  progress.finish();
  if (InterruptGuard::requested() || (!co.done() && overTime())) {
    const int sig = InterruptGuard::signal();
    std::cerr << "coevolve: stopped " << (sig == SIGINT ? "by SIGINT" : sig == SIGTERM ? "by SIGTERM" : "at --time-limit")
              << " with " << co.generationsDone() << " generations saved; continue with: ubot coevolve --resume "
              << co.dir() << "\n";
    printPopulation(co);
    return sig != 0 ? 128 + sig : 0;
  }
  printPopulation(co);
  return 0;
}

}  // namespace tools
