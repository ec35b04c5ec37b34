// The city env: the city it generates (buildings off the roads, cars keeping right in
// their lanes, pedestrians on the sidewalks, the route), the same episode for the same
// seed with its traffic moving, a car that runs into the drone, and cars and pedestrians
// in the camera's RGB and depth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vn/uav/world_file.hpp>

#include "drone_test_support.hpp"

namespace {

using vn::test::Flight;

std::shared_ptr<vn::Environment> city(const std::function<void(vn::Params&)>& set = {}) {
  return vn::test::make_plugin<vn::Environment>("city", set);
}

// The city on a test world, its traffic starting where the world file puts it.
std::shared_ptr<vn::Environment> city_world(const std::string& name, const std::function<void(vn::Params&)>& set = {}) {
  return city([&](vn::Params& p) {
    p.set("world_file", vn::test::world_path(name));
    p.set("vary_traffic", false);
    if (set) set(p);
  });
}

// The world a generated city uses, read back from the file it saves.
vn::uav::World generated(const std::function<void(vn::Params&)>& set = {}) {
  const auto file = vn::test::fresh_dir("city") / "world.yaml";
  city([&](vn::Params& p) {
    p.set("save_world", file.string());
    if (set) set(p);
  });
  return vn::uav::read_world(file);
}

TEST(City, KeepsTheNeighborhoodsParameterNamesSoOneBaseConfigServesBoth) {
  const auto finder = vn::PluginFinder::standard({VN_FIXTURE_DIR});
  const vn::Schema& c = finder.find(vn::Kind::env, "city").schema;
  const vn::Schema& n = finder.find(vn::Kind::env, "neighborhood").schema;
  for (const char* name : {"width",
                           "height",
                           "fov",
                           "depth",
                           "depth_max",
                           "physics_hz",
                           "step_seconds",
                           "max_pitch",
                           "max_roll",
                           "max_yaw",
                           "mass",
                           "frame",
                           "thrust_to_weight",
                           "linear_drag",
                           "angular_drag",
                           "attitude_frequency",
                           "attitude_damping",
                           "yaw_frequency",
                           "yaw_damping",
                           "reach_radius",
                           "max_altitude",
                           "start_jitter",
                           "world_file",
                           "save_world",
                           "world_seed",
                           "size",
                           "block",
                           "road_width",
                           "route_length",
                           "altitude"}) {
    ASSERT_NE(c.find(name), nullptr) << name;
    ASSERT_NE(n.find(name), nullptr) << name;
    EXPECT_EQ(c.find(name)->type, n.find(name)->type) << name;
  }
  for (const char* name : {"depth_max", "physics_hz", "step_seconds", "max_pitch", "reach_radius", "max_altitude",
                           "route_length", "altitude", "size", "block"})
    EXPECT_EQ(std::get<double>(c.find(name)->default_value), std::get<double>(n.find(name)->default_value)) << name;
}

// The centre lines of the default city's roads, both ways: every 50 m across 200 m.
constexpr double kRoads[] = {-100, -50, 0, 50, 100};
constexpr double kHalfRoad = 5, kSidewalk = 3;

// Signed distance from the nearest road centre line.
double from_road(double x) {
  double best = INFINITY;
  for (double c : kRoads)
    if (std::abs(x - c) < std::abs(best)) best = x - c;
  return best;
}

TEST(City, BuildingsStandOffTheRoadsCarsKeepRightInTheirLanesPedestriansWalkTheSidewalks) {
  const vn::uav::World w = generated();
  int buildings = 0, cars = 0, pedestrians = 0;
  for (const vn::uav::Body& b : w.bodies) {
    if (b.kind == "building") {
      ++buildings;
      EXPECT_FALSE(b.moving());
      EXPECT_GE(b.size.z(), 15);
      EXPECT_LE(b.size.z(), 60);
      EXPECT_NEAR(b.pose.position.z(), -b.size.z() / 2, 1e-9);  // on the ground
      // Its footprint clear of every road and sidewalk.
      EXPECT_GE(std::abs(from_road(b.pose.position.x())), b.size.x() / 2 + kHalfRoad + kSidewalk);
      EXPECT_GE(std::abs(from_road(b.pose.position.y())), b.size.y() / 2 + kHalfRoad + kSidewalk);
    } else if (b.kind == "car") {
      ++cars;
      ASSERT_TRUE(b.moving());
      EXPECT_GE(b.path.speed, 8 * 0.75);
      EXPECT_LE(b.path.speed, 8 * 1.25);
      const auto& p = b.path.waypoints;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector3d a = p[i], to = p[(i + 1) % p.size()];
        EXPECT_NEAR(a.z(), -(0.04 + 0.75), 1e-9);  // on the road
        // In the middle of the right-hand lane, 2.5 m from the centre line: driving north
        // the lane is east of it, driving east south of it.
        if (to.x() > a.x() + 1e-9) EXPECT_NEAR(from_road(a.y()), 2.5, 1e-9) << "northbound";
        if (to.x() < a.x() - 1e-9) EXPECT_NEAR(from_road(a.y()), -2.5, 1e-9) << "southbound";
        if (to.y() > a.y() + 1e-9) EXPECT_NEAR(from_road(a.x()), -2.5, 1e-9) << "eastbound";
        if (to.y() < a.y() - 1e-9) EXPECT_NEAR(from_road(a.x()), 2.5, 1e-9) << "westbound";
      }
    } else if (b.kind == "pedestrian") {
      ++pedestrians;
      ASSERT_TRUE(b.moving());
      EXPECT_GE(b.path.speed, 1.4 * 0.8);
      EXPECT_LE(b.path.speed, 1.4 * 1.2);
      const auto& p = b.path.waypoints;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector3d a = p[i], to = p[(i + 1) % p.size()];
        EXPECT_NEAR(a.z(), -(0.15 + 1.75 / 2), 1e-9);  // on the pavement
        // Along a sidewalk: between the kerb and the sidewalk's inner edge.
        const double off = std::abs(std::abs(to.x() - a.x()) > 1e-9 ? from_road(a.y()) : from_road(a.x()));
        EXPECT_GT(off, kHalfRoad);
        EXPECT_LT(off, kHalfRoad + kSidewalk);
      }
    }
  }
  EXPECT_EQ(cars, 24);
  EXPECT_EQ(pedestrians, 48);
  EXPECT_GT(buildings, 40);  // 64 lots, 90% built on
  EXPECT_NEAR((w.destination - w.start).norm(), 100, 1e-9);
  EXPECT_DOUBLE_EQ(w.start.z(), -5);
}

