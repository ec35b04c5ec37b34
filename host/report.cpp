#include "report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include "plot.hpp"
#include "run_files.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

double mean_of(const std::vector<double>& x) {
  return x.empty() ? NAN : std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sample_std(const std::vector<double>& x) {
  if (x.size() < 2) return 0;
  const double m = mean_of(x);
  double squares = 0;
  for (double v : x) squares += (v - m) * (v - m);
  return std::sqrt(squares / static_cast<double>(x.size() - 1));
}

std::vector<EpisodeResult> episodes_of(const SweepRun& run) {
  const fs::path csv = run.folder / "episodes.csv";
  return fs::exists(csv) ? read_episodes(csv) : std::vector<EpisodeResult>{};
}

// A legend label: each key=value part keeps only the key's last segment
// (exploration.noise_sigma=0.1 -> noise_sigma=0.1), so labels stay short.
std::string label_of(const std::string& variant) {
  std::string label;
  std::size_t start = 0;
  while (start <= variant.size()) {
    std::size_t end = variant.find(',', start);
    if (end == std::string::npos) end = variant.size();
    std::string part = variant.substr(start, end - start);
    const auto equals = part.find('=');
    const auto dot = part.rfind('.', equals);
    if (equals != std::string::npos && dot != std::string::npos) part = part.substr(dot + 1);
    label += (label.empty() ? "" : ",") + part;
    start = end + 1;
  }
  return label;
}

}  // namespace

std::vector<VariantSummary> summarize_sweep(const Sweep& sweep) {
  std::vector<VariantSummary> summaries;
  for (const auto& variant : sweep.variants) {
    VariantSummary s{variant};
    std::vector<double> finals, successes, collisions, times;
    for (const auto& run : sweep.runs) {
      if (run.variant != variant) continue;
      const auto rows = episodes_of(run);
      if (rows.empty()) continue;
      const auto k = std::min<std::size_t>(rows.size(), static_cast<std::size_t>(sweep.report.last_episodes));
      double discounted = 0, success = 0, collided = 0;
      for (auto it = rows.end() - static_cast<std::ptrdiff_t>(k); it != rows.end(); ++it) {
        discounted += it->discounted_return;
        success += it->success;
        collided += it->collided;
      }
      finals.push_back(discounted / static_cast<double>(k));
      successes.push_back(success / static_cast<double>(k));
      collisions.push_back(collided / static_cast<double>(k));
      times.push_back(rows.back().wall_time_s);
    }
    s.seeds = static_cast<int>(finals.size());
    s.final_mean = mean_of(finals);
    s.final_std = sample_std(finals);
    s.success_rate = mean_of(successes);
    s.collision_rate = mean_of(collisions);
    s.wall_time_s = mean_of(times);
    summaries.push_back(s);
  }
  return summaries;
}

void write_report(const Sweep& sweep) {
  const auto summaries = summarize_sweep(sweep);
  const auto k = sweep.report.last_episodes;
  {
    std::ostringstream csv;
    csv << "variant,seeds,final_discounted_return_mean,final_discounted_return_std,success_rate,collision_rate,"
           "wall_time_s\n";
    for (const auto& s : summaries) {
      // Variant names hold commas: quoted, as CSV readers expect.
      csv << fmt::format("\"{}\",{},{:.9g},{:.9g},{:.6g},{:.6g},{:.3f}\n", s.variant, s.seeds, s.final_mean,
                         s.final_std, s.success_rate, s.collision_rate, s.wall_time_s);
    }
    write_atomically(sweep.folder / "summary.csv", csv.str());
  }
  {
    std::ostringstream md;
    md << "# Sweep " << sweep.name << "\n\n"
       << "Final performance: the mean discounted return over each run's last " << k
       << " episodes, mean ± std across seeds; success and collision rates over the same episodes.\n\n"
       << "| variant | seeds | discounted return | success | collisions | wall time (s) |\n"
       << "|---|---|---|---|---|---|\n";
    for (const auto& s : summaries) {
      md << fmt::format("| {} | {} | {:.2f} ± {:.2f} | {:.0f}% | {:.0f}% | {:.1f} |\n", s.variant, s.seeds, s.final_mean,
                        s.final_std, 100 * s.success_rate, 100 * s.collision_rate, s.wall_time_s);
    }
    write_atomically(sweep.folder / "summary.md", md.str());
  }
  std::vector<Curve> curves;
  for (const auto& variant : sweep.variants) {
    Curve curve{label_of(variant), {}};
    for (const auto& run : sweep.runs) {
      if (run.variant != variant) continue;
      std::vector<double> y;
      for (const auto& e : episodes_of(run)) y.push_back(e.discounted_return);
      if (!y.empty()) curve.runs.push_back(std::move(y));
    }
    if (!curve.runs.empty()) curves.push_back(std::move(curve));
  }
  PlotOptions options;
  options.title = "sweep " + sweep.name + ": mean across " + std::to_string(sweep.seeds.size()) + " seed(s)";
  options.smooth = static_cast<int>(sweep.report.smooth);
  options.band = sweep.report.band == "std"    ? PlotOptions::Band::std
                 : sweep.report.band == "none" ? PlotOptions::Band::none
                                               : PlotOptions::Band::min_max;
  write_learning_curves(curves, options, sweep.folder / "learning_curves.png");
}

}  // namespace vn::host
