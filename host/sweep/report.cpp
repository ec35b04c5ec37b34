#include "sweep/report.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "figures/plot.hpp"
#include "files/file_writes.hpp"
#include "outputs/run_files.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

std::vector<EpisodeResult> episodes_of(const SweepRun& run) {
  const fs::path csv = run.folder / "episodes.csv";
  return fs::exists(csv) ? read_episodes(csv) : std::vector<EpisodeResult>{};
}

// What a report reads of a run's summary.json: its eval success and what made it.
void read_summary(const SweepRun& run, RunFigures& f) {
  f.eval_success = NAN;
  f.eval_return = NAN;
  f.made_by = "not known: the run has not finished, or an older vnhost wrote its summary.json";
  const fs::path summary = run.folder / "summary.json";
  if (!fs::exists(summary)) return;
  try {
    const YAML::Node json = YAML::LoadFile(summary.string());  // JSON is YAML
    const YAML::Node eval = json["eval_success_rate"];
    if (eval && !eval.IsNull()) f.eval_success = eval.as<double>();
    if (const YAML::Node r = json["eval_return_mean"]; r && !r.IsNull()) f.eval_return = r.as<double>();
    if (const YAML::Node signals = json["env_signals"]; signals && signals.IsSequence()) {
      f.outcomes = false;
      for (const auto& name : signals)
        f.outcomes = f.outcomes || name.Scalar() == "reached" || name.Scalar() == "collided";
    }
    if (const YAML::Node p = json["provenance"]; p && p.IsMap()) {
      f.made_by =
          fmt::format("vnhost {} (source {})", p["vnhost"].as<std::string>(), p["source_commit"].as<std::string>());
      for (const auto& b : p["plugins"]) {
        f.made_by += fmt::format("; {} {} {} {}", b["role"].as<std::string>(), b["name"].as<std::string>(),
                                 b["version"].as<std::string>(), b["xxh3"].as<std::string>().substr(0, 8));
      }
    }
  } catch (const YAML::Exception&) {
    // A summary being written, or damaged: the run has no eval figure yet.
  }
}

RunFigures figures_of(const SweepRun& run, const std::vector<EpisodeResult>& rows, const ReportSettings& report) {
  RunFigures f;
  const auto k = std::min<std::size_t>(rows.size(), static_cast<std::size_t>(report.last_episodes));
  for (auto it = rows.end() - static_cast<std::ptrdiff_t>(k); it != rows.end(); ++it) {
    f.final_return += it->discounted_return;
    f.success += it->success;
    f.collision += it->collided;
  }
  f.final_return /= static_cast<double>(k);
  f.success /= static_cast<double>(k);
  f.collision /= static_cast<double>(k);
  read_summary(run, f);
  // A window of `smooth` episodes, as the learning curves are smoothed; the first full one
  // counts from its last episode. Only episodes once ε has come to its final value count:
  // while a schedule (or a guide, exploration.guide) still flies most episodes, their
  // successes are the exploration's, not the policy's.
  const auto window = static_cast<std::size_t>(report.smooth);
  f.episodes_to_half = NAN;
  std::size_t first = rows.size() - 1;
  while (first > 0 && rows[first - 1].epsilon == rows.back().epsilon) --first;
  double in_window = 0;
  for (std::size_t i = first; i < rows.size(); ++i) {
    in_window += rows[i].success;
    if (i >= first + window) in_window -= rows[i - window].success;
    if (i + 1 >= first + window && in_window >= 0.5 * static_cast<double>(window)) {
      f.episodes_to_half = static_cast<double>(rows[i].episode);
      break;
    }
  }
  f.wall_time_s = rows.back().wall_time_s;
  return f;
}

std::vector<double> column(const std::vector<RunFigures>& runs, double RunFigures::*figure) {
  std::vector<double> x;
  for (const RunFigures& r : runs) x.push_back(r.*figure);
  return x;
}

