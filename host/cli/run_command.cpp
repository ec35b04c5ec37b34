// vnhost run: a new run, or a run resumed from its checkpoint, trained (Algorithm 1),
// evaluated, and summed up in its run folder.
#include <fmt/format.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <optional>

#include "cli/commands.hpp"
#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "figures/pictures.hpp"
#include "outputs/console.hpp"
#include "outputs/episode_video.hpp"
#include "outputs/provenance.hpp"
#include "outputs/run_files.hpp"
#include "outputs/run_summary.hpp"
#include "outputs/tensorboard.hpp"
#include "outputs/trajectories.hpp"
#include "outputs/checkpoint.hpp"
#include "outputs/evaluation_during_training.hpp"
#include "outputs/periodic_checkpoint.hpp"
#include "train/stop_request.hpp"
#include "train/trainer.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

// The episodes a summary's training figures average (train_*_last10).
constexpr std::size_t kLastTraining = 10;

std::string emitted(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

// A learn.csv of an earlier vnhost, without its step column, gets one from the run's own
// episodes, so that the rows a resumed run appends match its header.
void add_step_column(const fs::path& file, const std::vector<EpisodeResult>& episodes) {
  std::ifstream in(file);
  std::string header;
  if (!std::getline(in, header) || header.starts_with("episode,step")) return;
  std::string text = "episode,step" + header.substr(std::string("episode").size()) + "\n";
  std::int64_t steps = 0;
  std::size_t i = 0;
  for (std::string line; std::getline(in, line) && i < episodes.size(); ++i) {
    steps += episodes[i].steps;
    const auto comma = line.find(',');
    text += line.substr(0, comma) + "," + std::to_string(steps) +
            (comma == std::string::npos ? "" : line.substr(comma)) + "\n";
  }
  write_atomically(file, text);
}

// What a resumed run had done by its checkpoint.
struct EarlierRun {
  std::vector<EpisodeResult> episodes;
  std::vector<EvalPoint> evals;
  std::vector<Trajectory> trajectories;
};

// Restores the trainer, agent and buffer from the folder's checkpoint, and cuts the run's
// files back to the episodes it counts: those after it are redone.
EarlierRun resume(const fs::path& folder, Experiment& ex, Trainer& trainer) {
  // The run's config.yaml, resolved again by this vnhost: a setting or plugin param added
  // since, with its default, is no difference.
  const fs::path saved = folder / "config.yaml";
  std::string started_with;
  try {
    started_with = emitted(resolved_config(read_spec(Config::load(saved))));
  } catch (const Error& e) {
    throw Error("run " + folder.string() +
                " cannot be resumed: the config it started with no longer reads: " + e.what());
  }
  if (started_with != emitted(resolved_config(ex.spec))) {
    throw Error("the config differs from the one run " + folder.string() +
                " started with (its config.yaml): resume with `vnhost run " + folder.string() +
                " --resume`, or start a new run");
  }
  TrainerState state;
  read_checkpoint(folder, state, *ex.agent, ex.buffer.get());
  trainer.restore(state);
  EarlierRun earlier;
  earlier.episodes = read_episodes(folder / "episodes.csv");
  const auto kept = static_cast<std::size_t>(state.totals.episodes);
  if (earlier.episodes.size() < kept) {
    throw Error(folder.string() + "/episodes.csv has fewer rows than its checkpoint: the run folder is damaged");
  }
  earlier.episodes.resize(kept);
  keep_first_rows(folder / "episodes.csv", kept);
  add_world_seed_column(folder / "episodes.csv");
  if (fs::exists(folder / "learn.csv")) {
    keep_first_rows(folder / "learn.csv", kept);
    add_step_column(folder / "learn.csv", earlier.episodes);
  }
  const auto after_checkpoint = [&](std::int64_t episode) { return episode > state.totals.episodes; };
  if (fs::exists(folder / "eval_during_training.csv")) {
    earlier.evals = read_evals_during_training(folder / "eval_during_training.csv");
    std::erase_if(earlier.evals, [&](const EvalPoint& p) { return after_checkpoint(p.episode); });
    keep_first_rows(folder / "eval_during_training.csv", earlier.evals.size());
    add_world_seed_column(folder / "eval_during_training.csv");
  }
  if (fs::exists(folder / kEventFileName)) keep_events_through_step(folder / kEventFileName, state.totals.steps);
  if (ex.spec.run.trajectories > 0 && fs::exists(folder / "trajectories.csv")) {
    earlier.trajectories = read_trajectories(folder / "trajectories.csv");
    std::erase_if(earlier.trajectories, [&](const Trajectory& t) { return after_checkpoint(t.episode); });
  }
  return earlier;
}

// The training episodes with what the run writes of them, in the order the trainer calls
// them: the rows first, the checkpoint that counts them last.
struct Training {
  Training(const fs::path& folder, Experiment& ex, Trainer& trainer, EarlierRun& earlier, bool resumed, RunLog& log)
      : episodes(folder / "episodes.csv", reward_names(ex), resumed),
        last(kLastTraining, earlier.episodes),
        progress(log, ex.spec.run.episodes, ex.spec.run.total_steps),
        paths(*ex.env, static_cast<std::size_t>(ex.spec.run.trajectories), folder / "trajectories.csv"),
        video(folder, ex.env->observation_spec(), ex.spec.run.video_every, log) {
    RunObservers observers{&episodes, &last, &progress, &paths, &video};
    paths.restore(earlier.trajectories);
    if (!ex.agent->stat_names().empty())
      observers.push_back(&learn.emplace(folder / "learn.csv", ex.agent->stat_names(), resumed));
    if (ex.spec.run.eval_every > 0) {
      observers.push_back(
          &evaluation.emplace(trainer, *ex.agent, ex.spec.run, folder, std::move(earlier.evals), log));
    }
    if (ex.spec.run.tensorboard) {
      const fs::path events = folder / kEventFileName;
      observers.push_back(&tensorboard.emplace(events, reward_names(ex), ex.agent->stat_names(),
                                               ex.env->signal_names(), evaluation ? &evaluation->points() : nullptr,
                                               resumed && fs::exists(events)));
    }
    checkpoint.emplace(folder, trainer, ex, observers);
    observers.push_back(&*checkpoint);
    all = std::move(observers);
  }

  EpisodeCsv episodes;
  EpisodeLog last;
  Progress progress;
  TrajectoryRecorder paths;
  EpisodeVideo video;
  std::optional<LearnCsv> learn;
  std::optional<EvaluationDuringTraining> evaluation;
  std::optional<TensorBoardEvents> tensorboard;
  std::optional<PeriodicCheckpoint> checkpoint;
  RunObservers all;
};

// trajectories.csv and .png; the files written, for the closing line.
std::string draw_flight_paths(const fs::path& folder, Experiment& ex, const TrajectoryRecorder& paths, RunLog& log) {
  if (!paths.records()) {
    if (ex.spec.run.trajectories > 0) {
      log.info("the env publishes no position_n and position_e features: no flight paths (trajectories.csv, .png)");
    }
    return "";
  }
  const FlightMap m = flight_map(ex.spec.run, paths.trajectories());
  const bool drawn =
      draw_trajectories(*ex.env, m, trajectories_title(ex.spec.run.name, m), 900, 700, folder / "trajectories.png", log);
  return drawn ? " trajectories.csv trajectories.png" : " trajectories.csv";
}

}  // namespace

