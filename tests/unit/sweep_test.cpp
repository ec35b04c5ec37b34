// Sweep plans (grid expansion, names, reward ablation) and report numbers, against hand
// computations on small files.
#include "sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "plugin_test_support.hpp"
#include "report.hpp"

namespace {
namespace fs = std::filesystem;
using vn::host::Sweep;

const char* kExperiment =
    "run: {episodes: 2, max_steps: 5}\n"
    "env: {plugin: pendulum}\n"
    "agent: {plugin: random}\n"
    "buffer: {plugin: er}\n"
    "rewards:\n"
    "  - {plugin: env_reward}\n"
    "  - {plugin: env_reward, name: shaped, weight: 0.5}\n";

class SweepFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = vn::test::fresh_dir("sweep");
    std::ofstream(dir_ / "experiment.yaml") << kExperiment;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& text) {
    std::ofstream(dir_ / "sweep.yaml") << text;
    return dir_ / "sweep.yaml";
  }
  fs::path dir_;
};

TEST_F(SweepFiles, GridExpandsToEveryCombinationWithReadableNames) {
  const Sweep s = vn::host::plan_sweep(write("config: experiment.yaml\nseeds: [1, 2]\noutput: " + dir_.string() +
                                             "\ngrid:\n  buffer.plugin: [er]\n  buffer.params.capacity: [100, 200]\n"
                                             "  exploration.noise_sigma: [0.1, 0.2]\n"));
  ASSERT_EQ(s.variants.size(), 4u);
  EXPECT_EQ(s.variants[0], "buffer=er,buffer.params.capacity=100,exploration.noise_sigma=0.1");
  EXPECT_EQ(s.variants[3], "buffer=er,buffer.params.capacity=200,exploration.noise_sigma=0.2");
  ASSERT_EQ(s.runs.size(), 8u);
  EXPECT_EQ(s.runs[1].variant, s.variants[0]);
  EXPECT_EQ(s.runs[1].seed, 2);
  EXPECT_EQ(s.runs[1].sets, (std::vector<std::string>{"buffer.plugin=er", "buffer.params.capacity=100",
                                                       "exploration.noise_sigma=0.1", "run.seed=2"}));
  EXPECT_EQ(s.runs[1].folder, dir_ / "sweep" / s.variants[0] / "seed_2");
}

TEST_F(SweepFiles, AblationAddsOneVariantPerTermWithExactlyThatTermRemoved) {
  const Sweep s = vn::host::plan_sweep(
      write("config: experiment.yaml\nablate: rewards\ngrid: {run.max_steps: [5, 6]}\nset: {run.episodes: 3}\n"));
  ASSERT_EQ(s.variants, (std::vector<std::string>{"run.max_steps=5,full_reward", "run.max_steps=5,no_env_reward",
                                                   "run.max_steps=5,no_shaped", "run.max_steps=6,full_reward",
                                                   "run.max_steps=6,no_env_reward", "run.max_steps=6,no_shaped"}));
  const auto& full = s.runs[0].sets;
  EXPECT_EQ(full, (std::vector<std::string>{"run.episodes=3", "run.max_steps=5", "run.seed=1"}));
  const auto& no_shaped = s.runs[2].sets;
  ASSERT_EQ(no_shaped.size(), 4u);
  EXPECT_EQ(no_shaped[2], "rewards=[{plugin: env_reward}]");
  const auto& no_env = s.runs[1].sets;
  EXPECT_EQ(no_env[2], "rewards=[{plugin: env_reward, name: shaped, weight: 0.5}]");
}

