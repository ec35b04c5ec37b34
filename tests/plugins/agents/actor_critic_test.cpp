// What is special to the td3 and ddpg plugins beyond vn-conform's agent checks:
// Algorithm 2's targets, priorities and importance weights, the delayed actor update,
// target policy smoothing, actions scaled at the boundary, depth scaling, checkpoints and
// the errors a user sees. Batches come from a buffer that returns one fixed batch.
#include <gtest/gtest.h>

#include <sstream>

#include "plugin_test_support.hpp"

namespace {

using vn::test::error_of;

// Hands out the same batch on every sample(), its discounts γ where the batch has none (a
// one-step buffer); records the returns it is asked for and the priorities it is sent.
class FixedBuffer final : public vn::ReplayBuffer {
 public:
  FixedBuffer(vn::Batch batch, bool prioritized, std::size_t size = 1000)
      : batch_(std::move(batch)), prioritized_(prioritized), size_(size) {}
  void add(const vn::Transition&) override {}
  std::size_t size() const override { return size_; }
  std::size_t capacity() const override { return size_; }
  void draw(int n, const vn::Returns& returns, vn::Rng&, vn::Batch& out) override {
    if (n != batch_.size()) throw vn::Error("FixedBuffer holds batches of " + std::to_string(batch_.size()));
    asked = returns;
    out = batch_;
    if (out.discounts.size() == 0) out.discounts.setConstant(n, returns.gamma);
  }
  bool prioritized() const override { return prioritized_; }
  void update_priorities(std::span<const std::int64_t> indices, std::span<const float> td_errors) override {
    sent_indices.assign(indices.begin(), indices.end());
    sent.assign(td_errors.begin(), td_errors.end());
    ++updates;
  }
  void save(std::ostream&) const override {}
  void load(std::istream&) override {}

  vn::Batch batch_;
  vn::Returns asked;
  std::vector<std::int64_t> sent_indices;
  std::vector<float> sent;
  int updates = 0;

