// ubot reproduce: the experiments of a grid as one pool of runs, then the verdicts.
#include "reproduce_command.hpp"

#include <csignal>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

#include "interrupt.hpp"
#include "progress.hpp"
#include "search/file_io.hpp"
#include "ubot/reproduction_verdicts.hpp"

namespace tools {

void addReproduceCommand(CLI::App& app, ReproduceArguments& a) {
  ubot::ReproduceOptions& o = a.options;
  CLI::App* c = app.add_subcommand("reproduce", "Run a grid of experiments (the paper's study) and decide its claims");
  c->footer(
      "Runs every experiment of GRID in DIR/NAME (resumable: run the same command again after a crash or Ctrl-C;\n"
      "finished experiments are skipped), all runs of all experiments sharing the threads, then writes\n"
      "DIR/verdicts.md, DIR/verdicts.csv and DIR/experiments.csv. Grid format: docs/grid-file.md; verdict rules:\n"
      "docs/reproduction.md.\n"
      "Example: ubot reproduce ubot/data/grids/paper.json --runs 10 --generations 100 --out paper-10x100");
  c->add_option("grid", o.grid, "Grid file (e.g. ubot/data/grids/paper.json)")->required();
  c->add_option("--out", o.out, "Directory of the study (created; a folder per experiment)")->required();
  c->add_option("--runs", o.scale.runs, "Replicate runs of every experiment (default: the grid's)")
      ->check(CLI::Range(1L, 1000L));
  c->add_option("--generations", o.scale.generations, "Generations per run (default: the grid's)")
      ->check(CLI::Range(1L, 1000000L));
  c->add_option("--particles", o.scale.particles, "Swarm size (default: the grid's)")
      ->check(CLI::Range(1L, static_cast<long>(ubot::search::kMaxParticles)));
  c->add_option("--threads", o.threads, "Threads (default: every core); results do not depend on it")
      ->check(CLI::Range(1, 1024));
  c->add_option("--pool-runs", o.pool_runs,
                "Runs of one experiment evaluated as one batch, in lockstep (default: the fewest whose swarms "
                "fill whole SIMD blocks, up to 8); results do not depend on it")
      ->check(CLI::Range(1, 1000));
  c->add_option("--only", o.only,
                "Run only the experiments whose names match these shell patterns (e.g. 'fig7-worm8-wave-*'); "
                "claims that need others are left out");
  c->add_flag("--verdicts-only", a.verdicts_only,
              "Evolve nothing: decide the claims on the complete runs already in DIR");
}

int runReproduce(const ReproduceArguments& a, const MpiRanks& ranks) {
  // Rank 0 opens the grid first (and starts what is not begun), the others
  // after it, each with its share of the grid's runs.
  ubot::ReproduceOptions options = a.options;
  options.share = ranks.share();
  std::unique_ptr<ubot::Reproduction> opened;
  if (ranks.rank() == 0) opened = std::make_unique<ubot::Reproduction>(options);
  ranks.barrier();
  if (ranks.rank() != 0) opened = std::make_unique<ubot::Reproduction>(options);
  ubot::Reproduction& study = *opened;
  const bool speaks = ranks.rank() == 0;  // the other ranks print nothing but errors
  const std::size_t n = study.experimentCount();
  std::size_t started = 0, done = study.experimentsDone();
  for (std::size_t i = 0; i < n; ++i) started += study.experiment(i).generationsDone() == 0 ? 1 : 0;
  if (speaks) {
    std::cerr << "reproduce: " << n << " experiments (" << done << " complete, " << n - done - started
              << " part-way, " << started << " not begun), " << study.totalGenerations() << " run-generations; "
              << study.threads() << " threads";
    if (study.poolRuns() > 1) std::cerr << ", " << study.poolRuns() << " runs per batch";
    if (ranks.shared()) std::cerr << " on each of " << ranks.ranks() << " ranks (counts and progress: rank 0's runs)";
    std::cerr << " -> " << study.dir() << "\n";
  }

  if (!a.verdicts_only && done < n) {
    std::vector<std::size_t> offset;  // of each experiment's runs in one list
    std::vector<double> best;
    for (std::size_t i = 0; i < n; ++i) {
      offset.push_back(best.size());
      for (const auto& r : study.experiment(i).outcomes())
        best.push_back(r.best.value_or(-std::numeric_limits<double>::infinity()));
    }
    InterruptGuard guard;
    Progress progress(study.totalGenerations(), study.generationsDone(), best, "reproduce");
    if (!speaks) progress.silence();
    progress.note(std::to_string(done) + "/" + std::to_string(n) + " experiments complete");
    std::vector<std::size_t> left(n);
    std::vector<double> cost;  // robot-steps of a generation, per run
    double cost_left = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const ubot::Experiment& x = study.experiment(i).experiment();
      left[i] = study.experiment(i).totalGenerations() - study.experiment(i).generationsDone();
      const double c = static_cast<double>(x.options.particles) * x.oracle->robot().modules * x.options.seconds;
      cost.insert(cost.end(), x.plan.runs, c);
      cost_left += c * static_cast<double>(left[i]);
    }
    progress.weigh(cost, cost_left);
    std::mutex m;
    ubot::search::PoolHooks hooks;
    hooks.generation_saved = [&](std::size_t e, std::size_t r, double objective) {
      {
        const std::lock_guard<std::mutex> lock(m);
        if (--left[e] == 0) progress.note(std::to_string(++done) + "/" + std::to_string(n) + " experiments complete");
      }
      progress.generationDone(offset[e] + r, objective);
    };
    hooks.stop_requested = [] { return InterruptGuard::requested(); };
    try {
      study.evolve(hooks);
    } catch (...) {
      progress.finish();
      if (speaks)
        std::cerr << "reproduce: stopped; every run keeps its last complete generation. Continue with the same "
                     "command.\n";
      throw;
    }
    progress.finish();
  }
  ranks.barrier();  // every rank's runs saved, whether it had any left or not
  if (InterruptGuard::requested()) {
    const int sig = InterruptGuard::signal();
    if (speaks)
      std::cerr << "reproduce: stopped by " << (sig == SIGINT ? "SIGINT" : "SIGTERM")
                << " with every run's last generation saved; run the same command again to continue\n";
    return 128 + sig;
  }
  if (!speaks) return 0;  // rank 0 decides, from the files every rank wrote
  std::cerr << "reproduce: deciding the claims (re-simulating the gaits the pattern claims need)\n";
  const ubot::VerdictReport report = ubot::decideClaims(study.grid(), study.dir());
  ubot::writeVerdicts(report);
  std::map<ubot::search::Verdict, int> tally;
  for (const ubot::ClaimResult& c : report.claims) ++tally[c.decision.verdict];
  for (const ubot::ClaimResult& c : report.claims)
    std::cout << c.claim.id << ": " << ubot::search::to_string(c.decision.verdict) << " (" << c.decision.reason << ")\n";
  std::cout << tally[ubot::search::Verdict::reproduced] << " reproduced, "
            << tally[ubot::search::Verdict::not_reproduced] << " not reproduced, "
            << tally[ubot::search::Verdict::inconclusive] << " inconclusive\nwrote " << study.dir()
            << "/verdicts.md, verdicts.csv, experiments.csv\n";
  return 0;
}

}  // namespace tools
