// The pendulum plugin against Gymnasium's Pendulum-v1 equations, recomputed here from
// each observation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plugin_test_support.hpp"

namespace {

double normalize(double x) { return std::remainder(x, 2 * std::numbers::pi); }

TEST(Pendulum, SpecsAreGymnasiums) {
  auto env = vn::test::make_plugin<vn::Environment>("pendulum");
  EXPECT_EQ(env->observation_spec().features(), 3);
  EXPECT_FALSE(env->observation_spec().rgb.present());
  EXPECT_EQ(env->action_spec().low[0], -2.0f);
  EXPECT_EQ(env->action_spec().high[0], 2.0f);
  EXPECT_EQ(env->signal_names()[0], "reward");
}

TEST(Pendulum, EveryStepFollowsTheEquationsOfPendulumV1) {
  auto env = vn::test::make_plugin<vn::Environment>("pendulum");
  vn::EnvStep now, next;
  env->prepare_step(now);
  env->prepare_step(next);
  env->reset(11, now);
  vn::Rng rng(2);
  Eigen::VectorXf u(1);
  const double dt = 0.05, g = 10, m = 1, l = 1;
  for (int t = 0; t < 200; ++t) {
    u[0] = static_cast<float>(rng.uniform(-3, 3));  // also outside the bounds: clipped
    env->step(u, next);
    const double theta = std::atan2(now.obs.features[1], now.obs.features[0]);
    const double theta_dot = now.obs.features[2];
    const double torque = std::clamp<double>(u[0], -2, 2);
    const double cost = std::pow(normalize(theta), 2) + 0.1 * theta_dot * theta_dot + 0.001 * torque * torque;
    const double new_theta_dot =
        std::clamp(theta_dot + (3 * g / (2 * l) * std::sin(theta) + 3.0 / (m * l * l) * torque) * dt, -8.0, 8.0);
    const double new_theta = theta + new_theta_dot * dt;
    ASSERT_NEAR(next.signals[0], -cost, 1e-4) << "step " << t;
    ASSERT_NEAR(next.obs.features[2], new_theta_dot, 1e-4) << "step " << t;
    ASSERT_NEAR(next.obs.features[0], std::cos(new_theta), 1e-5) << "step " << t;
    ASSERT_NEAR(next.obs.features[1], std::sin(new_theta), 1e-5) << "step " << t;
    ASSERT_LE(next.signals[0], 0.0);
    ASSERT_GE(next.signals[0], -16.2736044);  // π² + 0.1·8² + 0.001·2²
    ASSERT_FALSE(next.terminated);
    std::swap(now, next);
  }
}

TEST(Pendulum, ResetDrawsThetaAndVelocityFromTheirRangesAndRepeatsPerSeed) {
  auto env = vn::test::make_plugin<vn::Environment>("pendulum");
  vn::EnvStep a, b;
  env->prepare_step(a);
  env->prepare_step(b);
  double max_abs_velocity = 0, max_abs_theta = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    env->reset(seed, a);
    max_abs_velocity = std::max(max_abs_velocity, std::abs(double(a.obs.features[2])));
    max_abs_theta = std::max(max_abs_theta, double(std::abs(std::atan2(a.obs.features[1], a.obs.features[0]))));
    ASSERT_LE(std::abs(a.obs.features[2]), 1.0f);
  }
  EXPECT_GT(max_abs_velocity, 0.99);
  EXPECT_GT(max_abs_theta, 3.1);
  env->reset(5, a);
  env->reset(5, b);
  EXPECT_EQ(a.obs.features, b.obs.features);
  env->reset(6, b);
  EXPECT_NE(a.obs.features, b.obs.features);
}

}  // namespace
