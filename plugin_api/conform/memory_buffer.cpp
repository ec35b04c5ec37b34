#include "memory_buffer.hpp"

namespace vn::conform {

void MemoryBuffer::draw(int n, const Returns& returns, Rng& rng, Batch& out) {
  if (n < 1 || static_cast<std::size_t>(n) > stored_.size()) throw Error("cannot sample more than is stored");
  const auto rows = [](const ImageSpec& s) { return static_cast<Eigen::Index>(s.size()); };
  out.features.resize(spec_.features(), n);
  out.next_features.resize(spec_.features(), n);
  out.rgb.resize(rows(spec_.rgb), n);
  out.next_rgb.resize(rows(spec_.rgb), n);
  out.depth.resize(rows(spec_.depth), n);
  out.next_depth.resize(rows(spec_.depth), n);
  out.actions.resize(stored_.front().action.size(), n);
  out.rewards.resize(n);
  out.terminated.resize(n);
  out.discounts.resize(n);
  out.weights.setOnes(n);
  out.indices.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const auto i = static_cast<std::size_t>(rng.below(stored_.size()));
    const Stored& s = stored_[i];
    // The return (Returns): transitions are added in order, so an episode's next one
    // follows it until one ends it.
    float reward = 0, discount = 1;
    std::size_t last = i;
    for (int step = 0; step < returns.steps; ++step) {
      last = i + static_cast<std::size_t>(step);
      reward += discount * stored_[last].reward;
      discount *= returns.gamma;
      if (stored_[last].ends || last + 1 == stored_.size()) break;
    }
    const Stored& end = stored_[last];
    out.indices[static_cast<std::size_t>(j)] = static_cast<std::int64_t>(i);
    out.features.col(j) = s.obs.features;
    out.next_features.col(j) = end.next_obs.features;
    for (Eigen::Index k = 0; k < out.rgb.rows(); ++k) {
      out.rgb(k, j) = rgb_unit(s.obs.rgb.data[static_cast<std::size_t>(k)]);
      out.next_rgb(k, j) = rgb_unit(end.next_obs.rgb.data[static_cast<std::size_t>(k)]);
    }
    for (Eigen::Index k = 0; k < out.depth.rows(); ++k) {
      out.depth(k, j) = s.obs.depth.data[static_cast<std::size_t>(k)];
      out.next_depth(k, j) = end.next_obs.depth.data[static_cast<std::size_t>(k)];
    }
    out.actions.col(j) = s.action;
    out.rewards[j] = reward;
    out.terminated[j] = end.terminated ? 1.0f : 0.0f;
    out.discounts[j] = discount;
  }
  sampled_indices = out.indices;
}

}  // namespace vn::conform
