// Checks of an agent: its policy is finite, within bounds and deterministic; learn()
// reports finite statistics and changes the policy; a save/load round trip keeps the
// actions; on a one-step task the policy moves toward the best action; and with a
// prioritised buffer it sends priorities back.
//
// An agent with a `batch_size` parameter is checked with batch size 32 unless --set says
// otherwise. The random agent is not a learning agent: its conformance run leaves out the
// Agent.Deterministic*, Agent.Learn*, and Agent.MovesToward* checks.
#include <gtest/gtest.h>

#include <cmath>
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
  for (int t = 0; t < 100; ++t) {
    const Eigen::VectorXf action = act(*agent, random_observation(observation_spec(), rng));
    ASSERT_EQ(action.size(), a.size());
    for (int i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(std::isfinite(action[i])) << "action '" << a.names[i] << "' is " << action[i];
      ASSERT_GE(action[i], a.low[i]) << "action '" << a.names[i] << "' below its bound";
      ASSERT_LE(action[i], a.high[i]) << "action '" << a.names[i] << "' above its bound";
    }
  }
}

TEST(Agent, DeterministicPolicy) {
  auto agent = make_agent();
  Rng rng(2);
  const Observation obs = random_observation(observation_spec(), rng);
  const Eigen::VectorXf first = act(*agent, obs);
  act(*agent, random_observation(observation_spec(), rng));
  EXPECT_EQ(act(*agent, obs), first) << "the same observation gave another action";
}

TEST(Agent, LearnReportsFiniteStatsAndChangesThePolicy) {
  auto agent = make_agent();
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