TEST(City, TheTrafficChangesNothingElseOfTheWorld) {
  const vn::uav::World busy = generated();
  const vn::uav::World empty = generated([](vn::Params& p) {
    p.set("cars", std::int64_t{0});
    p.set("pedestrians", std::int64_t{0});
  });
  std::vector<const vn::uav::Body*> still;
  for (const vn::uav::Body& b : busy.bodies)
    if (!b.moving()) still.push_back(&b);
  ASSERT_EQ(still.size(), empty.bodies.size());
  for (std::size_t i = 0; i < still.size(); ++i) {
    EXPECT_EQ(still[i]->kind, empty.bodies[i].kind) << i;
    EXPECT_EQ(still[i]->pose.position, empty.bodies[i].pose.position) << i;
    EXPECT_EQ(still[i]->size, empty.bodies[i].size) << i;
  }
  EXPECT_EQ(busy.start, empty.start);
  EXPECT_EQ(busy.destination, empty.destination);
}

TEST(City, TooManyCarsForTheBlocksSaysWhatToChange) {
  const std::string m = vn::test::error_of([] { city([](vn::Params& p) { p.set("cars", std::int64_t{5000}); }); });
  EXPECT_NE(m.find("5000 cars do not fit round 16 blocks"), std::string::npos) << m;
  EXPECT_NE(m.find("lower cars or raise size"), std::string::npos) << m;
}

bool identical(const vn::EnvStep& a, const vn::EnvStep& b) {
  return a.obs.rgb.data == b.obs.rgb.data && a.obs.depth.data.size() == b.obs.depth.data.size() &&
         std::memcmp(a.obs.depth.data.data(), b.obs.depth.data.data(), a.obs.depth.data.size() * sizeof(float)) == 0 &&
         std::memcmp(a.obs.features.data(), b.obs.features.data(), a.obs.features.size() * sizeof(float)) == 0 &&
         a.signals == b.signals && a.terminated == b.terminated;
}

// reset(seed), then up to five steps of a fixed sequence of small actions.
std::vector<vn::EnvStep> episode(vn::Environment& env, std::uint64_t seed) {
  std::vector<vn::EnvStep> steps(6);
  for (auto& s : steps) env.prepare_step(s);
  env.reset(seed, steps[0]);
  vn::Rng rng(99);
  Eigen::VectorXf action(4);
  std::size_t t = 1;
  for (; t < steps.size() && !steps[t - 1].terminated; ++t) {
    for (int i = 0; i < 4; ++i) action[i] = static_cast<float>(rng.uniform(-0.1, 0.1));
    env.step(action, steps[t]);
  }
  steps.resize(t);
  return steps;
}

bool same_episode(const std::vector<vn::EnvStep>& a, const std::vector<vn::EnvStep>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t t = 0; t < a.size(); ++t)
    if (!identical(a[t], b[t])) return false;
  return true;
}

