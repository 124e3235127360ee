#pragma once
// ubot evolve: replicate runs of the PSO family on a robot, resumable after a
// crash (ubot/evolution.hpp does the work).
#include <CLI/CLI.hpp>

#include "ubot/evolve_experiment.hpp"
#include "mpi_ranks.hpp"

namespace tools {

struct EvolveArguments {
  ubot::EvolveOptions options;
  CLI::App* command = nullptr;  // to tell which options were given
};

void addEvolveCommand(CLI::App& app, EvolveArguments& a);
// 0 when every run finished, 130 after SIGINT (143 after SIGTERM), with the
// current generation of every run saved.
// Under MPI (ranks.shared()) each rank evolves its share of the runs; rank 0
// alone starts the experiment, prints the progress of its own runs and, once
// every rank is done, the summary of all.
int runEvolve(EvolveArguments& a, const MpiRanks& ranks);

}  // namespace tools
