// Sweep plans (grid expansion, names, reward ablation) and report numbers, against hand
// computations on small files.
#include "sweep/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "experiment/config.hpp"
#include "plugin_test_support.hpp"
#include "sweep/report.hpp"
#include "sweep/sweep_runner.hpp"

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

// A term weighted 0 (here by the sweep's set:) gets no variant, since leaving it out changes
// nothing; the sweep names it. Weighted 0.0 or 0 alike; a negative weight is a weight.
TEST_F(SweepFiles, AblationGivesATermOfWeightZeroNoVariant) {
  const Sweep s =
      vn::host::plan_sweep(write("config: experiment.yaml\nablate: rewards\nset: {rewards.1.weight: 0.0}\n"));
  EXPECT_EQ(s.variants, (std::vector<std::string>{"full_reward", "no_env_reward"}));
  EXPECT_EQ(s.weightless_terms, (std::vector<std::string>{"shaped"}));
  EXPECT_EQ(s.runs[1].sets.back(), "run.seed=1");
  EXPECT_EQ(s.runs[1].sets[1], "rewards=[{plugin: env_reward, name: shaped, weight: 0.0}]");
  const Sweep negative =
      vn::host::plan_sweep(write("config: experiment.yaml\nablate: rewards\nset: {rewards.1.weight: -1}\n"));
  EXPECT_EQ(negative.variants, (std::vector<std::string>{"full_reward", "no_env_reward", "no_shaped"}));
  EXPECT_TRUE(negative.weightless_terms.empty());
}

TEST_F(SweepFiles, MistakesAreNamed) {
  EXPECT_NE(vn::test::error_of([&] {
              vn::host::plan_sweep(write("config: experiment.yaml\nseed: [1]\n"));
            }).find("unknown key 'seed'"),
            std::string::npos);
  EXPECT_NE(vn::test::error_of([&] {
              vn::host::plan_sweep(write("config: experiment.yaml\ngrid: {x: 3}\n"));
            }).find("grid.x must be a list of values"),
            std::string::npos);
  EXPECT_NE(vn::test::error_of([&] { vn::host::plan_sweep(write("seeds: [1]\n")); }).find("names the experiment"),
            std::string::npos);
  EXPECT_NE(vn::test::error_of([&] {
              vn::host::plan_sweep(write("config: experiment.yaml\ngrid: {runn.seed: [1]}\n"));
            }).find("unknown key 'runn'"),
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
  // Until a run writes its summary.json it is part-way: its last episodes are not its final
  // ones, so no figure counts it.
  std::ofstream(s.runs[0].folder / "summary.json") << "{}\n";
  const auto part_way = vn::host::summarize_sweep(s);
  EXPECT_EQ(part_way[0].seeds, 1);
  EXPECT_EQ(part_way[0].unfinished, 1);
  EXPECT_DOUBLE_EQ(part_way[0].final_return.mean, -15.0);  // seed 1 alone
  std::ofstream(s.runs[1].folder / "summary.json") << "{}\n";

  const auto summary = vn::host::summarize_sweep(s);
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0].seeds, 2);
  EXPECT_EQ(summary[0].unfinished, 0);
  EXPECT_DOUBLE_EQ(summary[0].final_return.mean, -25.0);            // (-15 + -35) / 2
  EXPECT_DOUBLE_EQ(summary[0].final_return.std, std::sqrt(200.0));  // sample std of -15, -35
  // t₀.₉₇₅ with 1 degree of freedom is 12.7062047: the interval of two seeds is wide.
  EXPECT_NEAR(summary[0].final_return.ci95, 12.7062047 * std::sqrt(200.0) / std::sqrt(2.0), 1e-6);
  EXPECT_DOUBLE_EQ(summary[0].success.mean, 0.5);      // (1/2 + 1/2) / 2
  EXPECT_DOUBLE_EQ(summary[0].collision.mean, 0.25);   // (0/2 + 1/2) / 2
  EXPECT_DOUBLE_EQ(summary[0].wall_time_s.mean, 3.5);  // (3 + 4) / 2
  EXPECT_EQ(summary[0].eval_success.n, 0);             // no eval_success_rate in summary.json

  vn::host::write_report(s);
  std::ifstream csv(s.folder / "summary.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  // The smoothing window is 10 episodes, longer than the runs: no run reaches 50% in one.
  // Its runs' summaries predate env_signals: success is shown; no eval return in them.
  EXPECT_EQ(row, "\"buffer=er\",2,0,-25,14.1421356,127.062047,0.5,0,0.25,,,,,0,,,3.500");
  EXPECT_FALSE(fs::exists(s.folder / "comparisons.csv"));  // nothing to compare
  EXPECT_TRUE(fs::exists(s.folder / "learning_curves.png"));
  EXPECT_GT(fs::file_size(s.folder / "learning_curves.png"), 1000u);
}