TEST(City, TheSameSeedGivesTheSameEpisodeTrafficIncluded) {
  auto a = city();
  auto b = city();
  const auto first = episode(*a, 7);
  ASSERT_EQ(first.size(), 6u) << "the test wants five steps of flight";
  const auto other = episode(*a, 8);
  const auto again = episode(*a, 7);
  EXPECT_TRUE(same_episode(first, again)) << "the same env, after another episode";
  EXPECT_TRUE(same_episode(first, episode(*b, 7))) << "another env";
  // The same start and the same actions: what differs is where the traffic is.
  EXPECT_EQ(first[0].obs.features, other[0].obs.features);
  EXPECT_FALSE(same_episode(first, other)) << "each episode's seed starts the traffic elsewhere";

  auto fixed = city([](vn::Params& p) { p.set("vary_traffic", false); });
  EXPECT_TRUE(same_episode(episode(*fixed, 7), episode(*fixed, 8))) << "vary_traffic false: one traffic for all";
}

TEST(City, ACarDrivingIntoTheDroneIsACollision) {
  Flight f(city_world("city_car_crossing"));
  f.hold(3);
  ASSERT_FALSE(f.now.terminated) << "the car is still 2.5 m short of the drone at 3 s";
  f.hold(1);
  ASSERT_TRUE(f.now.terminated);
  EXPECT_EQ(f.signal("collided"), 1);
  EXPECT_EQ(f.signal("step"), 4);
  EXPECT_NEAR(f.position().y(), 0, 0.05) << "hit as it hovered";
  EXPECT_NEAR(f.altitude(), 1.2, 0.3);
}

TEST(City, ACarTurningInFromFarAwayHitsTheDroneToo) {
  // Far from the drone the van is not simulated (vn::uav::Physics): it must be where its path
  // says once it turns into the drone's road.
  Flight f(city_world("city_car_turning"));
  f.hold(6);
  ASSERT_FALSE(f.now.terminated) << "the van is still 0.75 s away at 6 s";
  f.hold(1);
  ASSERT_TRUE(f.now.terminated);
  EXPECT_EQ(f.signal("collided"), 1);
  EXPECT_EQ(f.signal("step"), 7);
}

// The camera's centre pixel: 65 × 65, so that its ray points straight ahead.
struct Centre {
  std::uint8_t r, g, b;
  float depth;
};
Centre centre(const Flight& f) {
  const std::uint8_t* p = &f.now.obs.rgb.data[(32 * 65 + 32) * 3];
  return {p[0], p[1], p[2], f.depth_at(32, 32)};
}
// The class colours, shaded by how a face meets the sun, keep their proportions.
bool car_coloured(const Centre& c) { return c.b > 2.5 * c.r && c.b > 1.8 * c.g; }
bool pedestrian_coloured(const Centre& c) { return c.r > 1.4 * c.g && c.g > 3 * c.b; }

TEST(City, CarsAndPedestriansShowInRgbAndDepthWhereTheyAre) {
  Flight f(city_world("city_traffic_ahead", [](vn::Params& p) {
    p.set("width", std::int64_t{65});
    p.set("height", std::int64_t{65});
  }));
  EXPECT_EQ(centre(f).depth, 100.0f) << "along the road to the horizon";
  f.hold(4);
  ASSERT_FALSE(f.now.terminated);
  const Centre car = centre(f);
  EXPECT_NEAR(car.depth, 10.0, 0.1) << "the car's near side";
  EXPECT_TRUE(car_coloured(car)) << int(car.r) << "," << int(car.g) << "," << int(car.b);
  f.hold(1);
  const Centre walker = centre(f);
  EXPECT_NEAR(walker.depth, 6.0, 0.1) << "the pedestrian's near side";
  EXPECT_TRUE(pedestrian_coloured(walker)) << int(walker.r) << "," << int(walker.g) << "," << int(walker.b);
  f.hold(2);
  EXPECT_EQ(centre(f).depth, 100.0f) << "both have passed";
}

TEST(City, WhatTheTrafficChangesInTheGeneratedCitysPicturesIsCarsAndPedestrians) {
  auto busy = city();
  auto empty = city([](vn::Params& p) {
    p.set("cars", std::int64_t{0});
    p.set("pedestrians", std::int64_t{0});
  });
  vn::EnvStep a, b;
  busy->prepare_step(a);
  empty->prepare_step(b);
  int changed = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    busy->reset(seed, a);
    empty->reset(seed, b);
    for (std::size_t i = 0; i < a.obs.depth.data.size(); ++i) {
      const std::uint8_t* p = &a.obs.rgb.data[i * 3];
      if (std::memcmp(p, &b.obs.rgb.data[i * 3], 3) == 0) continue;
      ++changed;
      const Centre c{p[0], p[1], p[2], a.obs.depth.data[i]};
      EXPECT_TRUE(car_coloured(c) || pedestrian_coloured(c)) << "seed " << seed << ", pixel " << i;
      EXPECT_LT(a.obs.depth.data[i], b.obs.depth.data[i]) << "in front of what it hides; seed " << seed;
    }
  }
  EXPECT_GT(changed, 0) << "no car or pedestrian in view at eight starts";
}

}  // namespace
