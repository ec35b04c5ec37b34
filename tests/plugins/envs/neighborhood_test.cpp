// The neighborhood env as generated: its specs, its routes (100 m, clear ends, a blocked
// line), the same observations for the same seed, and its world files.
#include <gtest/gtest.h>

#include <cstring>

#include "drone_test_support.hpp"

namespace {

using vn::test::Flight;

std::shared_ptr<vn::Environment> neighborhood(const std::function<void(vn::Params&)>& set = {}) {
  return vn::test::make_plugin<vn::Environment>("neighborhood", set);
}

TEST(Neighborhood, SpecsAreThePapersState) {
  auto env = neighborhood();
  const vn::ObservationSpec& obs = env->observation_spec();
  EXPECT_EQ(obs.rgb, (vn::ImageSpec{64, 64, 3}));
  EXPECT_EQ(obs.depth, (vn::ImageSpec{64, 64, 1}));
  EXPECT_EQ(obs.depth_max, 100.0f);
  EXPECT_EQ(obs.features(), 18);
  EXPECT_EQ(obs.feature_names.front(), "angular_velocity_n");
  EXPECT_EQ(obs.feature_names.back(), "angle_to_destination");
  const vn::ActionSpec& action = env->action_spec();
  EXPECT_EQ(action.names, (std::vector<std::string>{"delta_pitch", "delta_roll", "delta_yaw", "delta_throttle"}));
  EXPECT_EQ(action.high, Eigen::Vector4f(0.785398f, 0.785398f, 0.785398f, 0.5f));
  EXPECT_EQ(action.low, -action.high);
  for (const char* s : {"collided", "min_depth", "remaining_distance", "prev_remaining_distance", "angle_to_goal",
                        "step", "reached", "out_of_bounds", "altitude"})
    EXPECT_NE(std::find(env->signal_names().begin(), env->signal_names().end(), s), env->signal_names().end()) << s;
}

TEST(Neighborhood, EveryRouteIs100MetresWithClearEndsAndSomethingInTheWay) {
  for (std::int64_t seed : {1, 2, 3, 4, 5}) {
    // An odd width puts the centre pixel's ray exactly on the line to the destination.
    Flight f(neighborhood([&](vn::Params& p) {
      p.set("world_seed", seed);
      p.set("width", std::int64_t{65});
      p.set("height", std::int64_t{65});
    }));
    const Eigen::Vector3d destination(f.feature("destination_n"), f.feature("destination_e"),
                                      f.feature("destination_d"));
    EXPECT_NEAR((destination - f.position()).norm(), 100, 1e-4) << "seed " << seed;
    EXPECT_NEAR(f.altitude(), 5, 1e-6) << "seed " << seed;
    EXPECT_NEAR(destination.z(), -5, 1e-6) << "seed " << seed;
    EXPECT_NEAR(f.signal("angle_to_goal"), 0, 1e-6) << "seed " << seed;  // starts facing it
    EXPECT_LT(f.depth_at(32, 32), 99.0) << "seed " << seed << ": nothing on the straight line";
    f.hold(2);  // hovering at the start touches nothing
    EXPECT_EQ(f.signal("collided"), 0) << "seed " << seed;
  }
}

void expect_identical(const vn::EnvStep& a, const vn::EnvStep& b, const std::string& where) {
  EXPECT_EQ(a.obs.rgb.data, b.obs.rgb.data) << where;
  ASSERT_EQ(a.obs.depth.data.size(), b.obs.depth.data.size()) << where;
  EXPECT_EQ(std::memcmp(a.obs.depth.data.data(), b.obs.depth.data.data(), a.obs.depth.data.size() * sizeof(float)), 0)
      << where;
  EXPECT_EQ(std::memcmp(a.obs.features.data(), b.obs.features.data(), a.obs.features.size() * sizeof(float)), 0)
      << where;
  EXPECT_EQ(a.signals, b.signals) << where;
  EXPECT_EQ(a.terminated, b.terminated) << where;
}

// Five steps of a fixed action sequence from reset(seed), each step's result.
std::vector<vn::EnvStep> episode(vn::Environment& env, std::uint64_t seed) {
  std::vector<vn::EnvStep> steps(6);
  for (auto& s : steps) env.prepare_step(s);
  env.reset(seed, steps[0]);
  vn::Rng rng(99);
  Eigen::VectorXf action(4);
  for (std::size_t t = 1; t < steps.size() && !steps[t - 1].terminated; ++t) {
    for (int i = 0; i < 4; ++i) action[i] = static_cast<float>(rng.uniform(-0.1, 0.1));
    env.step(action, steps[t]);
  }
  return steps;
}

TEST(Neighborhood, TheSameSeedGivesBitIdenticalObservationsAndSignals) {
  auto a = neighborhood([](vn::Params& p) { p.set("start_jitter", 2.0); });
  auto b = neighborhood([](vn::Params& p) { p.set("start_jitter", 2.0); });
  const auto first = episode(*a, 7);
  const auto other_env = episode(*b, 7);
  episode(*a, 8);
  const auto again = episode(*a, 7);
  for (std::size_t t = 0; t < first.size(); ++t) {
    expect_identical(first[t], other_env[t], "another env, step " + std::to_string(t));
    expect_identical(first[t], again[t], "the same env again, step " + std::to_string(t));
  }
  const auto next = episode(*a, 8);
  EXPECT_NE(next[0].obs.features, first[0].obs.features) << "start_jitter draws the start from the seed";

  auto c = neighborhood([](vn::Params& p) { p.set("world_seed", std::int64_t{2}); });
  EXPECT_NE(episode(*c, 7)[0].obs.rgb.data, first[0].obs.rgb.data) << "another world_seed, another world";
}

TEST(Neighborhood, ASavedWorldFileGivesTheSameEpisodes) {
  const auto file = vn::test::fresh_dir("neighborhood") / "world.yaml";
  auto generated = neighborhood([&](vn::Params& p) {
    p.set("world_seed", std::int64_t{3});
    p.set("save_world", file.string());
  });
  auto read = neighborhood([&](vn::Params& p) { p.set("world_file", file.string()); });
  const auto a = episode(*generated, 1);
  const auto b = episode(*read, 1);
  for (std::size_t t = 0; t < a.size(); ++t) expect_identical(a[t], b[t], "step " + std::to_string(t));
}

TEST(Neighborhood, ALayoutWithNoRoomForARouteSaysWhatToChange) {
  const std::string m = vn::test::error_of([] {
    neighborhood([](vn::Params& p) {
      p.set("size", 60.0);
      p.set("block", 30.0);
    });
  });
  EXPECT_NE(m.find("raise size or lower route_length"), std::string::npos) << m;
}

}  // namespace