// Two buffers over three seeds, compared: eval success from each run's summary.json,
// episodes to 50% success over a 2-episode window, and Welch's test of per against er,
// against values computed by hand (t quantiles and the p-value by numerical integration
// of Student's density).
TEST_F(SweepFiles, ComparedPairsGetTheirDifferenceWithAConfidenceIntervalAndWelchsP) {
  Sweep s = vn::host::plan_sweep(write("config: experiment.yaml\nseeds: [1, 2, 3]\noutput: " + dir_.string() +
                                       "\ngrid: {buffer.plugin: [per, er]}\ncompare: {buffer: [per, er]}\n"
                                       "report: {last_episodes: 2, smooth: 2}\n"));
  ASSERT_EQ(s.compare.size(), 1u);
  // Successes per episode, and eval success, of per's and then er's three seeds.
  const std::vector<std::vector<int>> successes{{0, 1, 1, 1}, {0, 0, 1, 1}, {1, 0, 0, 1},
                                                {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 1, 1}};
  const double eval[] = {1.0, 0.8, 0.9, 0.2, 0.4, 0.3};
  ASSERT_EQ(s.runs.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    fs::create_directories(s.runs[i].folder);
    std::ofstream csv(s.runs[i].folder / "episodes.csv");
    csv << "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s\n";
    for (std::size_t e = 0; e < 4; ++e) csv << e + 1 << ",5,-1," << -double(e) << "," << successes[i][e] << ",0,1,1\n";
    std::ofstream(s.runs[i].folder / "summary.json") << "{\n  \"eval_success_rate\": " << eval[i] << "\n}\n";
  }
  const auto summary = vn::host::summarize_sweep(s);
  ASSERT_EQ(summary.size(), 2u);
  const auto& per = summary[0];
  EXPECT_EQ(per.variant, "buffer=per");
  EXPECT_NEAR(per.eval_success.mean, 0.9, 1e-12);
  EXPECT_NEAR(per.eval_success.ci95, 4.30265273 * 0.1 / std::sqrt(3.0), 1e-6);  // t₀.₉₇₅,₂ · s/√n
  EXPECT_EQ(per.episodes_to_half.n, 3);                                         // episodes 2, 3 and 2
  EXPECT_NEAR(per.episodes_to_half.mean, 7.0 / 3, 1e-12);
  EXPECT_NEAR(per.episodes_to_half.ci95, 1.43421758, 1e-6);
  EXPECT_EQ(summary[1].episodes_to_half.n, 1);  // one er seed reaches 50%, at episode 3
  EXPECT_DOUBLE_EQ(summary[1].episodes_to_half.mean, 3);
  EXPECT_TRUE(std::isnan(summary[1].episodes_to_half.ci95));

  const auto pairs = vn::host::compare_variants(s, summary);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].key, "buffer");
  EXPECT_EQ(pairs[0].with, "-");
  const auto& d = pairs[0].eval_success;  // 0.9 − 0.3, each side's variance 0.01/3
  EXPECT_NEAR(d.diff, 0.6, 1e-12);
  EXPECT_NEAR(d.t, 7.34846923, 1e-6);
  EXPECT_NEAR(d.df, 4, 1e-9);
  EXPECT_NEAR(d.ci_low, 0.6 - 0.226695794, 1e-6);
  EXPECT_NEAR(d.ci_high, 0.6 + 0.226695794, 1e-6);
  EXPECT_NEAR(d.p, 0.00182626067, 1e-8);
  EXPECT_TRUE(std::isnan(pairs[0].episodes_to_half.p));  // er has one value: no test

  vn::host::write_report(s);
  std::ifstream csv(s.folder / "comparisons.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "key,a,b,with,metric,difference,ci95_low,ci95_high,welch_t,welch_df,p_value");
  bool found = false;
  while (std::getline(csv, line)) found = found || line.starts_with("buffer,per,er,\"-\",eval_success_rate,0.6,");
  EXPECT_TRUE(found);
  // Figure 12's layout: a panel per pair (here one), per and er in it.
  for (const char* figure : {"compare_buffer_return.png", "compare_buffer_success.png"}) {
    EXPECT_GT(fs::file_size(s.folder / figure), 1000u) << figure;
  }
  // The report reads the comparison back from the folder as vnhost report does.
  vn::host::write_manifest(s);
  const Sweep again = vn::host::read_manifest(s.folder);
  ASSERT_EQ(again.compare.size(), 1u);
  EXPECT_EQ(again.compare[0].a, "per");
  EXPECT_EQ(again.compare[0].b, "er");
}

