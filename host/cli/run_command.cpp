#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <optional>
#include <sstream>

#include "cli/commands.hpp"
#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "experiment/settings.hpp"
#include "outputs/console.hpp"
#include "outputs/episode_video.hpp"
#include "outputs/run_files.hpp"
#include "outputs/trajectories.hpp"
#include "train/checkpoint.hpp"
#include "train/trainer.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

struct Stats {
  double mean = NAN, std = NAN, success_rate = NAN, collision_rate = NAN, out_of_bounds_rate = NAN;
};

Stats stats_of(const std::vector<EpisodeResult>& episodes) {
  Stats s;
  if (episodes.empty()) return s;
  const double n = static_cast<double>(episodes.size());
  double sum = 0, squares = 0, successes = 0, collisions = 0, exits = 0;
  for (const auto& e : episodes) {
    sum += e.total_return;
    successes += e.success;
    collisions += e.collided;
    exits += e.out_of_bounds;
  }
  s.mean = sum / n;
  for (const auto& e : episodes) squares += (e.total_return - s.mean) * (e.total_return - s.mean);
  s.std = std::sqrt(squares / n);
  s.success_rate = successes / n;
  s.collision_rate = collisions / n;
  s.out_of_bounds_rate = exits / n;
  return s;
}

std::string emitted(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> term_names(const Experiment& ex) {
  std::vector<std::string> names;
  for (const auto& r : ex.rewards) names.push_back(r.name);
  return names;
}

// The config a run or an evaluation starts from: a config file with its --set values, or,
// given a run folder, the config.yaml that run wrote.
Config load_config(const fs::path& path, const std::vector<std::string>& sets) {
  std::error_code ec;  // a path too long to look at is, like a missing one, for Config::load to name
  Config config = Config::load(fs::is_directory(path, ec) ? path / "config.yaml" : path);
  for (const auto& assignment : sets) config.set(assignment);
  return config;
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

void evaluate_into(Trainer& trainer, Experiment& ex, std::int64_t episodes, const fs::path& csv_file,
                   std::vector<EpisodeResult>& results) {
  EpisodeCsv csv(csv_file, term_names(ex));
  results = trainer.evaluate(episodes, [&](const EpisodeResult& e) { csv.write(e); });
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
                                                             : fs::path(ex.run.output) / ex.run.name;
  const std::string resolved = emitted(ex.resolved);

  refuse_foreign_folder(folder);
  const RunFolderLock lock(folder);
  Trainer trainer(ex);
  std::vector<EpisodeResult> kept;  // rows of the run before it was resumed
  std::vector<EvalPoint> evals;     // evaluations during training, those before it was resumed first
  bool resumed = false;
  if (options.resume && run_finished(folder)) {
    log.info("run " + folder.string() + " has finished already: nothing to resume");
    return;
  }
  if (options.resume && fs::exists(folder / "checkpoint.bin")) {
    const std::string saved = read_text(folder / "config.yaml");
    if (saved.find(resolved) == std::string::npos) {
      throw Error("the config differs from the one run " + folder.string() +
                  " started with (its config.yaml): resume with `vnhost run " + folder.string() +
                  " --resume`, or start a new run");
    }
    TrainerState state;
    read_checkpoint(folder, state, *ex.agent, ex.buffer.get());
    trainer.restore(state);
    kept = read_episodes(folder / "episodes.csv");
    if (kept.size() < static_cast<std::size_t>(state.totals.episodes)) {
      throw Error(folder.string() + "/episodes.csv has fewer rows than its checkpoint: the run folder is damaged");
    }
    kept.resize(static_cast<std::size_t>(state.totals.episodes));  // rows after the checkpoint are redone
    keep_first_rows(folder / "episodes.csv", kept.size());
    if (fs::exists(folder / "learn.csv")) {
      keep_first_rows(folder / "learn.csv", kept.size());
      add_step_column(folder / "learn.csv", kept);
    }
    if (fs::exists(folder / "eval_during_training.csv")) {
      evals = read_evals_during_training(folder / "eval_during_training.csv");
      std::erase_if(evals, [&](const EvalPoint& p) { return p.episode > static_cast<std::int64_t>(kept.size()); });
      keep_first_rows(folder / "eval_during_training.csv", evals.size());
    }
    resumed = true;
  } else {
    make_run_folder(folder, options.overwrite || options.resume);
    write_config(folder / "config.yaml", ex.resolved);
  }
  log.add_file(folder / "log.txt");

  // Where the drone flew in the last run.trajectories episodes, and the filmed ones.
  const Params run_params = read_params(config, "run", run_schema(), "the run", "see docs/config.md");
  TrajectoryRecorder paths(*ex.env, static_cast<std::size_t>(run_params.integer("trajectories")));
  if (resumed && paths.records() && fs::exists(folder / "trajectories.csv")) {
    std::vector<Trajectory> earlier = read_trajectories(folder / "trajectories.csv");
    std::erase_if(earlier, [&](const Trajectory& t) { return t.episode > static_cast<std::int64_t>(kept.size()); });
    paths.restore(earlier);
  }
  EpisodeVideo video(folder, ex.env->observation_spec(), run_params.integer("video_every"), log);
  trainer.set_step_hook([&](std::int64_t episode, std::int64_t step, const EnvStep& out, bool last) {
    paths.on_step(episode, step, out, last);
    video.on_step(episode, step, out, last);
  });
  log.info(fmt::format("run {}: env {}, agent {}, buffer {}, {} reward term(s); seed {}{}", ex.run.name,
                       ex.resolved["env"]["plugin"].Scalar(), ex.resolved["agent"]["plugin"].Scalar(),
                       ex.resolved["buffer"]["plugin"].Scalar(), ex.rewards.size(), ex.run.seed,
                       resumed ? fmt::format(", resumed after episode {}", kept.size()) : ""));

  std::vector<EpisodeResult> last_training(kept.end() - std::min<std::ptrdiff_t>(10, kept.size()), kept.end());
  TrainingTotals totals;
  {
    EpisodeCsv csv(folder / "episodes.csv", term_names(ex), resumed);
    const std::vector<std::string> stat_names = ex.agent->stat_names();
    std::optional<LearnCsv> learn_csv;
    if (!stat_names.empty()) learn_csv.emplace(folder / "learn.csv", stat_names, resumed);
    std::optional<EvalDuringTrainingCsv> eval_csv;
    if (ex.run.eval_every > 0) {
      eval_csv.emplace(folder / "eval_during_training.csv", resumed && fs::exists(folder / "eval_during_training.csv"));
    }
    Progress progress(log, ex.run.episodes);
    std::int64_t steps = trainer.state().totals.steps;
    totals = trainer.train([&](const EpisodeResult& e) {
      csv.write(e);
      steps += e.steps;
      if (learn_csv) learn_csv->write(e, steps);
      progress.update(e, steps);
      last_training.push_back(e);
      if (last_training.size() > 10) last_training.erase(last_training.begin());
      if (eval_csv && e.episode % ex.run.eval_every == 0) {
        const Stats s = stats_of(trainer.evaluate(ex.run.eval_episodes, nullptr));
        evals.push_back({steps, e.episode, s.mean, s.std, s.success_rate, s.collision_rate, s.out_of_bounds_rate});
        eval_csv->write(evals.back());
        log.info(fmt::format("episode {}: evaluated {} episodes: return {:.2f} ± {:.2f}, success {:.0f}%", e.episode,
                             ex.run.eval_episodes, s.mean, s.std, 100 * s.success_rate));
      }
      if (ex.run.checkpoint_every > 0 && e.episode % ex.run.checkpoint_every == 0) {
        // The rows the checkpoint counts are on disk before it is: resuming needs them.
        csv.sync();
        if (learn_csv) learn_csv->sync();
        if (eval_csv) eval_csv->sync();
        write_checkpoint(folder, trainer.state(), *ex.agent, *ex.buffer);
        if (paths.records()) write_trajectories(folder / "trajectories.csv", paths.trajectories());
      }
    });
    progress.finish();
    csv.sync();
    if (learn_csv) learn_csv->sync();
    if (eval_csv) eval_csv->sync();
  }
  write_checkpoint(folder, trainer.state(), *ex.agent, *ex.buffer);

  std::vector<EpisodeResult> eval;
  if (ex.run.eval_episodes > 0) evaluate_into(trainer, ex, ex.run.eval_episodes, folder / "eval.csv", eval);

  std::string pictures;
  if (paths.records()) {
    write_trajectories(folder / "trajectories.csv", paths.trajectories());
    pictures += " trajectories.csv";
    if (draw_trajectories(*ex.env, ex.run.seed, paths.trajectories(),
                          trajectories_title(ex.run.name, paths.trajectories()), 900, 700, folder / "trajectories.png",
                          log)) {
      pictures += " trajectories.png";
    }
  } else if (run_params.integer("trajectories") > 0) {
    log.info("the env publishes no position_n and position_e features: no flight paths (trajectories.csv, .png)");
  }
  if (video.filmed() > 0) pictures += " video_episode_*.avi";

  const Stats last = stats_of(last_training);
  const Stats evaluated = stats_of(eval);
  // The best evaluation during training: the highest success, then the highest return.
  const EvalPoint none{0, 0, NAN, NAN, NAN, NAN, NAN};
  const EvalPoint& latest = evals.empty() ? none : evals.back();
  const EvalPoint& best =
      evals.empty() ? none : *std::max_element(evals.begin(), evals.end(), [](const EvalPoint& a, const EvalPoint& b) {
        return std::tie(a.success_rate, a.return_mean) < std::tie(b.success_rate, b.return_mean);
      });
  const double steps_per_s = totals.wall_time_s > 0 ? totals.steps / totals.wall_time_s : NAN;
  JsonObject()
      .string("run", ex.run.name)
      .integer("episodes", totals.episodes)
      .integer("total_steps", totals.steps)
      .integer("learn_calls", totals.learn_calls)
      .number("wall_time_s", totals.wall_time_s)
      .number("steps_per_second", steps_per_s)
      .number("train_return_mean_last10", last.mean)
      .number("train_success_rate_last10", last.success_rate)
      .number("train_collision_rate_last10", last.collision_rate)
      .integer("eval_episodes", static_cast<std::int64_t>(eval.size()))
      .number("eval_return_mean", evaluated.mean)
      .number("eval_return_std", evaluated.std)
      .number("eval_success_rate", evaluated.success_rate)
      .number("eval_collision_rate", evaluated.collision_rate)
      .number("eval_out_of_bounds_rate", evaluated.out_of_bounds_rate)
      .integer("evals_during_training", static_cast<std::int64_t>(evals.size()))
      .integer("best_eval_episode", best.episode)
      .integer("best_eval_step", best.step)
      .number("best_eval_success_rate", best.success_rate)
      .number("best_eval_return_mean", best.return_mean)
      .number("last_eval_success_rate", latest.success_rate)
      .number("last_eval_return_mean", latest.return_mean)
      .write(folder / "summary.json");

  log.info(fmt::format("trained {} episodes, {} steps in {:.1f} s ({:.0f} steps/s), {} learn() calls", totals.episodes,
                       totals.steps, totals.wall_time_s, steps_per_s, totals.learn_calls));
  if (!eval.empty()) {
    log.info(fmt::format(
        "evaluated {} episodes: return {:.2f} ± {:.2f}, success {:.0f}%, collisions {:.0f}%, out of bounds {:.0f}%",
        eval.size(), evaluated.mean, evaluated.std, 100 * evaluated.success_rate, 100 * evaluated.collision_rate,
        100 * evaluated.out_of_bounds_rate));
  }
  log.info(fmt::format("outputs in {}/: config.yaml episodes.csv{}{}{} summary.json log.txt checkpoint.bin{}",
                       folder.string(), ex.agent->stat_names().empty() ? "" : " learn.csv",
                       eval.empty() ? "" : " eval.csv", evals.empty() ? "" : " eval_during_training.csv", pictures));
}

void eval_command(const EvalOptions& options) {
  const Config config = load_config(options.config, options.sets);
  RunLog log;
  Experiment ex = build_experiment(config, log);
  if (options.episodes) ex.run.eval_episodes = *options.episodes;
  if (ex.run.eval_episodes < 1) throw Error("say how many episodes to evaluate: --episodes N");
  TrainerState state;
  if (!read_checkpoint(options.checkpoint, state, *ex.agent, nullptr)) {
    throw Error(options.checkpoint.string() + " holds no checkpoint.bin: name the folder of a run");
  }
  const fs::path folder = options.out ? *options.out : options.checkpoint / "evaluation";
  fs::create_directories(folder);
  log.add_file(folder / "log.txt");

  Trainer trainer(ex);
  std::vector<EpisodeResult> eval;
  evaluate_into(trainer, ex, ex.run.eval_episodes, folder / "eval.csv", eval);
  const Stats s = stats_of(eval);
  JsonObject()
      .string("checkpoint", fs::absolute(options.checkpoint).lexically_normal().string())
      .integer("trained_episodes", state.totals.episodes)
      .integer("episodes", static_cast<std::int64_t>(eval.size()))
      .number("return_mean", s.mean)
      .number("return_std", s.std)
      .number("success_rate", s.success_rate)
      .number("collision_rate", s.collision_rate)
      .number("out_of_bounds_rate", s.out_of_bounds_rate)
      .write(folder / "eval.json");
  log.info(
      fmt::format("evaluated {} episodes after {} trained: return {:.2f} ± {:.2f}, success {:.0f}%, "
                  "collisions {:.0f}%, out of bounds {:.0f}%",
                  eval.size(), state.totals.episodes, s.mean, s.std, 100 * s.success_rate, 100 * s.collision_rate,
                  100 * s.out_of_bounds_rate));
  log.info("outputs in " + folder.string() + "/: eval.csv eval.json log.txt");
}

}  // namespace vn::host
