// The report of a sweep: per variant, the final performance across seeds (summary.csv,
// summary.md) and learning curves (learning_curves.png), as the paper's Figures 8-12.
#pragma once

#include <string>
#include <vector>

#include "sweep.hpp"

namespace vn::host {

struct VariantSummary {
  std::string variant;
  int seeds = 0;  // runs with at least one episode
  // Per run: the mean discounted return over its last K episodes; then mean and sample
  // standard deviation across seeds (0 for one seed).
  double final_mean = 0, final_std = 0;
  double success_rate = 0, collision_rate = 0;  // over the last K episodes, mean across seeds
  double wall_time_s = 0;                       // mean across seeds
};

std::vector<VariantSummary> summarize_sweep(const Sweep& sweep);

// Writes summary.csv, summary.md and learning_curves.png into the sweep folder.
void write_report(const Sweep& sweep);

}  // namespace vn::host
