#include "outputs/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace vn::host {
namespace {

// In the order written, so that a person reads the file top down.
using json = nlohmann::ordered_json;

json to_json(const Provenance& p) {
  json plugins = json::array();
  for (const auto& b : p.plugins) {
    plugins.push_back({{"role", b.role}, {"name", b.name}, {"version", b.version}, {"file", b.file}, {"xxh3", b.xxh3}});
  }
  return {{"vnhost", p.vnhost_version}, {"source_commit", p.source_commit}, {"plugins", plugins}};
}

// NaN and infinity are written as null (nlohmann's dump), the figures a person reads with
// no more digits than a double needs. The config's text is checked for UTF-8 when it is
// read; a path that is not (a plugin's file) is written with U+FFFD for its odd bytes
// rather than fail the run's last write.
void write_json(const std::filesystem::path& file, const json& value) {
  write_atomically(file, value.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
}

}  // namespace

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
  // The best evaluation during training (the first of equals, as run.keep_best keeps it).
  const EvalPoint none{0, 0, NAN, NAN, NAN, NAN, NAN};
  const EvalPoint& latest = r.evals.empty() ? none : r.evals.back();
  const EvalPoint& best = r.evals.empty() ? none : *std::max_element(r.evals.begin(), r.evals.end(), ranks_below);
  const TrainingTotals& t = r.totals;
  json summary = {
      {"run", r.run},
      {"episodes", t.episodes},
      {"total_steps", t.steps},
      {"learn_calls", t.learn_calls},
      {"wall_time_s", t.wall_time_s},
      {"steps_per_second", t.wall_time_s > 0 ? t.steps / t.wall_time_s : NAN},
      {"train_return_mean_last10", last.return_mean},
      {"train_success_rate_last10", last.success_rate},
      {"train_collision_rate_last10", last.collision_rate},
      {"eval_episodes", r.eval.size()},
      {"eval_return_mean", evaluated.return_mean},
      {"eval_return_std", evaluated.return_std},
      {"eval_success_rate", evaluated.success_rate},
      {"eval_collision_rate", evaluated.collision_rate},
      {"eval_out_of_bounds_rate", evaluated.out_of_bounds_rate},
      {"evals_during_training", r.evals.size()},
      {"best_eval_episode", best.episode},
      {"best_eval_step", best.step},
      {"best_eval_success_rate", best.success_rate},
      {"best_eval_return_mean", best.return_mean},
      {"last_eval_success_rate", latest.success_rate},
      {"last_eval_return_mean", latest.return_mean},
      {"env_signals", r.env_signals},
      {"provenance", to_json(r.provenance)},
  };
  if (!r.curriculum.empty()) {
    summary["curriculum_stage_episodes"] = r.stage_starts;
    summary["curriculum_difficulty"] = r.curriculum[r.stage_starts.size() - 1];
  }
  write_json(file, summary);
}

void write_eval_summary(const std::filesystem::path& file, const EvalSummary& e) {
  const EpisodeStats s = episode_stats(e.episodes);
  const json summary = {
      {"checkpoint", std::filesystem::absolute(e.checkpoint).lexically_normal().string()},
      {"trained_episodes", e.trained_episodes},
      {"episodes", e.episodes.size()},
      {"return_mean", s.return_mean},
      {"return_std", s.return_std},
      {"success_rate", s.success_rate},
      {"collision_rate", s.collision_rate},
      {"out_of_bounds_rate", s.out_of_bounds_rate},
      {"provenance", to_json(e.provenance)},
  };
  write_json(file, summary);
}

}  // namespace vn::host
