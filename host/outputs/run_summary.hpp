// What a run and an evaluation sum up at the end: summary.json of a run folder, eval.json
// of `vnhost eval`, and the statistics of a set of episodes both are made of.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "outputs/provenance.hpp"
#include "outputs/run_files.hpp"
#include "train/trainer.hpp"

namespace vn::host {

// Over a set of episodes; NaN for none. return_std is the population std (÷ n).
struct EpisodeStats {
  double return_mean = NAN, return_std = NAN;
  double success_rate = NAN, collision_rate = NAN, out_of_bounds_rate = NAN;
};
EpisodeStats episode_stats(const std::vector<EpisodeResult>& episodes);

struct RunSummary {
  std::string run;
  TrainingTotals totals;
  std::vector<EpisodeResult> last_training;  // the last 10 training episodes
  std::vector<EpisodeResult> eval;           // run.eval_episodes after training
  std::vector<EvalPoint> evals;              // run.eval_every's, during training
  std::vector<std::string> env_signals;      // what the env publishes: a report shows success only where it can be
  std::vector<double> curriculum;            // run.curriculum's difficulties; empty: none
  std::vector<std::int64_t> stage_starts;    // with one, the training episode each stage reached began with
  Provenance provenance;
};

// summary.json, written atomically and last: a run with one is finished (run_finished).
// Non-finite figures (no episodes of a kind) are null.
void write_run_summary(const std::filesystem::path& file, const RunSummary& summary);

// eval.json of `vnhost eval`.
struct EvalSummary {
  std::filesystem::path checkpoint;  // the run folder evaluated
  std::int64_t trained_episodes = 0;
  std::vector<EpisodeResult> episodes;
  Provenance provenance;
};
void write_eval_summary(const std::filesystem::path& file, const EvalSummary& summary);

}  // namespace vn::host
