// The report of a sweep: per variant, the final performance across seeds with 95%
// confidence intervals (summary.csv, summary.md), the pairs the sweep file names under
// `compare:` with Welch's test (comparisons.csv), and learning curves
// (learning_curves.png), as the paper's Figures 8-12.
#pragma once

#include <string>
#include <vector>

#include "sweep/statistics.hpp"
#include "sweep/sweep.hpp"

namespace vn::host {

// One run's final figures.
struct RunFigures {
  double final_return = 0;            // mean discounted return (Eq. 1) over the run's last K episodes
  double success = 0, collision = 0;  // rates over the same episodes
  double eval_success = 0;            // summary.json's eval_success_rate: the deterministic policy; NaN without
  double eval_return = 0;             // summary.json's eval_return_mean, the same policy's; NaN without
  // Whether the env publishes `reached` or `collided` (summary.json's env_signals; true for
  // a run whose summary predates them): success and collisions mean something.
  bool outcomes = true;
  // The first episode at which the success rate over the last `smooth` episodes reaches
  // 50%, counting from the episode where ε reached its final value; NaN if it never does.
  double episodes_to_half = 0;
  double wall_time_s = 0;
  // What made it (summary.json's provenance): "vnhost 0.2.0 (source 1234abcd5678); env
  // neighborhood 1.0.0 b65af3d5, ..." with the first 8 digits of each plugin's file hash.
  std::string made_by;
};

struct VariantSummary {
  std::string variant;
  int seeds = 0;       // finished runs (summary.json written), the only ones its figures count
  int unfinished = 0;  // runs part-way (episodes, no summary.json): left out, as their last
                       // episodes are not their final ones
  std::vector<RunFigures> runs;
  Estimate final_return, success, collision, eval_success, eval_return, episodes_to_half, wall_time_s;
  bool outcomes = false;            // any of its runs' envs publishes success or collisions
  std::vector<std::string> builds;  // the distinct made_by of its runs, in seed order
};

std::vector<VariantSummary> summarize_sweep(const Sweep& sweep);

// One pair of `compare:`: the variant with key=a against the one with key=b, the rest
// (`with`) the same; each figure's difference a − b over seeds.
struct PairComparison {
  std::string key, a, b, with;
  std::string variant_a, variant_b;  // the two variants' names
  Difference final_return, success, eval_success, episodes_to_half;
};

// The paper's Figures 9 and 10 (settings_by_<key>_*.png): per value of one compared key
// (agent=td3), a panel with a curve for each setting of the other compared keys (buffer ×
// depth), the rest of the variant (its world) the same. None with fewer than two compared
// keys. Each curve is (variant, its legend label).
struct SettingsPanel {
  std::string title;
  std::vector<std::pair<std::string, std::string>> curves;
};
std::vector<SettingsPanel> settings_panels(const Sweep& sweep, const ComparePair& by);

std::vector<PairComparison> compare_variants(const Sweep& sweep, const std::vector<VariantSummary>& summaries);

// Writes summary.csv, summary.md, comparisons.csv and compare_*.png (with `compare:`),
// learning_curves.png and the settings' figures into the sweep folder; returns the names of
// the files it wrote, for the closing line.
std::vector<std::string> write_report(const Sweep& sweep);

}  // namespace vn::host