 private:
  bool prioritized_;
  std::size_t size_;
};

vn::ActionSpec bounds(Eigen::Vector2f low, Eigen::Vector2f high) {
  vn::ActionSpec a;
  a.names = {"u", "v"};
  a.low = low;
  a.high = high;
  return a;
}

const vn::ActionSpec kUnit = bounds({-1, -1}, {1, 1});

vn::ObservationSpec features_only() {
  vn::ObservationSpec s;
  s.feature_names = {"x", "y", "z"};
  return s;
}

vn::ObservationSpec with_images(float depth_max = 50) {
  vn::ObservationSpec s = features_only();
  s.rgb = {12, 10, 3};
  s.depth = {12, 10, 1};
  s.depth_max = depth_max;
  return s;
}

constexpr int kBatch = 16;

// Random s, s′ and actions in [-1, 1] mapped into `action`'s bounds.
vn::Batch random_batch(const vn::ObservationSpec& spec, const vn::ActionSpec& action, vn::Rng& rng,
                       bool all_terminal = false) {
  vn::Batch b;
  const auto images = [&](Eigen::MatrixXf& m, Eigen::Index rows, double high) {
    m.resize(rows, kBatch);
    for (Eigen::Index i = 0; i < m.size(); ++i) m(i) = static_cast<float>(rng.uniform(0, high));
  };
  b.features = Eigen::MatrixXf::Random(spec.features(), kBatch);
  b.next_features = Eigen::MatrixXf::Random(spec.features(), kBatch);
  images(b.rgb, static_cast<Eigen::Index>(spec.rgb.size()), 1);
  images(b.next_rgb, static_cast<Eigen::Index>(spec.rgb.size()), 1);
  images(b.depth, static_cast<Eigen::Index>(spec.depth.size()), spec.depth_max);
  images(b.next_depth, static_cast<Eigen::Index>(spec.depth.size()), spec.depth_max);
  const Eigen::MatrixXf unit = Eigen::MatrixXf::Random(action.size(), kBatch);
  b.actions =
      ((unit.array() + 1).colwise() * (0.5f * (action.high - action.low)).array()).colwise() + action.low.array();
  b.rewards.resize(kBatch);
  b.terminated.resize(kBatch);
  b.weights.setOnes(kBatch);
  for (int i = 0; i < kBatch; ++i) {
    b.rewards[i] = all_terminal ? 100.0f + i : static_cast<float>(rng.normal());
    b.terminated[i] = all_terminal || i % 4 == 3 ? 1.0f : 0.0f;
    b.indices.push_back(1000 + 3 * i);
  }
  return b;
}

std::function<void(vn::Params&)> small(std::function<void(vn::Params&)> more = {}) {
  return [more](vn::Params& p) {
    p.set("batch_size", std::int64_t{kBatch});
    p.set("hidden", vn::IntList{32, 32});
    p.set("conv", vn::IntTable{{4, 3, 2}, {8, 3, 1, 1}});
    p.set("image_fc", vn::IntList{16});
    if (more) more(p);
  };
}

std::shared_ptr<vn::Agent> make(const std::string& name, const vn::ObservationSpec& spec,
                                const vn::ActionSpec& action = kUnit, std::function<void(vn::Params&)> more = {},
                                std::uint64_t seed = 1) {
  return vn::test::make_plugin<vn::Agent>(name, small(std::move(more)), spec, action, seed);
}

vn::Observation probe(const vn::ObservationSpec& spec, std::uint64_t seed) {
  vn::Rng rng(seed);
  vn::Observation o;
  o.resize(spec);
  for (Eigen::Index i = 0; i < o.features.size(); ++i) o.features[i] = static_cast<float>(rng.uniform(-1, 1));
  for (auto& v : o.rgb.data) v = static_cast<std::uint8_t>(rng.below(256));
  for (auto& v : o.depth.data) v = static_cast<float>(rng.uniform(0, spec.depth_max));
  return o;
}

Eigen::VectorXf act(vn::Agent& agent, const vn::Observation& obs) {
  Eigen::VectorXf a(2);
  agent.policy(obs, a);
  return a;
}

std::vector<double> learn(vn::Agent& agent, vn::ReplayBuffer& buffer, std::uint64_t seed, int times = 1) {
  std::vector<double> stats(agent.stat_names().size(), -7.0);
  vn::Rng rng(seed);
  for (int i = 0; i < times; ++i) agent.learn(buffer, rng, stats);
  return stats;
}

class BothAgents : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Agents, BothAgents, ::testing::Values("td3", "ddpg"));

TEST_P(BothAgents, ReturnsWithoutLearningUntilTheBufferHoldsABatch) {
  vn::Rng rng(1);
  auto agent = make(GetParam(), features_only());
  FixedBuffer buffer(random_batch(features_only(), kUnit, rng), true, kBatch - 1);
  const vn::Observation obs = probe(features_only(), 2);
  const Eigen::VectorXf before = act(*agent, obs);
  vn::Rng learn_rng(3);
  const vn::Rng::State rng_before = learn_rng.state();
  std::vector<double> stats(agent->stat_names().size(), -7.0);
  agent->learn(buffer, learn_rng, stats);
  EXPECT_EQ(stats, std::vector<double>(stats.size(), -7.0));
  EXPECT_EQ(learn_rng.state(), rng_before);
  EXPECT_EQ(buffer.updates, 0);
  EXPECT_EQ(act(*agent, obs), before);
}

