// Flying the drone by Eq. (7) actions in the neighborhood plugin, on test worlds, against
// the signs of the paper's Figure 1 in NED and against Newton with linear drag: with the
// default 1 kg drone, hover thrust equals its weight and the drag is 0.3 N per m/s.
#include <gtest/gtest.h>

#include <cmath>

#include "drone_test_support.hpp"

namespace {

using vn::test::drone_env;
using vn::test::Flight;

constexpr double kG = 9.81, kMass = 1.0, kDrag = 0.3;

// Distance covered from rest in time t under a constant force F against linear drag.
double distance_under_drag(double force, double t) {
  return force / kDrag * (t - kMass / kDrag * (1 - std::exp(-kDrag * t / kMass)));
}

TEST(DroneFlight, HoverThrottleHoldsAltitudeWithinHalfAMetreForFiveSeconds) {
  Flight f(drone_env("open_field"));
  ASSERT_DOUBLE_EQ(f.altitude(), 5.0);
  for (int s = 1; s <= 5; ++s) {
    f.step(0, 0, 0, 0);
    ASSERT_FALSE(f.now.terminated) << "second " << s;
    EXPECT_NEAR(f.altitude(), 5.0, 0.5) << "second " << s;
    EXPECT_NEAR(f.position().head<2>().norm(), 0.0, 0.01) << "second " << s;
  }
}

TEST(DroneFlight, PositivePitchFliesNorthAsNewtonWithDragSays) {
  Flight f(drone_env("open_field"));
  f.step(0.2f, 0, 0, 0);
  f.hold(2);
  ASSERT_FALSE(f.now.terminated);
  // Thrust = weight, tilted 0.2 rad forward: m·g·sin(0.2) pushes north.
  const double expected = distance_under_drag(kMass * kG * std::sin(0.2), 3.0);
  EXPECT_NEAR(f.position().x(), expected, 0.12 * expected);
  EXPECT_NEAR(f.position().y(), 0.0, 0.05);
  EXPECT_NEAR(f.heading(), 0.0, 0.01);
}

TEST(DroneFlight, PositiveRollFliesEast) {
  Flight f(drone_env("open_field"));
  f.step(0, 0.2f, 0, 0);
  f.hold(2);
  ASSERT_FALSE(f.now.terminated);
  const double expected = distance_under_drag(kMass * kG * std::sin(0.2), 3.0);
  EXPECT_NEAR(f.position().y(), expected, 0.12 * expected);
  EXPECT_NEAR(f.position().x(), 0.0, 0.05);
}

TEST(DroneFlight, PositiveYawTurnsClockwiseByTheCommandedAngleAndPitchThenFliesThatWay) {
  Flight f(drone_env("open_field"));
  f.step(0, 0, 0.5f, 0);
  f.hold(1);
  EXPECT_NEAR(f.heading(), 0.5, 0.01);  // from north towards east: clockwise seen from above
  EXPECT_NEAR(f.position().head<2>().norm(), 0.0, 0.05);
  f.step(0.2f, 0, 0, 0);
  f.hold(2);
  const Eigen::Vector3d p = f.position();
  EXPECT_GT(p.head<2>().norm(), 4.0);
  EXPECT_NEAR(std::atan2(p.y(), p.x()), 0.5, 0.03);
  // Eq. (7): the second action added nothing to yaw.
  EXPECT_NEAR(f.heading(), 0.5, 0.01);
}

TEST(DroneFlight, CommandsAreClampedToTheirLimits) {
  Flight a(drone_env("open_field")), b(drone_env("open_field"));
  // Eq. (7): two Δpitch of 0.6 make 1.2, clamped to the 0.785398 limit; 0.6 and then
  // 0.185398 make the same command, so the flights are the same.
  a.step(0.6f, 0, 0, 0);
  b.step(0.6f, 0, 0, 0);
  a.step(0.6f, 0, 0, 0);
  b.step(0.785398f - 0.6f, 0, 0, 0);
  EXPECT_EQ(a.now.obs.features, b.now.obs.features);
  EXPECT_GT(a.position().x(), 5.0);
  // Throttle in [0, 1]: hover (1/1.7) + 0.3 + 0.3 is clamped to full throttle, as is
  // hover + 0.3 + (1 − 1/1.7 − 0.3).
  Flight c(drone_env("open_field")), d(drone_env("open_field"));
  c.step(0, 0, 0, 0.3f);
  d.step(0, 0, 0, 0.3f);
  c.step(0, 0, 0, 0.3f);
  d.step(0, 0, 0, static_cast<float>(1 - 1 / 1.7 - 0.3));
  EXPECT_NEAR(c.altitude(), d.altitude(), 1e-3);
  EXPECT_GT(c.altitude(), 9.0);
}

TEST(DroneFlight, FeaturesAreThoseOfEquationFiveInNed) {
  Flight f(drone_env("open_field"));
  EXPECT_EQ(f.env->observation_spec().features(), 18);
  EXPECT_DOUBLE_EQ(f.feature("destination_n"), 250);
  EXPECT_DOUBLE_EQ(f.feature("remaining_distance"), 250);
  EXPECT_DOUBLE_EQ(f.feature("angle_to_destination"), 0);
  EXPECT_DOUBLE_EQ(f.feature("orientation_w"), 1);

  // A throttle step of +0.2: 0.2 × 1.7 × m·g upwards, decaying with drag, a = a0·e^(−c·t/m).
  f.step(0, 0, 0, 0.2f);
  const double a0 = 0.2 * 1.7 * kG;
  EXPECT_NEAR(f.feature("linear_acceleration_d"), -a0 * std::exp(-kDrag * 1.0 / kMass), 0.02 * a0);
  EXPECT_NEAR(f.feature("linear_acceleration_n"), 0, 1e-3);
  EXPECT_GT(f.altitude(), 5.5);

  // Turn 0.6 rad off the destination's bearing: Eqs. (3)-(4), recomputed from the features.
  f.step(0, 0, 0.6f, -0.2f);
  f.hold(1);
  const Eigen::Vector3d to_destination =
      Eigen::Vector3d(f.feature("destination_n"), f.feature("destination_e"), f.feature("destination_d")) -
      f.position();
  const Eigen::Vector3d facing = f.orientation() * Eigen::Vector3d::UnitX();
  const double angle = std::acos(to_destination.normalized().dot(facing.normalized()));
  EXPECT_NEAR(f.feature("angle_to_destination"), angle, 1e-5);
  EXPECT_NEAR(f.signal("angle_to_goal"), angle, 1e-5);
  EXPECT_NEAR(angle, 0.6, 0.03);
  EXPECT_NEAR(f.feature("remaining_distance"), to_destination.norm(), 1e-3);
  EXPECT_NEAR(f.signal("remaining_distance"), to_destination.norm(), 1e-3);
  EXPECT_NEAR(f.signal("altitude"), f.altitude(), 1e-4);
  EXPECT_EQ(f.signal("step"), 3);
  EXPECT_NEAR(
      Eigen::Vector3d(f.feature("angular_velocity_n"), f.feature("angular_velocity_e"), f.feature("angular_velocity_d"))
          .norm(),
      0, 0.02);
}

TEST(DroneFlight, ClimbingAboveMaxAltitudeEndsTheEpisodeOutOfBounds) {
  Flight f(drone_env("open_field"));
  f.step(0, 0, 0, 0.5f);  // full throttle: 1.7 g up against 1 g down
  f.hold(3);
  ASSERT_TRUE(f.now.terminated);
  EXPECT_EQ(f.signal("out_of_bounds"), 1);
  EXPECT_EQ(f.signal("collided"), 0);
  EXPECT_GT(f.altitude(), 10.0);
  EXPECT_LT(f.altitude(), 10.1);  // stopped at the physics step it crossed
}

TEST(DroneFlight, FallingToTheGroundIsACollision) {
  Flight f(drone_env("open_field"));
  f.step(0, 0, 0, -0.5f);
  f.hold(3);
  ASSERT_TRUE(f.now.terminated);
  EXPECT_EQ(f.signal("collided"), 1);
  EXPECT_NEAR(f.altitude(), 0.055, 0.05);  // half the frame's height above the grass
}

TEST(DroneFlight, FlyingIntoAWallSetsCollidedAndEndsTheEpisode) {
  Flight f(drone_env("wall_ahead"));
  f.step(0.3f, 0, 0, 0.1f);
  f.hold(5);
  ASSERT_TRUE(f.now.terminated);
  EXPECT_EQ(f.signal("collided"), 1);
  EXPECT_EQ(f.signal("reached"), 0);
  // The wall's face is at 10 m; the frame reaches about 0.24 m ahead of its centre.
  EXPECT_NEAR(f.position().x(), 10 - 0.24, 0.15);
  EXPECT_LT(f.signal("min_depth"), 0.5);
  const std::string message = vn::test::error_of([&] { f.step(0, 0, 0, 0); });
  EXPECT_NE(message.find("call reset()"), std::string::npos) << message;
  f.env->reset(1, f.now);
  EXPECT_FALSE(f.now.terminated);
  EXPECT_EQ(f.signal("collided"), 0);
  EXPECT_DOUBLE_EQ(f.position().x(), 0);
}

// start_jitter draws starts over its disc, but only those 3 m clear of every body, as the
// world's own start is (kRouteClearance): with a crown of radius 1 m 5 m east of the start,
// a point drawn within 1.33 m of its centre (the crown and the drone's half span) would
// collide at the first step whatever the agent does, in about 3% of episodes.
TEST(DroneFlight, AJitteredStartIsClearOfEveryBodyAndStillSpreadOverItsDisc) {
  Flight f(drone_env("tree_by_start", [](vn::Params& p) { p.set("start_jitter", 5.0); }));
  const Eigen::Vector2d crown(0, 5);
  int too_near = 0, collided = 0, east = 0;
  double farthest = 0, spread = 0;
  constexpr int kEpisodes = 300;
  for (std::uint64_t seed = 1; seed <= kEpisodes; ++seed) {
    f.env->reset(seed, f.now);
    const Eigen::Vector2d start = f.position().head<2>();
    ASSERT_LE(start.norm(), 5 + 1e-4) << "seed " << seed;
    too_near += (start - crown).norm() - 1 < 3 - 1e-3;
    ASSERT_NEAR(f.altitude(), 5, 1e-4);
    farthest = std::max(farthest, start.norm());
    spread += start.norm() / kEpisodes;
    east += start.y() > 0;
    f.step(0, 0, 0, 0);  // one second of hover
    collided += f.signal("collided") == 1;
  }
  EXPECT_EQ(too_near, 0) << "starts within 3 m of the crown, of " << kEpisodes;
  EXPECT_EQ(collided, 0) << "episodes that collided in their first second of hover, of " << kEpisodes;
  // Uniform over the disc of 5 m outside the crown's 4 m (74% of it): a mean distance from
  // the start of 3.28 m (3.33 over the whole disc) and 32% of the starts east of it, on the
  // crown's side (both by Monte Carlo over 200,000 points).
  EXPECT_GT(farthest, 4.8);
  EXPECT_NEAR(spread, 3.28, 0.25);
  EXPECT_NEAR(east, 0.32 * kEpisodes, 25) << "starts east of the world's start, of " << kEpisodes;
}

TEST(DroneFlight, AMovingBodyThatHitsTheDroneIsACollision) {
  Flight f(drone_env("car_through_start"));
  f.hold(3);
  EXPECT_FALSE(f.now.terminated);
  f.hold(1);  // the box's side meets the drone's 3.75 s in
  ASSERT_TRUE(f.now.terminated);
  EXPECT_EQ(f.signal("collided"), 1);
  EXPECT_EQ(f.signal("step"), 4);
}

TEST(DroneFlight, ReachingTheDestinationRadiusEndsTheEpisode) {
  Flight f(drone_env("near_destination"));
  f.step(0.4f, 0, 0, 0.1f);
  f.hold(8);
  ASSERT_TRUE(f.now.terminated);
  EXPECT_EQ(f.signal("reached"), 1);
  EXPECT_EQ(f.signal("collided"), 0);
  EXPECT_LE(f.signal("remaining_distance"), 15.0);
  EXPECT_GT(f.signal("remaining_distance"), 14.8);
  EXPECT_GT(f.signal("prev_remaining_distance"), f.signal("remaining_distance"));
}

// The observation extras and absolute actions of the learnable recipe (configs/learnable/).
TEST(DroneFlight, AbsoluteActionsAreTheCommandWhichIsObservedWithTheVelocity) {
  Flight f(drone_env("open_field", [](vn::Params& p) {
    p.set("action_mode", std::string("absolute"));
    p.set("observe_velocity", true);
    p.set("observe_command", true);
  }));
  const vn::ActionSpec& a = f.env->action_spec();
  EXPECT_EQ(a.names, (std::vector<std::string>{"pitch", "roll", "yaw", "throttle"}));
  EXPECT_FLOAT_EQ(a.low[3], 0);
  EXPECT_FLOAT_EQ(a.high[3], 1);
  EXPECT_FLOAT_EQ(a.high[0], 0.785398f);
  ASSERT_EQ(f.env->observation_spec().features(), 18 + 3 + 4);
  // Reset: level at hover throttle, 1 / thrust_to_weight, at rest.
  EXPECT_DOUBLE_EQ(f.feature("command_pitch"), 0);
  EXPECT_NEAR(f.feature("command_throttle"), 1 / 1.7, 1e-6);
  EXPECT_DOUBLE_EQ(f.feature("velocity_n"), 0);

  const float hover = 1 / 1.7f;
  f.step(0.2f, 0, 0, hover);
  f.step(0.2f, 0, 0, hover);  // the same command again, not another 0.2 on top
  f.step(0.2f, 0, 0, hover);
  ASSERT_FALSE(f.now.terminated);
  EXPECT_NEAR(f.feature("command_pitch"), 0.2, 1e-6);
  EXPECT_NEAR(f.feature("command_throttle"), hover, 1e-6);
  // Newton with drag from rest for 3 s under m·g·sin(0.2): v = F/c·(1 − e^(−c·t/m)).
  const double force = kMass * kG * std::sin(0.2);
  const double v = force / kDrag * (1 - std::exp(-kDrag * 3.0 / kMass));
  EXPECT_NEAR(f.feature("velocity_n"), v, 0.12 * v);
  EXPECT_NEAR(f.feature("velocity_e"), 0, 0.05);
  EXPECT_NEAR(f.position().x(), distance_under_drag(force, 3.0), 0.12 * distance_under_drag(force, 3.0));
}

TEST(DroneFlight, DeltaActionsAddUpInTheObservedCommand) {
  Flight f(drone_env("open_field", [](vn::Params& p) { p.set("observe_command", true); }));
  EXPECT_EQ(f.env->action_spec().names[0], "delta_pitch");
  f.step(0.2f, -0.1f, 0, 0);
  f.step(0.2f, -0.1f, 0, 0);
  EXPECT_NEAR(f.feature("command_pitch"), 0.4, 1e-6);  // Eq. (7)
  EXPECT_NEAR(f.feature("command_roll"), -0.2, 1e-6);
  EXPECT_THROW(f.feature("velocity_n"), vn::Error);  // not observed unless asked
}

// action_mode course: (turn, altitude, speed), flown for each step by the pilot's flight
// law. Held, the drone climbs to the altitude and flies at the speed along the turned
// bearing to the destination.
TEST(DroneFlight, CourseActionsFlyTheTurnedBearingAtTheAltitudeAndSpeedAsked) {
  const auto course_env = [] {
    return drone_env("open_field", [](vn::Params& p) {
      p.set("action_mode", std::string("course"));
      p.set("observe_velocity", true);
      p.set("max_altitude", 20.0);
    });
  };
  Flight f(course_env());
  const vn::ActionSpec& a = f.env->action_spec();
  EXPECT_EQ(a.names, (std::vector<std::string>{"turn", "altitude", "speed"}));
  EXPECT_FLOAT_EQ(a.low[0], -1.570796f);
  EXPECT_FLOAT_EQ(a.high[1], 20);
  EXPECT_FLOAT_EQ(a.high[2], 14);
  for (const float turn : {0.0f, 0.5f}) {
    Flight g(course_env());
    Eigen::VectorXf action(3);
    action << turn, 12, 8;
    for (int t = 0; t < 6; ++t) g.env->step(action, g.now);
    ASSERT_FALSE(g.now.terminated) << "turn " << turn;
    EXPECT_NEAR(g.signal("altitude"), 12, 1.0) << "turn " << turn;
    const Eigen::Vector2d v(g.feature("velocity_n"), g.feature("velocity_e"));
    EXPECT_NEAR(v.norm(), 8, 1.0) << "turn " << turn;
    const Eigen::Vector2d to_goal(g.feature("destination_n") - g.feature("position_n"),
                                  g.feature("destination_e") - g.feature("position_e"));
    const double off = std::remainder(std::atan2(v.y(), v.x()) - std::atan2(to_goal.y(), to_goal.x()), 2 * M_PI);
    EXPECT_NEAR(off, turn, 0.1) << "turn " << turn;
  }
  Eigen::VectorXf four(4);
  four.setZero();
  EXPECT_NE(vn::test::error_of([&] { f.env->step(four, f.now); }).find("3 entries (turn, altitude, speed), not 4"),
            std::string::npos);
  // The course's altitudes and speeds are the action's bounds.
  Flight narrow(drone_env("open_field", [](vn::Params& p) {
    p.set("action_mode", std::string("course"));
    p.set("course_altitudes", vn::NumberList{7.5, 9.5});
    p.set("course_speeds", vn::NumberList{8, 14});
  }));
  EXPECT_EQ(narrow.env->action_spec().low, Eigen::Vector3f(-1.570796f, 7.5f, 8));
  EXPECT_EQ(narrow.env->action_spec().high, Eigen::Vector3f(1.570796f, 9.5f, 14));
  const std::string backwards = vn::test::error_of([] {
    drone_env("open_field", [](vn::Params& p) { p.set("course_speeds", vn::NumberList{14, 8}); });
  });
  EXPECT_NE(backwards.find("course_speeds is [low, high] with low <= high, e.g. [0, 14]; 14 is above 8"),
            std::string::npos) << backwards;
}

TEST(DroneFlight, WithoutImagesTheCameraStillMeasuresMinDepth) {
  Flight f(drone_env("wall_ahead", [](vn::Params& p) { p.set("images", false); }));
  const vn::ObservationSpec& spec = f.env->observation_spec();
  EXPECT_FALSE(spec.rgb.present());
  EXPECT_FALSE(spec.depth.present());
  EXPECT_TRUE(f.now.obs.rgb.data.empty());
  EXPECT_EQ(spec.features(), 18);
  // The same reading as with the camera observed: the ground at the bottom edge of the
  // 90° view, 5 m below: 5 / sin 45° ≈ 7.07 m.
  const Flight seen(drone_env("wall_ahead"));
  EXPECT_EQ(f.signal("min_depth"), seen.signal("min_depth"));
  EXPECT_NEAR(f.signal("min_depth"), 5 / std::sin(0.785398), 0.1);
}

// obstacle_profile: a wall 10 m ahead, wider than the view, seen in 4 strips of the 90°
// image: the outer strips' nearest point lies at their inner edge, atan(0.5) = 26.6° off
// the axis, 10 / cos(26.6°) = 11.18 m away; the inner strips' on the axis, 10 m. The ground
// (below 1 m) is no obstacle: the open field reads depth_max in every strip.
TEST(DroneFlight, TheObstacleProfileReadsTheNearestSurfaceInEachStripOfTheDepthMap) {
  const auto with_profile = [](vn::Params& p) { p.set("obstacle_profile", std::int64_t{4}); };
  const Flight wall(drone_env("wall_ahead", with_profile));
  const std::vector<double> expected{10 / std::cos(std::atan(0.5)), 10, 10, 10 / std::cos(std::atan(0.5))};
  ASSERT_EQ(wall.env->observation_spec().features(), 18 + 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(wall.feature("obstacle_" + std::to_string(i + 1)), expected[i], 0.1) << i;
  const Flight open(drone_env("open_field", with_profile));
  for (int i = 1; i <= 4; ++i) EXPECT_EQ(open.feature("obstacle_" + std::to_string(i)), 100) << i;
}

// observe_step: the step count as a feature, after the velocity and the command and
// before the obstacle profile; 0 at the reset, one more each step, again 0 at a reset.
TEST(DroneFlight, ObserveStepCountsTheEpisodesSteps) {
  const auto all = [](vn::Params& p) {
    p.set("observe_velocity", true);
    p.set("observe_command", true);
    p.set("observe_step", true);
    p.set("obstacle_profile", std::int64_t{2});
  };
  Flight f(drone_env("open_field", all));
  const auto& names = f.env->observation_spec().feature_names;
  ASSERT_EQ(names.size(), 18u + 3 + 4 + 1 + 2);
  EXPECT_EQ(names[25], "step");
  EXPECT_EQ(names[26], "obstacle_1");
  EXPECT_EQ(f.feature("step"), 0);
  for (int t = 1; t <= 3; ++t) {
    f.hold(1);
    EXPECT_EQ(f.feature("step"), t);
    EXPECT_EQ(f.signal("step"), t);
  }
  f.env->reset(2, f.now);
  EXPECT_EQ(f.feature("step"), 0);
}

}  // namespace