// Figures 9 and 10's layout: by one compared key, a panel per value of it and of what the
// variants do not vary in the compared keys (here run.max_steps), a curve per setting of the
// other compared keys.
TEST_F(SweepFiles, SettingsFiguresHaveAPanelPerValueOfTheKeyAndACurvePerOtherSetting) {
  Sweep s = vn::host::plan_sweep(
      write("config: experiment.yaml\noutput: " + dir_.string() +
            "\ngrid: {buffer.plugin: [per, er], exploration.noise_sigma: [0.1, 0.3], run.max_steps: [5, 6]}\n"
            "compare: {buffer: [per, er], exploration.noise_sigma: [0.1, 0.3]}\n"));
  ASSERT_EQ(s.compare.size(), 2u);
  const auto panels = vn::host::settings_panels(s, s.compare[0]);
  ASSERT_EQ(panels.size(), 4u);
  EXPECT_EQ(panels[0].title, "buffer=per,run.max_steps=5");
  EXPECT_EQ(panels[1].title, "buffer=per,run.max_steps=6");
  EXPECT_EQ(panels[2].title, "buffer=er,run.max_steps=5");
  EXPECT_EQ(panels[3].title, "buffer=er,run.max_steps=6");
  using Curves = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(panels[2].curves, (Curves{{"buffer=er,exploration.noise_sigma=0.1,run.max_steps=5", "noise_sigma=0.1"},
                                      {"buffer=er,exploration.noise_sigma=0.3,run.max_steps=5", "noise_sigma=0.3"}}));
  const auto by_sigma = vn::host::settings_panels(s, s.compare[1]);
  ASSERT_EQ(by_sigma.size(), 4u);
  EXPECT_EQ(by_sigma[0].title, "exploration.noise_sigma=0.1,run.max_steps=5");
  EXPECT_EQ(by_sigma[0].curves.size(), 2u);
  EXPECT_EQ(by_sigma[0].curves[1].second, "buffer=er");
  // With one compared key there are no other settings to draw.
  s.compare.pop_back();
  EXPECT_TRUE(vn::host::settings_panels(s, s.compare[0]).empty());
}

// Episodes to 50% count from where ε reaches its final value: before it, the successes are
// the exploration's (a guide's flights), not the policy's.
TEST_F(SweepFiles, EpisodesToHalfCountOnceEpsilonHasEnded) {
  Sweep s = vn::host::plan_sweep(
      write("config: experiment.yaml\noutput: " + dir_.string() + "\nreport: {last_episodes: 2, smooth: 2}\n"));
  fs::create_directories(s.runs[0].folder);
  std::ofstream csv(s.runs[0].folder / "episodes.csv");
  csv << "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s\n";
  const int success[] = {1, 1, 1, 0, 1, 1};
  const double epsilon[] = {1, 1, 0.5, 0.1, 0.1, 0.1};
  for (int e = 0; e < 6; ++e) csv << e + 1 << ",5,-1,-1," << success[e] << ",0," << epsilon[e] << ",1\n";
  csv.close();
  std::ofstream(s.runs[0].folder / "summary.json") << "{}\n";
  const auto summary = vn::host::summarize_sweep(s);
  ASSERT_EQ(summary[0].runs.size(), 1u);
  EXPECT_DOUBLE_EQ(summary[0].runs[0].episodes_to_half, 5);  // episodes 4 and 5: one success in two
}

TEST_F(SweepFiles, ACompareOutsideTheGridIsAnErrorThatSaysWhere) {
  const auto error = [&](const std::string& compare) {
    return vn::test::error_of([&] {
      vn::host::plan_sweep(write("config: experiment.yaml\noutput: " + dir_.string() +
                                 "\ngrid: {buffer.plugin: [per, er]}\ncompare: " + compare + "\n"));
    });
  };
  EXPECT_NE(error("{agent: [td3, ddpg]}").find("agent is not a key of the grid"), std::string::npos)
      << error("{agent: [td3, ddpg]}");
  EXPECT_NE(error("{buffer: [per, prioritised]}").find("prioritised is not among the grid's values of buffer"),
            std::string::npos);
  EXPECT_NE(error("{buffer: [per]}").find("must be two values"), std::string::npos);
  EXPECT_NE(error("{buffer: [per]}").find("sweep.yaml:"), std::string::npos);
}

