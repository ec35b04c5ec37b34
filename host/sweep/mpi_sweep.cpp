// Sweeps over the ranks of an MPI job: rank 0 deals, one run at a time, to whichever rank
// reports free, since runs differ in length; every other rank runs what it is dealt as a
// child process and writes only that run's folder.
#include <mpi.h>

#include <cstdlib>

#include "sweep/sweep_runner.hpp"
#include "train/stop_request.hpp"

namespace vn::host {
namespace {

constexpr int kTagReady = 1, kTagRun = 2;
constexpr int kStop = -1;

struct MpiSession {
  MpiSession() { MPI_Init(nullptr, nullptr); }
  ~MpiSession() { MPI_Finalize(); }
};

}  // namespace

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

std::vector<const SweepRun*> run_with_mpi(const std::vector<const SweepRun*>& todo, int threads, bool& is_dealer) {
  MpiSession session;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  is_dealer = rank == 0;
  std::vector<const SweepRun*> failed;
  if (size == 1) return run_locally(todo, 1, threads);

  if (rank == 0) {
    // A worker's message is its last run's result: [index, exit code], index -1 at first.
    int next = 0, stopped = 0;
    SweepProgress progress(todo.size());
    while (stopped < size - 1) {
      int result[2];
      MPI_Status status;
      MPI_Recv(result, 2, MPI_INT, MPI_ANY_SOURCE, kTagReady, MPI_COMM_WORLD, &status);
      if (result[0] >= 0 && progress.ended(result[1])) failed.push_back(todo[static_cast<std::size_t>(result[0])]);
      int deal = next < static_cast<int>(todo.size()) ? next++ : kStop;
      if (deal == kStop) ++stopped;
      MPI_Send(&deal, 1, MPI_INT, status.MPI_SOURCE, kTagRun, MPI_COMM_WORLD);
    }
    return failed;
  }
  // A stop signal goes on to the run (run_child), and no new run is asked for after it.
  watch_for_stop_signals(true);
  int result[2] = {-1, 0};
  for (;;) {
    MPI_Send(result, 2, MPI_INT, 0, kTagReady, MPI_COMM_WORLD);
    int deal = kStop;
    MPI_Recv(&deal, 1, MPI_INT, 0, kTagRun, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (deal == kStop) return failed;
    result[0] = deal;
    result[1] = run_child(*todo[static_cast<std::size_t>(deal)], threads);
    if (stop_signal() != 0) return failed;
  }
}

}  // namespace vn::host
