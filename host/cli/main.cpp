// vnhost: reads an experiment config and runs it with the plugins it names.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <vn/error.hpp>
#include <vn/plugin.hpp>

#include "cli/commands.hpp"

namespace {

// Every count on the command line has a range, so that a slip of the keyboard (0, -1, an
// extra nine) is refused at once instead of running for days or being quietly replaced.
constexpr std::int64_t kMaxEpisodes = 1'000'000;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vnhost: train vision-based drone navigation agents with off-policy deep RL"};
  app.set_version_flag("--version", "vnhost 0.1.0 (plugin API " + std::to_string(VN_PLUGIN_ABI_VERSION) + ")");
  app.require_subcommand(1);

  vn::host::RunOptions run;
  std::string out;
  auto* run_cmd = app.add_subcommand("run", "train an agent as a config says, then evaluate it");
  run_cmd->add_option("config", run.config, "experiment config (YAML)")->required();
  run_cmd->add_option("--set", run.sets, "override a config value: --set agent.params.gamma=0.98 (repeatable)");
  run_cmd->add_option("--out", out, "run folder (default: run.output/run.name)");
  run_cmd->add_flag("--overwrite", run.overwrite, "replace a run folder that already holds a run");
  run_cmd->add_flag("--resume", run.resume,
                    "continue the run from its last checkpoint (CONFIG may be the run folder); a finished run "
                    "is left as it is");

  vn::host::EvalOptions eval;
  std::string eval_out;
  std::int64_t eval_episodes = 0;
  auto* eval_cmd = app.add_subcommand("eval", "evaluate a trained agent: deterministic policy, no learning");
  eval_cmd->add_option("config", eval.config, "config (or run folder) giving the env and agent")->required();
  eval_cmd->add_option("--checkpoint", eval.checkpoint, "run folder holding checkpoint.bin")->required();
  eval_cmd->add_option("--episodes", eval_episodes, "episodes (default: the config's run.eval_episodes)")
      ->check(CLI::Range(std::int64_t{1}, kMaxEpisodes));
  eval_cmd->add_option("--set", eval.sets, "override a config value (repeatable)");
  eval_cmd->add_option("--out", eval_out, "output folder (default: CHECKPOINT/evaluation)");

  vn::host::SweepOptions sweep;
  auto* sweep_cmd = app.add_subcommand("sweep", "run a sweep (seeds × grid × reward ablations), then report it");
  sweep_cmd->add_option("sweep", sweep.file, "sweep file (YAML)")->required();
  sweep_cmd->add_option("--jobs", sweep.jobs, "runs at once (default: one per core)")->check(CLI::Range(1, 1024));

  std::filesystem::path report_folder;
  auto* report_cmd = app.add_subcommand("report", "write a sweep's summary.csv, summary.md and learning curves");
  report_cmd->add_option("sweep_dir", report_folder, "the sweep folder")->required();
  std::string report_x;
  report_cmd->add_option("--x", report_x, "the curves' axis: episodes or steps (default: the sweep's report.x)")
      ->check(CLI::IsMember({"episodes", "steps"}));

  vn::host::PlotCommandOptions plot;
  auto* plot_cmd = app.add_subcommand("plot", "learning curves of runs, one line per run");
  plot_cmd->add_option("runs", plot.runs, "run folders")->required();
  plot_cmd->add_option("-o,--out", plot.out, "PNG file (default: learning_curves.png)");
  plot_cmd->add_option("--metric", plot.metric, "discounted_return, return, success, collided, steps, or eval_success and eval_return (run.eval_every)");
  plot_cmd->add_option("--smooth", plot.smooth, "moving-average window in episodes (default 10)")
      ->check(CLI::Range(1, 1000000));
  plot_cmd->add_option("--x", plot.x, "the axis: episodes (default) or steps, the runs at equal environment steps")
      ->check(CLI::IsMember({"episodes", "steps"}));

  vn::host::SnapshotOptions snapshot;
  auto* snapshot_cmd =
      app.add_subcommand("snapshot", "pictures of a config's env at the start of training: camera RGB, depth, map");
  snapshot_cmd->add_option("config", snapshot.config, "experiment config (or run folder)")->required();
  snapshot_cmd->add_option("--set", snapshot.sets, "override a config value (repeatable)");
  snapshot_cmd->add_option("--out", snapshot.out, "folder for rgb.png, depth.png and map.png")->required();
  snapshot_cmd->add_option("--scale", snapshot.scale, "picture pixels per camera pixel (default: 512 px or more)")
      ->check(CLI::Range(1, 8192));
  snapshot_cmd->add_option("--map-size", snapshot.map_size, "map.png size, WIDTHxHEIGHT (default 900x700)");

  vn::host::TrajectoriesOptions trajectories;
  std::int64_t trajectories_last = 0;
  std::string trajectories_out;
  auto* trajectories_cmd =
      app.add_subcommand("trajectories", "draw a run's trajectories.png again from its trajectories.csv");
  trajectories_cmd->add_option("run_dir", trajectories.run, "the run folder")->required();
  trajectories_cmd->add_option("--last", trajectories_last, "the last N episodes (default: its run.trajectories)")
      ->check(CLI::Range(std::int64_t{1}, kMaxEpisodes));
  trajectories_cmd->add_option("--size", trajectories.size, "WIDTHxHEIGHT (default 900x700)");
  trajectories_cmd->add_option("-o,--out", trajectories_out, "PNG file (default: RUN_DIR/trajectories.png)");

  std::vector<std::filesystem::path> plugin_path;
  auto* plugins_cmd = app.add_subcommand("plugins", "list the plugins found, or show one's parameters");
  plugins_cmd->add_option("--plugin-path", plugin_path, "extra plugin folder, searched first (repeatable)");
  vn::host::PluginsShowOptions show;
  auto* show_cmd = plugins_cmd->add_subcommand(
      "show", "a plugin's contract: its parameters, and what it declares when built (specs, signals, learning)");
  show_cmd->add_option("name", show.name, "plugin name, or path to its .so")->required();
  show_cmd->add_option("--set", show.sets, "build it with this parameter value: --set width=32 (repeatable)");
  show_cmd->add_option("--env", show.env, "an agent or buffer is built for this env's specs (default pendulum)");
  show_cmd->add_flag("--json", show.json, "write it as JSON, for tools");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << app.version() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "vnhost: error: " << vn::shorten(e.what(), 200) << " (vnhost --help lists the commands and options)\n";
    return 2;
  }

  try {
    if (*run_cmd) {
      if (!out.empty()) run.out = out;
      vn::host::run_command(run);
    } else if (*eval_cmd) {
      if (!eval_out.empty()) eval.out = eval_out;
      if (eval_cmd->count("--episodes") > 0) eval.episodes = eval_episodes;
      vn::host::eval_command(eval);
    } else if (*sweep_cmd) {
      vn::host::sweep_command(sweep);
    } else if (*report_cmd) {
      vn::host::report_command(report_folder, report_x);
    } else if (*plot_cmd) {
      vn::host::plot_command(plot);
    } else if (*snapshot_cmd) {
      vn::host::snapshot_command(snapshot);
    } else if (*trajectories_cmd) {
      if (trajectories_cmd->count("--last") > 0) trajectories.last = trajectories_last;
      if (!trajectories_out.empty()) trajectories.out = trajectories_out;
      vn::host::trajectories_command(trajectories);
    } else if (*show_cmd) {
      show.plugin_path = plugin_path;
      vn::host::plugins_show_command(show);
    } else if (*plugins_cmd) {
      vn::host::plugins_command(plugin_path);
    }
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::cerr << "vnhost: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
