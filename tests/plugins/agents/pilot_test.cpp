// The scripted pilot: what it reaches in the shipped worlds through the host's trainer
// (the figures of docs/results.md, on fewer episodes), the features it needs, and its use
// as the exploration guide of the learnable recipe.
#include <gtest/gtest.h>

#include "plugin_test_support.hpp"
#include "train/trainer.hpp"

namespace {

using vn::host::Config;
using vn::host::EpisodeResult;

double success_rate(const std::vector<EpisodeResult>& episodes) {
  double reached = 0;
  for (const EpisodeResult& e : episodes) reached += e.success;
  return reached / static_cast<double>(episodes.size());
}

std::vector<EpisodeResult> evaluate(Config config, int episodes) {
  auto ex = vn::host::build_experiment(config, vn::test::null_logger());
  vn::host::Trainer trainer(ex);
  return trainer.evaluate(episodes, {});
}

// The training episodes of a run of `config`.
std::vector<EpisodeResult> train(const Config& config) {
  auto ex = vn::host::build_experiment(config, vn::test::null_logger());
  vn::host::Trainer trainer(ex);
  vn::host::EpisodeLog episodes;
  trainer.train({&episodes});
  return episodes.episodes();
}

TEST(Pilot, ReachesTheNeighbourhoodsDestinationOverTheRoofs) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/pilot/neighborhood.yaml");
  config.set("env.params.start_jitter=5");
  const auto episodes = evaluate(config, 20);
  EXPECT_GE(success_rate(episodes), 0.95);  // 100 of 100 in docs/results.md
  for (const EpisodeResult& e : episodes) EXPECT_LE(e.steps, 10);
}

TEST(Pilot, CannotPassTheRoofsUnderThePrintedTenMetreCeiling) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/pilot/neighborhood.yaml");
  config.set("env.params.max_altitude=10");
  for (const char* cruise : {"9.0", "9.8"}) {
    config.set(std::string("agent.params.cruise_altitude=") + cruise);
    EXPECT_EQ(success_rate(evaluate(config, 5)), 0.0) << "cruising at " << cruise << " m";
  }
  // At its 10.5 m, above the ceiling: every flight ends out of bounds, none in a collision.
  config.set("agent.params.cruise_altitude=10.5");
  for (const EpisodeResult& e : evaluate(config, 3)) {
    EXPECT_TRUE(e.out_of_bounds);
    EXPECT_FALSE(e.collided);
  }
}

// The vision benchmark's held-out worlds: houses rise above the 10 m ceiling and one of
// them stands on every straight line, so a blind flight cannot pass at any height (5 of
// 100 in docs/results.md, where it scrapes by under a roof's edge).
TEST(Pilot, CannotPassTheVisionBenchmarksHeldOutNeighbourhoods) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/vision/baselines/pilot_neighborhood.yaml");
  const auto episodes = evaluate(config, 10);
  EXPECT_LE(success_rate(episodes), 0.2);
  config.set("agent.params.cruise_altitude=9.5");  // as high as the ceiling allows
  EXPECT_LE(success_rate(evaluate(config, 10)), 0.1);
}

// The vision benchmark's blind guide: a turn of its own each episode (drawn in ±0.7 rad
// from the episode's seed) finds a way round in some worlds, where the straight flight
// scrapes by in one. On 20 training worlds (none held out): 8 and 1 here; 24% and 3% of
// worlds 1-100.
TEST(Pilot, ADetourOfItsOwnEachEpisodeFindsWaysRoundTheBlockingHouse) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/vision/baselines/pilot_neighborhood.yaml");
  config.set("run.train_worlds=[1001,10000]");
  config.set("run.eval_worlds=[1,20]");
  const auto straight = evaluate(config, 20);
  config.set("agent.params.detour_angle=0.7");
  config.set("agent.params.detour_distance=25");
  const auto detour = evaluate(config, 20);
  EXPECT_LE(success_rate(straight), 0.1);
  EXPECT_GE(success_rate(detour), 0.25);
  // The worlds it reaches are others than the one the straight flight does.
  int arrivals_only_by_detour = 0;
  for (std::size_t i = 0; i < detour.size(); ++i) arrivals_only_by_detour += detour[i].success && !straight[i].success;
  EXPECT_GE(arrivals_only_by_detour, 4);
}