// With every s′ terminal, q′* = r (line 12), so the priorities |q′* − Q1| and the stats
// can be checked against the rewards alone: rewards near 100 are far above the untrained
// Q, so |r − Q1| = r − Q1 and mean(r − priority) is mean Q1.
TEST_P(BothAgents, AllTerminalTargetsAreTheRewardsAndPrioritiesTheTdErrors) {
  vn::Rng rng(4);
  auto agent = make(GetParam(), features_only());
  FixedBuffer buffer(random_batch(features_only(), kUnit, rng, true), true);
  const std::vector<double> stats = learn(*agent, buffer, 5, 2);  // the second includes TD3's first actor update
  ASSERT_EQ(buffer.updates, 2);
  EXPECT_EQ(buffer.sent_indices, buffer.batch_.indices);
  ASSERT_EQ(buffer.sent.size(), std::size_t{kBatch});
  double mean_reward = 0, mean_q1 = 0, mse = 0;
  for (int i = 0; i < kBatch; ++i) {
    mean_reward += buffer.batch_.rewards[i] / kBatch;
    mean_q1 += (buffer.batch_.rewards[i] - buffer.sent[i]) / kBatch;
    mse += double(buffer.sent[i]) * buffer.sent[i] / kBatch;
  }
  EXPECT_NEAR(stats[3], mean_reward, 1e-4);  // target_mean
  EXPECT_NEAR(stats[2], mean_q1, 1e-4);      // q1_mean / q_mean
  EXPECT_LT(std::abs(mean_q1), 5.0);
  if (GetParam() == "ddpg")
    EXPECT_NEAR(stats[0], mse, 1e-3 * mse);  // one critic: the loss is the mean squared TD error
  else
    EXPECT_GT(stats[0], 1.5 * mse);  // two critics, each with about that loss
}

// n_step asks the buffer for n-step returns with the agent's γ, and the target bootstraps
// by each sample's discount: with every discount 0, q′* = r, whatever s′ is.
TEST_P(BothAgents, NStepAsksForItsReturnsAndBootstrapsByTheirDiscounts) {
  vn::Rng rng(41);
  const auto three_steps = [](vn::Params& p) {
    p.set("n_step", std::int64_t{3});
    p.set("gamma", 0.9);
  };
  vn::Batch batch = random_batch(features_only(), kUnit, rng);
  batch.discounts.setZero(kBatch);
  FixedBuffer buffer(batch, false);
  auto agent = make(GetParam(), features_only(), kUnit, three_steps);
  const double target_mean = learn(*agent, buffer, 42)[3];
  EXPECT_EQ(buffer.asked.steps, 3);
  EXPECT_EQ(buffer.asked.gamma, 0.9f);
  EXPECT_NEAR(target_mean, batch.rewards.mean(), 1e-5);

  // The default is the paper's one-step target: one reward, bootstrapped by γ.
  FixedBuffer one_step(random_batch(features_only(), kUnit, rng), false);
  auto paper = make(GetParam(), features_only());
  learn(*paper, one_step, 42);
  EXPECT_EQ(one_step.asked.steps, 1);
  EXPECT_EQ(one_step.asked.gamma, 0.99f);
}

// Lines 15 and 17: each sample's squared error is multiplied by its importance weight.
TEST_P(BothAgents, ImportanceWeightsScaleEachSamplesLoss) {
  vn::Rng rng(6);
  vn::Batch batch = random_batch(features_only(), kUnit, rng, true);
  for (int i = 0; i < kBatch; ++i) batch.weights[i] = 0.1f * static_cast<float>(i % 5);
  FixedBuffer weighted(batch, true);
  auto agent = make(GetParam(), features_only());
  const std::vector<double> stats = learn(*agent, weighted, 7);
  double weighted_q1_loss = 0;
  for (int i = 0; i < kBatch; ++i)
    weighted_q1_loss += batch.weights[i] * double(weighted.sent[i]) * weighted.sent[i] / kBatch;
  if (GetParam() == "ddpg") EXPECT_NEAR(stats[0], weighted_q1_loss, 1e-3 * weighted_q1_loss);

  // Doubling every weight doubles the loss of the same first step.
  for (int i = 0; i < kBatch; ++i) batch.weights[i] *= 2;
  FixedBuffer doubled(batch, true);
  auto twin = make(GetParam(), features_only());
  EXPECT_NEAR(learn(*twin, doubled, 7)[0], 2 * stats[0], 1e-4 * stats[0]);

  // An unprioritised buffer's weights are not importance weights: they are ignored.
  FixedBuffer plain(batch, false), plain_ones(random_batch(features_only(), kUnit, rng, true), false);
  plain_ones.batch_ = batch;
  plain_ones.batch_.weights.setOnes();
  auto a = make(GetParam(), features_only()), b = make(GetParam(), features_only());
  EXPECT_EQ(learn(*a, plain, 8), learn(*b, plain_ones, 8));
  EXPECT_EQ(plain.updates, 0);
}