// Whether `part` (key=value) is one of the comma-separated parts of `variant`; where.
std::size_t find_part(const std::string& variant, const std::string& part) {
  for (std::size_t at = variant.find(part); at != std::string::npos; at = variant.find(part, at + 1)) {
    const bool starts = at == 0 || variant[at - 1] == ',';
    const std::size_t end = at + part.size();
    if (starts && (end == variant.size() || variant[end] == ',')) return at;
  }
  return std::string::npos;
}

// The variant name without the part at `at` of length `size`: what the pair shares.
std::string without_part(const std::string& variant, std::size_t at, std::size_t size) {
  std::string rest = variant;
  rest.erase(at, size);
  if (at < rest.size() && rest[at] == ',')
    rest.erase(at, 1);
  else if (at > 0 && at == rest.size())
    rest.erase(at - 1, 1);
  return rest.empty() ? "-" : rest;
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

// NaN reads as empty in the CSV files, and as a dash in the tables.
std::string csv_number(double x, const char* format = "{:.9g}") {
  return std::isfinite(x) ? fmt::format(fmt::runtime(format), x) : "";
}

// "mean ± ci95" with the unit after each number; a dash without a value.
std::string md_estimate(const Estimate& e, double scale, const char* format, const char* unit = "") {
  if (e.n == 0) return "–";
  const std::string mean = fmt::format(fmt::runtime(format), scale * e.mean) + unit;
  return std::isfinite(e.ci95) ? mean + " ± " + fmt::format(fmt::runtime(format), scale * e.ci95) + unit : mean;
}

void write_summary_csv(const fs::path& file, const std::vector<VariantSummary>& summaries) {
  std::ostringstream csv;
  csv << "variant,seeds,unfinished,final_discounted_return_mean,final_discounted_return_std,final_discounted_return_"
         "ci95,"
         "success_rate,success_rate_ci95,collision_rate,eval_success_rate,eval_success_rate_ci95,"
         "episodes_to_50pct_success,episodes_to_50pct_success_ci95,reached_50pct_success,eval_return_mean,"
         "eval_return_ci95,wall_time_s\n";
  for (const auto& s : summaries) {
    // Success and collisions are empty where the env publishes neither (pendulum): 0% would
    // read as a failure.
    const auto outcome = [&](double x) { return s.outcomes ? csv_number(x, "{:.6g}") : std::string(); };
    // Variant names hold commas: quoted, as CSV readers expect.
    csv << fmt::format("\"{}\",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.variant, s.seeds, s.unfinished,
                       csv_number(s.final_return.mean), csv_number(s.final_return.std), csv_number(s.final_return.ci95),
                       outcome(s.success.mean), outcome(s.success.ci95), outcome(s.collision.mean),
                       outcome(s.eval_success.mean), outcome(s.eval_success.ci95), outcome(s.episodes_to_half.mean),
                       outcome(s.episodes_to_half.ci95), s.outcomes ? std::to_string(s.episodes_to_half.n) : "",
                       csv_number(s.eval_return.mean), csv_number(s.eval_return.ci95),
                       csv_number(s.wall_time_s.mean, "{:.3f}"));
  }
  write_atomically(file, csv.str());
}

struct NamedDifference {
  const char* metric;
  const Difference PairComparison::*difference;
};

constexpr NamedDifference kCompared[] = {{"final_discounted_return", &PairComparison::final_return},
                                         {"success_rate", &PairComparison::success},
                                         {"eval_success_rate", &PairComparison::eval_success},
                                         {"episodes_to_50pct_success", &PairComparison::episodes_to_half}};

void write_comparisons_csv(const fs::path& file, const std::vector<PairComparison>& pairs) {
  std::ostringstream csv;
  csv << "key,a,b,with,metric,difference,ci95_low,ci95_high,welch_t,welch_df,p_value\n";
  for (const auto& c : pairs) {
    for (const auto& [metric, member] : kCompared) {
      const Difference& d = c.*member;
      csv << fmt::format("{},{},{},\"{}\",{},{},{},{},{},{},{}\n", c.key, c.a, c.b, c.with, metric, csv_number(d.diff),
                         csv_number(d.ci_low), csv_number(d.ci_high), csv_number(d.t, "{:.6g}"),
                         csv_number(d.df, "{:.6g}"), csv_number(d.p, "{:.4g}"));
    }
  }
  write_atomically(file, csv.str());
}

void write_summary_md(const Sweep& sweep, const std::vector<VariantSummary>& summaries,
                      const std::vector<PairComparison>& pairs) {
  std::ostringstream md;
  md << "# Sweep " << sweep.name << "\n\n"
     << "Per variant, mean ± the half-width of the 95% confidence interval (Student's t) across seeds: the "
        "discounted return (Eq. 1) and the success and collision rates over each run's last "
     << sweep.report.last_episodes
     << " training episodes; eval success and eval return, the deterministic policy's after training; the first "
        "episode at which "
        "the success rate over "
     << sweep.report.smooth
     << " episodes reaches 50% (over the seeds that reach it: n of them). Only finished runs count (those with a "
        "summary.json); runs part-way are counted under unfinished and drawn in the learning curves.\n\n"
     << "Success and collisions are shown where an env publishes them (its `reached` and `collided` signals).\n\n";
  // The outcome columns only where some variant's env has outcomes (a drone world, not pendulum).
  const bool outcomes = std::any_of(summaries.begin(), summaries.end(), [](const auto& s) { return s.outcomes; });
  md << "| variant | seeds | unfinished | discounted return | "
     << (outcomes ? "success | collisions | eval success | episodes to 50% | " : "")
     << "eval return | wall time (s) |\n"
     << (outcomes ? "|---|---|---|---|---|---|---|---|---|---|\n" : "|---|---|---|---|---|---|\n");
  for (const auto& s : summaries) {
    md << fmt::format("| {} | {} | {} | {} | ", s.variant, s.seeds, s.unfinished,
                      md_estimate(s.final_return, 1, "{:.2f}"));
    if (outcomes) {
      md << (s.outcomes ? fmt::format("{} | {} | {} | {} (n={}) | ", md_estimate(s.success, 100, "{:.0f}", "%"),
                                      md_estimate(s.collision, 100, "{:.0f}", "%"),
                                      md_estimate(s.eval_success, 100, "{:.0f}", "%"),
                                      md_estimate(s.episodes_to_half, 1, "{:.0f}"), s.episodes_to_half.n)
                        : "– | – | – | – | ");
    }
    md << fmt::format("{} | {} |\n", md_estimate(s.eval_return, 1, "{:.2f}"),
                      s.seeds > 0 ? fmt::format("{:.1f}", s.wall_time_s.mean) : "–");
  }
  if (!pairs.empty()) {
    md << "\n## Compared\n\nEach pair differs in one key; the difference is a − b across seeds, with its 95% "
          "confidence interval and the two-sided p-value of Welch's t-test.\n\n"
       << "| a − b | with | eval success | success | discounted return | episodes to 50% "
          "|\n|---|---|---|---|---|---|\n";
    const auto cell = [](const Difference& d, double scale, const char* format) {
      if (!std::isfinite(d.diff)) return std::string("–");
      std::string out = fmt::format(fmt::runtime(format), scale * d.diff);
      if (std::isfinite(d.p)) {
        out += fmt::format(" [{}, {}] p={:.2g}", fmt::format(fmt::runtime(format), scale * d.ci_low),
                           fmt::format(fmt::runtime(format), scale * d.ci_high), d.p);
      }
      return out;
    };
    for (const auto& c : pairs) {
      md << fmt::format("| {}={} − {} | {} | {} | {} | {} | {} |\n", c.key, c.a, c.b, c.with,
                        cell(c.eval_success, 100, "{:.0f}"), cell(c.success, 100, "{:.0f}"),
                        cell(c.final_return, 1, "{:.1f}"), cell(c.episodes_to_half, 1, "{:.0f}"));
    }
  }
  md << "\n## Made by\n\nThe vnhost and the plugin builds (name, version, the first digits of the file's XXH3 "
        "hash) of each variant's runs, from their summary.json.\n\n";
  for (const auto& s : summaries) {
    if (s.builds.size() == 1) md << "- " << s.variant << ": " << s.builds[0] << "\n";
    if (s.builds.size() < 2) continue;
    md << "- " << s.variant << ": **its runs were made by " << s.builds.size() << " different builds**, so their "
       << "spread is not only the seeds':\n";
    for (const auto& b : s.builds) md << "  - " << b << "\n";
  }
  write_atomically(sweep.folder / "summary.md", md.str());
}

PlotOptions plot_options(const ReportSettings& report) {
  PlotOptions options;
  options.smooth = static_cast<int>(report.smooth);
  options.band = report.band == "std"    ? PlotOptions::Band::std
                 : report.band == "none" ? PlotOptions::Band::none
                                         : PlotOptions::Band::min_max;
  return options;
}

// One curve per variant: a y per episode of each of its runs (seeds).
template <class Y>
Curve curve_of(const Sweep& sweep, const std::string& variant, const std::string& label, Y EpisodeResult::*y) {
  // The variant's place in the sweep: its colour in every figure of the report.
  const auto place = std::ranges::find(sweep.variants, variant) - sweep.variants.begin();
  Curve curve{label, {}, {}, static_cast<std::size_t>(place)};
  for (const auto& run : sweep.runs) {
    if (run.variant != variant) continue;
    std::vector<double> values, steps;
    double taken = 0;
    for (const auto& e : episodes_of(run)) {
      values.push_back(static_cast<double>(e.*y));
      steps.push_back(taken += static_cast<double>(e.steps));
    }
    if (values.empty()) continue;
    curve.runs.push_back(std::move(values));
    curve.steps.push_back(std::move(steps));
  }
  return curve;
}

// With report.x steps, the curves read at equal environment steps (about 500 points).
void put_on_axis(std::vector<Curve>& curves, const ReportSettings& report, PlotOptions& options) {
  if (report.x != "steps") return;
  options.x_step = resample_to_steps(curves, options.smooth, 500);
  options.smooth = 1;
  options.x_label = "environment steps";
}

// A grid of panels, four wide, each of its curves mean and band over seeds, into `file`;
// `width` a panel (its legend takes up to a quarter).
void write_panels(const Sweep& sweep, std::vector<Panel> panels, bool success, const fs::path& file, int width = 560) {
  if (panels.empty()) return;
  PlotOptions options = plot_options(sweep.report);
  if (sweep.report.x == "steps") {
    // One step grid for every panel: the shortest run of all sets it.
    std::vector<Curve> all;
    for (Panel& p : panels) all.insert(all.end(), p.curves.begin(), p.curves.end());
    put_on_axis(all, sweep.report, options);
    std::size_t next = 0;
    for (Panel& p : panels) {
      for (Curve& c : p.curves) c = all[next++];
    }
  }
  options.y_label = success ? "success rate" : "discounted return";
  options.width = width;
  options.height = 360;
  write_learning_curve_panels(panels, options, std::min<int>(4, static_cast<int>(panels.size())), file);
}

Curve metric_curve(const Sweep& sweep, const std::string& variant, const std::string& label, bool success) {
  return success ? curve_of(sweep, variant, label, &EpisodeResult::success)
                 : curve_of(sweep, variant, label, &EpisodeResult::discounted_return);
}

// The paper's layout (Figures 8, 11 and 12): per compared key, one panel per pair with the
// two values' curves, mean and band over seeds; once for the discounted return (the
// paper's metric) and once for the success rate.
void write_compared_figures(const Sweep& sweep, const std::vector<PairComparison>& pairs) {
  for (const ComparePair& c : sweep.compare) {
    for (const bool success : {false, true}) {
      std::vector<Panel> panels;
      for (const PairComparison& p : pairs) {
        if (p.key != c.key || p.a != c.a || p.b != c.b) continue;
        // Titled by what the rest of the variant is, or by the pair itself when nothing else varies.
        Panel panel{p.with == "-" ? c.key + ": " + c.a + " against " + c.b : p.with, {}};
        for (const auto& [variant, value] : {std::pair{p.variant_a, p.a}, std::pair{p.variant_b, p.b}}) {
          Curve curve = metric_curve(sweep, variant, label_of(c.key + "=" + value), success);
          if (!curve.runs.empty()) panel.curves.push_back(std::move(curve));
        }
        if (!panel.curves.empty()) panels.push_back(std::move(panel));
      }
      write_panels(sweep, std::move(panels), success,
                   sweep.folder / ("compare_" + c.key + (success ? "_success.png" : "_return.png")));
    }
  }
}

void write_settings_figures(const Sweep& sweep) {
  for (const ComparePair& by : sweep.compare) {
    for (const bool success : {false, true}) {
      std::vector<Panel> panels;
      for (const SettingsPanel& p : settings_panels(sweep, by)) {
        Panel panel{p.title, {}};
        for (const auto& [variant, label] : p.curves) {
          Curve curve = metric_curve(sweep, variant, label, success);
          if (!curve.runs.empty()) panel.curves.push_back(std::move(curve));
        }
        if (!panel.curves.empty()) panels.push_back(std::move(panel));
      }
      write_panels(sweep, std::move(panels), success,
                   sweep.folder / ("settings_by_" + by.key + (success ? "_success.png" : "_return.png")), 800);
    }
  }
}

}  // namespace

