// The drone worlds' top-down map (vn::Environment::top_down_map), on a test world whose
// bodies and marks sit at known places: each shows in its class colour at the pixel its
// north and east give through the map's extent, a car where its path has taken it, and the
// legend names what shows and nothing hidden.
#include <gtest/gtest.h>

#include <vn/uav/world.hpp>

#include "drone_test_support.hpp"

namespace {

using vn::test::Flight;

struct Colour {
  int r, g, b;
  friend bool operator==(const Colour&, const Colour&) = default;
};
std::ostream& operator<<(std::ostream& os, const Colour& c) {
  return os << "(" << c.r << ", " << c.g << ", " << c.b << ")";
}

Colour class_colour(const char* kind) {
  const Eigen::Vector3f c = vn::uav::class_colour(kind) * 255.0f;
  return {int(std::lround(c.x())), int(std::lround(c.y())), int(std::lround(c.z()))};
}

// The colour of the pixel holding the point `north`, `east` (m).
Colour at(const vn::TopDownMap& map, double north, double east) {
  const int col = static_cast<int>((east - map.east_min) / (map.east_max - map.east_min) * map.image.width);
  const int row = static_cast<int>((map.north_max - north) / (map.north_max - map.north_min) * map.image.height);
  const std::uint8_t* p = &map.image.data[(row * map.image.width + col) * 3];
  return {p[0], p[1], p[2]};
}

std::shared_ptr<vn::Environment> layout() {
  return vn::test::make_plugin<vn::Environment>("city", [](vn::Params& p) {
    p.set("world_file", vn::test::world_path("map_layout"));
    p.set("vary_traffic", false);
  });
}

TEST(TopDownMap, CoversTheWorldWithSquarePixelsTheLongerWayWidened) {
  Flight f(layout());
  vn::TopDownMap map;
  ASSERT_TRUE(f.env->top_down_map(600, 400, map));
  EXPECT_EQ(map.image.width, 600);
  EXPECT_EQ(map.image.height, 400);
  EXPECT_EQ(map.image.channels, 3);
  ASSERT_EQ(map.image.data.size(), 600u * 400u * 3u);
  // 200 m × 200 m into 600 × 400: 0.5 m a pixel, the east extent widened to 300 m.
  EXPECT_DOUBLE_EQ(map.north_min, -100);
  EXPECT_DOUBLE_EQ(map.north_max, 100);
  EXPECT_DOUBLE_EQ(map.east_min, -150);
  EXPECT_DOUBLE_EQ(map.east_max, 150);
}

TEST(TopDownMap, BodiesStartAndDestinationShowInTheirColoursWhereTheyAre) {
  Flight f(layout());
  vn::TopDownMap map;
  ASSERT_TRUE(f.env->top_down_map(600, 400, map));
  EXPECT_EQ(at(map, 0, 0), class_colour("building"));
  EXPECT_EQ(at(map, -30, 40), class_colour("roof")) << "the roof over the house";
  EXPECT_EQ(at(map, -80, -120), class_colour("ground")) << "open ground, in no shadow";
  EXPECT_EQ(at(map, -50, -50), (Colour{255, 255, 255})) << "the start";
  EXPECT_EQ(at(map, 50, 40), (Colour{255, 210, 0})) << "the destination";
  EXPECT_EQ(at(map, 70, -40), class_colour("car")) << "the car at its first waypoint";

  // Four seconds at 5 m/s east: the map is of the moment it is asked for.
  f.hold(4);
  ASSERT_FALSE(f.now.terminated);
  ASSERT_TRUE(f.env->top_down_map(600, 400, map));
  EXPECT_EQ(at(map, 70, -20), class_colour("car"));
  EXPECT_NE(at(map, 70, -40), class_colour("car"));
}

TEST(TopDownMap, TheLegendNamesWhatShowsInItsColoursAndNothingHidden) {
  Flight f(layout());
  vn::TopDownMap map;
  ASSERT_TRUE(f.env->top_down_map(600, 400, map));
  std::vector<std::string> labels;
  for (const auto& k : map.legend) {
    labels.push_back(k.label);
    const Colour c{k.r, k.g, k.b};
    if (k.label == "start")
      EXPECT_EQ(c, (Colour{255, 255, 255}));
    else if (k.label == "destination")
      EXPECT_EQ(c, (Colour{255, 210, 0}));
    else
      EXPECT_EQ(c, class_colour(k.label.c_str())) << k.label;
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"ground", "building", "roof", "car", "start", "destination"}))
      << "the house is under its roof";
}

TEST(TopDownMap, EveryDroneWorldHasOneAndOtherEnvsNone) {
  vn::TopDownMap map;
  EXPECT_TRUE(vn::test::make_plugin<vn::Environment>("neighborhood")->top_down_map(100, 100, map));
  EXPECT_FALSE(vn::test::make_plugin<vn::Environment>("pendulum")->top_down_map(100, 100, map));
  const std::string m = vn::test::error_of([] {
    vn::TopDownMap m;
    vn::test::make_plugin<vn::Environment>("neighborhood")->top_down_map(100000, 10, m);
  });
  EXPECT_NE(m.find("ask for 16 to 8192 pixels a side"), std::string::npos) << m;
}

}  // namespace