void run_command(const RunOptions& options) {
  // Everything that can be wrong with the input is found here, before any file is written.
  if (std::error_code ec; fs::is_directory(options.config, ec)) refuse_foreign_folder(options.config);
  const Config config = load_config(options.config, options.sets);
  RunLog log;
  Experiment ex = build_experiment(config, log);
  const fs::path folder = options.out                        ? *options.out
                          : fs::is_directory(options.config) ? options.config
                                                             : fs::path(ex.spec.run.output) / ex.spec.run.name;
  const Provenance provenance = provenance_of(ex);
  refuse_foreign_folder(folder);
  const RunFolderLock lock(folder);
  if (options.resume && run_finished(folder)) {
    log.info("run " + folder.string() + " has finished already: nothing to resume");
    return;
  }

  Trainer trainer(ex);
  const bool resumed = options.resume && fs::exists(folder / "checkpoint.bin");
  EarlierRun earlier;
  if (resumed) {
    earlier = resume(folder, ex, trainer);
  } else {
    make_run_folder(folder, options.overwrite || options.resume);
    write_config(folder / "config.yaml", resolved_config(ex.spec), provenance_comment(provenance));
  }
  log.add_file(folder / "log.txt", resumed);
  log.info(fmt::format("run {}: env {}, agent {}, buffer {}, {} reward term(s); seed {}{}", ex.spec.run.name,
                       ex.spec.env.resolved_plugin(), ex.spec.agent.resolved_plugin(),
                       ex.spec.buffer.resolved_plugin(), ex.rewards.size(), ex.spec.run.seed,
                       resumed ? fmt::format(", resumed after episode {}", earlier.episodes.size()) : ""));

  RunSummary summary{.run = ex.spec.run.name, .env_signals = ex.env->signal_names(), .provenance = provenance};
  std::string also_written;  // the closing line's files beyond the CSVs: pictures, videos, events
  watch_for_stop_signals();
  {
    Training training(folder, ex, trainer, earlier, resumed, log);
    summary.totals = trainer.train(training.all, [] { return stop_signal() != 0; });
    if (const int signal = stop_signal(); signal != 0) {
      // The checkpoint and the rows are on disk (the end of training wrote them).
      log.info(fmt::format(
          "stopped by {} after episode {}: checkpoint.bin and the rows so far are in {}/; go on "
          "with: vnhost run {} --resume",
          signal == SIGINT ? "Ctrl-C (SIGINT)" : "SIGTERM", summary.totals.episodes, folder.string(), folder.string()));
      throw Stopped{signal};
    }
    summary.last_training = training.last.episodes();
    summary.curriculum = ex.spec.run.curriculum;
    summary.stage_starts = trainer.curriculum().stage_starts;
    if (training.evaluation) summary.evals = training.evaluation->points();
    if (ex.spec.run.eval_episodes > 0) {
      EpisodeCsv eval_csv(folder / "eval.csv", reward_names(ex));
      summary.eval = trainer.evaluate(ex.spec.run.eval_episodes, {&eval_csv});
      eval_csv.sync();
      if (training.tensorboard) training.tensorboard->final_evaluation(summary.totals.steps, episode_stats(summary.eval));
    }
    also_written = draw_flight_paths(folder, ex, training.paths, log);
    if (training.video.filmed() > 0) also_written += " video_episode_*.avi";
    if (training.tensorboard) also_written += " " + std::string(kEventFileName);
  }
  write_run_summary(folder / "summary.json", summary);

  const TrainingTotals& t = summary.totals;
  // An agent that names no learning statistics is a fixed policy: its learn() calls change nothing.
  const std::string learnt = ex.agent->stat_names().empty() ? "a fixed policy, nothing learnt"
                                                            : fmt::format("{} learn() calls", t.learn_calls);
  log.info(fmt::format("trained {} episodes, {} steps in {:.1f} s ({:.0f} steps/s), {}", t.episodes, t.steps,
                       t.wall_time_s, t.wall_time_s > 0 ? t.steps / t.wall_time_s : 0.0, learnt));
  if (!summary.eval.empty()) {
    const EpisodeStats s = episode_stats(summary.eval);
    log.info(fmt::format(
        "evaluated {} episodes: return {:.2f} ± {:.2f}, success {:.0f}%, collisions {:.0f}%, out of bounds {:.0f}%",
        summary.eval.size(), s.return_mean, s.return_std, 100 * s.success_rate, 100 * s.collision_rate,
        100 * s.out_of_bounds_rate));
  }
  log.info(fmt::format("outputs in {}/: config.yaml episodes.csv{}{}{} summary.json log.txt checkpoint.bin{}",
                       folder.string(), ex.agent->stat_names().empty() ? "" : " learn.csv",
                       summary.eval.empty() ? "" : " eval.csv",
                       summary.evals.empty() ? "" : " eval_during_training.csv", also_written));
}

}  // namespace vn::host
