// Checks of an agent: its policy is finite and within bounds, also on extreme and real
// observations; deterministic, also when calls interleave; repeatable from its seed;
// learn() reports finite statistics and changes the policy; a save/load round trip keeps
// the actions; on a one-step task the policy moves toward the best action; and with a
// prioritised buffer it sends priorities back.
//
// An agent with a `batch_size` parameter is checked with batch size 32 unless --set says
// otherwise. An agent that learns nothing (a scripted or random policy, as the shipped
// `random`) is checked with --fixed-policy: the checks of learning and of determinism skip
// (a fixed policy may draw at random), its repeatability from the seed still counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "conform.hpp"
#include "memory_buffer.hpp"

namespace vn::conform {
namespace {

Params agent_params() { return params({"batch_size=32"}); }

std::shared_ptr<Agent> make_agent() { return make<Agent>(agent_params()); }

// The one state of the one-step task: mid-grey images, zero features.
Observation single_state() {
  Observation o;
  o.resize(observation_spec());
  std::fill(o.rgb.data.begin(), o.rgb.data.end(), std::uint8_t{128});
  std::fill(o.depth.data.begin(), o.depth.data.end(), observation_spec().depth_max / 2);
  o.features.setZero();
  return o;
}

// Transitions with random observations and actions, and a reward of the action.
void fill(ReplayBuffer& buffer, int n, Rng& rng, const Eigen::VectorXf* best = nullptr) {
  const ActionSpec& a = action_spec();
  Eigen::VectorXf action(a.size());
  for (int k = 0; k < n; ++k) {
    Observation obs = best ? single_state() : random_observation(observation_spec(), rng);
    const Observation next = random_observation(observation_spec(), rng);
    for (int i = 0; i < a.size(); ++i) action[i] = static_cast<float>(rng.uniform(a.low[i], a.high[i]));
    const float reward = best ? -(action - *best).squaredNorm() : static_cast<float>(rng.uniform(-1, 1));
    buffer.add({obs, action, reward, next, best != nullptr || k % 10 == 9, false});
  }
}

// An observation and what it is, for messages.
struct Probe {
  Observation obs;
  std::string what;
};

// Observations at the edges of what a policy may be handed: every feature zero, tiny or
// huge, of one sign or alternating; black and white images, depth at 0 and at depth_max.
// Noise inside a policy that saturation hides on ordinary inputs shows at zero and tiny
// ones; huge ones find overflow.
std::vector<Probe> extreme_observations() {
  const ObservationSpec& spec = observation_spec();
  auto uniform = [&](float feature, bool alternate, std::uint8_t pixel, float depth, std::string what) {
    Probe p{{}, std::move(what)};
    p.obs.resize(spec);
    for (Eigen::Index i = 0; i < p.obs.features.size(); ++i)
      p.obs.features[i] = alternate && i % 2 ? -feature : feature;
    std::fill(p.obs.rgb.data.begin(), p.obs.rgb.data.end(), pixel);
    std::fill(p.obs.depth.data.begin(), p.obs.depth.data.end(), depth);
    return p;
  };
  const float far = spec.depth_max;
  return {uniform(0, false, 0, 0, "all-zero observation"),
          uniform(1e-30f, false, 0, 0, "observation with features 1e-30"),
          uniform(-1e-30f, true, 255, far, "observation with features -1e-30, 1e-30, ..."),
          uniform(1e6f, false, 255, far, "observation with features 1e6"),
          uniform(-1e6f, false, 0, 0, "observation with features -1e6"),
          uniform(1e6f, true, 0, far, "observation with features 1e6, -1e6, ...")};
}

// Random observations, the extreme ones, and with --env up to `from_env` observations of
// its episodes, spread over them.
std::vector<Probe> probes(Rng& rng, int random, std::size_t from_env) {
  std::vector<Probe> all;
  for (int k = 0; k < random; ++k) all.push_back({random_observation(observation_spec(), rng), "random observation"});
  for (auto& p : extreme_observations()) all.push_back(std::move(p));
  const EnvRecording& recording = env_recording();
  std::size_t steps = 0;
  for (const auto& episode : recording.episodes) steps += episode.size();
  const std::size_t stride = std::max<std::size_t>(1, steps / std::max<std::size_t>(1, from_env));
  std::size_t k = 0;
  for (std::size_t e = 0; e < recording.episodes.size(); ++e) {
    for (std::size_t t = 0; t < recording.episodes[e].size(); ++t, ++k) {
      if (k % stride != 0) continue;
      all.push_back({recording.episodes[e][t].obs, "observation of " + recording.env + "'s episode " +
                                                       std::to_string(e + 1) + " at step " + std::to_string(t)});
    }
  }
  return all;
}

bool same_bits(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0;
}

std::string shown(const Eigen::VectorXf& action) {
  std::ostringstream out;
  out << std::setprecision(9) << "(" << action.transpose() << ")";
  return out.str();
}

std::vector<double> learn(Agent& agent, ReplayBuffer& buffer, Rng& rng, int times) {
  std::vector<double> stats(agent.stat_names().size());
  for (int i = 0; i < times; ++i) agent.learn(buffer, rng, stats);
  return stats;
}

Eigen::VectorXf act(Agent& agent, const Observation& obs) {
  Eigen::VectorXf action(action_spec().size());
  agent.policy(obs, action);
  return action;
}

TEST(Agent, ActionsAreFiniteAndWithinBounds) {
  auto agent = make_agent();
  Rng rng(1);
  const ActionSpec& a = action_spec();
  for (const Probe& p : probes(rng, 100, 100)) {
    const Eigen::VectorXf action = act(*agent, p.obs);
    ASSERT_EQ(action.size(), a.size()) << "for the " << p.what;
    for (int i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(std::isfinite(action[i]))
          << "action '" << a.names[i] << "' is " << action[i] << " for the " << p.what;
      ASSERT_GE(action[i], a.low[i]) << "action '" << a.names[i] << "' below its bound for the " << p.what;
      ASSERT_LE(action[i], a.high[i]) << "action '" << a.names[i] << "' above its bound for the " << p.what;
    }
  }
}

TEST(Agent, DeterministicPolicy) {
  if (options().random_policy) {
    GTEST_SKIP() << "--random-policy: its actions are draws, not a function of the observation; "
                    "Agent.TheSameSeedGivesTheSameActions checks that they repeat from its seed";
  }
  auto agent = make_agent();
  Rng rng(2);
  const std::vector<Probe> all = probes(rng, 10, 20);
  // Each observation a is asked in the order a, b, a, a, b, a, b the next one: a policy that
  // keeps anything between calls (a toggle, a counter, noise) answers some a otherwise.
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Probe& a = all[k];
    const Probe& b = all[(k + 1) % all.size()];
    const Eigen::VectorXf first = act(*agent, a.obs);
    int call = 1;
    for (const Probe* p : {&b, &a, &a, &b, &a}) {
      ++call;
      const Eigen::VectorXf action = act(*agent, p->obs);
      if (p != &a) continue;
      ASSERT_TRUE(same_bits(action, first))
          << "the " << a.what << " gave " << shown(first) << " at call 1 and " << shown(action) << " at call " << call
          << " of a, b, a, a, b, a (b the " << b.what << "): the policy must be a function of the observation alone";
    }
  }
}

TEST(Agent, TheSameSeedGivesTheSameActions) {
  auto one = make_agent();
  auto two = make_agent();
  Rng rng(10);
  for (const Probe& p : probes(rng, 10, 20)) {
    const Eigen::VectorXf a = act(*one, p.obs), b = act(*two, p.obs);
    ASSERT_TRUE(same_bits(a, b)) << "two agents made with the same seed gave " << shown(a) << " and " << shown(b)
                                 << " for the " << p.what << ": an agent's randomness comes from its Context seed";
  }
}

// begin_episode starts an episode's state from its seed alone: the same seed gives the same
// actions, whatever episodes came before (a frame stack not cleared, a detour not redrawn,
// fail here).
TEST(Agent, AnEpisodeIsItsSeedsAlone) {
  if (options().random_policy) {
    GTEST_SKIP() << "--random-policy: its draws go on from episode to episode; "
                    "Agent.TheSameSeedGivesTheSameActions checks that they repeat from its seed";
  }
  auto one = make_agent();
  auto two = make_agent();
  Rng rng(11);
  const std::vector<Probe> all = probes(rng, 10, 20);
  one->begin_episode(7);
  std::vector<Eigen::VectorXf> first;
  for (const Probe& p : all) first.push_back(act(*one, p.obs));
  two->begin_episode(8);  // another episode first, on the observations in reverse
  for (auto p = all.rbegin(); p != all.rend(); ++p) act(*two, p->obs);
  two->begin_episode(7);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Eigen::VectorXf again = act(*two, all[k].obs);
    ASSERT_TRUE(same_bits(again, first[k]))
        << "begin_episode(7) gave " << shown(first[k]) << " for the " << all[k].what << " on a new agent, and "
        << shown(again) << " after an episode of seed 8: an episode's state must come from its seed alone";
  }
}

