#pragma once
// ubot reproduce: every experiment of a grid file, resumable, then the
// paper's claims decided (ubot/reproduction.hpp, docs/reproduction.md).
#include <CLI/CLI.hpp>

#include "ubot/reproduction.hpp"
#include "mpi_ranks.hpp"

namespace tools {

struct ReproduceArguments {
  ubot::ReproduceOptions options;
  bool verdicts_only = false;
};

void addReproduceCommand(CLI::App& app, ReproduceArguments& a);
// 0 when every experiment is complete and the verdicts written; 130 or 143
// after SIGINT or SIGTERM, every run's last generation saved.
// Under MPI each rank evolves its share of the grid's runs; rank 0 alone
// prints, and decides the claims once every rank is done.
int runReproduce(const ReproduceArguments& a, const MpiRanks& ranks);

}  // namespace tools
