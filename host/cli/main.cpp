// vnhost: reads an experiment config and runs it with the plugins it names.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <vn/error.hpp>
#include <vn/plugin.hpp>

#include "cli/commands.hpp"
#include "train/stop_request.hpp"

namespace {

// Every count on the command line has a range, so that a slip of the keyboard (0, -1, an
// extra nine) is refused at once instead of running for days or being quietly replaced.
constexpr std::int64_t kMaxEpisodes = 1'000'000;

// One struct per subcommand: its constructor adds the subcommand and its options to the
// app, execute() calls the command once the command line is parsed. CLI11 keeps pointers
// to the members it fills, so each lives where main made it, never copied. An option whose
// default belongs to the command (an std::optional there) is parsed into a member of its own
// and passed on only when it was given.

struct RunCommand {
  vn::host::RunOptions options;
  std::string out;
  CLI::App* cmd;

  explicit RunCommand(CLI::App& app)
      : cmd(app.add_subcommand("run", "train an agent as a config says, then evaluate it")) {
    cmd->add_option("config", options.config, "experiment config (YAML)")->required();
    cmd->add_option("--set", options.sets, "override a config value: --set agent.params.gamma=0.98 (repeatable)");
    cmd->add_option("--out", out, "run folder (default: run.output/run.name)");
    cmd->add_flag("--overwrite", options.overwrite, "replace a run folder that already holds a run");
    cmd->add_flag("--resume", options.resume,
                  "continue the run from its last checkpoint (CONFIG may be the run folder); a finished run "
                  "is left as it is");
  }
  void execute() {
    if (!out.empty()) options.out = out;
    vn::host::run_command(options);
  }
};

struct EvalCommand {
  vn::host::EvalOptions options;
  std::string out;
  std::int64_t episodes = 0;
  CLI::App* cmd;

  explicit EvalCommand(CLI::App& app)
      : cmd(app.add_subcommand("eval", "evaluate a trained agent: deterministic policy, no learning")) {
    cmd->add_option("config", options.config, "config (or run folder) giving the env and agent")->required();
    cmd->add_option("--checkpoint", options.checkpoint, "run folder holding checkpoint.bin")->required();
    cmd->add_option("--episodes", episodes, "episodes (default: the config's run.eval_episodes)")
        ->check(CLI::Range(std::int64_t{1}, kMaxEpisodes));
    cmd->add_option("--set", options.sets, "override a config value (repeatable)");
    cmd->add_option("--out", out, "output folder (default: CHECKPOINT/evaluation)");
    cmd->add_flag("--overwrite", options.overwrite, "replace the evaluation already in the output folder");
    cmd->add_option("--video", options.video_every,
                    "film every N-th episode's camera (RGB and depth side by side) into video_episode_<n>.avi, as "
                    "run.video_every does; 1: every episode")
        ->check(CLI::Range(std::int64_t{1}, kMaxEpisodes));
  }
  void execute() {
    if (!out.empty()) options.out = out;
    if (cmd->count("--episodes") > 0) options.episodes = episodes;
    vn::host::eval_command(options);
  }
};

struct SweepCommand {
  vn::host::SweepOptions options;
  CLI::App* cmd;

  explicit SweepCommand(CLI::App& app)
      : cmd(app.add_subcommand("sweep", "run a sweep (seeds × grid × reward ablations), then report it")) {
    cmd->add_option("sweep", options.file, "sweep file (YAML)")->required();
    cmd->add_option("--jobs", options.jobs, "runs at once (default: one per core)")->check(CLI::Range(1, 1024));
  }
  void execute() { vn::host::sweep_command(options); }
};

struct ReportCommand {
  std::filesystem::path folder;
  std::string x;
  CLI::App* cmd;

  explicit ReportCommand(CLI::App& app)
      : cmd(app.add_subcommand("report", "write a sweep's summary.csv, summary.md and learning curves")) {
    cmd->add_option("sweep_dir", folder, "the sweep folder")->required();
    cmd->add_option("--x", x, "the curves' axis: episodes or steps (default: the sweep's report.x)")
        ->check(CLI::IsMember({"episodes", "steps"}));
  }
  void execute() { vn::host::report_command(folder, x); }
};

struct PlotCommand {
  vn::host::PlotCommandOptions options;
  CLI::App* cmd;

  explicit PlotCommand(CLI::App& app)
      : cmd(app.add_subcommand("plot", "learning curves of runs, one line per run or per label the runs share")) {
    cmd->add_option("runs", options.runs, "run folders")->required();
    cmd->add_option("-o,--out", options.out, "PNG file (default: learning_curves.png)");
    cmd->add_option("--metric", options.metric,
                    "any column of episodes.csv (return, discounted_return, success, r_<term>, ...) or learn.csv "
                    "(critic_loss, ...), or eval_<column> of eval_during_training.csv (eval_success, eval_return, "
                    "eval_collision_rate, ...; run.eval_every)");
    cmd->add_option("--label", options.labels,
                    "the legend of each run, in order (repeatable; default: the shortest distinct ends of the "
                    "run folders' paths); runs with the same label are one curve, their mean with a band");
    cmd->add_option("--band", options.band,
                    "the band of a curve of several runs: min_max (default: from the lowest run to the highest), "
                    "std (the mean ± one standard deviation across them) or none")
        ->check(CLI::IsMember({"min_max", "std", "none"}));
    cmd->add_option("--smooth", options.smooth, "moving-average window in episodes (default 10)")
        ->check(CLI::Range(1, 1000000));
    cmd->add_option("--x", options.x, "the axis: episodes (default) or steps, the runs at equal environment steps")
        ->check(CLI::IsMember({"episodes", "steps"}));
  }
  void execute() { vn::host::plot_command(options); }
};

struct SnapshotCommand {
  vn::host::SnapshotOptions options;
  CLI::App* cmd;

