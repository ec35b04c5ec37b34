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
  Eigen::RowVectorXf weights;               // 1 × n, importance weights (all 1 unless prioritised)
  std::vector<std::int64_t> indices;        // where each sample lives, for update_priorities

  int size() const { return static_cast<int>(rewards.size()); }
};

class ReplayBuffer : public Plugin {
 public:
  virtual void add(const Transition& transition) = 0;
  virtual std::size_t size() const = 0;
  virtual std::size_t capacity() const = 0;

  // Draws n transitions (n <= size(), else vn::Error) into `out`.
  virtual void sample(int n, Rng& rng, Batch& out) = 0;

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
};

}  // namespace vn
