// run.on_non_finite: every value a plugin hands the training loop is checked for NaN and
// infinity as it arrives: the env's features, depth image and signals after reset and
// step, the agent's (or the guide's) action, each reward term, the weighted reward, and
// the statistics of each learn() call. A NaN that gets into the buffer or the networks
// spoils every later episode without a word, and a run that exits 0 with `-nan` returns
// is worse than one that stops: so by default (`error`) the run stops at the first one,
// with one line naming the plugin, the value, the episode and the step; the episodes
// finished before it stay in episodes.csv and the last checkpoint stays whole. `warn`
// says so (the first few times) and goes on.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>
#include <vn/environment.hpp>
#include <vn/logger.hpp>

#include "experiment/experiment.hpp"

namespace vn::host {

class FiniteChecks {
 public:
  explicit FiniteChecks(const Experiment& ex);

  // Where the values come from: the episode (1-based, training or evaluation) and step
  // (0: the reset).
  void at(std::int64_t episode, std::int64_t step, bool evaluating) {
    episode_ = episode;
    step_ = step;
    evaluating_ = evaluating;
  }
  void env_wrote(const EnvStep& out, const char* call);                // call: "reset" or "step"
  void action(const Eigen::VectorXf& action, const std::string& who);  // who: "agent 'td3'"
  void reward_term(std::size_t term, double value);
  void reward(double weighted_sum);
  void learn_stats(const std::vector<double>& stats);

  // The plugins by role and name ("agent 'td3'"), for messages about them.
  const std::string& env() const { return env_; }
  const std::string& agent() const { return agent_; }
  const std::string& guide() const { return guide_; }
  const std::string& buffer() const { return buffer_; }
  const std::string& reward_term_plugin(std::size_t term) const { return reward_labels_[term]; }

 private:
  void found(const std::string& what, double value);

  const Experiment& ex_;
  const std::vector<std::string>& features_;
  const std::vector<std::string>& signals_;
  std::vector<std::string> stat_names_;
  std::string env_, agent_, guide_, buffer_;
  std::vector<std::string> reward_plugins_;
  std::vector<std::string> reward_labels_;  // "reward term 'x' (plugin 'distance')"
  std::int64_t episode_ = 0, step_ = 0;
  bool evaluating_ = false;
  int warned_ = 0;
};

}  // namespace vn::host
