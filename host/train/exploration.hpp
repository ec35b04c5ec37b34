// Exploration during training (Algorithm 1, lines 14-16): decaying ε-greedy action
// selection, Gaussian noise N(0, σ) on the chosen action, and clipping to the bounds.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vn/rng.hpp>
#include <vn/spaces.hpp>

#include "experiment/settings.hpp"

namespace vn::host {

class Exploration {
 public:
  Exploration(const ExplorationSettings& settings, const ActionSpec& action);

  // ε for the episode with this 0-based index.
  double epsilon(std::int64_t episode) const;

  // Line 14: true when this step takes a random action instead of the policy's.
  bool explores(double epsilon, Rng& rng) const { return epsilon > 0 && rng.uniform() < epsilon; }

  // exploration.epsilon_per: episode: ε is drawn once an episode, for all its steps.
  bool per_episode() const { return settings_.per_episode; }

  // A uniform random action within the middle of the bounds ± random_scale × half the range
  // (the whole range at 1, drawn exactly as before the setting existed).
  void random_action(Eigen::VectorXf& action, Rng& rng) const;

  // Lines 15-16: adds N(0, σ·(high−low)/2) to each entry, then clips to [low, high].
  // σ is a fraction of half the range, as sfujim/TD3's expl_noise is of max_action.
  void add_noise_and_clip(Eigen::VectorXf& action, Rng& rng) const;

 private:
  ExplorationSettings settings_;
  Eigen::VectorXf low_, high_, noise_std_;
};

}  // namespace vn::host
