// vn::Agent: picks actions and learns from replay batches (Algorithm 1 line 14 and
// line 22, which runs Algorithm 2).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>
#include <vn/plugin_base.hpp>
#include <vn/replay_buffer.hpp>
#include <vn/rng.hpp>
#include <vn/spaces.hpp>

namespace vn {

class Agent : public Plugin {
 public:
  // The deterministic policy μ(s), within the action bounds of Context::action for any
  // observation: a function of `obs` (and of what begin_episode set) alone, so no noise and
  // nothing that changes from call to call (learn() and load() may change it). The host adds
  // exploration (ε-greedy and noise) itself. Only a baseline that learns nothing may draw at
  // random on purpose, as `random` does, from its Context seed.
  virtual void policy(const Observation& obs, Eigen::VectorXf& action) = 0;

  // Called before each episode's first policy(), in training and evaluation, with a seed of
  // that episode's own (the same on a rerun of the run, another for every episode). A policy
  // with a per-episode state starts it here: a frame stack or a recurrent state is cleared, a
  // scripted guide draws the detour it flies this episode. Most agents keep nothing.
  virtual void begin_episode(std::uint64_t /*seed*/) {}

  // Names of the statistics learn() reports (e.g. critic_loss), in the order it writes them.
  virtual std::vector<std::string> stat_names() const { return {}; }

  // One learning step on a batch from `buffer`; writes stat_names().size() values to
  // `stats`. An agent that has too few transitions for a batch returns without learning.
  virtual void learn(ReplayBuffer& buffer, Rng& rng, std::span<double> stats) = 0;

  // Networks, optimiser state and counters, for checkpoints.
  virtual void save(std::ostream& out) const = 0;
  virtual void load(std::istream& in) = 0;
};

}  // namespace vn
