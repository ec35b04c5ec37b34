// The drone's EGL camera, rendered for real (llvmpipe here and in CI), against the
// geometry of a pinhole camera: every pixel's depth is the Euclidean distance along its ray
// to the wall 10 m ahead or to the ground 5 m below, worked out here from the pixel's
// position and the field of view.
#include <gtest/gtest.h>

#include <cmath>
#include <vn/uav/camera.hpp>
#include <vn/uav/world_file.hpp>

#include "drone_test_support.hpp"

namespace {

using vn::test::drone_env;
using vn::test::Flight;

// The ray through a pixel's centre in the camera frame (x forward, y right, z down), for a
// horizontal field of view of 90°.
Eigen::Vector3d ray(int row, int col, int width, int height) {
  const double fx = 1.0, fy = fx * width / height;
  return {1, (2 * (col + 0.5) / width - 1) / fx, (2 * (row + 0.5) / height - 1) / fy};
}

// What a camera 5 m above flat ground sees along a ray: the ground, or first a wall 10 m
// north when there is one.
double distance_along(const Eigen::Vector3d& r, bool wall = true) {
  const double to_wall = wall ? 10 / r.x() : INFINITY;        // ray parameter at x = 10
  const double to_ground = r.z() > 0 ? 5 / r.z() : INFINITY;  // at z = 0, 5 m down
  return std::min(to_wall, to_ground) * r.norm();
}

TEST(DroneCamera, ABoxTenMetresAheadReadsTenMetresAtTheCentrePixel) {
  Flight f(drone_env("wall_ahead"));
  EXPECT_NEAR(f.depth_at(32, 32), 10.0, 0.1);
}

TEST(DroneCamera, EveryPixelReadsTheEuclideanDistanceAlongItsRay) {
  for (auto [w, h] : {std::pair{64, 64}, {80, 40}}) {
    Flight f(drone_env("wall_ahead", [&](vn::Params& p) {
      p.set("width", std::int64_t{w});
      p.set("height", std::int64_t{h});
    }));
    ASSERT_EQ(f.now.obs.depth.width, w);
    ASSERT_EQ(f.now.obs.depth.height, h);
    double worst = 0;
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c) {
        const double expected = distance_along(ray(r, c, w, h));
        // Skip the pixels the wall's foot crosses: they may show either surface.
        if (std::abs(10 / ray(r, c, w, h).x() * ray(r, c, w, h).z() - 5) < 0.3) continue;
        worst = std::max(worst, std::abs(f.depth_at(r, c) - expected) / expected);
      }
    EXPECT_LT(worst, 1e-3) << w << "x" << h;
    // Not the z-buffer's depth: the top left corner is 10 m ahead along the axis but
    // 10·√(1 + x² + y²) away along its ray.
    EXPECT_NEAR(f.depth_at(0, 0), distance_along(ray(0, 0, w, h)), 0.01);
    EXPECT_GT(f.depth_at(0, 0), 12.0);
  }
}

TEST(DroneCamera, TheSkyAndAnythingFartherReadTheMaximumRange) {
  Flight wide(drone_env("open_field"));
  EXPECT_EQ(wide.depth_at(0, 32), 100.0f);  // sky
  EXPECT_EQ(wide.depth_at(32, 0), 100.0f);  // the ground, 450 m away along this ray
  EXPECT_NEAR(wide.depth_at(63, 32), distance_along(ray(63, 32, 64, 64), false), 0.01);

  Flight short_range(drone_env("open_field", [](vn::Params& p) { p.set("depth_max", 20.0); }));
  EXPECT_EQ(short_range.now.obs.depth.data.size(), 64u * 64u);
  EXPECT_EQ(short_range.env->observation_spec().depth_max, 20.0f);
  for (int r = 32; r < 64; ++r) {
    const double expected = std::min(20.0, distance_along(ray(r, 32, 64, 64), false));
    EXPECT_NEAR(short_range.depth_at(r, 32), expected, 0.02) << "row " << r;
  }
  EXPECT_EQ(short_range.depth_at(35, 32), 20.0f);  // the ground 36 m away
}