// With every weight 0 the critics do not move: TD3's first step (no actor update yet)
// leaves the priorities of the next step as they were.
TEST(Td3, ZeroImportanceWeightsLeaveTheCriticsAsTheyWere) {
  vn::Rng rng(9);
  vn::Batch batch = random_batch(features_only(), kUnit, rng, true);
  batch.weights.setZero();
  FixedBuffer zero(batch, true);
  auto agent = make("td3", features_only());
  learn(*agent, zero, 10);
  const std::vector<float> first = zero.sent;
  learn(*agent, zero, 10);
  EXPECT_EQ(zero.sent, first);

  batch.weights.setOnes();
  FixedBuffer ones(batch, true);
  auto other = make("td3", features_only());
  learn(*other, ones, 10);
  const std::vector<float> before = ones.sent;
  learn(*other, ones, 10);
  EXPECT_NE(ones.sent, before);
}

// TD3's delay (Algorithm 2's d); DDPG takes it too, the TD3 paper's "DDPG + DP" ablation.
TEST_P(BothAgents, UpdatesTheActorEveryPolicyFreqCriticUpdates) {
  vn::Rng rng(11);
  FixedBuffer buffer(random_batch(features_only(), kUnit, rng), false);
  auto agent = make(GetParam(), features_only(), kUnit, [](vn::Params& p) { p.set("policy_freq", std::int64_t{3}); });
  const vn::Observation obs = probe(features_only(), 12);
  const Eigen::VectorXf start = act(*agent, obs);
  vn::Rng learn_rng(13);
  std::vector<double> stats(agent->stat_names().size());
  for (int update = 1; update <= 6; ++update) {
    const Eigen::VectorXf before = act(*agent, obs);
    agent->learn(buffer, learn_rng, stats);
    if (update % 3 == 0)
      EXPECT_NE(act(*agent, obs), before) << "update " << update;
    else
      EXPECT_EQ(act(*agent, obs), before) << "update " << update;
    if (update < 3) EXPECT_EQ(stats[1], 0.0) << "no actor loss before the first actor update";
  }
  EXPECT_NE(act(*agent, obs), start);
}

TEST(Ddpg, UpdatesTheActorOnEveryStep) {
  vn::Rng rng(14);
  FixedBuffer buffer(random_batch(features_only(), kUnit, rng), false);
  auto agent = make("ddpg", features_only());
  const vn::Observation obs = probe(features_only(), 15);
  vn::Rng learn_rng(16);
  std::vector<double> stats(agent->stat_names().size());
  for (int update = 1; update <= 3; ++update) {
    const Eigen::VectorXf before = act(*agent, obs);
    agent->learn(buffer, learn_rng, stats);
    EXPECT_NE(act(*agent, obs), before) << "update " << update;
    EXPECT_NE(stats[1], 0.0);
  }
}

// actor_saturation is the share of μ(s) over the batch within 1% of a bound, at the actor
// update: recomputed here from the policy on the batch's states just before each update.
// A large actor_lr drives the actor to its limits within a few dozen updates.
TEST_P(BothAgents, ActorSaturationIsTheShareOfTheBatchsActionsAtTheirBounds) {
  vn::Rng rng(31);
  const vn::Batch batch = random_batch(features_only(), kUnit, rng);
  FixedBuffer buffer(batch, false);
  auto agent = make(GetParam(), features_only(), kUnit, [](vn::Params& p) {
    p.set("actor_lr", 0.02);
    p.set("preactivation_penalty", 0.0);
    p.set("policy_freq", std::int64_t{1});
  });
  const auto saturation = [&] {
    int at_bounds = 0;
    vn::Observation o;
    o.resize(features_only());
    for (int i = 0; i < kBatch; ++i) {
      o.features = batch.features.col(i);
      at_bounds += static_cast<int>((act(*agent, o).array().abs() >= 0.99f).count());
    }
    return at_bounds / (2.0 * kBatch);
  };
  vn::Rng learn_rng(32);
  std::vector<double> stats(agent->stat_names().size());
  ASSERT_EQ(agent->stat_names().back(), "actor_saturation");
  double first = -1, last = -1;
  for (int update = 0; update < 60; ++update) {
    const double expected = saturation();
    agent->learn(buffer, learn_rng, stats);
    // One action either side of the threshold: a batch product rounds unlike one column's.
    ASSERT_NEAR(stats[4], expected, 1.0 / (2 * kBatch)) << "update " << update;
    if (first < 0) first = expected;
    last = expected;
  }
  EXPECT_EQ(first, 0.0) << "a fresh actor's outputs are near 0";
  EXPECT_GT(last, 0.5) << "actor_lr 0.02 should have driven most actions to a bound";
}

