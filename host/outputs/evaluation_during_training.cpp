#include "outputs/evaluation_during_training.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "outputs/checkpoint.hpp"
#include "outputs/run_summary.hpp"

namespace vn::host {
namespace {

// "first-last" of the eval worlds run.eval_episodes episodes fly (eval_world); empty: the env's own.
std::string worlds_flown(const RunSettings& run) {
  if (run.eval_worlds.empty()) return "";
  const std::uint64_t flown = std::min<std::uint64_t>(run.eval_worlds.count, run.eval_episodes);
  return fmt::format("{}-{}", *eval_world(run, 0), *eval_world(run, static_cast<std::int64_t>(flown) - 1));
}

}  // namespace

EvaluationDuringTraining::EvaluationDuringTraining(Trainer& trainer, const Agent& agent, const RunSettings& run,
                                                   const std::filesystem::path& folder, std::vector<EvalPoint> earlier,
                                                   Logger& log)
    : trainer_(trainer),
      agent_(agent),
      best_(run.keep_best ? std::optional(folder / "best") : std::nullopt),
      every_(run.eval_every),
      episodes_(run.eval_episodes),
      worlds_(worlds_flown(run)),
      csv_(folder / "eval_during_training.csv", !earlier.empty()),
      points_(std::move(earlier)),
      log_(log) {}

void EvaluationDuringTraining::on_episode(const EpisodeResult& e) {
  if (e.episode % every_ != 0) return;
  const EpisodeStats s = episode_stats(trainer_.evaluate(episodes_));
  const EvalPoint point{e.total_steps,  e.episode,        s.return_mean,        s.return_std,
                        s.success_rate, s.collision_rate, s.out_of_bounds_rate, worlds_};
  const bool best =
      std::all_of(points_.begin(), points_.end(), [&](const EvalPoint& p) { return ranks_below(p, point); });
  points_.push_back(point);
  csv_.write(point);
  if (best && best_) write_policy(*best_, trainer_.state(), agent_);
  log_.info(fmt::format("episode {}: evaluated {} episodes: return {:.2f} ± {:.2f}, success {:.0f}%{}", e.episode,
                        episodes_, s.return_mean, s.return_std, 100 * s.success_rate,
                        best && best_ ? ", the best so far: its policy in best/" : ""));
}

}  // namespace vn::host