TEST(DroneCamera, RgbShowsEachClassInItsOwnColourInRgbOrder) {
  Flight f(drone_env("wall_ahead"));
  const auto& rgb = f.now.obs.rgb;
  ASSERT_EQ(rgb.channels, 3);
  auto pixel = [&](int r, int c) { return &rgb.data[(r * rgb.width + c) * 3]; };
  const std::uint8_t* wall = pixel(16, 32);  // magenta: red, then blue, then green
  EXPECT_GT(wall[0], wall[2]);
  EXPECT_GT(wall[2], wall[1] + 20);
  const std::uint8_t* grass = pixel(62, 32);  // green, then red, then blue
  EXPECT_GT(grass[1], grass[0] + 20);
  EXPECT_GT(grass[0], grass[2]);

  Flight open(drone_env("open_field"));
  const std::uint8_t* sky = &open.now.obs.rgb.data[(0 * 64 + 32) * 3];  // blue, then green, then red
  EXPECT_GT(sky[2], sky[1]);
  EXPECT_GT(sky[1], sky[0]);
}

TEST(DroneCamera, WithoutDepthTheObservationHasNoDepthImageButMinDepthIsStillMeasured) {
  Flight with(drone_env("wall_ahead"));
  Flight without(drone_env("wall_ahead", [](vn::Params& p) { p.set("depth", false); }));
  EXPECT_FALSE(without.env->observation_spec().depth.present());
  EXPECT_TRUE(without.env->observation_spec().rgb.present());
  EXPECT_TRUE(without.now.obs.depth.data.empty());
  EXPECT_EQ(without.now.obs.rgb.data, with.now.obs.rgb.data);
  const float nearest = *std::min_element(with.now.obs.depth.data.begin(), with.now.obs.depth.data.end());
  EXPECT_EQ(with.signal("min_depth"), nearest);
  EXPECT_EQ(without.signal("min_depth"), nearest);
  double expected = INFINITY;
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) expected = std::min(expected, distance_along(ray(r, c, 64, 64)));
  EXPECT_NEAR(nearest, expected, 0.01);  // the ground, seen at the bottom of the image
}

TEST(DroneCamera, MovingBodiesAreSeenWhereTheirPathTakesThem) {
  Flight f(drone_env("moving_box"));
  EXPECT_EQ(f.depth_at(32, 32), 100.0f);  // the box starts 20 m west of the view's centre
  f.hold(4);                              // at 5 m/s it crosses the route at t = 4 s
  EXPECT_NEAR(f.depth_at(32, 32), 10.0, 0.1);
  f.hold(4);
  EXPECT_EQ(f.depth_at(32, 32), 100.0f);
}

TEST(DroneCamera, BodiesReachingIntoTheViewFromOutsideItAreDrawn) {
  Flight f(drone_env("view_edges", [](vn::Params& p) { p.set("max_altitude", 30.0); }));
  // Sky or ground (28 m and more from 20 m up) unless the box at that edge is drawn.
  EXPECT_LT(f.depth_at(32, 0), 20) << "left";
  EXPECT_LT(f.depth_at(32, 63), 20) << "right";
  EXPECT_LT(f.depth_at(0, 32), 20) << "above";
  EXPECT_LT(f.depth_at(63, 32), 20) << "below";
  EXPECT_EQ(f.depth_at(20, 20), 100.0f);
}

TEST(DroneCamera, LogsTheEglPlatformItRendersOn) {
  struct Capture final : vn::Logger {
    std::string text;
    void log(Level, std::string_view m) override { text += std::string(m) + "\n"; }
  } capture;
  const vn::uav::World world = vn::uav::read_world(vn::test::world_path("wall_ahead"));
  vn::uav::Camera camera(world, {}, capture);
  EXPECT_NE(capture.text.find("64x64 RGB and depth on EGL "), std::string::npos) << capture.text;
  EXPECT_TRUE(capture.text.find("device platform") != std::string::npos ||
              capture.text.find("surfaceless platform") != std::string::npos)
      << capture.text;
  EXPECT_NE(capture.text.find("OpenGL ES 3"), std::string::npos) << capture.text;
}

}  // namespace