TEST_P(BothAgents, AnActorStuckAtItsBoundsIsWarnedOfOnce) {
  vn::Rng rng(33);
  FixedBuffer buffer(random_batch(features_only(), kUnit, rng), false);
  vn::test::RecordingLogger log;
  auto agent = vn::test::make_plugin<vn::Agent>(
      GetParam(), small([](vn::Params& p) {
        p.set("actor_lr", 0.05);
        p.set("preactivation_penalty", 0.0);
        p.set("policy_freq", std::int64_t{1});
      }),
      features_only(), kUnit, 1, log);
  vn::Rng learn_rng(34);
  std::vector<double> stats(agent->stat_names().size());
  int saturated_in_a_row = 0, warned_at = -1;
  for (int update = 1; update <= 600 && warned_at < 0; ++update) {
    agent->learn(buffer, learn_rng, stats);
    saturated_in_a_row = stats[4] == 1.0 ? saturated_in_a_row + 1 : 0;
    if (!log.lines.empty()) warned_at = saturated_in_a_row;
  }
  ASSERT_EQ(log.lines.size(), 1u) << "no warning in 600 updates";
  EXPECT_EQ(warned_at, 200) << "warned after that many fully saturated updates in a row";
  EXPECT_TRUE(log.lines[0].starts_with("warn " + GetParam() + ": every action of the actor")) << log.lines[0];
  EXPECT_NE(log.lines[0].find("agent.params.preactivation_penalty"), std::string::npos) << log.lines[0];
  for (int update = 0; update < 100; ++update) agent->learn(buffer, learn_rng, stats);
  EXPECT_EQ(log.lines.size(), 1u) << "warned again while still stuck";
}

// Lines 9-10: noise clipped to ±noise_clip (a clip of 0 removes it, whatever its std), then ã
// clipped to [−1, 1].
TEST(Td3, TargetPolicyNoiseIsClippedByNoiseClip) {
  vn::Rng rng(17);
  FixedBuffer buffer(random_batch(features_only(), kUnit, rng), false);
  auto target_mean = [&](double noise, double clip) {
    auto agent = make("td3", features_only(), kUnit, [&](vn::Params& p) {
      p.set("policy_noise", noise);
      p.set("noise_clip", clip);
      p.set("gamma", 0.99);
    });
    return learn(*agent, buffer, 18)[3];
  };
  EXPECT_EQ(target_mean(0.5, 0.0), target_mean(0.0, 0.5));
  EXPECT_NE(target_mean(0.5, 0.5), target_mean(0.0, 0.5));
  // Then ã is clipped to the bounds: noise far beyond them (±2 or ±10⁶, of the same signs)
  // gives the same target actions, ±1.
  EXPECT_EQ(target_mean(1e6, 2.0), target_mean(1e6, 1e6));
}

