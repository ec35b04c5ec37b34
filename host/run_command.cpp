#include <fmt/format.h>

#include <cmath>
#include <numeric>

#include "commands.hpp"
#include "config.hpp"
#include "console.hpp"
#include "experiment.hpp"
#include "run_files.hpp"
#include "trainer.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

struct Stats {
  double mean = NAN, std = NAN, success_rate = NAN, collision_rate = NAN;
};

Stats stats_of(const std::vector<EpisodeResult>& episodes) {
  Stats s;
  if (episodes.empty()) return s;
  const double n = static_cast<double>(episodes.size());
  double sum = 0, squares = 0, successes = 0, collisions = 0;
  for (const auto& e : episodes) {
    sum += e.total_return;
    successes += e.success;
    collisions += e.collided;
  }
  s.mean = sum / n;
  for (const auto& e : episodes) squares += (e.total_return - s.mean) * (e.total_return - s.mean);
  s.std = std::sqrt(squares / n);
  s.success_rate = successes / n;
  s.collision_rate = collisions / n;
  return s;
}

}  // namespace

void run_command(const RunOptions& options) {
  // Everything that can be wrong with the input is found here, before any file is written.
  Config config = Config::load(options.config);
  for (const auto& assignment : options.sets) config.set(assignment);
  RunLog log;
  Experiment ex = build_experiment(config, log);
  const fs::path folder = options.out ? *options.out : fs::path(ex.run.output) / ex.run.name;

  make_run_folder(folder, options.overwrite);
  log.add_file(folder / "log.txt");
  write_config(folder / "config.yaml", ex.resolved);

  std::vector<std::string> term_names;
  for (const auto& r : ex.rewards) term_names.push_back(r.name);
  log.info(fmt::format("run {}: env {}, agent {}, buffer {}, {} reward term(s); seed {}", ex.run.name,
                       ex.resolved["env"]["plugin"].Scalar(), ex.resolved["agent"]["plugin"].Scalar(),
                       ex.resolved["buffer"]["plugin"].Scalar(), ex.rewards.size(), ex.run.seed));

  Trainer trainer(ex);
  std::vector<EpisodeResult> last_training;
  TrainingTotals totals;
  {
    EpisodeCsv csv(folder / "episodes.csv", term_names);
    Progress progress(log, ex.run.episodes);
    std::int64_t steps = 0;
    totals = trainer.train([&](const EpisodeResult& e) {
      csv.write(e);
      steps += e.steps;
      progress.update(e, steps);
      last_training.push_back(e);
      if (last_training.size() > 10) last_training.erase(last_training.begin());
    });
    progress.finish();
  }
  std::vector<EpisodeResult> eval;
  if (ex.run.eval_episodes > 0) {
    EpisodeCsv csv(folder / "eval.csv", term_names);
    eval = trainer.evaluate(ex.run.eval_episodes, [&](const EpisodeResult& e) { csv.write(e); });
  }

  const Stats last = stats_of(last_training);
  const Stats evaluated = stats_of(eval);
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
      .write(folder / "summary.json");

  log.info(fmt::format("trained {} episodes, {} steps in {:.1f} s ({:.0f} steps/s), {} learn() calls", totals.episodes,
                       totals.steps, totals.wall_time_s, steps_per_s, totals.learn_calls));
  if (!eval.empty()) {
    log.info(fmt::format("evaluated {} episodes: return {:.2f} ± {:.2f}, success {:.0f}%, collisions {:.0f}%",
                         eval.size(), evaluated.mean, evaluated.std, 100 * evaluated.success_rate,
                         100 * evaluated.collision_rate));
  }
  log.info(fmt::format("outputs in {}/: config.yaml episodes.csv{} summary.json log.txt", folder.string(),
                       eval.empty() ? "" : " eval.csv"));
}

}  // namespace vn::host