std::vector<VariantSummary> summarize_sweep(const Sweep& sweep) {
  std::vector<VariantSummary> summaries;
  for (const auto& variant : sweep.variants) {
    VariantSummary s{variant};
    for (const auto& run : sweep.runs) {
      if (run.variant != variant) continue;
      const auto rows = episodes_of(run);
      if (rows.empty()) continue;
      if (run_finished(run.folder))
        s.runs.push_back(figures_of(run, rows, sweep.report));
      else
        ++s.unfinished;
    }
    s.seeds = static_cast<int>(s.runs.size());
    for (const auto& r : s.runs) {
      if (std::find(s.builds.begin(), s.builds.end(), r.made_by) == s.builds.end()) s.builds.push_back(r.made_by);
    }
    s.final_return = estimate(column(s.runs, &RunFigures::final_return));
    s.success = estimate(column(s.runs, &RunFigures::success));
    s.collision = estimate(column(s.runs, &RunFigures::collision));
    s.eval_success = estimate(column(s.runs, &RunFigures::eval_success));
    s.eval_return = estimate(column(s.runs, &RunFigures::eval_return));
    for (const auto& r : s.runs) s.outcomes = s.outcomes || r.outcomes;
    s.episodes_to_half = estimate(column(s.runs, &RunFigures::episodes_to_half));
    s.wall_time_s = estimate(column(s.runs, &RunFigures::wall_time_s));
    summaries.push_back(std::move(s));
  }
  return summaries;
}

