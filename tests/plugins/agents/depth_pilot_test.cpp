// The scripted depth baseline on the vision benchmark's held-out worlds, through the host's
// trainer (docs/results.md "Vision benchmark" has 100 episodes a world): it reaches the
// destination where the blind pilot cannot (pilot_test.cpp), in the neighbourhood round
// houses above the ceiling and in the city along the streets.
#include <gtest/gtest.h>

#include "plugin_test_support.hpp"
#include "train/trainer.hpp"

namespace {

using vn::host::Config;
using vn::host::EpisodeResult;

double success_rate(const std::string& config, int episodes) {
  auto ex = vn::host::build_experiment(Config::load(VN_SOURCE_DIR "/" + config), vn::test::null_logger());
  vn::host::Trainer trainer(ex);
  double reached = 0;
  for (const EpisodeResult& e : trainer.evaluate(episodes, {})) reached += e.success;
  return reached / episodes;
}

TEST(DepthPilot, ReachesMostHeldOutNeighbourhoodsUnderTheTenMetreCeiling) {
  EXPECT_GE(success_rate("configs/vision/baselines/depth_pilot_neighborhood.yaml", 10), 0.6);
}

TEST(DepthPilot, ReachesMostHeldOutCities) {
  EXPECT_GE(success_rate("configs/vision/baselines/depth_pilot_city.yaml", 10), 0.6);
}

TEST(DepthPilot, SaysWhatItNeedsToSee) {
  Config config = Config::load(VN_SOURCE_DIR "/configs/vision/baselines/depth_pilot_neighborhood.yaml");
  config.set("env.params.depth=false");
  const std::string message =
      vn::test::error_of([&] { vn::host::build_experiment(config, vn::test::null_logger()); });
  EXPECT_NE(message.find("depth"), std::string::npos) << message;
  // It maps one depth frame at a time: stacked frames (run.frame_stack) are refused by name.
  Config stacked = Config::load(VN_SOURCE_DIR "/configs/vision/baselines/depth_pilot_neighborhood.yaml");
  stacked.set("run.frame_stack=2");
  const std::string refused =
      vn::test::error_of([&] { vn::host::build_experiment(stacked, vn::test::null_logger()); });
  EXPECT_NE(refused.find("has 2 channels, and it reads one frame: leave run.frame_stack at 1"), std::string::npos)
      << refused;
}

}  // namespace
