#include "outputs/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace vn::host {

EpisodeStats episode_stats(const std::vector<EpisodeResult>& episodes) {
  EpisodeStats s;
  if (episodes.empty()) return s;
  const double n = static_cast<double>(episodes.size());
  double sum = 0, squares = 0, successes = 0, collisions = 0, exits = 0;
  for (const auto& e : episodes) {
    sum += e.total_return;
    successes += e.success;
    collisions += e.collided;
    exits += e.out_of_bounds;
  }
  s.return_mean = sum / n;
  for (const auto& e : episodes) squares += (e.total_return - s.return_mean) * (e.total_return - s.return_mean);
  s.return_std = std::sqrt(squares / n);
  s.success_rate = successes / n;
  s.collision_rate = collisions / n;
  s.out_of_bounds_rate = exits / n;
  return s;
}

void write_run_summary(const std::filesystem::path& file, const RunSummary& r) {
  const EpisodeStats last = episode_stats(r.last_training);
  const EpisodeStats evaluated = episode_stats(r.eval);
  // The best evaluation during training: the highest success, then the highest return.
  const EvalPoint none{0, 0, NAN, NAN, NAN, NAN, NAN};
  const EvalPoint& latest = r.evals.empty() ? none : r.evals.back();
  const EvalPoint& best = r.evals.empty() ? none
                                          : *std::max_element(r.evals.begin(), r.evals.end(), [](const auto& a, const auto& b) {
                                              return std::tie(a.success_rate, a.return_mean) <
                                                     std::tie(b.success_rate, b.return_mean);
                                            });
  const TrainingTotals& t = r.totals;
  JsonObject()
      .string("run", r.run)
      .integer("episodes", t.episodes)
      .integer("total_steps", t.steps)
      .integer("learn_calls", t.learn_calls)
      .number("wall_time_s", t.wall_time_s)
      .number("steps_per_second", t.wall_time_s > 0 ? t.steps / t.wall_time_s : NAN)
      .number("train_return_mean_last10", last.return_mean)
      .number("train_success_rate_last10", last.success_rate)
      .number("train_collision_rate_last10", last.collision_rate)
      .integer("eval_episodes", static_cast<std::int64_t>(r.eval.size()))
      .number("eval_return_mean", evaluated.return_mean)
      .number("eval_return_std", evaluated.return_std)
      .number("eval_success_rate", evaluated.success_rate)
      .number("eval_collision_rate", evaluated.collision_rate)
      .number("eval_out_of_bounds_rate", evaluated.out_of_bounds_rate)
      .integer("evals_during_training", static_cast<std::int64_t>(r.evals.size()))
      .integer("best_eval_episode", best.episode)
      .integer("best_eval_step", best.step)
      .number("best_eval_success_rate", best.success_rate)
      .number("best_eval_return_mean", best.return_mean)
      .number("last_eval_success_rate", latest.success_rate)
      .number("last_eval_return_mean", latest.return_mean)
      .write(file);
}

}  // namespace vn::host
