// The paper's neighbourhood config (PER DRGB), trained for a few episodes as vnhost would, with the
// random agent and ER standing in for TD3 and PER.
#include <gtest/gtest.h>

#include <cmath>

#include "plugin_test_support.hpp"
#include "train/trainer.hpp"

namespace {

using vn::host::Config;
using vn::host::EpisodeResult;

Config shipped(const std::vector<std::string>& sets = {}) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/paper/neighborhood/td3_per_drgb.yaml");
  config.set("agent={plugin: random}");
  config.set("buffer={plugin: er, params: {capacity: 1000}}");
  config.set("run.episodes=4");
  for (const auto& s : sets) config.set(s);
  return config;
}

std::vector<EpisodeResult> train(vn::host::Experiment& ex) {
  vn::host::Trainer trainer(ex);
  vn::host::EpisodeLog episodes;
  trainer.train({&episodes});
  return episodes.episodes();
}

TEST(NeighborhoodConfig, TrainsWithThePapersStepLimitAndRewardTerms) {
  Config config = shipped();
  auto ex = vn::host::build_experiment(config, vn::test::null_logger());
  ASSERT_EQ(ex.rewards.size(), 4u);
  EXPECT_EQ(ex.rewards[0].name, "collision");
  EXPECT_EQ(ex.rewards[3].name, "time_step");
  EXPECT_TRUE(ex.env->observation_spec().depth.present());
  const auto episodes = train(ex);
  ASSERT_EQ(episodes.size(), 4u);
  for (const EpisodeResult& e : episodes) {
    EXPECT_GE(e.steps, 1);
    EXPECT_LE(e.steps, 10);
    // Eq. (11) with αs = −10 over steps 1..n: −10·ln(n!).
    EXPECT_NEAR(e.terms[3], -10 * std::lgamma(e.steps + 1.0), 1e-9);
    // Eq. (8): a collision costs ρc = −100 on its step; every other step pays at most λc = 1.
    if (e.collided) EXPECT_LE(e.terms[0], -100 + (e.steps - 1));
    double sum = 0;
    for (double term : e.terms) sum += term;
    EXPECT_NEAR(e.total_return, sum, 1e-6);  // Eq. (12), all weights 1
  }
}

TEST(NeighborhoodConfig, ThePrintedConstantsAreOneSetAway) {
  Config config = shipped({"run.episodes=1", "rewards.1.params.beta=0.1", "env.params.depth=false"});
  auto ex = vn::host::build_experiment(config, vn::test::null_logger());
  EXPECT_FALSE(ex.env->observation_spec().depth.present());
  const auto episodes = train(ex);
  // βd = +0.1 about 100 m from the destination: ±100·e^10 ≈ 2.2·10⁶ per step.
  EXPECT_GT(std::abs(episodes[0].terms[1]), 1e6);
}

}  // namespace
