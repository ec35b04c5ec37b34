// What a run does with its steps and episodes besides learning from them: write their
// rows, show its progress, record flight paths, film, evaluate, checkpoint. Each of those
// is an observer in its own file; the trainer calls them in the order it is given them.
#pragma once

#include <cstdint>
#include <vector>
#include <vn/environment.hpp>

namespace vn::host {

struct EpisodeResult;

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // What the env wrote at `step` of episode `episode` (1-based): step 0 is the reset;
  // `last` marks the step that ends the episode (terminated or truncated).
  virtual void on_step(std::int64_t /*episode*/, std::int64_t /*step*/, const EnvStep& /*out*/, bool /*last*/) {}
  virtual void on_episode(const EpisodeResult& /*episode*/) {}
  // Puts what it wrote so far on disk: before a checkpoint that counts it, and when
  // training ends.
  virtual void sync() {}
  // Training has ended (the last episode's on_episode came before).
  virtual void on_training_end() { sync(); }
};

using RunObservers = std::vector<RunObserver*>;

}  // namespace vn::host
