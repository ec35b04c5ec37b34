// vn::ReplayBuffer: stores transitions and samples batches (Algorithm 1 line 20,
// Algorithm 2 lines 2-6 and 16).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <vector>
#include <vn/plugin_base.hpp>
#include <vn/rng.hpp>
#include <vn/spaces.hpp>

namespace vn {

// One experience e(s, a, r, s'), by reference: the buffer copies what it keeps.
struct Transition {
  const Observation& obs;
  const Eigen::VectorXf& action;
  float reward;
  const Observation& next_obs;
  bool terminated;  // s' is terminal: no bootstrapping from it
  bool truncated;   // the episode was cut at the step limit after this transition
};

// The return a sample's reward is (Algorithm 2 line 12). The paper's is one step: r, then
// γ·Q(s′) with s′ the next observation. With `steps` = n, the n-step return of Sutton &
// Barto (2018, §7.1) and DrQ-v2 (Yarats et al. 2021): a sample's reward is
// r_t + γ·r_{t+1} + … + γ^(k−1)·r_{t+k−1} and its s′ the observation after the last of those,
// where k = n, or fewer where the episode ends (terminated or truncated) or the buffer's
// newest transition comes first. Batch::discounts holds γ^k, so a target is
// reward + discount·(1 − terminated)·Q(s′) whatever k a sample has.
struct Returns {
  int steps = 1;
  float gamma = 1.0f;
};

// A sampled mini-batch laid out for the networks: one column per sample, images as
// floats (RGB scaled to [0, 1], depth in metres), so an agent does no reshuffling.
// A buffer sizes the matrices on the first sample and reuses them afterwards.
struct Batch {
  Eigen::MatrixXf features, next_features;  // feature count × n
  Eigen::MatrixXf rgb, next_rgb;            // (h·w·3) × n, empty without an RGB camera
  Eigen::MatrixXf depth, next_depth;        // (h·w) × n, empty without a depth camera
  Eigen::MatrixXf actions;                  // action size × n
  Eigen::RowVectorXf rewards;               // 1 × n
  Eigen::RowVectorXf terminated;            // 1 × n, 1 where s' is terminal
  Eigen::RowVectorXf discounts;             // 1 × n, γ^k: what the target's bootstrap from s' is worth
  Eigen::RowVectorXf weights;               // 1 × n, importance weights (all 1 unless prioritised)
  std::vector<std::int64_t> indices;        // where each sample lives, for update_priorities

  int size() const { return static_cast<int>(rewards.size()); }
};

class ReplayBuffer : public Plugin {
 public:
  virtual void add(const Transition& transition) = 0;
  virtual std::size_t size() const = 0;
  virtual std::size_t capacity() const = 0;

  // Draws n transitions (n <= size(), else vn::Error) into `out`, their rewards, next
  // observations and discounts those of `returns` (one step, γ = 1, unless asked).
  void sample(int n, Rng& rng, Batch& out, const Returns& returns = {}) { draw(n, returns, rng, out); }

  // Prioritised buffers weight samples and take new priorities from the agent's TD errors.
  virtual bool prioritized() const { return false; }
  virtual void update_priorities(std::span<const std::int64_t> indices,
                                 std::span<const float> td_errors) {
    (void)indices;
    (void)td_errors;
  }

  // Part of a run's checkpoint. load() of a truncated or foreign stream throws vn::Error.
  virtual void save(std::ostream& out) const = 0;
  virtual void load(std::istream& in) = 0;

 protected:
  // What sample() does, for a buffer to implement: TransitionStore::gather sums the returns
  // for a buffer that keeps its transitions there. A buffer that cannot sum them throws
  // vn::Error for returns.steps > 1, naming itself.
  virtual void draw(int n, const Returns& returns, Rng& rng, Batch& out) = 0;
};

}  // namespace vn