// The networks work in [−1, 1]: an env whose bounds are another range, given the same
// experience in its own units, learns the same policy in its own units. Target smoothing
// noise, in [−1, 1] too, scales with the range.
TEST_P(BothAgents, ActionsAreScaledBetweenTheEnvBoundsAndTheNetworks) {
  const vn::ActionSpec wide = bounds({0, -4}, {10, -2});
  vn::Rng rng(19);
  const vn::Batch unit_batch = random_batch(features_only(), kUnit, rng);
  vn::Batch wide_batch = unit_batch;
  wide_batch.actions =
      ((unit_batch.actions.array() + 1).colwise() * (0.5f * (wide.high - wide.low)).array()).colwise() +
      wide.low.array();
  FixedBuffer a_buffer(unit_batch, false), b_buffer(wide_batch, false);
  auto a = make(GetParam(), features_only(), kUnit), b = make(GetParam(), features_only(), wide);
  learn(*a, a_buffer, 20, 6);
  learn(*b, b_buffer, 20, 6);
  for (std::uint64_t k = 0; k < 5; ++k) {
    const vn::Observation obs = probe(features_only(), 30 + k);
    const Eigen::VectorXf in_unit = act(*a, obs), in_wide = act(*b, obs);
    const Eigen::VectorXf expected = wide.low.array() + (in_unit.array() + 1) * 0.5f * (wide.high - wide.low).array();
    EXPECT_LT((in_wide - expected).cwiseAbs().maxCoeff(), 1e-4)
        << in_wide.transpose() << " vs " << expected.transpose();
    EXPECT_TRUE((in_wide.array() >= wide.low.array()).all() && (in_wide.array() <= wide.high.array()).all());
  }
}

// The depth stream sees depth / depth_max: metres against another range give the same net.
TEST(Td3, DepthIsScaledByTheEnvsDepthMax) {
  vn::Rng rng(21);
  const vn::ObservationSpec near = with_images(50), far = with_images(100);
  const vn::Batch near_batch = random_batch(near, kUnit, rng);
  vn::Batch far_batch = near_batch;
  far_batch.depth *= 2;
  far_batch.next_depth *= 2;
  FixedBuffer a_buffer(near_batch, false), b_buffer(far_batch, false);
  auto a = make("td3", near), b = make("td3", far);
  learn(*a, a_buffer, 22, 4);
  learn(*b, b_buffer, 22, 4);
  vn::Observation obs = probe(near, 23), far_obs = obs;
  for (float& d : far_obs.depth.data) d *= 2;
  EXPECT_LT((act(*a, obs) - act(*b, far_obs)).cwiseAbs().maxCoeff(), 1e-4);
}

// actor_images=false: the policy reads the features alone, whatever the camera shows; the
// default actor sees the images (Figure 5).
TEST(Td3, AnActorWithoutImagesIgnoresTheCamera) {
  const vn::ObservationSpec spec = with_images();
  auto blind = make("td3", spec, kUnit, [](vn::Params& p) { p.set("actor_images", false); });
  auto seeing = make("td3", spec);
  vn::Observation obs = probe(spec, 31), other = obs;
  for (auto& v : other.rgb.data) v = static_cast<std::uint8_t>(255 - v);
  for (auto& v : other.depth.data) v = spec.depth_max - v;
  EXPECT_EQ(act(*blind, obs), act(*blind, other));
  EXPECT_GT((act(*seeing, obs) - act(*seeing, other)).cwiseAbs().maxCoeff(), 1e-4);
}

// A checkpoint holds networks, targets, Adam moments and counters: after a reload the
// policy is bit-identical, and further learning goes exactly the same way.
TEST_P(BothAgents, CheckpointRestoresActionsAndFurtherLearningExactly) {
  vn::Rng rng(24);
  const vn::ObservationSpec spec = with_images();
  FixedBuffer buffer(random_batch(spec, kUnit, rng), true);
  auto agent = make(GetParam(), spec);
  learn(*agent, buffer, 25, 5);
  std::stringstream saved;
  agent->save(saved);
  auto restored = make(GetParam(), spec, kUnit, {}, 99);  // another seed: nothing may come from the constructor
  restored->load(saved);
  for (std::uint64_t k = 0; k < 4; ++k) {
    const vn::Observation obs = probe(spec, 40 + k);
    ASSERT_EQ(act(*restored, obs), act(*agent, obs));
  }
  const std::vector<double> a = learn(*agent, buffer, 26, 3);
  const std::vector<float> a_priorities = buffer.sent;
  const std::vector<double> b = learn(*restored, buffer, 26, 3);
  EXPECT_EQ(a, b);
  EXPECT_EQ(buffer.sent, a_priorities);
  EXPECT_EQ(act(*restored, probe(spec, 50)), act(*agent, probe(spec, 50)));
}

