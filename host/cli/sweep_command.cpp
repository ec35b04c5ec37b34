#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <thread>

#include "cli/commands.hpp"
#include "figures/plot.hpp"
#include "outputs/run_files.hpp"
#include "sweep/report.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_runner.hpp"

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
    std::fflush(stdout);
    failed = run_locally(todo, jobs, threads);
  }
  if (report) write_manifest(sweep);
  if (!failed.empty()) {
    std::string which;
    for (const auto* run : failed) which += (which.empty() ? "" : ", ") + run->folder.string() + ".log";
    throw Error(std::to_string(failed.size()) + " run(s) failed; see " + which +
                " (vnhost sweep again resumes them)");
  }
  write_report(sweep);
  fmt::print("report in {}/: summary.csv summary.md learning_curves.png\n", sweep.folder.string());
}

void report_command(const fs::path& folder, const std::string& x) {
  Sweep sweep = read_manifest(folder);
  if (!x.empty()) sweep.report.x = x;
  write_report(sweep);
  fmt::print("report in {}/: summary.csv summary.md learning_curves.png\n", folder.string());
}

void plot_command(const PlotCommandOptions& options) {
  std::vector<Curve> curves;
  for (const auto& run : options.runs) {
    const auto rows = read_episodes(run / "episodes.csv");
    Curve curve{run.filename().string() == "" ? run.parent_path().filename().string() : run.filename().string(), {}, {}};
    std::vector<double> y, steps;
    double taken = 0;
    // The evaluations during training hold from their episode until the next one.
    const bool during_training = options.metric == "eval_success" || options.metric == "eval_return";
    std::vector<EvalPoint> evals;
    if (during_training) {
      if (!fs::exists(run / "eval_during_training.csv")) {
        throw Error(run.string() + " has no eval_during_training.csv: run it with run.eval_every set");
      }
      evals = read_evals_during_training(run / "eval_during_training.csv");
    }
    std::size_t next_eval = 0;
    double held = NAN;
    for (const auto& e : rows) {
      steps.push_back(taken += static_cast<double>(e.steps));
      while (next_eval < evals.size() && evals[next_eval].episode <= e.episode) {
        held = options.metric == "eval_success" ? evals[next_eval].success_rate : evals[next_eval].return_mean;
        ++next_eval;
      }
      if (during_training) y.push_back(held);
      else if (options.metric == "discounted_return") y.push_back(e.discounted_return);
      else if (options.metric == "return") y.push_back(e.total_return);
      else if (options.metric == "success") y.push_back(e.success);
      else if (options.metric == "collided") y.push_back(e.collided);
      else if (options.metric == "steps") y.push_back(static_cast<double>(e.steps));
      else {
        throw Error("--metric " + options.metric +
                    ": choose discounted_return, return, success, collided, steps, eval_success or eval_return");
      }
    }
    curve.runs.push_back(std::move(y));
    curve.steps.push_back(std::move(steps));
    curves.push_back(std::move(curve));
  }
  PlotOptions plot;
  plot.y_label = options.metric == "discounted_return" ? "discounted return" : options.metric;
  plot.title = "learning curves";
  // Evaluations are not smoothed: each is already a mean over its episodes.
  plot.smooth = options.metric.starts_with("eval_") ? 1 : options.smooth;
  plot.band = PlotOptions::Band::none;
  if (options.x == "steps") {
    plot.x_step = resample_to_steps(curves, plot.smooth, 500);
    plot.smooth = 1;
    plot.x_label = "environment steps";
  }
  write_learning_curves(curves, plot, options.out);
  fmt::print("plot in {}\n", options.out.string());
}

}  // namespace vn::host
