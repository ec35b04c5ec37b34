// What the buffer tests share: specs, observations that say which step they are, episodes
// added as the trainer adds them, and the check that a batch column is what was added.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <vector>
#include <vn/replay_buffer.hpp>

namespace vn::test {

inline ObservationSpec spec_with_images(int width = 4, int height = 3) {
  ObservationSpec s;
  s.rgb = {width, height, 3};
  s.depth = {width, height, 1};
  s.depth_max = 100;
  s.feature_names = {"a", "b"};
  return s;
}

inline ObservationSpec features_only(int features = 1) {
  ObservationSpec s;
  for (int i = 0; i < features; ++i) s.feature_names.push_back("f" + std::to_string(i));
  return s;
}

inline ActionSpec action_spec(int size = 1) {
  ActionSpec a;
  for (int i = 0; i < size; ++i) a.names.push_back("u" + std::to_string(i));
  a.low = Eigen::VectorXf::Constant(size, -1);
  a.high = Eigen::VectorXf::Constant(size, 1);
  return a;
}

// Observation number k: every value a function of k, so a sample says which it is.
inline Observation observation(const ObservationSpec& spec, int k) {
  Observation o;
  o.resize(spec);
  for (int i = 0; i < o.features.size(); ++i) o.features[i] = i % 2 ? float(-k) : float(k);
  for (std::size_t i = 0; i < o.rgb.data.size(); ++i) o.rgb.data[i] = static_cast<std::uint8_t>((k * 7 + i) % 256);
  for (std::size_t i = 0; i < o.depth.data.size(); ++i) {
    o.depth.data[i] = std::min(float(k) + 0.25f * float(i), spec.depth_max);
  }
  return o;
}

// A transition as added, kept by value to compare samples with.
struct Added {
  Observation obs, next_obs;
  Eigen::VectorXf action;
  float reward;
  bool terminated, truncated;
};

// Adds episodes as the trainer does: the obs of each step is the next_obs of the step
// before; an episode ends terminated or truncated and the next starts with a fresh obs.
// Observation numbers run on across episodes (an episode's first obs is a new number).
class EpisodeWriter {
 public:
  // `sink`: a ReplayBuffer or a TransitionStore.
  template <class Sink>
  EpisodeWriter(Sink& sink, const ObservationSpec& spec, int action_size = 1)
      : add_([&sink](const Transition& t) { sink.add(t); }), spec_(spec), action_size_(action_size) {}

  // One episode of `steps` transitions; the last is terminated or else truncated.
  void episode(int steps, bool terminated) {
    Observation obs = observation(spec_, next_++);
    for (int t = 0; t < steps; ++t) {
      const bool last = t == steps - 1;
      Observation next = observation(spec_, next_++);
      const int k = static_cast<int>(added.size());
      Eigen::VectorXf action = Eigen::VectorXf::LinSpaced(action_size_, 0.001f * k, 0.002f * k);
      added.push_back({obs, next, action, 10.0f * k, last && terminated, last && !terminated});
      const Added& a = added.back();
      add_({a.obs, a.action, a.reward, a.next_obs, a.terminated, a.truncated});
      obs = std::move(next);
    }
  }

  std::vector<Added> added;  // by serial: the k-th transition added is serial k

 private:
  std::function<void(const Transition&)> add_;
  ObservationSpec spec_;
  int action_size_;
  int next_ = 0;
};

// Half a depth step: the most a stored depth differs from the one added (plus float rounding).
inline float depth_tolerance(const ObservationSpec& spec) { return spec.depth_max / 65535 * 0.5f + 1e-5f; }

// Column j of `batch` equals `a` field by field (depth within its quantisation error).
inline void expect_column_is(const Batch& batch, int j, const Added& a, const ObservationSpec& spec) {
  for (int i = 0; i < batch.features.rows(); ++i) {
    ASSERT_EQ(batch.features(i, j), a.obs.features[i]);
    ASSERT_EQ(batch.next_features(i, j), a.next_obs.features[i]);
  }
  ASSERT_EQ(batch.rgb.rows(), static_cast<Eigen::Index>(a.obs.rgb.data.size()));
  for (int i = 0; i < batch.rgb.rows(); ++i) {
    ASSERT_FLOAT_EQ(batch.rgb(i, j), a.obs.rgb.data[i] / 255.0f);
    ASSERT_FLOAT_EQ(batch.next_rgb(i, j), a.next_obs.rgb.data[i] / 255.0f);
  }
  ASSERT_EQ(batch.depth.rows(), static_cast<Eigen::Index>(a.obs.depth.data.size()));
  for (int i = 0; i < batch.depth.rows(); ++i) {
    ASSERT_NEAR(batch.depth(i, j), a.obs.depth.data[i], depth_tolerance(spec));
    ASSERT_NEAR(batch.next_depth(i, j), a.next_obs.depth.data[i], depth_tolerance(spec));
  }
  for (int i = 0; i < batch.actions.rows(); ++i) ASSERT_EQ(batch.actions(i, j), a.action[i]);
  ASSERT_EQ(batch.rewards[j], a.reward);
  ASSERT_EQ(batch.terminated[j], a.terminated ? 1.0f : 0.0f);
}

}  // namespace vn::test
