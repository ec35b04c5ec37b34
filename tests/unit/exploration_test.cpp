#include "train/exploration.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {
using vn::host::Exploration;
using vn::host::ExplorationSettings;

vn::ActionSpec two_dims() {
  vn::ActionSpec a;
  a.names = {"x", "y"};
  a.low = Eigen::Vector2f(-1, 0);
  a.high = Eigen::Vector2f(1, 4);
  return a;
}

ExplorationSettings settings(const std::string& schedule, double sigma = 0.1) {
  return {.epsilon_start = 1.0, .epsilon_end = 0.1, .epsilon_decay_episodes = 100, .epsilon_schedule = schedule,
          .noise_sigma = sigma, .random_scale = 1.0, .per_episode = false};
}

TEST(Exploration, EpsilonSchedulesReachEndAtDecayEpisodes) {
  const Exploration linear(settings("linear"), two_dims());
  EXPECT_DOUBLE_EQ(linear.epsilon(0), 1.0);
  EXPECT_DOUBLE_EQ(linear.epsilon(50), 0.55);
  EXPECT_DOUBLE_EQ(linear.epsilon(100), 0.1);
  EXPECT_DOUBLE_EQ(linear.epsilon(5000), 0.1);

  const Exploration exponential(settings("exponential"), two_dims());
  EXPECT_DOUBLE_EQ(exponential.epsilon(0), 1.0);
  EXPECT_NEAR(exponential.epsilon(50), std::sqrt(0.1), 1e-12);  // geometric mean half way
  EXPECT_NEAR(exponential.epsilon(100), 0.1, 1e-12);

  const Exploration step(settings("step"), two_dims());
  EXPECT_DOUBLE_EQ(step.epsilon(99), 1.0);
  EXPECT_DOUBLE_EQ(step.epsilon(100), 0.1);

  const Exploration constant(settings("constant"), two_dims());
  EXPECT_DOUBLE_EQ(constant.epsilon(1000), 1.0);
}

TEST(Exploration, ExploresWithProbabilityEpsilon) {
  const Exploration e(settings("linear"), two_dims());
  vn::Rng rng(3);
  int random = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) random += e.explores(0.3, rng);
  EXPECT_NEAR(random / double(n), 0.3, 0.006);  // 4 standard errors
  for (int i = 0; i < 1000; ++i) ASSERT_FALSE(e.explores(0.0, rng));
}

TEST(Exploration, RandomActionsAreUniformWithinBounds) {
  const Exploration e(settings("linear"), two_dims());
  vn::Rng rng(4);
  Eigen::VectorXf a;
  double sum_y = 0;
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    e.random_action(a, rng);
    ASSERT_GE(a[0], -1);
    ASSERT_LE(a[0], 1);
    ASSERT_GE(a[1], 0);
    ASSERT_LE(a[1], 4);
    sum_y += a[1];
  }
  EXPECT_NEAR(sum_y / n, 2.0, 0.03);  // uniform on [0, 4]: mean 2, standard error 0.005
}

TEST(Exploration, RandomScaleKeepsRandomActionsNearTheMiddle) {
  ExplorationSettings s = settings("linear");
  s.random_scale = 0.25;
  const Exploration e(s, two_dims());
  vn::Rng rng(5);
  Eigen::VectorXf a;
  double sum_y = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    e.random_action(a, rng);
    ASSERT_GE(a[0], -0.25);  // middle 0 ± 0.25 · 1
    ASSERT_LE(a[0], 0.25);
    ASSERT_GE(a[1], 1.5);  // middle 2 ± 0.25 · 2
    ASSERT_LE(a[1], 2.5);
    sum_y += a[1];
  }
  EXPECT_NEAR(sum_y / n, 2.0, 0.01);
}

TEST(Exploration, NoiseStdIsSigmaTimesHalfTheRangeThenClipped) {
  const Exploration e(settings("linear", 0.1), two_dims());
  vn::Rng rng(5);
  Eigen::VectorXf a(2);
  double s0 = 0, s1 = 0, q0 = 0, q1 = 0;
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    a << 0.0f, 2.0f;
    e.add_noise_and_clip(a, rng);
    s0 += a[0];
    q0 += a[0] * a[0];
    s1 += a[1];
    q1 += (a[1] - 2) * (a[1] - 2);
  }
  EXPECT_NEAR(std::sqrt(q0 / n), 0.1, 0.003);  // half range 1 -> std 0.1
  EXPECT_NEAR(std::sqrt(q1 / n), 0.2, 0.006);  // half range 2 -> std 0.2
  EXPECT_NEAR(s0 / n, 0.0, 0.003);

  a << 0.99f, 3.99f;  // near the top: noise pushes over, clipping brings back
  for (int i = 0; i < 1000; ++i) {
    Eigen::VectorXf b = a;
    e.add_noise_and_clip(b, rng);
    ASSERT_LE(b[0], 1.0f);
    ASSERT_LE(b[1], 4.0f);
  }
  a << 5.0f, -3.0f;  // out of bounds, no noise: clipped exactly
  const Exploration quiet(settings("linear", 0.0), two_dims());
  quiet.add_noise_and_clip(a, rng);
  EXPECT_EQ(a[0], 1.0f);
  EXPECT_EQ(a[1], 0.0f);
}

}  // namespace
