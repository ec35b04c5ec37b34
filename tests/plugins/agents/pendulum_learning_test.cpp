// Learning, shown: td3 and ddpg from configs/pendulum_*.yaml, cut to 10,000 steps (1,000
// random, then one update a step) with 128-128 networks and batches of 128, swing the
// pendulum up. Their deterministic evaluation must beat the random agent's, on the same
// ten evaluation episodes, by a wide margin: random scores about −1,200, these runs about
// −110 to −160 over seeds 1-4, a broken learner stays near random.
#include <gtest/gtest.h>

#include <numeric>

#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "plugin_test_support.hpp"
#include "train/trainer.hpp"

namespace {

constexpr int kEvalEpisodes = 10;

double eval_return_mean(vn::host::Config config) {
  vn::host::Experiment ex = vn::host::build_experiment(config, vn::test::null_logger());
  vn::host::Trainer trainer(ex);
  trainer.train({});
  const auto episodes = trainer.evaluate(kEvalEpisodes, {});
  return std::accumulate(episodes.begin(), episodes.end(), 0.0,
                         [](double sum, const vn::host::EpisodeResult& e) { return sum + e.total_return; }) /
         kEvalEpisodes;
}

double random_agent_return() {
  vn::host::Config config = vn::host::Config::load(VN_SOURCE_DIR "/configs/pendulum.yaml");
  config.set("run.episodes=1");
  return eval_return_mean(config);
}

double learned_return(const std::string& agent) {
  vn::host::Config config = vn::host::Config::load(VN_SOURCE_DIR "/configs/pendulum_" + agent + ".yaml");
  for (const char* s : {"run.total_steps=10000", "run.learn_start=1000", "exploration.epsilon.decay_episodes=5",
                        "agent.params.hidden=[128, 128]", "agent.params.batch_size=128"}) {
    config.set(s);
  }
  return eval_return_mean(config);
}

TEST(PendulumLearning, Td3SwingsThePendulumUp) {
  const double random = random_agent_return();
  EXPECT_LT(random, -900);  // the baseline is what it should be
  const double td3 = learned_return("td3");
  EXPECT_GT(td3, -400) << "random agent: " << random;
  EXPECT_GT(td3, random + 600);
}

TEST(PendulumLearning, DdpgSwingsThePendulumUp) {
  const double random = random_agent_return();
  const double ddpg = learned_return("ddpg");
  EXPECT_GT(ddpg, -400) << "random agent: " << random;
  EXPECT_GT(ddpg, random + 600);
}

}  // namespace
