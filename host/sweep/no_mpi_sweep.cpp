// Sweeps without MPI: this vnhost was built without Open MPI. Under mpirun every rank
// would run the whole sweep into the same folders, so that is refused.
#include <cstdlib>
#include <vn/error.hpp>

#include "sweep/sweep_runner.hpp"

namespace vn::host {

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

std::vector<const SweepRun*> run_with_mpi(const std::vector<const SweepRun*>&, int, bool&) {
  throw Error("this vnhost was built without MPI: install libopenmpi-dev and rebuild to spread a sweep over "
              "mpirun's ranks, or run the sweep without mpirun");
}

}  // namespace vn::host
