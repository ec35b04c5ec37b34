// run.checkpoint_every = N: checkpoint.bin after every N-th training episode and when
// training ends, each time after the files of the observers named first are on disk: a
// resumed run needs the rows its checkpoint counts. It comes last among a run's observers.
#pragma once

#include <filesystem>

#include "experiment/experiment.hpp"
#include "train/trainer.hpp"

namespace vn::host {

class PeriodicCheckpoint final : public RunObserver {
 public:
  PeriodicCheckpoint(std::filesystem::path folder, const Trainer& trainer, const Experiment& ex,
                     RunObservers written_first);
  void on_episode(const EpisodeResult& episode) override;
  void on_training_end() override { save(); }

 private:
  void save();

  std::filesystem::path folder_;
  const Trainer& trainer_;
  const Experiment& ex_;
  RunObservers written_first_;
};

}  // namespace vn::host