  explicit SnapshotCommand(CLI::App& app)
      : cmd(app.add_subcommand("snapshot",
                               "pictures of a config's env at the start of training: camera RGB, depth, map")) {
    cmd->add_option("config", options.config, "experiment config (or run folder)")->required();
    cmd->add_option("--set", options.sets, "override a config value (repeatable)");
    cmd->add_option("--out", options.out, "folder for rgb.png, depth.png and map.png")->required();
    cmd->add_option("--scale", options.scale, "picture pixels per camera pixel (default: 512 px or more)")
        ->check(CLI::Range(1, 8192));
    cmd->add_option("--map-size", options.map_size, "map.png size, WIDTHxHEIGHT (default 900x700)");
    cmd->add_option("--world-seed", options.world_seed,
                    "picture the world of this seed, as a run with run.train_worlds or run.eval_worlds flies it "
                    "(default: the world of the first training episode)");
  }
  void execute() { vn::host::snapshot_command(options); }
};

struct TrajectoriesCommand {
  vn::host::TrajectoriesOptions options;
  std::int64_t last = 0;
  std::string out;
  CLI::App* cmd;

  explicit TrajectoriesCommand(CLI::App& app)
      : cmd(app.add_subcommand("trajectories", "draw a run's trajectories.png again from its trajectories.csv")) {
    cmd->add_option("run_dir", options.run, "the run folder")->required();
    cmd->add_option("--last", last, "the last N episodes (default: its run.trajectories)")
        ->check(CLI::Range(std::int64_t{1}, kMaxEpisodes));
    cmd->add_option("--size", options.size, "WIDTHxHEIGHT (default 900x700)");
    cmd->add_option("-o,--out", out, "PNG file (default: RUN_DIR/trajectories.png)");
  }
  void execute() {
    if (cmd->count("--last") > 0) options.last = last;
    if (!out.empty()) options.out = out;
    vn::host::trajectories_command(options);
  }
};

// `plugins` lists them; `plugins show` is its subcommand, and shares its --plugin-path.
struct PluginsCommand {
  std::vector<std::filesystem::path> plugin_path;
  vn::host::PluginsShowOptions show;
  CLI::App* cmd;
  CLI::App* show_cmd;

  explicit PluginsCommand(CLI::App& app)
      : cmd(app.add_subcommand("plugins", "list the plugins found, or show one's parameters")) {
    cmd->add_option("--plugin-path", plugin_path, "extra plugin folder, searched first (repeatable)");
    show_cmd = cmd->add_subcommand(
        "show", "a plugin's contract: its parameters, and what it declares when built (specs, signals, learning)");
    show_cmd->add_option("name", show.name, "plugin name, or path to its .so")->required();
    show_cmd->add_option("--set", show.sets, "build it with this parameter value: --set width=32 (repeatable)");
    show_cmd->add_option("--env", show.env, "an agent or buffer is built for this env's specs (default pendulum)");
    show_cmd->add_flag("--json", show.json, "write it as JSON, for tools");
  }
  void execute() {
    if (*show_cmd) {
      show.plugin_path = plugin_path;
      vn::host::plugins_show_command(show);
    } else {
      vn::host::plugins_command(plugin_path);
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  // A write past the file size limit (ulimit -f) then fails as a write to a full disk does,
  // and is reported in one line, instead of killing vnhost with a core dump.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"vnhost: train vision-based drone navigation agents with off-policy deep RL"};
  app.set_version_flag(
      "--version", std::string("vnhost ") + VN_VERSION + " (plugin API " + std::to_string(VN_PLUGIN_ABI_VERSION) + ")");
  app.require_subcommand(1);
  RunCommand run(app);
  EvalCommand eval(app);
  SweepCommand sweep(app);
  ReportCommand report(app);
  PlotCommand plot(app);
  SnapshotCommand snapshot(app);
  TrajectoriesCommand trajectories(app);
  PluginsCommand plugins(app);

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
    if (*run.cmd) {
      run.execute();
    } else if (*eval.cmd) {
      eval.execute();
    } else if (*sweep.cmd) {
      sweep.execute();
    } else if (*report.cmd) {
      report.execute();
    } else if (*plot.cmd) {
      plot.execute();
    } else if (*snapshot.cmd) {
      snapshot.execute();
    } else if (*trajectories.cmd) {
      trajectories.execute();
    } else if (*plugins.cmd) {
      plugins.execute();
    }
  } catch (const vn::host::Stopped& stopped) {  // it said what it kept
    std::fflush(stdout);
    return 128 + stopped.signal;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::cerr << "vnhost: error: " << e.what() << "\n";
    return 1;
  } catch (...) {  // the calls into plugins name theirs; this is the net under any other
    std::fflush(stdout);
    std::cerr << "vnhost: error: something threw what is not a std::exception (an int, a string literal?); "
                 "plugins throw vn::Error with a message\n";
    return 1;
  }
  return 0;
}