// A --fixed-policy agent names no statistics: one that does is treated by runs as learning.
TEST(Agent, LearnReportsFiniteStatsAndChangesThePolicy) {
  auto agent = make_agent();
  if (options().fixed_policy) {
    ASSERT_TRUE(agent->stat_names().empty())
        << "--fixed-policy, but stat_names() names " << agent->stat_names().size()
        << " statistics, so runs treat the agent as learning: leave out --fixed-policy, or name none";
    GTEST_SKIP() << "--fixed-policy: the agent learns nothing";
  }
  Rng rng(3);
  MemoryBuffer buffer(observation_spec(), false);
  fill(buffer, 300, rng);
  const Observation probe = random_observation(observation_spec(), rng);
  const Eigen::VectorXf before = act(*agent, probe);
  const std::vector<double> stats = learn(*agent, buffer, rng, 20);
  for (std::size_t i = 0; i < stats.size(); ++i) {
    EXPECT_TRUE(std::isfinite(stats[i])) << "stat '" << agent->stat_names()[i] << "' is " << stats[i];
  }
  EXPECT_NE(act(*agent, probe), before) << "20 learn() calls left the policy as it was";
}

TEST(Agent, SaveLoadKeepsActionsAndLearning) {
  auto agent = make_agent();
  Rng rng(4);
  MemoryBuffer buffer(observation_spec(), false);
  fill(buffer, 200, rng);
  learn(*agent, buffer, rng, 5);
  std::stringstream saved;
  agent->save(saved);
  auto restored = make<Agent>(agent_params(), 99);  // another seed: everything must come from the file
  restored->load(saved);
  Rng probes(5);
  for (int t = 0; t < 10; ++t) {
    const Observation obs = random_observation(observation_spec(), probes);
    ASSERT_EQ(act(*restored, obs), act(*agent, obs)) << "actions differ after load";
  }
  Rng a(6), b(6);
  learn(*agent, buffer, a, 3);
  learn(*restored, buffer, b, 3);
  const Observation obs = random_observation(observation_spec(), probes);
  EXPECT_EQ(act(*restored, obs), act(*agent, obs)) << "learning after load went another way";
}

