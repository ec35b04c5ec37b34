#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <thread>

#include "cli/commands.hpp"
#include "figures/plot.hpp"
#include "outputs/run_files.hpp"
#include "sweep/report.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_runner.hpp"
#include "train/stop_request.hpp"

namespace vn::host {
namespace fs = std::filesystem;

void sweep_command(const SweepOptions& options) {
  const Sweep sweep = plan_sweep(options.file);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = options.jobs > 0 ? options.jobs : cores;
  const int threads = std::max(1, cores / jobs);  // each run's share of the cores (OMP_NUM_THREADS)

  std::vector<const SweepRun*> todo;
  for (const auto& run : sweep.runs) {
    if (!run_finished(run.folder)) todo.push_back(&run);
  }
  bool report = true;
  std::vector<const SweepRun*> failed;
  if (launched_by_mpi()) {
    failed = run_with_mpi(todo, threads, report);
    if (!report) return;  // a worker rank: the dealer reports
  } else {
    write_manifest(sweep);
    fmt::print("sweep {}: {} variant(s) × {} seed(s) = {} runs, {} finished already; {} at a time\n", sweep.name,
               sweep.variants.size(), sweep.seeds.size(), sweep.runs.size(), sweep.runs.size() - todo.size(), jobs);
    if (!sweep.weightless_terms.empty()) {
      fmt::print("ablate: rewards: no variant leaves out {}: weight 0, it adds nothing to the reward\n",
                 fmt::join(sweep.weightless_terms, ", "));
    }
    std::fflush(stdout);
    failed = run_locally(todo, jobs, threads);
    if (const int signal = stop_signal(); signal != 0) {
      fmt::print("sweep stopped by {}: each run stopped at its checkpoint; go on with: vnhost sweep {}\n",
                 signal == SIGINT ? "Ctrl-C (SIGINT)" : "SIGTERM", options.file.string());
      std::fflush(stdout);
      throw Stopped{signal};
    }
  }
  if (report) write_manifest(sweep);
  if (!failed.empty()) {
    std::string which;
    for (const auto* run : failed) which += (which.empty() ? "" : ", ") + run->folder.string() + ".log";
    throw Error(std::to_string(failed.size()) + " run(s) failed; see " + which + " (vnhost sweep again resumes them)");
  }
  fmt::print("report in {}/: {}\n", sweep.folder.string(), fmt::join(write_report(sweep), " "));
}

}  // namespace vn::host