// action_mode course: the env flies (turn, altitude, speed) through the pilot's own flight
// law, so the pilot's course (turn 0 or its detour, its altitude and speed) is its flight
// under absolute commands, episode by episode (to the rounding of the features the pilot
// reads as floats).
TEST(Pilot, ItsCourseFlownByTheEnvIsItsOwnFlight) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/vision/baselines/pilot_neighborhood.yaml");
  config.set("run.train_worlds=[1001,10000]");
  config.set("run.eval_worlds=[1,20]");
  config.set("agent.params.detour_angle=0.7");
  config.set("env.params.action_mode=absolute");
  const auto commands = evaluate(config, 20);
  config.set("env.params.action_mode=course");
  const auto course = evaluate(config, 20);
  for (std::size_t i = 0; i < commands.size(); ++i) {
    EXPECT_EQ(course[i].success, commands[i].success) << "world " << *commands[i].world_seed;
    EXPECT_EQ(course[i].steps, commands[i].steps) << "world " << *commands[i].world_seed;
    EXPECT_NEAR(course[i].total_return, commands[i].total_return, 1e-3) << "world " << *commands[i].world_seed;
  }
  EXPECT_GE(success_rate(course), 0.25);
}

TEST(Pilot, FliesTheCitysStreetThroughItsWaypoint) {
  const auto episodes = evaluate(Config::load(VN_SOURCE_DIR "/configs/pilot/city.yaml"), 5);
  EXPECT_EQ(success_rate(episodes), 1.0);
  Config straight = Config::load(VN_SOURCE_DIR "/configs/pilot/city.yaml");
  straight.set("agent.params.waypoints=[]");  // into the high-rises
  EXPECT_EQ(success_rate(evaluate(straight, 5)), 0.0);
}

TEST(Pilot, SaysWhichFeatureItLacks) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/pilot/neighborhood.yaml");
  config.set("env.params.observe_velocity=false");
  const std::string message =
      vn::test::error_of([&] { vn::host::build_experiment(config, vn::test::null_logger()); });
  EXPECT_NE(message.find("no feature 'velocity_n'"), std::string::npos) << message;
  EXPECT_NE(message.find("observe_velocity: true"), std::string::npos) << message;
}

// ε = 1 and no noise: every training step is the guide's, so a random agent's training
// flights reach the destination as the pilot's do; without the guide they never do.
TEST(Pilot, AsTheExplorationGuideItFliesTheEpsilonSteps) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/pilot/neighborhood.yaml");
  config.set("agent={plugin: random}");
  config.set("run.episodes=6");
  config.set("exploration={epsilon: {start: 1, end: 1}, noise_sigma: 0}");
  EXPECT_EQ(success_rate(train(config)), 0.0);
  config.set("exploration.guide={plugin: pilot}");
  EXPECT_EQ(success_rate(train(config)), 1.0);
}

// exploration.epsilon_per: episode: ε = 0.5 makes about half the training episodes the
// guide's, all of them, which arrive as the pilot's do (binomially 4-16 of 20 with
// probability 0.997); drawn step by step, random commands among the guide's break every
// flight.
TEST(Pilot, EpsilonPerEpisodeGivesTheGuideWholeFlights) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/pilot/neighborhood.yaml");
  config.set("agent={plugin: random}");
  config.set("run.episodes=20");
  config.set("exploration={epsilon: {start: 0.5, end: 0.5}, noise_sigma: 0, guide: {plugin: pilot}}");
  EXPECT_LE(success_rate(train(config)), 0.05);
  config.set("exploration.epsilon_per=episode");
  const auto whole = train(config);
  EXPECT_GE(success_rate(whole), 0.2);
  EXPECT_LE(success_rate(whole), 0.8);
}

}  // namespace
