// The vnhost subcommands; main.cpp parses the command line and calls one of these.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vn::host {

struct RunOptions {
  std::filesystem::path config;              // a config file, or a run folder (its config.yaml)
  std::vector<std::string> sets;             // --set key.path=value, in order
  std::optional<std::filesystem::path> out;  // the run folder; default run.output/run.name
  bool overwrite = false;
  bool resume = false;  // continue from the run folder's checkpoint; nothing to do if it finished
};

// vnhost run: train, evaluate, write the run folder, and say where it is.
void run_command(const RunOptions& options);

struct EvalOptions {
  std::filesystem::path config;      // what to evaluate on: a config file or a run folder
  std::vector<std::string> sets;
  std::filesystem::path checkpoint;  // the run folder whose checkpoint.bin holds the agent
  std::optional<std::int64_t> episodes;
  std::optional<std::filesystem::path> out;  // default: CHECKPOINT/evaluation
  bool overwrite = false;                     // replace an evaluation already there
  std::int64_t video_every = 0;               // film every N-th episode; 0: none
};

// vnhost eval: the checkpoint's deterministic policy, no learning: eval.csv and eval.json.
void eval_command(const EvalOptions& options);

struct SweepOptions {
  std::filesystem::path file;
  int jobs = 0;  // runs at once; 0: one per core
};

// vnhost sweep: every run of the sweep that has not finished (unfinished ones resume),
// then the report. Under mpirun, rank 0 deals the runs to the other ranks.
void sweep_command(const SweepOptions& options);

// vnhost report SWEEP_DIR [--x episodes|steps]: summary.csv, summary.md, comparisons.csv and
// the figures; `x`, when given, replaces the sweep's report.x.
void report_command(const std::filesystem::path& sweep_folder, const std::string& x = "");

struct PlotCommandOptions {
  std::vector<std::filesystem::path> runs;
  std::filesystem::path out = "learning_curves.png";
  std::string metric = "discounted_return";
  int smooth = 10;
  std::string x = "episodes";  // or steps: the curves at equal environment steps
  std::vector<std::string> labels;  // the legend, one per run; default: the shortest distinct ends of their paths
  std::string band = "min_max";     // of a curve of several runs (a shared label): min_max, std or none
};

// vnhost plot RUN_DIR...: one learning curve per run, or per label several runs share (their mean and band).
void plot_command(const PlotCommandOptions& options);

struct SnapshotOptions {
  std::filesystem::path config;  // a config file, or a run folder (its config.yaml)
  std::vector<std::string> sets;
  std::filesystem::path out;
  int scale = 0;  // picture pixels per camera pixel; 0: the longer side at least 512
  std::string map_size = "900x700";
  std::optional<std::uint64_t> world_seed;  // that world; none: the first training episode's
};

// vnhost snapshot: rgb.png, depth.png and map.png of the env at the start of the run's
// first training episode (of the world options.world_seed when set), in options.out.
void snapshot_command(const SnapshotOptions& options);

struct TrajectoriesOptions {
  std::filesystem::path run;         // a run folder
  std::optional<std::int64_t> last;  // episodes drawn; default: its run.trajectories
  std::string size = "900x700";
  std::optional<std::filesystem::path> out;  // default: RUN/trajectories.png
};

// vnhost trajectories RUN_DIR: trajectories.png again, from the run's trajectories.csv.
void trajectories_command(const TrajectoriesOptions& options);

// vnhost plugins: every plugin found, and where it looked.
void plugins_command(const std::vector<std::filesystem::path>& plugin_path);

struct PluginsShowOptions {
  std::string name;                     // a plugin name, or the path of its .so
  std::vector<std::string> sets;        // --set key=value, the plugin's params to build it with
  std::string env = "pendulum";         // agents and buffers are built for this env's specs
  bool json = false;
  std::vector<std::filesystem::path> plugin_path;
};

// vnhost plugins show NAME: its params, and what it declares when built with them.
void plugins_show_command(const PluginsShowOptions& options);

}  // namespace vn::host
