// vnhost plot: learning curves of runs, one per run folder.
#include <fmt/format.h>

#include <cmath>

#include "cli/commands.hpp"
#include "figures/plot.hpp"
#include "outputs/run_files.hpp"

namespace vn::host {
namespace fs = std::filesystem;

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
