// Checks of a replay buffer: what is sampled is what was added, capacity and wrap-around,
// the sampling distribution, importance weights, and a save/load round trip.
//
// Transition k carries k in every field, so a sample says which transition it is. A
// buffer with a `capacity` parameter is checked at capacity 64 unless --set says otherwise.
#include <gtest/gtest.h>

#include <algorithm>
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

// Whether column j of (features, rgb, depth) is `o`, as the store keeps it.
::testing::AssertionResult column_is(const Eigen::MatrixXf& features, const Eigen::MatrixXf& rgb,
                                     const Eigen::MatrixXf& depth, int j, const Observation& o) {
  const float depth_tolerance = 1e-3f * std::max(1.0f, observation_spec().depth_max);
  for (Eigen::Index i = 0; i < o.features.size(); ++i) {
    if (features(i, j) != o.features[i]) return ::testing::AssertionFailure() << "feature " << i;
  }
  for (Eigen::Index i = 0; i < rgb.rows(); ++i) {
    if (std::abs(rgb(i, j) * 255 - o.rgb.data[static_cast<std::size_t>(i)]) > 0.51f) {
      return ::testing::AssertionFailure() << "rgb value " << i;
    }
  }
  for (Eigen::Index i = 0; i < depth.rows(); ++i) {
    if (std::abs(depth(i, j) - o.depth.data[static_cast<std::size_t>(i)]) > depth_tolerance) {
      return ::testing::AssertionFailure() << "depth value " << i;
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult holds_transition(const Batch& batch, int j, int k) {
  if (auto obs = column_is(batch.features, batch.rgb, batch.depth, j, observation_of(k)); !obs) return obs << " of obs";
  auto next = column_is(batch.next_features, batch.next_rgb, batch.next_depth, j, observation_of(k + 1));
  if (!next) return next << " of next_obs";
  const Eigen::VectorXf action = action_of(k);
  for (Eigen::Index i = 0; i < action.size(); ++i) {
    if (batch.actions(i, j) != action[i]) return ::testing::AssertionFailure() << "action " << i;
  }
  if (batch.rewards[j] != 0.5f * static_cast<float>(k)) return ::testing::AssertionFailure() << "reward";
  if (batch.terminated[j] != (k % 5 == 4 ? 1.0f : 0.0f)) return ::testing::AssertionFailure() << "terminated";
  if (batch.discounts.size() != batch.size() || batch.discounts[j] != 1.0f) {
    return ::testing::AssertionFailure() << "discount (γ = 1 for one step by default)";
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult batch_shaped(const Batch& b, int n) {
  const ObservationSpec& s = observation_spec();
  if (b.size() != n || b.features.cols() != n || b.actions.cols() != n || b.weights.size() != n ||
      b.terminated.size() != n || b.discounts.size() != n || b.indices.size() != static_cast<std::size_t>(n)) {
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

// Returns{3, 0.5}: a sample's reward sums up to three rewards of its episode, halved at
// each step (exact in floats), and its next_obs is the one after the last of them. Episodes
// of 5 steps end truncated and terminated in turn; the newest episode is still under way,
// and the buffer has wrapped around.
TEST(Buffer, NStepReturnsSumTheRewardsOfTheirEpisode) {
  auto buffer = make_buffer();
  ASSERT_LE(buffer->capacity(), 100000u) << "set a small capacity with --set to check wrap-around";
  const int kept = static_cast<int>(buffer->capacity());
  const int added = kept + 38 - kept % 5;  // the last 3 begin an episode that goes on
  for (int k = 0; k < added; ++k) {
    const bool last = k % 5 == 4, terminated = last && k % 10 == 9;
    buffer->add({observation_of(k), action_of(k), 0.5f * static_cast<float>(k), observation_of(k + 1), terminated,
                 last && !terminated});
  }
  Rng rng(7);
  Batch batch;
  std::set<int> lengths;
  for (int draw = 0; draw < 40; ++draw) {
    buffer->sample(32, rng, batch, Returns{3, 0.5f});
    ASSERT_TRUE(batch_shaped(batch, 32));
    for (int j = 0; j < batch.size(); ++j) {
      const int k = transition_in(batch, j);
      ASSERT_TRUE(k >= added - kept && k < added) << "sampled a transition not held (" << k << ")";
      const int episode_end = k - k % 5 + 4;  // the index of its episode's last transition
      const int steps = std::min({3, episode_end - k + 1, added - k});
      float reward = 0;
      for (int i = 0; i < steps; ++i) reward += std::ldexp(0.5f * static_cast<float>(k + i), -i);
      const bool terminated = k + steps - 1 == episode_end && episode_end % 10 == 9;
      lengths.insert(steps);
      ASSERT_TRUE(column_is(batch.features, batch.rgb, batch.depth, j, observation_of(k))) << "obs of " << k;
      ASSERT_TRUE(column_is(batch.next_features, batch.next_rgb, batch.next_depth, j, observation_of(k + steps)))
          << "the next_obs of transition " << k << "'s " << steps << "-step return is not observation " << k + steps;
      ASSERT_EQ(batch.rewards[j], reward) << "transition " << k << ": the " << steps << "-step return";
      ASSERT_EQ(batch.terminated[j], terminated ? 1.0f : 0.0f) << "transition " << k;
      ASSERT_EQ(batch.discounts[j], std::ldexp(1.0f, -steps)) << "transition " << k << ": γ^" << steps;
    }
  }
  EXPECT_EQ(lengths, (std::set<int>{1, 2, 3})) << "draws should meet returns of every length";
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
  EXPECT_EQ(x.discounts, y.discounts);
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