std::vector<PairComparison> compare_variants(const Sweep& sweep, const std::vector<VariantSummary>& summaries) {
  std::vector<PairComparison> pairs;
  for (const ComparePair& c : sweep.compare) {
    const std::string part_a = c.key + "=" + c.a, part_b = c.key + "=" + c.b;
    for (const VariantSummary& a : summaries) {
      const std::size_t at = find_part(a.variant, part_a);
      if (at == std::string::npos) continue;
      const std::string b_name = a.variant.substr(0, at) + part_b + a.variant.substr(at + part_a.size());
      for (const VariantSummary& b : summaries) {
        if (b.variant != b_name) continue;
        PairComparison p{c.key, c.a, c.b, without_part(a.variant, at, part_a.size()), a.variant, b.variant};
        const auto differ = [&](double RunFigures::*figure) {
          return welch(column(a.runs, figure), column(b.runs, figure));
        };
        p.final_return = differ(&RunFigures::final_return);
        p.success = differ(&RunFigures::success);
        p.eval_success = differ(&RunFigures::eval_success);
        p.episodes_to_half = differ(&RunFigures::episodes_to_half);
        pairs.push_back(std::move(p));
      }
    }
  }
  return pairs;
}

std::vector<SettingsPanel> settings_panels(const Sweep& sweep, const ComparePair& by) {
  std::vector<SettingsPanel> panels;
  if (sweep.compare.size() < 2) return panels;
  for (const auto& variant : sweep.variants) {
    // The panel is what is left of the variant without the other compared keys; the curve
    // is named by them.
    std::string title = variant, setting;
    for (const ComparePair& other : sweep.compare) {
      if (other.key == by.key) continue;
      for (const std::string& value : {other.a, other.b}) {
        const std::string part = other.key + "=" + value;
        const std::size_t at = find_part(title, part);
        if (at == std::string::npos) continue;
        title = without_part(title, at, part.size());
        setting += (setting.empty() ? "" : ",") + part;
      }
    }
    auto panel = std::find_if(panels.begin(), panels.end(), [&](const SettingsPanel& p) { return p.title == title; });
    if (panel == panels.end()) panel = panels.insert(panels.end(), SettingsPanel{title, {}});
    panel->curves.emplace_back(variant, label_of(setting.empty() ? "-" : setting));
  }
  return panels;
}

