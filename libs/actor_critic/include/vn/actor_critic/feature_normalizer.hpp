// Running mean and variance of the state features, and features scaled by them: what the
// networks see when agent.params.normalize_features is on.
//
// The drone's features span four orders of magnitude (a quaternion's parts under 1,
// positions and the remaining distance near 100 m, one-tick accelerations spiking to
// hundreds of m/s²); entering FC4 raw, the large ones dominate its first products and
// Adam's early steps. Each feature becomes (x − mean) / (std + 1e-3), clipped to ±10, as
// Stable-Baselines3's VecNormalize does. The statistics are updated only by learn(), from
// the states of each sampled batch (Chan et al.'s parallel update), so they follow what
// the networks train on and stay frozen wherever learning stops — in evaluation.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vn/error.hpp>
#include <vn/nn/matrix.hpp>
#include <vn/nn/serialize.hpp>

namespace vn::actor_critic {

class FeatureNormalizer {
 public:
  explicit FeatureNormalizer(Eigen::Index features)
      : mean_(Eigen::VectorXd::Zero(features)),
        m2_(Eigen::VectorXd::Zero(features)),
        shift_(Eigen::VectorXf::Zero(features)),
        scale_(Eigen::VectorXf::Ones(features)) {}

  // Adds the columns of `batch` (features × samples) to the statistics. Allocates nothing.
  void update(nn::View batch) {
    if (batch.cols() == 0) return;
    const double n = static_cast<double>(batch.cols()), total = count_ + n;
    for (Eigen::Index i = 0; i < batch.rows(); ++i) {
      double mean = 0, m2 = 0;
      for (Eigen::Index j = 0; j < batch.cols(); ++j) mean += batch(i, j);
      mean /= n;
      for (Eigen::Index j = 0; j < batch.cols(); ++j) m2 += (batch(i, j) - mean) * (batch(i, j) - mean);
      const double delta = mean - mean_[i];
      mean_[i] += delta * n / total;
      m2_[i] += m2 + delta * delta * count_ * n / total;
    }
    count_ = total;
    refresh();
  }

  // `in` scaled into `into`; unchanged until the first update().
  nn::View apply(nn::View in, nn::Buffer& into) const {
    nn::MutableView out = into.resize(in.rows(), in.cols());
    if (count_ == 0) out = in;
    else out = ((in.colwise() - shift_).array().colwise() * scale_.array()).cwiseMax(-kClip).cwiseMin(kClip).matrix();
    return into.view();
  }

  // The statistics as they are, in double: rounded to float (as checkpoints of version 3
  // held them), a reloaded scale could differ from the one in memory in its last bit, and a
  // resumed run or `vnhost eval` of a checkpoint drifted from the run that wrote it.
  void save(nn::StateWriter& w) const {
    w.put(count_);
    w.put(static_cast<std::uint64_t>(mean_.size()));
    for (Eigen::Index i = 0; i < mean_.size(); ++i) {
      w.put(mean_[i]);
      w.put(m2_[i]);
    }
  }
  void load(nn::StateReader& r) {
    count_ = r.f64();
    if (const std::uint64_t n = r.u64(); n != static_cast<std::uint64_t>(mean_.size())) {
      throw Error("the checkpoint's feature statistics are of " + std::to_string(n) + " features; this agent has " +
                  std::to_string(mean_.size()) + ": it was saved for another env");
    }
    for (Eigen::Index i = 0; i < mean_.size(); ++i) {
      mean_[i] = r.f64();
      m2_[i] = r.f64();
    }
    if (count_ > 0) refresh();
  }

 private:
  static constexpr float kClip = 10;
  void refresh() {
    for (Eigen::Index i = 0; i < mean_.size(); ++i) {
      shift_[i] = static_cast<float>(mean_[i]);
      scale_[i] = static_cast<float>(1 / (std::sqrt(m2_[i] / count_) + 1e-3));
    }
  }

  double count_ = 0;
  Eigen::VectorXd mean_, m2_;  // per feature: the mean, and the sum of squared deviations
  Eigen::VectorXf shift_, scale_;  // what apply() uses: the mean and 1 / (std + 1e-3)
};

}  // namespace vn::actor_critic