// The learnable recipe's options: a shared image encoder, feature statistics and shifted
// images are all in the checkpoint, and a checkpoint read with other settings says which.
TEST_P(BothAgents, CheckpointsKeepTheSharedEncoderAndFeatureStatistics) {
  vn::Rng rng(27);
  const vn::ObservationSpec spec = with_images();
  FixedBuffer buffer(random_batch(spec, kUnit, rng), true);
  const auto recipe = [](vn::Params& p) {
    p.set("encoder", std::string("shared"));
    p.set("normalize_features", true);
    p.set("image_shift", std::int64_t{1});
  };
  auto agent = make(GetParam(), spec, kUnit, recipe);
  const vn::Observation obs = probe(spec, 60);
  const Eigen::VectorXf before = act(*agent, obs);
  learn(*agent, buffer, 28, 5);
  EXPECT_GT((act(*agent, obs) - before).cwiseAbs().maxCoeff(), 1e-5);  // the encoder and actor learnt
  std::stringstream saved;
  agent->save(saved);
  auto restored = make(GetParam(), spec, kUnit, recipe, 99);
  restored->load(saved);
  EXPECT_EQ(act(*restored, obs), act(*agent, obs));
  EXPECT_EQ(learn(*agent, buffer, 29, 3), learn(*restored, buffer, 29, 3));
  EXPECT_EQ(act(*restored, obs), act(*agent, obs));

  const auto load_with = [&](std::function<void(vn::Params&)> settings) {
    return error_of([&] {
      std::stringstream in(saved.str());
      make(GetParam(), spec, kUnit, std::move(settings))->load(in);
    });
  };
  EXPECT_NE(load_with([&](vn::Params& p) {
              recipe(p);
              p.set("encoder", std::string("separate"));
            }).find("another architecture"),
            std::string::npos);
  EXPECT_NE(load_with([&](vn::Params& p) {
              recipe(p);
              p.set("normalize_features", false);
            }).find("written with normalize_features true"),
            std::string::npos);
  // Read by an agent that sees two frames stacked (run.frame_stack 2 doubles the channels):
  // the message names the host's setting too, which the agent's params do not hold.
  vn::ObservationSpec stacked = spec;
  stacked.rgb.channels *= 2;
  stacked.depth.channels *= 2;
  std::stringstream in(saved.str());
  EXPECT_NE(error_of([&] {
              make(GetParam(), stacked, kUnit, recipe)->load(in);
            }).find("load it with the params, env and run.frame_stack it was trained with"),
            std::string::npos);
}

// The feature statistics come back as learn() left them, to the bit: a checkpoint that
// rounded them to float gave a reloaded agent scales one ulp off in some features, so
// `vnhost eval` of a run's checkpoint, and a resumed run, drifted from the run itself.
// Many features of the drone's magnitudes (tens to hundreds) make such a feature certain.
TEST_P(BothAgents, FeatureStatisticsSurviveACheckpointBitForBit) {
  vn::ObservationSpec spec;
  for (int i = 0; i < 64; ++i) spec.feature_names.push_back("f" + std::to_string(i));
  vn::Rng rng(35);
  vn::Batch batch = random_batch(spec, kUnit, rng);
  for (Eigen::Index i = 0; i < batch.features.rows(); ++i) {
    batch.features.row(i) = (batch.features.row(i).array() * (1.0f + 7.0f * static_cast<float>(i)) + 30.0f).matrix();
  }
  FixedBuffer buffer(std::move(batch), false);
  const auto normalized = [](vn::Params& p) { p.set("normalize_features", true); };
  auto agent = make(GetParam(), spec, kUnit, normalized);
  learn(*agent, buffer, 36, 7);
  std::stringstream saved;
  agent->save(saved);
  auto restored = make(GetParam(), spec, kUnit, normalized, 99);
  restored->load(saved);
  for (std::uint64_t k = 0; k < 8; ++k) {
    vn::Observation obs = probe(spec, 70 + k);
    obs.features = obs.features * 200.0f;
    ASSERT_EQ(act(*restored, obs), act(*agent, obs)) << "probe " << k;
  }
  EXPECT_EQ(learn(*agent, buffer, 37, 2), learn(*restored, buffer, 37, 2));
}

