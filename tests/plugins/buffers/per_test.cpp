// The per buffer against Schaul et al. 2016 computed by hand: sampling frequencies follow
// p^α / Σ p^α and every batch is stratified, importance weights equal (N·P(i))^−β / max_j w_j
// with β annealed to 1, new transitions enter with the largest priority, an overwritten
// index never takes a stale priority, and checkpoints round-trip.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <vn/params_yaml.hpp>

#include "buffer_test_support.hpp"
#include "plugin_test_support.hpp"

namespace {

using vn::test::action_spec;
using vn::test::observation;

struct PerParams {
  int capacity;
  double alpha = 0.6, beta0 = 0.4;
  std::int64_t beta_steps = 100000;
  double epsilon = 1e-6;
};

std::shared_ptr<vn::ReplayBuffer> make_per(const PerParams& pp, const vn::ObservationSpec& spec) {
  return vn::test::make_plugin<vn::ReplayBuffer>(
      "per",
      [&](vn::Params& p) {
        p.set("capacity", std::int64_t{pp.capacity});
        p.set("alpha", pp.alpha);
        p.set("beta0", pp.beta0);
        p.set("beta_steps", pp.beta_steps);
        p.set("epsilon", pp.epsilon);
      },
      spec, action_spec());
}

// Transitions first..last-1, transition k from observation k to k + 1 (one episode).
void add_range(vn::ReplayBuffer& buffer, const vn::ObservationSpec& spec, int first, int last) {
  const Eigen::VectorXf action = Eigen::VectorXf::Zero(1);
  for (int k = first; k < last; ++k) {
    const vn::Observation obs = observation(spec, k), next = observation(spec, k + 1);
    buffer.add({obs, action, float(k), next, false, false});
  }
}

// P(i) = p_i^α / Σ_k p_k^α with p = |δ| + ε, in double.
std::vector<double> probabilities(const std::vector<float>& td, double alpha, double epsilon) {
  std::vector<double> v;
  double sum = 0;
  for (float d : td) sum += v.emplace_back(std::pow(std::abs(double(d)) + epsilon, alpha));
  for (double& x : v) x /= sum;
  return v;
}

// With all priorities equal, a batch of size() stratified draws takes every leaf once, in
// order: the serials 0..n-1 of a buffer that has not wrapped.
std::vector<std::int64_t> every_index(vn::ReplayBuffer& buffer) {
  vn::Rng rng(1);
  vn::Batch batch;
  buffer.sample(static_cast<int>(buffer.size()), rng, batch);
  return batch.indices;
}

TEST(Per, SampledTransitionsEqualWhatWasAddedAlsoAfterWrapAround) {
  const auto spec = vn::test::spec_with_images();
  auto buffer = make_per({.capacity = 10}, spec);
  EXPECT_TRUE(buffer->prioritized());
  vn::test::EpisodeWriter writer(*buffer, spec);
  for (int e = 0; e < 9; ++e) writer.episode(1 + e % 4, e % 2 == 1);
  vn::Rng rng(2);
  vn::Batch batch;
  buffer->sample(10, rng, batch);
  for (int j = 0; j < batch.size(); ++j) {
    const std::int64_t serial = batch.indices[static_cast<std::size_t>(j)];
    ASSERT_GE(serial, static_cast<std::int64_t>(writer.added.size()) - 10) << "an overwritten transition was sampled";
    vn::test::expect_column_is(batch, j, writer.added[static_cast<std::size_t>(serial)], spec);
  }
}

TEST(Per, FrequenciesFollowPAlphaOverTheSumAndEveryBatchIsStratified) {
  // 256 transitions in 16 groups of 16 neighbours; group g has TD error g + 1.
  const auto spec = vn::test::features_only();
  auto buffer = make_per({.capacity = 256}, spec);
  add_range(*buffer, spec, 0, 256);
  const std::vector<std::int64_t> indices = every_index(*buffer);
  for (std::size_t k = 0; k < 256; ++k) ASSERT_EQ(indices[k], static_cast<std::int64_t>(k));
  std::vector<float> td(256), group_td(16);
  for (std::size_t k = 0; k < 256; ++k) td[k] = float(k / 16 + 1);
  for (std::size_t g = 0; g < 16; ++g) group_td[g] = float(g + 1);
  buffer->update_priorities(indices, td);
  const std::vector<double> P = probabilities(group_td, 0.6, 1e-6);  // of one group, as all its members are alike

  vn::Rng rng(7);
  vn::Batch batch;
  const int n = 256, batches = 200;
  std::vector<double> counts(16, 0);
  for (int b = 0; b < batches; ++b) {
    buffer->sample(n, rng, batch);
    std::vector<int> in_batch(16, 0);
    for (int j = 0; j < n; ++j) ++in_batch[static_cast<std::size_t>(batch.features(0, j)) / 16];
    // Stratified: group g spans n·P(g) of the batch's n equal segments and gets one draw
    // from each segment inside it, so its count is within 2 of n·P(g). Independent draws
    // miss this by ±4 (one standard deviation) and more.
    for (std::size_t g = 0; g < 16; ++g) {
      ASSERT_LE(std::abs(in_batch[g] - n * P[g]), 2.0) << "batch " << b << ", group " << g;
      counts[g] += in_batch[g];
    }
  }
  double chi2 = 0;
  for (std::size_t g = 0; g < 16; ++g) {
    const double expected = double(n) * batches * P[g];
    chi2 += (counts[g] - expected) * (counts[g] - expected) / expected;
  }
  // Independent draws give χ² with 15 degrees of freedom (mean 15; below 5 with probability
  // 0.8%); stratified draws far less. α = 0.55 or 0.65 instead of 0.6 gives about 45.
  EXPECT_LT(chi2, 5.0);
}

TEST(Per, AlphaZeroSamplesUniformly) {
  const auto spec = vn::test::features_only();
  auto buffer = make_per({.capacity = 20, .alpha = 0}, spec);
  add_range(*buffer, spec, 0, 20);
  std::vector<float> td(20);
  for (int k = 0; k < 20; ++k) td[static_cast<std::size_t>(k)] = float(k * k);
  buffer->update_priorities(every_index(*buffer), td);
  vn::Rng rng(9);
  vn::Batch batch;
  std::map<int, int> counts;
  for (int i = 0; i < 100; ++i) {
    buffer->sample(20, rng, batch);
    for (int j = 0; j < batch.size(); ++j) ++counts[static_cast<int>(batch.features(0, j))];
    for (int j = 0; j < batch.size(); ++j) ASSERT_FLOAT_EQ(batch.weights[j], 1.0f);
  }
  for (auto [k, c] : counts) EXPECT_EQ(c, 100) << k;  // stratified over equal priorities: each once a batch
}

TEST(Per, WeightsEqualTheFormulaAndBetaReachesOneAtBetaSteps) {
  const auto spec = vn::test::features_only();
  const double alpha = 0.6, beta0 = 0.4, epsilon = 1e-6;
  const std::int64_t beta_steps = 4;
  auto buffer = make_per({.capacity = 8, .alpha = alpha, .beta0 = beta0, .beta_steps = beta_steps}, spec);
  add_range(*buffer, spec, 0, 8);
  vn::Rng rng(3);
  vn::Batch batch;
  buffer->sample(8, rng, batch);  // sample 0: all priorities equal, all weights 1
  for (int j = 0; j < 8; ++j) EXPECT_FLOAT_EQ(batch.weights[j], 1.0f);
  const std::vector<float> td = {0.1f, 3, 0.7f, 12, 0, 5, 1, 2};  // 0: p = ε, the least
  std::vector<float> sent(8);
  for (int j = 0; j < 8; ++j) sent[static_cast<std::size_t>(j)] = td[static_cast<std::size_t>(batch.features(0, j))];
  buffer->update_priorities(batch.indices, sent);

  const std::vector<double> P = probabilities(td, alpha, epsilon);
  const double P_min = *std::min_element(P.begin(), P.end());
  for (std::int64_t k = 1; k <= 7; ++k) {
    const double beta = beta0 + (1 - beta0) * std::min(1.0, double(k) / double(beta_steps));
    buffer->sample(8, rng, batch);
    for (int j = 0; j < 8; ++j) {
      const auto i = static_cast<std::size_t>(batch.features(0, j));
      const double w = std::pow(8 * P[i], -beta) / std::pow(8 * P_min, -beta);
      EXPECT_NEAR(batch.weights[j], w, 1e-6) << "sample " << k << ", transition " << i;
      EXPECT_GT(batch.weights[j], 0.0f);
      EXPECT_LE(batch.weights[j], 1.0f);
    }
  }
}

// The same calls give the same numbers to the last bit, wherever the buffer's memory lies:
// p^α once came from Eigen's vectorised log and exp over a std::vector, whose first values
// (up to the first aligned address, which moves from run to run) took the scalar path, so
// two runs of one seed sampled differently. Eight buffers put their scratch at several
// alignments.
TEST(Per, PrioritiesDoNotDependOnWhereTheBufferLives) {
  const auto spec = vn::test::features_only();
  std::vector<std::shared_ptr<vn::ReplayBuffer>> buffers;
  for (int b = 0; b < 8; ++b) {
    buffers.push_back(make_per({.capacity = 256, .alpha = 0.6, .beta0 = 0.4, .beta_steps = 100}, spec));
    add_range(*buffers.back(), spec, 0, 256);
    std::vector<char> shift_the_heap(static_cast<std::size_t>(4 * b + 4));
    (void)shift_the_heap;
  }
  std::vector<std::vector<float>> weights(buffers.size());
  for (std::size_t b = 0; b < buffers.size(); ++b) {
    vn::Rng rng(11), td_rng(12);
    vn::Batch batch;
    for (int round = 0; round < 20; ++round) {
      buffers[b]->sample(64, rng, batch);
      std::vector<float> td(64);
      for (float& e : td) e = static_cast<float>(td_rng.uniform(0, 10));
      buffers[b]->update_priorities(batch.indices, td);
      weights[b].insert(weights[b].end(), batch.weights.data(), batch.weights.data() + 64);
    }
  }
  for (std::size_t b = 1; b < buffers.size(); ++b) EXPECT_EQ(weights[b], weights[0]) << "buffer " << b;
}

TEST(Per, ANewTransitionEntersWithTheLargestPrioritySeen) {
  const auto spec = vn::test::features_only();
  auto buffer = make_per({.capacity = 8, .beta0 = 1}, spec);
  add_range(*buffer, spec, 0, 4);
  const std::vector<std::int64_t> indices = every_index(*buffer);
  buffer->update_priorities(indices, std::vector<float>{1, 9, 2, 3});
  add_range(*buffer, spec, 4, 5);
  // p = 1 + ε is the least, so with β = 1 transition 4 (p = 9 + ε) weighs ((1 + ε) / (9 + ε))^α.
  vn::Rng rng(5);
  vn::Batch batch;
  bool seen = false;
  for (int draw = 0; draw < 10 && !seen; ++draw) {
    buffer->sample(5, rng, batch);
    for (int j = 0; j < batch.size(); ++j) {
      if (batch.features(0, j) != 4) continue;
      EXPECT_NEAR(batch.weights[j], std::pow((1 + 1e-6) / (9 + 1e-6), 0.6), 1e-6);
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
}

TEST(Per, AnIndexOverwrittenBeforeItsUpdateDoesNotTakeTheStalePriority) {
  const auto spec = vn::test::features_only();
  auto buffer = make_per({.capacity = 4, .beta0 = 1}, spec);
  add_range(*buffer, spec, 0, 4);
  const std::vector<std::int64_t> sampled = every_index(*buffer);
  add_range(*buffer, spec, 4, 5);  // overwrites transition 0, which the agent is learning from
  buffer->update_priorities(sampled, std::vector<float>{100, 100, 100, 100});
  // Transition 4 keeps the priority it entered with (1), the least; 1-3 got 100 + ε.
  vn::Rng rng(6);
  vn::Batch batch;
  std::map<int, int> counts;
  for (int draw = 0; draw < 2000; ++draw) {
    buffer->sample(4, rng, batch);
    for (int j = 0; j < batch.size(); ++j) {
      const int k = static_cast<int>(batch.features(0, j));
      ++counts[k];
      ASSERT_NE(k, 0) << "an overwritten transition was sampled";
      const double w = k == 4 ? 1.0 : std::pow(1 / (100 + 1e-6), 0.6);
      ASSERT_NEAR(batch.weights[j], w, 1e-6) << "transition " << k;
    }
  }
  // P(4) = 1 / (1 + 3·100^0.6) = 0.021: 165 of 8000 draws (a standard deviation of 12);
  // with the stale priority it would be 0.25.
  EXPECT_NEAR(counts[4], 8000 / (1 + 3 * std::pow(100.0, 0.6)), 40);
}

TEST(Per, UpdatesThatNoSampleCouldHaveSentAreClearErrors) {
  const auto spec = vn::test::features_only();
  auto buffer = make_per({.capacity = 4}, spec);
  add_range(*buffer, spec, 0, 3);
  const std::vector<std::int64_t> two = {0, 1}, unknown = {0, 7};
  EXPECT_EQ(vn::test::error_of([&] { buffer->update_priorities(two, std::vector<float>{1}); }),
            "per: update_priorities got 2 indices and 1 TD errors; send one TD error per sampled transition");
  EXPECT_EQ(vn::test::error_of([&] {
              buffer->update_priorities(unknown, std::vector<float>{1, 2});
            }),
            "per: index 7 was never handed out by this buffer; send back the Batch::indices of a sample");
  EXPECT_NE(vn::test::error_of([&] {
              buffer->update_priorities(two, std::vector<float>{1, NAN});
            }).find("per: the TD error of index 1 is nan; the critic has diverged"),
            std::string::npos);
}

TEST(Per, SaveLoadGivesIdenticalSamplesAndBadFilesAreErrors) {
  const auto spec = vn::test::spec_with_images();
  auto a = make_per({.capacity = 16, .beta_steps = 10}, spec);
  vn::test::EpisodeWriter writer(*a, spec);
  for (int e = 0; e < 7; ++e) writer.episode(1 + e % 5, e % 2 == 0);
  vn::Rng rng(11);
  vn::Batch batch;
  for (int i = 0; i < 3; ++i) {
    a->sample(8, rng, batch);
    a->update_priorities(batch.indices, std::vector<float>(batch.rewards.data(), batch.rewards.data() + 8));
  }
  std::stringstream saved;
  a->save(saved);
  const std::string bytes = saved.str();
  auto b = make_per({.capacity = 16, .beta_steps = 10}, spec);
  b->load(saved);
  EXPECT_EQ(b->size(), a->size());

  vn::Rng ra(3), rb(3);
  vn::Batch x, y;
  for (int round = 0; round < 2; ++round) {
    a->sample(16, ra, x);
    b->sample(16, rb, y);
    EXPECT_EQ(x.indices, y.indices);
    EXPECT_EQ(x.weights, y.weights);  // priorities, their minimum and β's progress came back
    EXPECT_EQ(x.features, y.features);
    EXPECT_EQ(x.rgb, y.rgb);
    EXPECT_EQ(x.next_depth, y.next_depth);
    EXPECT_EQ(x.rewards, y.rewards);
    const std::vector<float> td(16, 40.0f);
    a->update_priorities(x.indices, td);
    b->update_priorities(y.indices, td);
    const vn::Observation obs = observation(spec, 900 + round), next = observation(spec, 901 + round);
    const Eigen::VectorXf action = Eigen::VectorXf::Zero(1);
    for (auto* buffer : {a.get(), b.get()}) buffer->add({obs, action, 1, next, true, false});
  }

  auto load_error = [&](const std::string& data, const PerParams& pp = {.capacity = 16, .beta_steps = 10}) {
    auto c = make_per(pp, spec);
    std::stringstream in(data);
    const std::string error = vn::test::error_of([&] { c->load(in); });
    EXPECT_EQ(c->size(), 0u) << "a failed load leaves the buffer empty";
    return error;
  };
  EXPECT_NE(load_error(bytes.substr(0, bytes.size() / 2)).find("per: the checkpoint is truncated"), std::string::npos);
  EXPECT_NE(load_error(bytes.substr(0, bytes.size() - 3)).find("per: the checkpoint is truncated"), std::string::npos);
  std::string flipped = bytes;
  flipped[bytes.size() - 20] ^= 0x40;  // inside the priorities
  EXPECT_NE(load_error(flipped).find("per: the checkpoint is corrupted"), std::string::npos);
  EXPECT_EQ(load_error("definitely not a buffer"), "per: not a VizNav checkpoint (it does not start with VNCKPT02)");
  std::stringstream er_checkpoint;
  vn::test::make_plugin<vn::ReplayBuffer>("er", {}, spec, action_spec())->save(er_checkpoint);
  EXPECT_EQ(load_error(er_checkpoint.str()),
            "per: the checkpoint was written by 'er', not 'per'; load it into what wrote it");
  EXPECT_NE(load_error(bytes, {.capacity = 16, .alpha = 0.7}).find("alpha 0.6"), std::string::npos);
}

TEST(Per, BadParamsAreClearErrors) {
  const vn::LoadedPlugin& plugin = vn::PluginFinder::standard({VN_FIXTURE_DIR}).find(vn::Kind::buffer, "per");
  auto read = [&](const std::string& yaml) {
    return vn::test::error_of([&] {
      vn::params_from_yaml(
          YAML::Load(yaml), "buffer.params", plugin.schema,
          [](const std::string& path) { return "x.yaml (" + path + ")"; }, "buffer 'per'", "vnhost plugins show per");
    });
  };
  EXPECT_NE(read("{capacity: 0}").find("buffer.params.capacity = 0 must be >= 1"), std::string::npos);
  EXPECT_NE(read("{alpha: -0.5}").find("buffer.params.alpha = -0.5 must be >= 0"), std::string::npos);
  EXPECT_NE(read("{beta0: 1.5}").find("buffer.params.beta0 = 1.5 must be <= 1"), std::string::npos);
  EXPECT_NE(read("{beta_steps: 0}").find("buffer.params.beta_steps = 0 must be >= 1"), std::string::npos);
  EXPECT_EQ(read("{capacity: 10, alpha: 0.7, beta0: 0.5, beta_steps: 10, epsilon: 0.01}"), "(no error)");

  const auto spec = vn::test::features_only();
  EXPECT_NE(vn::test::error_of([&] {
              make_per({.capacity = 4, .epsilon = 0}, spec);
            }).find("per: epsilon must be greater than 0"),
            std::string::npos);
  auto buffer = make_per({.capacity = 10}, spec);
  add_range(*buffer, spec, 0, 8);
  vn::Rng rng(1);
  vn::Batch batch;
  EXPECT_EQ(vn::test::error_of([&] { buffer->sample(9, rng, batch); }),
            "per: cannot sample 9 transitions from a buffer of 8");
}

}  // namespace
