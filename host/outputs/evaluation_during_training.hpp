// run.eval_every = N: after every N-th training episode, run.eval_episodes deterministic
// episodes (Trainer::evaluate, which leaves training as it was), a row of
// eval_during_training.csv and a log line. The best and the last go into summary.json;
// with run.keep_best, the best's policy into best/checkpoint.bin as it is evaluated.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>
#include <vn/logger.hpp>

#include "outputs/run_files.hpp"
#include "train/trainer.hpp"

namespace vn::host {

class EvaluationDuringTraining final : public RunObserver {
 public:
  // `earlier`: a resumed run's evaluations, whose rows eval_during_training.csv of `folder`
  // holds already (and whose best best/ holds, with run.keep_best).
  EvaluationDuringTraining(Trainer& trainer, const Agent& agent, const RunSettings& run,
                           const std::filesystem::path& folder, std::vector<EvalPoint> earlier, Logger& log);
  void on_episode(const EpisodeResult& episode) override;
  void sync() override { csv_.sync(); }
  const std::vector<EvalPoint>& points() const { return points_; }

 private:
  Trainer& trainer_;
  const Agent& agent_;
  std::optional<std::filesystem::path> best_;  // run.keep_best: where the best policy goes
  std::int64_t every_, episodes_;
  std::string worlds_;  // the world_seed column: the eval worlds its episodes fly
  EvalDuringTrainingCsv csv_;
  std::vector<EvalPoint> points_;
  Logger& log_;
};

}  // namespace vn::host
