// Checks of a replay buffer: what is sampled is what was added, capacity and wrap-around,
// the sampling distribution, importance weights, and a save/load round trip.
//
// Transition k carries k in every field, so a sample says which transition it is. A
// buffer with a `capacity` parameter is checked at capacity 64 unless --set says otherwise.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "conform.hpp"

namespace vn::conform {
namespace {

constexpr int kCapacity = 64;

std::shared_ptr<ReplayBuffer> make_buffer() { return make<ReplayBuffer>(params({"capacity=64"})); }

Observation observation_of(int k) {
  const ObservationSpec& spec = observation_spec();
  Observation o;
  o.resize(spec);
  for (Eigen::Index i = 0; i < o.features.size(); ++i) o.features[i] = static_cast<float>(k) + 0.125f * i;
  for (std::size_t i = 0; i < o.rgb.data.size(); ++i) o.rgb.data[i] = static_cast<std::uint8_t>((k * 31 + i * 7) % 256);
  for (std::size_t i = 0; i < o.depth.data.size(); ++i) {
    o.depth.data[i] = std::fmod(0.37f * static_cast<float>(k) + 0.11f * i, spec.depth_max);
  }
  return o;
}

Eigen::VectorXf action_of(int k) {
  const ActionSpec& a = action_spec();
  Eigen::VectorXf action(a.size());
  for (int i = 0; i < a.size(); ++i) {
    action[i] = a.low[i] + (a.high[i] - a.low[i]) * static_cast<float>((k * 13 + i * 5) % 97) / 96.0f;
  }
  return action;
}

// Episodes of 5 steps, the last one terminal: the store may share frames within an episode.
void add_transitions(ReplayBuffer& buffer, int from, int to) {
  for (int k = from; k < to; ++k) {
    const bool last = k % 5 == 4;
    buffer.add({observation_of(k), action_of(k), 0.5f * static_cast<float>(k), observation_of(k + 1), last, false});
  }
}

// Which transition column j of the batch holds, or -1 when no field says the same.
int transition_in(const Batch& batch, int j) { return static_cast<int>(std::lround(batch.features(0, j))); }

::testing::AssertionResult holds_transition(const Batch& batch, int j, int k) {
  const Observation obs = observation_of(k), next = observation_of(k + 1);
  const Eigen::VectorXf action = action_of(k);
  const float depth_tolerance = 1e-3f * std::max(1.0f, observation_spec().depth_max);
  for (Eigen::Index i = 0; i < obs.features.size(); ++i) {
    if (batch.features(i, j) != obs.features[i]) return ::testing::AssertionFailure() << "feature " << i << " of obs";
    if (batch.next_features(i, j) != next.features[i]) {
      return ::testing::AssertionFailure() << "feature " << i << " of next_obs";
    }
  }
  for (Eigen::Index i = 0; i < batch.rgb.rows(); ++i) {
    if (std::abs(batch.rgb(i, j) * 255 - obs.rgb.data[static_cast<std::size_t>(i)]) > 0.51f) {
      return ::testing::AssertionFailure() << "rgb value " << i << " of obs";
    }
    if (std::abs(batch.next_rgb(i, j) * 255 - next.rgb.data[static_cast<std::size_t>(i)]) > 0.51f) {
      return ::testing::AssertionFailure() << "rgb value " << i << " of next_obs";
    }
  }
  for (Eigen::Index i = 0; i < batch.depth.rows(); ++i) {
    if (std::abs(batch.depth(i, j) - obs.depth.data[static_cast<std::size_t>(i)]) > depth_tolerance) {
      return ::testing::AssertionFailure() << "depth value " << i << " of obs";
    }
    if (std::abs(batch.next_depth(i, j) - next.depth.data[static_cast<std::size_t>(i)]) > depth_tolerance) {
      return ::testing::AssertionFailure() << "depth value " << i << " of next_obs";
    }
  }
  for (Eigen::Index i = 0; i < action.size(); ++i) {
    if (batch.actions(i, j) != action[i]) return ::testing::AssertionFailure() << "action " << i;
  }
  if (batch.rewards[j] != 0.5f * static_cast<float>(k)) return ::testing::AssertionFailure() << "reward";
  if (batch.terminated[j] != (k % 5 == 4 ? 1.0f : 0.0f)) return ::testing::AssertionFailure() << "terminated";
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult batch_shaped(const Batch& b, int n) {
  const ObservationSpec& s = observation_spec();
  if (b.size() != n || b.features.cols() != n || b.actions.cols() != n || b.weights.size() != n ||
      b.terminated.size() != n || b.indices.size() != static_cast<std::size_t>(n)) {
    return ::testing::AssertionFailure() << "the batch does not hold " << n << " samples in every field";
  }
  if (b.features.rows() != s.features() || b.rgb.rows() != static_cast<Eigen::Index>(s.rgb.size()) ||
      b.depth.rows() != static_cast<Eigen::Index>(s.depth.size()) || b.actions.rows() != action_spec().size()) {
    return ::testing::AssertionFailure() << "batch rows differ from the specs";
  }
  return ::testing::AssertionSuccess();
}

TEST(Buffer, SampledTransitionsEqualWhatWasAdded) {
  auto buffer = make_buffer();
  add_transitions(*buffer, 0, 40);
  ASSERT_EQ(buffer->size(), 40u);
  Rng rng(1);
  Batch batch;
  for (int draw = 0; draw < 10; ++draw) {
    buffer->sample(32, rng, batch);
    ASSERT_TRUE(batch_shaped(batch, 32));
    for (int j = 0; j < batch.size(); ++j) {
      const int k = transition_in(batch, j);
      ASSERT_TRUE(k >= 0 && k < 40) << "sampled a transition that was never added (" << k << ")";
      ASSERT_TRUE(holds_transition(batch, j, k)) << "transition " << k << " came back changed";
    }
  }
}

TEST(Buffer, CapacityHoldsAndTheOldestAreOverwritten) {
  auto buffer = make_buffer();
  const std::size_t capacity = buffer->capacity();
  ASSERT_GT(capacity, 0u);
  ASSERT_LE(capacity, 100000u) << "set a small capacity with --set to check wrap-around";
  const int total = static_cast<int>(capacity) + 23;
  add_transitions(*buffer, 0, total);
  EXPECT_EQ(buffer->size(), capacity);
  Rng rng(2);
  Batch batch;
  std::set<int> seen;
  for (int draw = 0; draw < 40; ++draw) {
    buffer->sample(static_cast<int>(std::min<std::size_t>(capacity, 32)), rng, batch);
    for (int j = 0; j < batch.size(); ++j) {
      const int k = transition_in(batch, j);
      ASSERT_GE(k, total - static_cast<int>(capacity)) << "an overwritten transition was sampled";
      ASSERT_LT(k, total);
      ASSERT_TRUE(holds_transition(batch, j, k)) << "transition " << k << " came back changed after wrap-around";
      seen.insert(k);
    }
  }
  EXPECT_GT(seen.size(), capacity / 2) << "sampling reaches only part of the buffer";
}

TEST(Buffer, SamplingMoreThanItHoldsIsAnError) {
  auto buffer = make_buffer();
  add_transitions(*buffer, 0, 3);
  Rng rng(3);
  Batch batch;
  EXPECT_THROW(buffer->sample(4, rng, batch), Error);
}

TEST(Buffer, WeightsLieInZeroToOne) {
  auto buffer = make_buffer();
  add_transitions(*buffer, 0, kCapacity);
  Rng rng(4);
  Batch batch;
  for (int draw = 0; draw < 20; ++draw) {
    buffer->sample(16, rng, batch);
    if (buffer->prioritized()) {
      std::vector<float> errors(batch.indices.size());
      for (std::size_t j = 0; j < errors.size(); ++j) errors[j] = static_cast<float>(rng.uniform(0, 5));
      buffer->update_priorities(batch.indices, errors);
    }
    for (int j = 0; j < batch.size(); ++j) {
      ASSERT_GT(batch.weights[j], 0.0f);
      ASSERT_LE(batch.weights[j], 1.0f);
    }
  }
}

// Uniform: a chi-square test over the stored transitions. Prioritised: transitions given
// higher priorities are sampled more often, and weighted less.
TEST(Buffer, SamplingFollowsTheDeclaredDistribution) {
  auto buffer = make_buffer();
  const int n = 20;
  add_transitions(*buffer, 0, n);
  Rng rng(5);
  Batch batch;
  if (buffer->prioritized()) {
    // Transition k gets TD error k + 1, through the indices the buffer reports.
    for (int round = 0; round < 50; ++round) {
      buffer->sample(n, rng, batch);
      std::vector<float> errors;
      for (int j = 0; j < batch.size(); ++j) errors.push_back(static_cast<float>(transition_in(batch, j) + 1));
      buffer->update_priorities(batch.indices, errors);
    }
  }
  std::map<int, int> counts;
  std::map<int, float> weights;
  const int draws = 2000;
  for (int d = 0; d < draws; ++d) {
    buffer->sample(n, rng, batch);
    for (int j = 0; j < batch.size(); ++j) {
      ++counts[transition_in(batch, j)];
      weights[transition_in(batch, j)] = batch.weights[j];
    }
  }
  if (!buffer->prioritized()) {
    const double expected = draws * n / double(n);
    double chi2 = 0;
    for (int k = 0; k < n; ++k) chi2 += std::pow(counts[k] - expected, 2) / expected;
    EXPECT_LT(chi2, 43.8) << "not uniform (99.9th percentile of chi-square, 19 degrees of freedom)";
    return;
  }
  // Priorities rise with k: so must the sampling frequency, and the weights must fall.
  EXPECT_GT(counts[n - 1], 2 * counts[0]) << "priority " << n << " is sampled about as often as priority 1";
  int ordered = 0;
  for (int k = 0; k + 1 < n; ++k) ordered += counts[k + 1] >= counts[k] * 0.9;
  EXPECT_GE(ordered, n - 4) << "sampling frequency does not follow the priorities";
  EXPECT_LT(weights[n - 1], weights[0]) << "the most sampled transition must weigh least";
}

TEST(Buffer, SaveLoadGivesIdenticalSamples) {
  auto buffer = make_buffer();
  add_transitions(*buffer, 0, kCapacity + 9);
  std::stringstream saved;
  buffer->save(saved);
  auto restored = make_buffer();
  restored->load(saved);
  EXPECT_EQ(restored->size(), buffer->size());
  Rng a(6), b(6);
  Batch x, y;
  buffer->sample(16, a, x);
  restored->sample(16, b, y);
  EXPECT_EQ(x.features, y.features);
  EXPECT_EQ(x.rgb, y.rgb);
  EXPECT_EQ(x.depth, y.depth);
  EXPECT_EQ(x.actions, y.actions);
  EXPECT_EQ(x.rewards, y.rewards);
  EXPECT_EQ(x.weights, y.weights);
  EXPECT_EQ(x.indices, y.indices);

  const std::string bytes = saved.str();
  std::stringstream truncated(bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(make_buffer()->load(truncated), Error) << "a truncated checkpoint must be a vn::Error";
  std::stringstream garbage("not a buffer checkpoint at all");
  EXPECT_THROW(make_buffer()->load(garbage), Error) << "a foreign stream must be a vn::Error";
}

}  // namespace
}  // namespace vn::conform
