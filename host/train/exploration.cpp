#include "train/exploration.hpp"

#include <algorithm>
#include <cmath>

namespace vn::host {

Exploration::Exploration(const ExplorationSettings& settings, const ActionSpec& action)
    : settings_(settings),
      low_(action.low),
      high_(action.high),
      noise_std_(static_cast<float>(settings.noise_sigma) * (action.high - action.low) / 2) {}

double Exploration::epsilon(std::int64_t episode) const {
  const double start = settings_.epsilon_start;
  const double end = settings_.epsilon_end;
  const auto decay = settings_.epsilon_decay_episodes;
  const std::string& schedule = settings_.epsilon_schedule;
  if (schedule == "constant") return start;
  if (episode >= decay) return end;
  const double progress = static_cast<double>(episode) / static_cast<double>(decay);
  if (schedule == "step") return start;
  if (schedule == "exponential") return start * std::pow(end / start, progress);
  return start + (end - start) * progress;  // linear
}

void Exploration::random_action(Eigen::VectorXf& action, Rng& rng) const {
  action.resize(low_.size());
  const double scale = settings_.random_scale;
  for (Eigen::Index i = 0; i < action.size(); ++i) {
    if (scale == 1) {
      action[i] = static_cast<float>(rng.uniform(low_[i], high_[i]));
      continue;
    }
    const double middle = (low_[i] + high_[i]) / 2.0, half = scale * (high_[i] - low_[i]) / 2.0;
    action[i] = static_cast<float>(rng.uniform(middle - half, middle + half));
  }
}

void Exploration::add_noise_and_clip(Eigen::VectorXf& action, Rng& rng) const {
  if (settings_.noise_sigma > 0) {
    for (Eigen::Index i = 0; i < action.size(); ++i) action[i] += static_cast<float>(noise_std_[i] * rng.normal());
  }
  action = action.cwiseMax(low_).cwiseMin(high_);
}

}  // namespace vn::host
