#pragma once
// The process's place among MPI ranks. Started by mpirun (OpenMPI sets
// OMPI_COMM_WORLD_SIZE) in a build with MPI, MPI is initialised and the ranks
// share the runs of `ubot evolve` and `ubot reproduce`; otherwise the process
// is rank 0 of 1 and MPI is never touched, so a build with MPI runs alone as
// before (docs/cluster.md).
#include <cstddef>

#include "search/experiment.hpp"

namespace tools {

class MpiRanks {
 public:
  // InputError when started by mpirun with several ranks in a build without
  // MPI: each process would write every run's files.
  MpiRanks(int* argc, char*** argv);
  ~MpiRanks();  // MPI_Finalize, if initialised
  MpiRanks(const MpiRanks&) = delete;
  MpiRanks& operator=(const MpiRanks&) = delete;

  std::size_t rank() const { return rank_; }
  std::size_t ranks() const { return ranks_; }
  bool shared() const { return ranks_ > 1; }
  ubot::search::RunShare share() const { return {rank_, ranks_, 0}; }
  void barrier() const;  // every rank waits for the others (no-op alone)
  // Ends every rank with this exit code (MPI_Abort) when shared, so that an
  // error on one rank does not leave the others waiting; else returns code.
  int fail(int code) const;

 private:
  std::size_t rank_ = 0, ranks_ = 1;
  bool initialised_ = false;
};

}  // namespace tools
