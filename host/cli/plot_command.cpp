// vnhost plot: learning curves of runs, one per run folder or per label the runs share.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "cli/commands.hpp"
#include "figures/plot.hpp"
#include "outputs/run_files.hpp"

namespace vn::host {
namespace fs = std::filesystem;

namespace {

// A CSV a run writes (episodes.csv, learn.csv, eval_during_training.csv): its header and
// its rows split at commas (none of them quotes a cell).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  static Table read(const fs::path& file) {
    Table t;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> cells;
      std::stringstream split(line);
      for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
      if (t.header.empty())
        t.header = std::move(cells);
      else
        t.rows.push_back(std::move(cells));
    }
    return t;
  }
  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
  // Column `name` by episode: a blank or unreadable cell is NaN (a learn.csv row of an
  // episode that did not learn).
  std::map<std::int64_t, double> by_episode(const std::string& name) const {
    std::map<std::int64_t, double> values;
    const int c = column(name), e = column("episode");
    for (const auto& row : rows) {
      if (c < 0 || e < 0 || static_cast<std::size_t>(std::max(c, e)) >= row.size()) continue;
      double v = NAN;
      try {
        v = row[static_cast<std::size_t>(c)].empty() ? NAN : std::stod(row[static_cast<std::size_t>(c)]);
      } catch (const std::exception&) {
      }
      values[std::stoll(row[static_cast<std::size_t>(e)])] = v;
    }
    return values;
  }
};

// The metric of one run by episode.
struct Metric {
  std::map<std::int64_t, double> values;
  bool held = false;                      // an evaluation's: held from its episode to the next, never smoothed
  std::map<std::int64_t, double> spread;  // eval_return's: the std over each evaluation's episodes
};

// A column of episodes.csv, of learn.csv, or of eval_during_training.csv as eval_<column>
// (eval_success and eval_return name its success_rate and return_mean).
Metric metric_of(const fs::path& run, const std::string& metric) {
  const Table episodes = Table::read(run / "episodes.csv");
  if (metric != "episode" && episodes.column(metric) >= 0) return {episodes.by_episode(metric)};
  const Table learn = Table::read(run / "learn.csv");
  if (metric != "episode" && metric != "step" && learn.column(metric) >= 0) return {learn.by_episode(metric)};
  const Table evals = Table::read(run / "eval_during_training.csv");
  std::string column = metric.starts_with("eval_") ? metric.substr(5) : "";
  if (column == "success") column = "success_rate";
  if (column == "return") column = "return_mean";
  if (!column.empty() && evals.column(column) >= 0 && column != "episode" && column != "step" &&
      column != "world_seed") {
    return {evals.by_episode(column), true,
            column == "return_mean" ? evals.by_episode("return_std") : std::map<std::int64_t, double>{}};
  }
  if (!column.empty() && evals.header.empty()) {
    throw Error(run.string() + " has no eval_during_training.csv: run it with run.eval_every set");
  }
  std::string known;
  for (const auto& c : episodes.header) {
    if (c != "episode" && c != "world_seed") known += (known.empty() ? "" : ", ") + c;
  }
  for (const auto& c : learn.header) {
    if (c != "episode" && c != "step") known += ", " + c;
  }
  known += ", eval_success, eval_return";
  for (const auto& c : evals.header) {
    if (c != "episode" && c != "step" && c != "world_seed" && c != "success_rate" && c != "return_mean") {
      known += ", eval_" + c;
    }
  }
  throw Error("--metric " + shorten(metric) + ": " + run.string() + " has no such column; choose one of " + known);
}

}  // namespace

void plot_command(const PlotCommandOptions& options) {
  if (!options.labels.empty() && options.labels.size() != options.runs.size()) {
    throw Error("--label: " + std::to_string(options.labels.size()) + " labels for " +
                std::to_string(options.runs.size()) + " runs; give one per run, in order");
  }
  const std::vector<std::string> labels = options.labels.empty() ? distinct_labels(options.runs) : options.labels;
  // Runs that share a label are one curve, as the paper's Figures 8-12 draw seeds: their
  // mean, and the band of their spread (--band).
  std::vector<Curve> curves;
  std::map<std::string, std::size_t> curve_of;
  bool evaluation = false;
  for (std::size_t r = 0; r < options.runs.size(); ++r) {
    const fs::path& run = options.runs[r];
    const auto rows = read_episodes(run / "episodes.csv");
    const Metric metric = metric_of(run, options.metric);
    evaluation = metric.held;
    std::vector<double> y, steps, spread;
    std::vector<std::size_t> marks;
    double taken = 0, last = NAN, last_spread = NAN;
    for (const auto& e : rows) {
      steps.push_back(taken += static_cast<double>(e.steps));
      const auto it = metric.values.find(e.episode);
      if (metric.held) {
        // A dot where it was measured, held to the next; eval_return with its std as the band.
        if (it != metric.values.end()) {
          last = it->second;
          marks.push_back(y.size());
        }
        if (const auto s = metric.spread.find(e.episode); s != metric.spread.end()) last_spread = s->second;
        if (!metric.spread.empty()) spread.push_back(last_spread);
        y.push_back(last);
      } else {
        y.push_back(it == metric.values.end() ? NAN : it->second);
      }
    }
    const auto [at, first] = curve_of.try_emplace(labels[r], curves.size());
    if (first) curves.push_back(Curve{labels[r], {}, {}, std::nullopt, std::move(marks), std::move(spread)});
    Curve& curve = curves[at->second];
    // A curve of several runs has the band of their spread, not one evaluation's std.
    if (!first) curve.spread.clear();
    curve.runs.push_back(std::move(y));
    curve.steps.push_back(std::move(steps));
  }
  PlotOptions plot;
  plot.y_label = options.metric == "discounted_return" ? "discounted return" : options.metric;
  plot.title = "learning curves";
  // Evaluations are not smoothed: each is already a mean over its episodes.
  plot.smooth = evaluation ? 1 : options.smooth;
  plot.band = options.band == "std"    ? PlotOptions::Band::std
              : options.band == "none" ? PlotOptions::Band::none
                                       : PlotOptions::Band::min_max;
  if (options.x == "steps") {
    plot.x_step = resample_to_steps(curves, plot.smooth, 500);
    plot.smooth = 1;
    plot.x_label = "environment steps";
  }
  if (std::error_code ec; !options.out.parent_path().empty()) {
    fs::create_directories(options.out.parent_path(), ec);  // as snapshot --out does; a failure is the write's
  }
  write_learning_curves(curves, plot, options.out);
  fmt::print("plot in {}\n", options.out.string());
}

}  // namespace vn::host
