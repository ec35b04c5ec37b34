// The training loop against hand-computed numbers: the counter env's reward at step t is
// t, so returns, discounted returns and step counts are known in closed form.
#include "train/trainer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plugin_test_support.hpp"

namespace {
using vn::host::Config;
using vn::host::EpisodeResult;

std::string counter_config() {
  return "plugin_path: [" VN_FIXTURE_DIR "]\n"
         "run: {seed: 1, episodes: 4, max_steps: 5, learn_start: 3, discount: 0.5}\n"
         "exploration: {noise_sigma: 0.1}\n"
         "env: {plugin: counter}\n"
         "agent: {plugin: random}\n"
         "buffer: {plugin: er, params: {capacity: 100}}\n"
         "rewards:\n"
         "  - {plugin: env_reward, weight: 2.0}\n"
         "  - {plugin: env_reward, name: again, weight: -0.5}\n";
}

std::vector<EpisodeResult> train(vn::host::Experiment& ex, vn::host::TrainingTotals* totals = nullptr) {
  vn::host::Trainer trainer(ex);
  vn::host::EpisodeLog episodes;
  const auto t = trainer.train({&episodes});
  if (totals) *totals = t;
  return episodes.episodes();
}

vn::host::Experiment build(Config config) { return vn::host::build_experiment(config, vn::test::null_logger()); }

TEST(Trainer, ReturnsAreTheWeightedSumOfTermsAndDiscountedByGamma) {
  auto ex = build(Config::parse(counter_config(), "counter.yaml"));
  vn::host::TrainingTotals totals;
  const auto episodes = train(ex, &totals);
  ASSERT_EQ(episodes.size(), 4u);
  for (const auto& e : episodes) {
    EXPECT_EQ(e.steps, 5);  // truncated at max_steps
    // Terms: Σ t for t = 1..5 = 15, each; weights 2 and -0.5: r_t = 1.5 t.
    EXPECT_DOUBLE_EQ(e.terms[0], 15);
    EXPECT_DOUBLE_EQ(e.terms[1], 15);
    EXPECT_DOUBLE_EQ(e.total_return, 22.5);
    // Σ 0.5^(t-1) · 1.5 t = 1.5 · (1 + 1 + 0.75 + 0.5 + 0.3125)
    EXPECT_DOUBLE_EQ(e.discounted_return, 1.5 * 3.5625);
    EXPECT_FALSE(e.success);
  }
  EXPECT_EQ(totals.episodes, 4);
  EXPECT_EQ(totals.steps, 20);
  // learn() once the buffer holds 3 transitions: after the 3rd add and every one after.
  EXPECT_EQ(totals.learn_calls, 18);
}

TEST(Trainer, TerminationEndsTheEpisodeAndIsStoredAsTerminal) {
  Config config = Config::parse(counter_config(), "counter.yaml");
  config.set("env.params.terminate_at=3");
  auto ex = build(config);
  const auto episodes = train(ex);
  for (const auto& e : episodes) {
    EXPECT_EQ(e.steps, 3);
    EXPECT_TRUE(e.success);  // the counter's `reached` signal
    EXPECT_DOUBLE_EQ(e.total_return, 1.5 * 6);
  }
  // Every stored transition whose next observation is t = 3 is terminal, and no other.
  vn::Rng rng(1);
  vn::Batch batch;
  ex.buffer->sample(12, rng, batch);
  for (int j = 0; j < batch.size(); ++j) {
    EXPECT_EQ(batch.terminated[j], batch.next_features(0, j) == 3 ? 1.0f : 0.0f);
    EXPECT_EQ(batch.next_features(0, j), batch.features(0, j) + 1);
    EXPECT_DOUBLE_EQ(batch.rewards[j], 1.5 * batch.next_features(0, j));
  }
}

// run.time_limit: bootstrap stores the cut-off at max_steps as not terminal, as sfujim/TD3
// does; terminal stores it as the end of the task.
TEST(Trainer, TheTimeLimitIsACutOffOrTheEndOfTheTaskAsTheRunSays) {
  for (const std::string limit : {"bootstrap", "terminal"}) {
    Config config = Config::parse(counter_config(), "counter.yaml");
    config.set("run.time_limit=" + limit);
    auto ex = build(config);
    const auto episodes = train(ex);
    for (const auto& e : episodes) EXPECT_EQ(e.steps, 5);
    vn::Rng rng(1);
    vn::Batch batch;
    ex.buffer->sample(20, rng, batch);
    int last = 0;
    for (int j = 0; j < batch.size(); ++j) {
      const bool at_limit = batch.next_features(0, j) == 5;  // the counter's feature is t
      last += at_limit;
      EXPECT_EQ(batch.terminated[j], at_limit && limit == "terminal" ? 1.0f : 0.0f) << limit;
    }
    EXPECT_GT(last, 0) << "no transition at the step limit was sampled";
  }
}

TEST(Trainer, StopsOnWhicheverLimitComesFirst) {
  Config config = Config::parse(counter_config(), "counter.yaml");
  config.set("run.episodes=0");
  config.set("run.total_steps=12");
  auto ex = build(config);
  vn::host::TrainingTotals totals;
  const auto episodes = train(ex, &totals);
  ASSERT_EQ(episodes.size(), 3u);  // 5 + 5 + 2
  EXPECT_EQ(episodes[2].steps, 2);
  EXPECT_EQ(totals.steps, 12);

  Config both = Config::parse(counter_config(), "counter.yaml");
  both.set("run.episodes=2");
  both.set("run.total_steps=100");
  auto ex2 = build(both);
  EXPECT_EQ(train(ex2).size(), 2u);
}

TEST(Trainer, LearnsEveryTrainFreqStepsGradientStepsTimes) {
  Config config = Config::parse(counter_config(), "counter.yaml");
  config.set("run.train_freq=2");
  config.set("run.gradient_steps=3");
  auto ex = build(config);
  vn::host::TrainingTotals totals;
  train(ex, &totals);
  // Steps 1..20, the buffer holding 3 from step 3: the even steps 4..20, 9 of them, × 3.
  EXPECT_EQ(totals.learn_calls, 27);
}

TEST(Trainer, EpsilonFollowsItsSchedulePerEpisode) {
  Config config = Config::parse(counter_config(), "counter.yaml");
  config.set("exploration.epsilon={start: 1, end: 0, decay_episodes: 2}");
  auto ex = build(config);
  const auto episodes = train(ex);
  EXPECT_DOUBLE_EQ(episodes[0].epsilon, 1.0);
  EXPECT_DOUBLE_EQ(episodes[1].epsilon, 0.5);
  EXPECT_DOUBLE_EQ(episodes[2].epsilon, 0.0);
}

TEST(Trainer, SameSeedSameRunOtherSeedOtherRun) {
  auto run = [](int seed) {
    Config config = Config::load(VN_SOURCE_DIR "/configs/pendulum.yaml");
    config.set("run.episodes=3");
    config.set("run.seed=" + std::to_string(seed));
    auto ex = build(config);
    std::vector<double> returns;
    for (const auto& e : train(ex)) returns.push_back(e.total_return);
    return returns;
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_NE(run(1), run(2));
}

TEST(Trainer, EvaluationIsDeterministicAndLeavesTheBufferAlone) {
  auto ex = build(Config::parse(counter_config(), "counter.yaml"));
  vn::host::Trainer trainer(ex);
  const auto eval = trainer.evaluate(3, {});
  ASSERT_EQ(eval.size(), 3u);
  EXPECT_EQ(ex.buffer->size(), 0u);
  EXPECT_DOUBLE_EQ(eval[0].total_return, 22.5);
  EXPECT_EQ(eval[0].epsilon, 0.0);
}

// run.on_non_finite: a NaN feature stops training at once, with a line naming the env,
// the feature, the episode and the step; the episodes before it are the observers'.
TEST(Trainer, ANonFiniteFeatureStopsTrainingNamingWhereItCameFrom) {
  Config config = Config::parse(counter_config(), "counter.yaml");
  config.set("env.params.nan_episode=3");
  auto ex = build(config);
  vn::host::Trainer trainer(ex);
  vn::host::EpisodeLog episodes;
  try {
    trainer.train({&episodes});
    FAIL() << "training went on past a NaN feature";
  } catch (const vn::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "training episode 3, step 2: env 'counter' wrote feature t in step() = nan: the run stops here "
              "(run.on_non_finite: error); the episodes before it and the last checkpoint are kept");
  }
  EXPECT_EQ(episodes.episodes().size(), 2u);
}

TEST(Trainer, AWeightedRewardThatOverflowsIsNamedAsSuch) {
  Config config = Config::parse(counter_config(), "counter.yaml");
  config.set("rewards.0.weight=1e308");  // r_1 = 1e308 - 0.5 is finite, r_2 = 2e308 is not
  auto ex = build(config);
  vn::host::Trainer trainer(ex);
  try {
    trainer.train();
    FAIL() << "training went on past an infinite reward";
  } catch (const vn::Error& e) {
    EXPECT_NE(std::string(e.what()).find("training episode 1, step 2: the weighted reward (Eq. 12"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("= inf"), std::string::npos) << e.what();
  }
}

TEST(Trainer, WarnGoesOnPastNonFiniteValues) {
  Config config = Config::parse(counter_config(), "counter.yaml");
  config.set("env.params.nan_episode=3");
  config.set("run.on_non_finite=warn");
  auto ex = build(config);
  EXPECT_EQ(train(ex).size(), 4u);
}

// run.curriculum [0, 0.5, 1] judged every 3 episodes at 50%: the counter reaches its goal
// (at step 2) up to difficulty 0.5, so stage 2 begins with episode 4, stage 3 with episode 7,
// and from there no episode arrives; evaluation is at difficulty 1 whatever the stage.
Config curriculum_config() {
  Config config = Config::parse(counter_config(), "counter.yaml");
  for (const char* set : {"env.params.worlds=true", "env.params.difficulties=true", "env.params.terminate_at=2", "env.params.reachable_difficulty=0.5",
                          "run.episodes=12", "run.train_worlds=[1, 10]", "run.eval_worlds=[11, 20]",
                          "run.curriculum=[0, 0.5, 1]", "run.curriculum_window=3", "run.curriculum_promote=0.5"}) {
    config.set(set);
  }
  return config;
}

TEST(Trainer, ACurriculumMovesOnAfterAWindowAtItsPromoteRateAndEvaluatesTheTask) {
  auto ex = build(curriculum_config());
  vn::host::Trainer trainer(ex);
  vn::host::EpisodeLog log;
  ASSERT_FALSE(trainer.evaluate(1, {})[0].success) << "evaluation flew an easier task than the run's";
  trainer.train({&log});
  EXPECT_EQ(trainer.curriculum().stage_starts, (std::vector<std::int64_t>{1, 4, 7}));
  for (const EpisodeResult& e : log.episodes()) EXPECT_EQ(e.success, e.episode < 7) << "episode " << e.episode;
  EXPECT_FALSE(trainer.evaluate(1, {})[0].success);

  // A rate below the promote rate holds the stage, window after window.
  Config strict = curriculum_config();
  strict.set("env.params.reachable_difficulty=0");
  auto held = build(strict);
  vn::host::Trainer stuck(held);
  stuck.train();
  EXPECT_EQ(stuck.curriculum().stage_starts, (std::vector<std::int64_t>{1, 4}));
}

// A run resumed from the state an observer saw after episode 5 (where a checkpoint is
// written) moves on where an uninterrupted one does.
struct StateAfter final : vn::host::RunObserver {
  StateAfter(const vn::host::Trainer& t, std::int64_t episode) : trainer(t), episode(episode) {}
  void on_episode(const EpisodeResult& e) override {
    if (e.episode == episode) state = trainer.state();
  }
  const vn::host::Trainer& trainer;
  std::int64_t episode;
  vn::host::TrainerState state;
};

TEST(Trainer, ACurriculumResumesWhereItStood) {
  auto a = build(curriculum_config());
  vn::host::Trainer before(a);
  StateAfter checkpoint(before, 5);  // within stage 2's first window
  before.train({&checkpoint});
  const vn::host::TrainerState& state = checkpoint.state;
  EXPECT_EQ(state.totals.episodes, 5);
  EXPECT_EQ(state.curriculum.stage_starts, (std::vector<std::int64_t>{1, 4}));
  EXPECT_EQ(state.curriculum.window_episodes, 2);  // episodes 4 and 5

  auto b = build(curriculum_config());
  vn::host::Trainer after(b);
  after.restore(state);
  after.train();
  EXPECT_EQ(after.curriculum().stage_starts, (std::vector<std::int64_t>{1, 4, 7}));
}

TEST(Trainer, ACurriculumNeedsWorldsAndAnEnvWithDifficulties) {
  Config no_worlds = curriculum_config();
  no_worlds.set("run.train_worlds=[]");
  no_worlds.set("run.eval_worlds=[]");
  EXPECT_NE(vn::test::error_of([&] { build(no_worlds); }).find("run.curriculum changes the worlds training flies"),
            std::string::npos);
  Config one_difficulty = curriculum_config();
  one_difficulty.set("env.params.difficulties=false");
  EXPECT_NE(vn::test::error_of([&] { build(one_difficulty); }).find("has one difficulty"), std::string::npos);
  Config falling = curriculum_config();
  falling.set("run.curriculum=[0.5, 0.2]");
  EXPECT_NE(vn::test::error_of([&] { build(falling); }).find("run.curriculum must rise stage by stage"),
            std::string::npos);
}

// run.frame_stack 3 on the counter's one-row camera: what the buffer stores of step s is the
// frames of steps s-2, s-1, s (oldest first, channels of a pixel together), an episode
// starting from its first frame three times; the features are the newest frame's.
TEST(Trainer, StackedFramesReachTheBufferOldestFirstAndRestartEachEpisode) {
  Config config = Config::parse(counter_config(), "counter.yaml");
  config.set("env.params.image_width=2");
  EXPECT_EQ(build(config).observed.rgb.channels, 3);  // frame_stack 1: the env's own
  config.set("run.frame_stack=3");
  auto ex = build(config);
  ASSERT_EQ(ex.observed.rgb.channels, 9);
  ASSERT_EQ(ex.observed.depth.channels, 3);
  train(ex);
  vn::Rng rng(1);
  vn::Batch batch;
  ex.buffer->sample(20, rng, batch);
  ASSERT_EQ(batch.rgb.rows(), 2 * 9);
  for (int j = 0; j < batch.size(); ++j) {
    for (const bool next : {false, true}) {
      const int s = static_cast<int>(next ? batch.next_features(0, j) : batch.features(0, j));
      const Eigen::MatrixXf& rgb = next ? batch.next_rgb : batch.rgb;
      const Eigen::MatrixXf& depth = next ? batch.next_depth : batch.depth;
      for (int p = 0; p < 2; ++p) {
        for (int f = 0; f < 3; ++f) {
          const int step = std::max(s - 2 + f, 0);  // each episode restarts at t = 0
          // The store keeps depth in steps of depth_max / 65535 (100 m here).
          EXPECT_NEAR(depth(p * 3 + f, j), static_cast<float>(step) + 0.25f * static_cast<float>(p), 100.0 / 65535)
              << "step " << s << ", pixel " << p << ", frame " << f;
          for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(rgb((p * 3 + f) * 3 + c, j), vn::rgb_unit(static_cast<std::uint8_t>((16 * step + 4 * p + c) % 256)))
                << "step " << s << ", pixel " << p << ", frame " << f << ", channel " << c;
          }
        }
      }
    }
  }
}

}  // namespace
