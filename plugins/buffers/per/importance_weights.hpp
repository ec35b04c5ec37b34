// Importance-sampling weights of prioritised replay (Schaul et al. 2016, Section 3.4).
#pragma once

#include <Eigen/Core>
#include <span>

namespace vn::per {

// w_i = (N·P(i))^−β / max_j w_j with P(i) = v_i / Σ_k v_k (v = p^α, the sum-tree's leaves)
// and the max over every stored transition, as OpenAI baselines does. The max belongs to the
// least v, so w_i = (v_i / v_min)^−β: N and Σ v cancel, and every weight lies in (0, 1].
inline void importance_weights(std::span<const float> v, float v_min, float beta, Eigen::RowVectorXf& out) {
  const Eigen::Map<const Eigen::ArrayXf> values(v.data(), static_cast<Eigen::Index>(v.size()));
  out.resize(values.size());
  out.array() = ((values / v_min).log() * -beta).exp().transpose();
}

}  // namespace vn::per
