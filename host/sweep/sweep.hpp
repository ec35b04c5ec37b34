// Sweeps: one experiment config run over seeds, a grid of config values, and reward
// ablations, each variant × seed one ordinary `vnhost run` folder under the sweep folder.
//
//   name: td3_buffers              # the sweep folder under `output` (default: the file's name)
//   output: sweeps
//   config: ../pendulum_td3.yaml   # the experiment every run starts from (relative to this file)
//   seeds: [1, 2, 3]
//   set: {run.episodes: 200}       # overrides for every run
//   grid:                          # key paths as --set takes them; every combination is a variant
//     buffer.plugin: [er, per]     # (the key `config` is a list of experiment files instead)
//   ablate: rewards                # also one variant per reward term, with that term removed
//                                  # (none for a term of weight 0: it would repeat the full reward)
//   report: {last_episodes: 100, smooth: 10, band: min_max}
//   compare: {buffer: [per, er]}   # the report sets each per variant against its er twin
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vn::host {

struct SweepRun {
  std::string variant;               // readable: "buffer=per,env.params.depth=false"
  std::int64_t seed;
  std::filesystem::path config;      // the experiment config file
  std::vector<std::string> sets;     // --set values, the seed's last
  std::filesystem::path folder;      // its run folder
};

struct ReportSettings {
  std::int64_t last_episodes;  // K: final performance is the mean over each run's last K episodes
  std::int64_t smooth;         // moving-average window of the learning curves
  std::string band;            // across seeds: min_max, std or none
  std::string x = "episodes";  // the learning curves' axis: episodes or (environment) steps
};

// A pair of values of one grid key that the report compares: every variant with key=a
// against the variant that differs from it only in key=b. The key as variant names spell
// it (buffer, not buffer.plugin).
struct ComparePair {
  std::string key, a, b;
};

struct Sweep {
  std::string name;
  std::filesystem::path folder;
  std::vector<std::string> variants;  // in the order they were expanded
  std::vector<std::int64_t> seeds;
  std::vector<SweepRun> runs;         // variant-major, then seed
  ReportSettings report;
  std::vector<ComparePair> compare;
  std::vector<std::string> weightless_terms;  // ablate: rewards: the terms of weight 0, which get no variant
};

// Expands a sweep file into its runs. Errors name the file, line and key.
Sweep plan_sweep(const std::filesystem::path& file);

// The plan as the sweep folder keeps it (sweep.yaml), so that `vnhost report` and a
// restarted sweep see the same runs.
void write_manifest(const Sweep& sweep);
Sweep read_manifest(const std::filesystem::path& sweep_folder);

}  // namespace vn::host
