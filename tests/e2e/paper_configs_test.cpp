// The paper's 16 experiment configs (configs/paper/<env>/<agent>_<buffer>_<image>.yaml), the
// learnable recipe and the vision benchmark's configs all load and train as they are, for
// two episodes each, learning from the first steps.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>

#include "run_vnhost.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::lines_of;
using vn::test::read_file;
using vn::test::run_vnhost;

std::vector<std::string> paper_configs() {
  std::vector<std::string> names;
  for (const char* env : {"neighborhood", "city"})
    for (const char* agent : {"td3", "ddpg"})
      for (const char* buffer : {"er", "per"})
        for (const char* image : {"rgb", "drgb"})
          names.push_back(std::string(env) + "/" + agent + "_" + buffer + "_" + image);
  return names;
}

// A config's path under configs/ as a test's name: neighborhood/td3_er_rgb -> neighborhood_td3_er_rgb.
std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& ch : n) ch = ch == '/' ? '_' : ch;
  return n;
}

class PaperConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperConfig, TrainsTwoEpisodesAsItIs) {
  const std::string name = GetParam();
  const fs::path out = vn::test::test_dir() / "run";
  const auto outcome = run_vnhost("run " VN_SOURCE_DIR "/configs/paper/" + name +
                                  ".yaml --set run.episodes=2 --set run.eval_episodes=1 --set run.learn_start=4 "
                                  "--set agent.params.batch_size=4 --out " + out.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(lines_of(read_file(out / "episodes.csv")).size(), 3u);

  // The merged config says what the file's name says, and keeps the shared constants.
  const YAML::Node c = YAML::LoadFile((out / "config.yaml").string());
  const std::string env = name.substr(0, name.find('/'));
  const std::string rest = name.substr(name.find('/') + 1);
  EXPECT_EQ(c["env"]["plugin"].as<std::string>(), env);
  EXPECT_EQ(c["agent"]["plugin"].as<std::string>(), rest.substr(0, rest.find('_')));
  EXPECT_EQ(c["buffer"]["plugin"].as<std::string>(), rest.find("_per_") != std::string::npos ? "per" : "er");
  EXPECT_EQ(c["env"]["params"]["depth"].as<bool>(), rest.ends_with("_drgb"));
  EXPECT_EQ(c["run"]["max_steps"].as<int>(), 10);
  EXPECT_DOUBLE_EQ(c["rewards"][1]["params"]["beta"].as<double>(), -0.1);
  const YAML::Node summary = YAML::LoadFile((out / "summary.json").string());
  EXPECT_GT(summary["learn_calls"].as<int>(), 0);
}

INSTANTIATE_TEST_SUITE_P(Grid, PaperConfig, ::testing::ValuesIn(paper_configs()), test_name);

// The learnable recipe in both worlds, on the camera as shipped: the guide flies the first
// episode (ε = 1), the paper's constants stay, and the recipe's readings are what it says.
class LearnableConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(LearnableConfig, TrainsTwoEpisodesWithItsGuideAndReadings) {
  const fs::path out = vn::test::test_dir() / "run";
  const auto outcome = run_vnhost("run " VN_SOURCE_DIR "/configs/learnable/" + GetParam() +
                                  "_td3_per_drgb.yaml --set run.episodes=2 --set run.eval_episodes=1 "
                                  "--set run.learn_start=4 --set agent.params.batch_size=4 --out " + out.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const YAML::Node c = YAML::LoadFile((out / "config.yaml").string());
  EXPECT_EQ(c["env"]["plugin"].as<std::string>(), GetParam());
  EXPECT_TRUE(c["env"]["params"]["depth"].as<bool>());
  EXPECT_EQ(c["env"]["params"]["action_mode"].as<std::string>(), "absolute");
  EXPECT_EQ(c["exploration"]["guide"]["plugin"].as<std::string>(), "pilot");
  EXPECT_EQ(c["rewards"][4]["plugin"].as<std::string>(), "progress");
  EXPECT_DOUBLE_EQ(c["rewards"][3]["weight"].as<double>(), 0);
  EXPECT_DOUBLE_EQ(c["env"]["params"]["max_altitude"].as<double>(), 12);
  EXPECT_EQ(c["run"]["max_steps"].as<int>(), 10);
  // The first episode is the guide's (ε = 1 at episode 1): in the neighbourhood it arrives.
  const auto first = vn::test::split(lines_of(read_file(out / "episodes.csv"))[1], ',');
  if (GetParam() == "neighborhood") EXPECT_EQ(first[4], "1");
}

INSTANTIATE_TEST_SUITE_P(Worlds, LearnableConfig, ::testing::Values("neighborhood", "city"));

}  // namespace

// The vision benchmark's configs and its recipes (configs/vision/): each trains two
// episodes as it is, under the printed 10 m ceiling, on a world per episode.
class VisionConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(VisionConfig, TrainsTwoEpisodesAsItIs) {
  const fs::path out = vn::test::test_dir() / "run";
  const auto outcome = run_vnhost("run " VN_SOURCE_DIR "/configs/vision/" + GetParam() +
                                  ".yaml --set run.episodes=2 --set run.eval_episodes=1 --set run.eval_every=0 "
                                  "--set run.learn_start=4 --set agent.params.batch_size=4 --out " + out.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(lines_of(read_file(out / "episodes.csv")).size(), 3u);
  const YAML::Node c = YAML::LoadFile((out / "config.yaml").string());
  EXPECT_DOUBLE_EQ(c["env"]["params"]["max_altitude"].as<double>(), 10);
  EXPECT_EQ(c["run"]["train_worlds"].size(), 2u);
  // Ten 1 s steps, or the finer recipes' twenty of 0.5 s and forty of 0.25 s: the same 10 s
  // of flight; the small settings' 40 m routes fly 6 s of 0.25 s steps.
  struct Flight {
    double step_seconds, seconds;
  };
  const std::map<std::string, Flight> flights = {{"course/neighborhood_fine", {0.5, 10}},
                                                 {"course/neighborhood_guide_fades", {0.5, 10}},
                                                 {"course/neighborhood_finer", {0.25, 10}},
                                                 {"course/neighborhood_small", {0.25, 6}},
                                                 {"course/city_small", {0.25, 6}},
                                                 {"course/city_curriculum", {0.5, 10}}};
  const Flight flight = flights.contains(GetParam()) ? flights.at(GetParam()) : Flight{1.0, 10};
  EXPECT_DOUBLE_EQ(c["env"]["params"]["step_seconds"].as<double>(), flight.step_seconds);
  EXPECT_EQ(c["run"]["max_steps"].as<int>(), static_cast<int>(std::lround(flight.seconds / flight.step_seconds)));
}

INSTANTIATE_TEST_SUITE_P(Recipes, VisionConfig,
                         ::testing::Values("neighborhood", "city", "course/neighborhood", "course/neighborhood_timed",
                                           "course/neighborhood_fine", "course/neighborhood_guide_fades",
                                           "course/neighborhood_finer", "course/city_timed", "course/neighborhood_small",
                                           "course/city_small", "course/city_curriculum"),
                         test_name);
