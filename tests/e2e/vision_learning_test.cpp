// Learning from the camera, CI-sized: configs/vision/course/neighborhood_small.yaml, the
// vision benchmark's recipe on 40 m routes whose straight line a house blocks under the 10 m
// ceiling, trained 1000 episodes on 32x32 RGB + depth (five minutes on one core) and
// evaluated on 50 worlds no training episode saw. It fails if the learner stops learning to
// fly round what is in its way: flying straight arrives only where the house stands within
// the destination's reach, the guide it explores with arrives little more often, and the
// same learner on the features alone (a minute) cannot know where the house is.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "run_vnhost.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::run_vnhost;

const std::string kSmall = VN_SOURCE_DIR "/configs/vision/course/neighborhood_small.yaml";

// The eval success of the small setting with `sets`, run into `dir`.
double eval_success(const fs::path& dir, const std::string& sets) {
  const auto outcome = run_vnhost("run " + kSmall + " " + sets + " --out " + dir.string());
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  return YAML::LoadFile((dir / "summary.json").string())["eval_success_rate"].as<double>();
}

// The same held-out worlds flown by `agent` with nothing learnt: one training episode, no guide.
double baseline(const fs::path& dir, const std::string& agent) {
  return eval_success(dir, "--set 'agent=" + agent + "' --set exploration.guide=null --set run.episodes=1 "
                           "--set run.eval_every=0 --set 'buffer={plugin: er}'");
}

TEST(VisionLearning, TD3OnTheCameraFliesRoundTheHouseInTheWayOnUnseenWorlds) {
  const fs::path dir = vn::test::test_dir();
  // docs/results.md, "A small vision setting": 8%, 14%, 0% of the 50 worlds.
  const double straight = baseline(dir / "pilot", "{plugin: pilot, params: {cruise_altitude: 8.5}}");
  const double guide = baseline(dir / "detour_pilot", "{plugin: pilot, params: {cruise_altitude: 8.5, "
                                                      "detour_angle: 0.7, detour_distance: 25}}");
  const double random = baseline(dir / "random", "{plugin: random}");
  EXPECT_LE(straight, 0.15) << "the straight line is no longer blocked: the setting stopped needing the camera";
  EXPECT_LE(guide, 0.2);
  EXPECT_EQ(random, 0.0);

  // 70% at seed 1 (76% at its best evaluation, episode 900); on the features alone 20%.
  const double learned = eval_success(dir / "td3_rgbd", "--set run.seed=1");
  const double blind = eval_success(dir / "td3_features", "--set run.seed=1 --set env.params.images=false "
                                                          "--set agent.params.batch_size=256");
  EXPECT_GE(learned, 0.5) << "blind pilot " << straight << ", its detour guide " << guide << ", random " << random
                          << ", TD3 on the features " << blind;
  EXPECT_GE(learned, guide + 0.3);
  EXPECT_LE(blind, 0.3) << "the features alone learnt to fly round the house: the camera is no longer the reason";
  EXPECT_GE(learned, blind + 0.3);
}

}  // namespace