TEST_F(SweepFiles, MistakesAreNamed) {
  EXPECT_NE(vn::test::error_of([&] { vn::host::plan_sweep(write("config: experiment.yaml\nseed: [1]\n")); })
                .find("unknown key 'seed'"),
            std::string::npos);
  EXPECT_NE(vn::test::error_of([&] { vn::host::plan_sweep(write("config: experiment.yaml\ngrid: {x: 3}\n")); })
                .find("grid.x must be a list of values"),
            std::string::npos);
  EXPECT_NE(vn::test::error_of([&] { vn::host::plan_sweep(write("seeds: [1]\n")); }).find("names the experiment"),
            std::string::npos);
  EXPECT_NE(vn::test::error_of([&] { vn::host::plan_sweep(write("config: experiment.yaml\ngrid: {runn.seed: [1]}\n")); })
                .find("unknown key 'runn'"),
            std::string::npos);
  // The values of set: and grid: are checked for every run as its config is, plugin
  // params included, before the first run starts.
  const std::string bad_set = vn::test::error_of(
      [&] { vn::host::plan_sweep(write("config: experiment.yaml\nset: {buffer.params.capacity: 0}\n")); });
  EXPECT_NE(bad_set.find("sweep.yaml: run base seed 1: --set buffer.params.capacity=0: buffer.params.capacity = 0 "
                         "must be >= 1"),
            std::string::npos)
      << bad_set;
  EXPECT_NE(vn::test::error_of([&] {
              vn::host::plan_sweep(write("config: experiment.yaml\ngrid: {buffer.params.capacity: [10, -1]}\n"));
            }).find("buffer.params.capacity = -1 must be >= 1"),
            std::string::npos);
}

TEST_F(SweepFiles, ReportNumbersEqualAHandComputation) {
  Sweep s = vn::host::plan_sweep(write("config: experiment.yaml\nseeds: [1, 2]\noutput: " + dir_.string() +
                                       "\ngrid: {buffer.plugin: [er]}\nreport: {last_episodes: 2}\n"));
  // Seed 1: last two discounted returns -10 and -20; seed 2: -30 and -40.
  const std::vector<std::vector<std::string>> rows{
      {"1,5,-1,-100,0,1,1,1.0", "2,5,-1,-10,1,0,1,2.0", "3,5,-1,-20,0,0,1,3.0"},
      {"1,5,-1,-30,0,0,1,1.5", "2,5,-1,-40,1,1,1,4.0"}};
  for (int i = 0; i < 2; ++i) {
    fs::create_directories(s.runs[static_cast<std::size_t>(i)].folder);
    std::ofstream csv(s.runs[static_cast<std::size_t>(i)].folder / "episodes.csv");
    csv << "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s\n";
    for (const auto& r : rows[static_cast<std::size_t>(i)]) csv << r << "\n";
  }
  const auto summary = vn::host::summarize_sweep(s);
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0].seeds, 2);
  EXPECT_DOUBLE_EQ(summary[0].final_mean, -25.0);               // (-15 + -35) / 2
  EXPECT_DOUBLE_EQ(summary[0].final_std, std::sqrt(200.0));     // sample std of -15, -35
  EXPECT_DOUBLE_EQ(summary[0].success_rate, 0.5);               // (1/2 + 1/2) / 2
  EXPECT_DOUBLE_EQ(summary[0].collision_rate, 0.25);            // (0/2 + 1/2) / 2
  EXPECT_DOUBLE_EQ(summary[0].wall_time_s, 3.5);                // (3 + 4) / 2

  vn::host::write_report(s);
  std::ifstream csv(s.folder / "summary.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_EQ(row, "\"buffer=er\",2,-25,14.1421356,0.5,0.25,3.500");
  EXPECT_TRUE(fs::exists(s.folder / "learning_curves.png"));
  EXPECT_GT(fs::file_size(s.folder / "learning_curves.png"), 1000u);
}

}  // namespace

namespace {

TEST(ShippedSweeps, TheRewardAblationDropsEachPaperTermInTurn) {
  const Sweep s = vn::host::plan_sweep(VN_SOURCE_DIR "/configs/sweeps/reward_ablation.yaml");
  EXPECT_EQ(s.variants, (std::vector<std::string>{"full_reward", "no_collision", "no_distance", "no_orientation",
                                                   "no_time_step"}));
  EXPECT_EQ(s.runs.size(), 15u);
}

TEST(ShippedSweeps, ThePaperGridHoldsTheSixteenExperimentsTimesThreeSeeds) {
  const Sweep s = vn::host::plan_sweep(VN_SOURCE_DIR "/configs/sweeps/paper_grid.yaml");
  ASSERT_EQ(s.variants.size(), 16u);
  EXPECT_EQ(s.variants.front(), "neighborhood/td3_er_rgb");
  EXPECT_EQ(s.variants.back(), "city/ddpg_per_drgb");
  EXPECT_EQ(s.runs.size(), 48u);
  EXPECT_EQ(s.runs[0].config.filename(), "td3_er_rgb.yaml");
}

}  // namespace