TEST(Statistics, TheIntervalAndWelchsTestMatchHandComputations) {
  const vn::host::Estimate e = vn::host::estimate({1, 2, 3, 4, NAN});  // NaN: a run that never got there
  EXPECT_EQ(e.n, 4);
  EXPECT_DOUBLE_EQ(e.mean, 2.5);
  EXPECT_NEAR(e.std, std::sqrt(5.0 / 3), 1e-12);
  EXPECT_NEAR(e.ci95, 3.18244631 * std::sqrt(5.0 / 3) / 2, 1e-7);
  // a = {1, 2, 3} (variance 1), b = {4, 6, 8, 10} (variance 20/3): se = √(1/3 + 5/3) = √2,
  // Welch–Satterthwaite df = 4 / ((1/3)²/2 + (5/3)²/3) = 4.0754717.
  const vn::host::Difference d = vn::host::welch({1, 2, 3}, {4, 6, 8, 10});
  EXPECT_DOUBLE_EQ(d.diff, -5);
  EXPECT_NEAR(d.t, -5 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d.df, 4.0754717, 1e-6);
  EXPECT_NEAR(d.ci_low, -8.89797545, 1e-6);
  EXPECT_NEAR(d.ci_high, -1.10202455, 1e-6);
  EXPECT_NEAR(d.p, 0.0233767676, 1e-8);
  EXPECT_TRUE(std::isnan(vn::host::welch({1}, {2, 3}).p));
  EXPECT_TRUE(std::isnan(vn::host::welch({1, 1}, {2, 2}).p));  // no spread: no test
  EXPECT_TRUE(std::isnan(vn::host::estimate({}).mean));
}
}  // namespace

namespace {

TEST(ShippedSweeps, TheRewardAblationDropsEachPaperTermInTurn) {
  const Sweep s = vn::host::plan_sweep(VN_SOURCE_DIR "/configs/sweeps/reward_ablation.yaml");
  EXPECT_EQ(s.variants,
            (std::vector<std::string>{"full_reward", "no_collision", "no_distance", "no_orientation", "no_time_step"}));
  EXPECT_EQ(s.runs.size(), 15u);
}

// On the vision recipe, whose orientation and time-step terms weigh 0: three variants of
// the reward besides the full one, not five.
TEST(ShippedSweeps, TheVisionRewardAblationLeavesOutTheTermsThatWeigh) {
  const Sweep s = vn::host::plan_sweep(VN_SOURCE_DIR "/configs/sweeps/reward_ablation_vision.yaml");
  EXPECT_EQ(s.variants, (std::vector<std::string>{"full_reward", "no_collision", "no_distance", "no_progress"}));
  EXPECT_EQ(s.weightless_terms, (std::vector<std::string>{"orientation", "time_step"}));
  EXPECT_EQ(s.runs.size(), 12u);
}

// The paper's comparisons on the learnable recipe: 16 settings × 3 seeds, each pair of a
// claim found (8 pairs per compared key), every run the recipe's 1500 episodes.
TEST(ShippedSweeps, ThePaperResultsSweepPairsEachClaimsSettings) {
  const Sweep s = vn::host::plan_sweep(VN_SOURCE_DIR "/configs/sweeps/paper_results.yaml");
  ASSERT_EQ(s.variants.size(), 16u);
  EXPECT_EQ(s.variants.front(), "learnable/neighborhood,agent=td3,buffer=per,env.params.depth=true");
  EXPECT_EQ(s.variants.back(), "learnable/city,agent=ddpg,buffer=er,env.params.depth=false");
  EXPECT_EQ(s.runs.size(), 48u);
  ASSERT_EQ(s.compare.size(), 3u);
  std::vector<vn::host::VariantSummary> none;
  for (const auto& v : s.variants) none.push_back({v});
  const auto pairs = vn::host::compare_variants(s, none);
  EXPECT_EQ(pairs.size(), 24u);
  EXPECT_EQ(pairs.front().with, "learnable/neighborhood,buffer=per,env.params.depth=true");
  vn::host::Config resolved = vn::host::Config::load(s.runs.back().config);
  for (const auto& set : s.runs.back().sets) resolved.set(set);
  EXPECT_EQ(resolved.root()["run"]["episodes"].as<int>(), 1500);
  EXPECT_EQ(resolved.root()["buffer"]["plugin"].as<std::string>(), "er");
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

// A sweep starts each run with the program at its own path, also after that file was
// replaced by a rebuild while the sweep ran (Linux then names the running one "PATH (deleted)").
TEST(SweepRunner, StartsItsRunsWithTheProgramAtItsPathAfterARebuild) {
  EXPECT_EQ(vn::host::vnhost_program("/opt/viznav/bin/vnhost"), "/opt/viznav/bin/vnhost");
  EXPECT_EQ(vn::host::vnhost_program("/opt/viznav/bin/vnhost (deleted)"), "/opt/viznav/bin/vnhost");
  EXPECT_EQ(vn::host::vnhost_program("/tmp/a (deleted) b"), "/tmp/a (deleted) b");
}