TEST(Agent, LearnMovesThePolicyTowardTheBestActionOfAOneStepTask) {
  if (options().fixed_policy) GTEST_SKIP() << "--fixed-policy: the agent learns nothing";
  auto agent = make_agent();
  Rng rng(7);
  const ActionSpec& a = action_spec();
  // The best action sits at a quarter of each range; reward -||a - best||², every step terminal.
  const Eigen::VectorXf best = a.low + 0.25f * (a.high - a.low);
  MemoryBuffer buffer(observation_spec(), false);
  fill(buffer, 2000, rng, &best);
  const Observation state = single_state();
  const float before = (act(*agent, state) - best).norm();
  learn(*agent, buffer, rng, 300);
  const float after = (act(*agent, state) - best).norm();
  EXPECT_LT(after, 0.7f * before) << "distance to the best action went from " << before << " to " << after;
}

TEST(Agent, SendsPrioritiesBackToAPrioritisedBuffer) {
  if (options().fixed_policy) GTEST_SKIP() << "--fixed-policy: the agent learns nothing";
  auto agent = make_agent();
  Rng rng(8);
  MemoryBuffer buffer(observation_spec(), true);
  fill(buffer, 200, rng);
  learn(*agent, buffer, rng, 1);
  ASSERT_GE(buffer.updates, 1) << "no update_priorities() call after learn()";
  EXPECT_EQ(buffer.sent_indices, buffer.sampled_indices) << "priorities must go to the indices of the batch";
  for (float e : buffer.sent_errors) {
    ASSERT_TRUE(std::isfinite(e) && e >= 0) << "a TD error of " << e << " was sent as a priority";
  }
}

}  // namespace
}  // namespace vn::conform
