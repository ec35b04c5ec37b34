// Running a sweep's runs: each as a child `vnhost run ... --resume` process, at most `jobs`
// at once here, or dealt out to the ranks of an MPI job (mpi_sweep.cpp).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "sweep/sweep.hpp"

namespace vn::host {

// The program a sweep starts its runs with, from the path of the running one (Boost.DLL's
// program_location): that path, also after the file was replaced while the sweep ran.
std::string vnhost_program(std::string running);

// Runs one run to its end as a child process in a process group of its own, its console
// output in <run folder>.log; a stop signal (watch_for_stop_signals) is passed on to it.
// Returns the child's exit code.
int run_child(const SweepRun& run, int threads);

// The line a sweep prints as each of its runs ends: "sweep: 3/12 runs done (1 failed), ETA
// 840 s", the ETA from the pace of the runs ended so far; a run stopped at its checkpoint
// by the sweep's stop signal is counted apart, and not as failed: it exits with 128 + the
// signal once its checkpoint is on disk, as asked.
class SweepProgress {
 public:
  explicit SweepProgress(std::size_t runs);
  // Counts a run that ended with `exit_code` and prints the line; true if the run failed.
  // `stop_signal`: the one the sweep passed on to its runs, 0 if none (and then an ETA).
  bool ended(int exit_code, int stop_signal = 0);

 private:
  std::size_t runs_, ended_ = 0, failed_ = 0, stopped_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// Runs `todo` with at most `jobs` children at once; returns the runs that failed.
std::vector<const SweepRun*> run_locally(const std::vector<const SweepRun*>& todo, int jobs, int threads);

// True when this process was started by mpirun (and vnhost was built with MPI).
bool launched_by_mpi();

// Rank 0 deals the runs one at a time to whichever rank is free and returns the failed
// ones; other ranks run what they are dealt and return empty. `is_dealer` says which.
std::vector<const SweepRun*> run_with_mpi(const std::vector<const SweepRun*>& todo, int threads, bool& is_dealer);

}  // namespace vn::host
