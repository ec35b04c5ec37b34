// A world per episode (vn::Environment::select_world, run.train_worlds) in both drone
// worlds: the world select_world builds from a seed is, bit for bit, the one the env builds
// from that world_seed param, whatever world it flew before; a world read from a file has
// no others; and memory stays flat over ten thousand worlds.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "drone_test_support.hpp"

namespace {

using vn::test::Flight;

std::shared_ptr<vn::Environment> env_of(const std::string& name, std::int64_t world_seed) {
  return vn::test::make_plugin<vn::Environment>(name, [&](vn::Params& p) { p.set("world_seed", world_seed); });
}

// The reset and three steps of one episode: every observation and signal.
std::vector<vn::EnvStep> episode(Flight& f, std::uint64_t seed) {
  f.env->reset(seed, f.now);
  std::vector<vn::EnvStep> steps{f.now};
  for (int t = 0; t < 3 && !f.now.terminated; ++t) {
    f.step(0.2f, -0.1f, 0.3f, 0.1f);
    steps.push_back(f.now);
  }
  return steps;
}

void expect_same(const std::vector<vn::EnvStep>& a, const std::vector<vn::EnvStep>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t t = 0; t < a.size(); ++t) {
    EXPECT_EQ(a[t].obs.rgb.data, b[t].obs.rgb.data) << what << ", step " << t;
    EXPECT_EQ(a[t].obs.depth.data, b[t].obs.depth.data) << what << ", step " << t;
    EXPECT_TRUE(a[t].obs.features == b[t].obs.features) << what << ", step " << t;
    EXPECT_EQ(a[t].signals, b[t].signals) << what << ", step " << t;
  }
}

class WorldPerEpisode : public ::testing::TestWithParam<std::string> {};

TEST_P(WorldPerEpisode, ASelectedWorldIsTheOneItsWorldSeedBuilds) {
  Flight drawn(env_of(GetParam(), 1));
  ASSERT_TRUE(drawn.env->select_world(7));
  const auto first = episode(drawn, 3);
  Flight built(env_of(GetParam(), 7));
  expect_same(first, episode(built, 3), "select_world(7) against world_seed 7");

  ASSERT_TRUE(drawn.env->select_world(8));
  const auto other = episode(drawn, 3);
  EXPECT_NE(first[0].obs.features.segment<3>(13), other[0].obs.features.segment<3>(13))
      << "world 8 has world 7's destination";
  EXPECT_NE(first[0].obs.depth.data, other[0].obs.depth.data) << "world 8 looks as world 7 does";
  ASSERT_TRUE(drawn.env->select_world(7));
  expect_same(first, episode(drawn, 3), "world 7 after world 8");
}

// A curriculum's difficulty (vn::Environment::set_difficulty) sets the route of the worlds
// drawn after it: easiest_route (40 m) at 0, route_length (100 m) at 1, in proportion
// between; back at 1 a world is the one its world_seed builds.
TEST_P(WorldPerEpisode, ADifficultySetsTheRouteFromEasiestRouteToRouteLength) {
  Flight f(env_of(GetParam(), 1));
  const auto route = [&](double level) {
    EXPECT_TRUE(f.env->set_difficulty(level));
    EXPECT_TRUE(f.env->select_world(7));
    f.env->reset(3, f.now);
    const Eigen::VectorXf& x = f.now.obs.features;  // position_n, _e at 10, 11; destination_n, _e at 13, 14
    return std::hypot(x[13] - x[10], x[14] - x[11]);
  };
  EXPECT_NEAR(route(0), 40, 1e-3);
  EXPECT_NEAR(route(0.5), 70, 1e-3);
  EXPECT_NEAR(route(1), 100, 1e-3);
  EXPECT_NEAR(route(0.25), 55, 1e-3) << "a new difficulty in the world just flown must draw it again";
  route(1);
  Flight built(env_of(GetParam(), 7));
  expect_same(episode(f, 3), episode(built, 3), "world 7 at difficulty 1 against world_seed 7");

  auto backwards = vn::test::make_plugin<vn::Environment>(GetParam(), [](vn::Params& p) {
    p.set("route_length", 30.0);
  });
  EXPECT_NE(vn::test::error_of([&] { backwards->set_difficulty(0); }).find("easiest_route (40.0 m) is longer than "
                                                                           "route_length (30.0 m)"),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(DroneWorlds, WorldPerEpisode, ::testing::Values("neighborhood", "city"));

TEST(WorldPerEpisodeFromAFile, AWorldReadFromAFileHasNoOthers) {
  auto env = vn::test::drone_env("open_field");
  EXPECT_FALSE(env->select_world(2));
  EXPECT_FALSE(env->set_difficulty(0)) << "a world read from a file has one route";
}

// Resident memory in bytes.
double rss() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

// A run of 10,000 episodes, each on its own world (with the 64 × 64 camera): what a world
// takes is given back, so memory after the first thousand worlds does not grow.
TEST(WorldPerEpisodeMemory, StaysFlatOverTenThousandWorlds) {
  Flight f(env_of("neighborhood", 1));
  double after_warm_up = 0;
  for (std::uint64_t w = 1; w <= 10000; ++w) {
    ASSERT_TRUE(f.env->select_world(w));
    f.env->reset(w, f.now);
    if (w == 1000) after_warm_up = rss();
  }
  const double growth = rss() - after_warm_up;
  EXPECT_LT(growth, 4e6) << "resident memory grew by " << growth / 1e6 << " MB over worlds 1001-10000";
}

}  // namespace