std::vector<std::string> write_report(const Sweep& sweep) {
  // A file's time comes from the kernel's coarse clock, a few ms behind this one.
  const auto started = fs::file_time_type::clock::now() - std::chrono::seconds(2);
  const auto summaries = summarize_sweep(sweep);
  int unfinished = 0;
  for (const auto& s : summaries) unfinished += s.unfinished;
  if (unfinished > 0) {
    fmt::print(stderr,
               "note: {} run(s) have not finished: the tables leave them out, the learning curves show them "
               "(summary.md: unfinished)\n",
               unfinished);
  }
  for (const auto& s : summaries) {
    if (s.builds.size() > 1) {
      fmt::print(stderr, "warning: the runs of variant {} were made by {} different builds (summary.md: Made by)\n",
                 s.variant, s.builds.size());
    }
  }
  const auto pairs = compare_variants(sweep, summaries);
  write_summary_csv(sweep.folder / "summary.csv", summaries);
  if (!sweep.compare.empty()) write_comparisons_csv(sweep.folder / "comparisons.csv", pairs);
  write_summary_md(sweep, summaries, pairs);
  std::vector<Curve> curves;
  for (const auto& variant : sweep.variants) {
    Curve curve = curve_of(sweep, variant, label_of(variant), &EpisodeResult::discounted_return);
    if (!curve.runs.empty()) curves.push_back(std::move(curve));
  }
  write_compared_figures(sweep, pairs);
  write_settings_figures(sweep);
  PlotOptions options = plot_options(sweep.report);
  options.title = "sweep " + sweep.name + ": mean across " + std::to_string(sweep.seeds.size()) + " seed(s)";
  put_on_axis(curves, sweep.report, options);
  write_learning_curves(curves, options, sweep.folder / "learning_curves.png");

  // What was written now: the files of the folder made since the report began, the tables
  // first, then the figures by name.
  std::vector<std::string> written;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(sweep.folder, ec)) {
    const std::string name = entry.path().filename().string();
    const bool report_file = name.ends_with(".csv") || name.ends_with(".md") || name.ends_with(".png");
    if (report_file && entry.is_regular_file(ec) && entry.last_write_time(ec) >= started) written.push_back(name);
  }
  std::sort(written.begin(), written.end(), [](const std::string& a, const std::string& b) {
    return std::pair(a.ends_with(".png"), a) < std::pair(b.ends_with(".png"), b);
  });
  return written;
}

}  // namespace vn::host
