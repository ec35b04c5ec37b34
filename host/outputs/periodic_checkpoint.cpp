#include "outputs/periodic_checkpoint.hpp"

#include "outputs/checkpoint.hpp"

namespace vn::host {

PeriodicCheckpoint::PeriodicCheckpoint(std::filesystem::path folder, const Trainer& trainer, const Experiment& ex,
                                       RunObservers written_first)
    : folder_(std::move(folder)), trainer_(trainer), ex_(ex), written_first_(std::move(written_first)) {}

void PeriodicCheckpoint::on_episode(const EpisodeResult& episode) {
  if (ex_.spec.run.checkpoint_every > 0 && episode.episode % ex_.spec.run.checkpoint_every == 0) save();
}

void PeriodicCheckpoint::save() {
  for (RunObserver* o : written_first_) o->sync();
  write_checkpoint(folder_, trainer_.state(), *ex_.agent, *ex_.buffer);
}

}  // namespace vn::host
