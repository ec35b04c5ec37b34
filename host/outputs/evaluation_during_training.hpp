// run.eval_every = N: after every N-th training episode, run.eval_episodes deterministic
// episodes (Trainer::evaluate, which leaves training as it was), a row of
// eval_during_training.csv and a log line. The best and the last go into summary.json.
#pragma once

#include <filesystem>
#include <vector>
#include <vn/logger.hpp>

#include "outputs/run_files.hpp"
#include "train/trainer.hpp"

namespace vn::host {

class EvaluationDuringTraining final : public RunObserver {
 public:
  // `earlier`: a resumed run's evaluations, whose rows `csv` holds already.
  EvaluationDuringTraining(Trainer& trainer, const RunSettings& run, const std::filesystem::path& csv,
                           std::vector<EvalPoint> earlier, Logger& log);
  void on_episode(const EpisodeResult& episode) override;
  void sync() override { csv_.sync(); }
  const std::vector<EvalPoint>& points() const { return points_; }

 private:
  Trainer& trainer_;
  std::int64_t every_, episodes_;
  std::string worlds_;  // the world_seed column: the eval worlds its episodes fly
  EvalDuringTrainingCsv csv_;
  std::vector<EvalPoint> points_;
  Logger& log_;
};

}  // namespace vn::host
