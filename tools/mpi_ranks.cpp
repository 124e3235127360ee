#include "mpi_ranks.hpp"

#include <cstdlib>
#include <string>

#include "search/input_error.hpp"

#ifdef UBOT_HAVE_MPI
#include <mpi.h>
#endif

namespace tools {
namespace {

// The rank count mpirun announces, before MPI is initialised: 1 when not started by it.
std::size_t announcedRanks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"}) {
    const char* v = std::getenv(name);
    if (v != nullptr && std::atol(v) > 0) return static_cast<std::size_t>(std::atol(v));
  }
  return 1;
}

}  // namespace

MpiRanks::MpiRanks(int* argc, char*** argv) {
  const std::size_t announced = announcedRanks();
  if (announced <= 1) return;
#ifdef UBOT_HAVE_MPI
  // Only the main thread calls MPI (between evolutions), the workers never.
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  rank_ = static_cast<std::size_t>(rank);
  ranks_ = static_cast<std::size_t>(size);
#else
  (void)argc;
  (void)argv;
  throw ubot::InputError("started by mpirun with " + std::to_string(announced) +
                         " ranks, but this ubot was built without MPI (Debian: libopenmpi-dev); "
                         "run it without mpirun or rebuild");
#endif
}

MpiRanks::~MpiRanks() {
#ifdef UBOT_HAVE_MPI
  if (initialised_) MPI_Finalize();
#endif
}

void MpiRanks::barrier() const {
#ifdef UBOT_HAVE_MPI
  if (initialised_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

int MpiRanks::fail(int code) const {
#ifdef UBOT_HAVE_MPI
  if (initialised_ && ranks_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  return code;
}

}  // namespace tools
