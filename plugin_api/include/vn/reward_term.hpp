// vn::RewardTerm: one term of the reward. The reward of a step is the weighted sum of the
// configured terms, r = Σ w_i · term_i (Eq. 12), and each term is also logged on its own.
#pragma once

#include <cstddef>
#include <string>
#include <vector>
#include <vn/plugin_base.hpp>
#include <vn/spaces.hpp>

namespace vn {

class RewardTerm : public Plugin {
 public:
  // The env signals this term reads, by name. The host refuses to start when the env does
  // not publish one of them, and otherwise binds each to its position once.
  virtual std::vector<std::string> required_signals() const = 0;

  // Called at the start of every episode, for terms with state.
  virtual void reset() {}

  // The term's value for the step that led from `before` to `now`.
  virtual double compute(const Signals& now, const Signals& before) = 0;

  void bind(std::vector<std::size_t> positions) { positions_ = std::move(positions); }

 protected:
  // The k-th required signal in `signals`.
  double signal(const Signals& signals, std::size_t k) const { return signals[positions_[k]]; }

 private:
  std::vector<std::size_t> positions_;
};

}  // namespace vn