// act_with: target flies the Polyak average θ′ (encoder included): with τ = 0 it never
// moves from the initial weights, which the online actor leaves as it learns; with τ = 1
// it is the online actor after every target update (TD3's come every policy_freq = 2).
TEST_P(BothAgents, ActingWithTheTargetFliesThePolyakAverage) {
  vn::Rng rng(31);
  const vn::ObservationSpec spec = with_images();
  FixedBuffer buffer(random_batch(spec, kUnit, rng), true);
  const auto with = [](const char* act_with, double tau) {
    return [=](vn::Params& p) {
      p.set("encoder", std::string("shared"));
      p.set("act_with", std::string(act_with));
      p.set("tau", tau);
    };
  };
  const vn::Observation obs = probe(spec, 61);
  auto online = make(GetParam(), spec, kUnit, with("online", 0));
  auto frozen = make(GetParam(), spec, kUnit, with("target", 0));
  auto follows = make(GetParam(), spec, kUnit, with("target", 1));
  const Eigen::VectorXf initial = act(*online, obs);
  ASSERT_EQ(act(*frozen, obs), initial);  // the targets start as copies
  for (auto* agent : {online.get(), frozen.get(), follows.get()}) learn(*agent, buffer, 32, 4);
  EXPECT_GT((act(*online, obs) - initial).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_EQ(act(*frozen, obs), initial);
  auto online_of_follows = make(GetParam(), spec, kUnit, with("online", 1));
  learn(*online_of_follows, buffer, 32, 4);
  EXPECT_EQ(act(*follows, obs), act(*online_of_follows, obs));
  EXPECT_NE(act(*follows, obs), initial);
}

TEST_P(BothAgents, BadCheckpointsAreErrorsThatSayWhatIsWrong) {
  auto agent = make(GetParam(), features_only());
  std::stringstream saved;
  agent->save(saved);
  const std::string bytes = saved.str();
  auto load = [&](const std::string& data, std::function<void(vn::Params&)> more = {}) {
    return error_of([&] {
      std::stringstream in(data);
      make(GetParam(), features_only(), kUnit, std::move(more))->load(in);
    });
  };
  EXPECT_EQ(load(bytes), "(no error)");
  EXPECT_NE(load(bytes.substr(0, bytes.size() - 100)).find("truncated"), std::string::npos);
  std::string corrupted = bytes;
  corrupted[bytes.size() / 2] ^= 1;
  EXPECT_NE(load(corrupted).find("corrupted"), std::string::npos);
  EXPECT_NE(load(bytes,
                 [](vn::Params& p) {
                   p.set("hidden", vn::IntList{32, 16});
                 })
                .find("another architecture"),
            std::string::npos);
  const std::string other = GetParam() == "td3" ? "ddpg" : "td3";
  std::stringstream other_saved;
  make(other, features_only())->save(other_saved);
  EXPECT_NE(load(other_saved.str()).find("written by '" + other + "', not '" + GetParam() + "'"), std::string::npos);
}

TEST(Td3, ConvLayersTheCameraCannotHoldAreAnErrorNamingTheLayer) {
  const std::string message = error_of([] {
    vn::test::make_plugin<vn::Agent>("td3", {}, with_images(), kUnit);  // default conv: 8/4 leaves 1×2 of 10×12
  });
  EXPECT_NE(message.find("conv layer 2 of the rgb stream: a kernel of 4 does not fit its 1×2 input"), std::string::npos)
      << message;
  const std::string malformed = error_of([] {
    vn::test::make_plugin<vn::Agent>(
        "td3",
        [](vn::Params& p) {
          p.set("conv", vn::IntTable{{8, 3, 1}, {8, 3}});
        },
        with_images(), kUnit);
  });
  EXPECT_NE(malformed.find("conv layer 2 is [8, 3]; write each layer as [out_channels, kernel, stride]"),
            std::string::npos)
      << malformed;
}

}  // namespace
