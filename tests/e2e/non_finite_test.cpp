// run.on_non_finite: values inside every declared range that still make NaN or infinity
// (a huge time step, reward weight or learning rate) stop the run with one line naming
// where the value came from, instead of a run that exits 0 with `-nan` returns.
#include <gtest/gtest.h>

#include <fstream>

#include "run_vnhost.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::lines_of;
using vn::test::read_file;
using vn::test::run_vnhost;

// TD3 on the pendulum, learning from the second episode on.
const std::string kTd3 =
    "run: {name: nf, episodes: 4, max_steps: 20, learn_start: 32, checkpoint_every: 1}\n"
    "env: {plugin: pendulum}\n"
    "agent: {plugin: td3, params: {batch_size: 32, hidden: [16, 16]}}\n"
    "buffer: {plugin: er, params: {capacity: 1000}}\n"
    "rewards:\n"
    "  - {plugin: env_reward}\n";

struct Stopped {
  vn::test::Outcome outcome;
  fs::path run;
};

Stopped run_with(const std::string& set) {
  const fs::path dir = vn::test::test_dir();
  std::ofstream(dir / "nf.yaml") << kTd3;
  const fs::path run = dir / "run";
  return {run_vnhost("run " + (dir / "nf.yaml").string() + " --out " + run.string() + " --set " + set), run};
}

void expect_one_line_naming(const Stopped& s, const std::vector<std::string>& pieces) {
  EXPECT_EQ(s.outcome.exit_code, 1) << s.outcome.err;
  const auto lines = lines_of(s.outcome.err);
  ASSERT_EQ(lines.size(), 1u) << s.outcome.err;
  for (const auto& piece : pieces) EXPECT_NE(lines[0].find(piece), std::string::npos) << piece << "\n" << lines[0];
  EXPECT_FALSE(fs::exists(s.run / "summary.json")) << "a stopped run is not finished";
}

TEST(NonFinite, AHugeTimeStepStopsTheRunAtTheEnvsFirstStep) {
  const Stopped s = run_with("env.params.dt=1e308");
  expect_one_line_naming(s, {"training episode 1, step 1: env 'pendulum' wrote feature", "in step() = ",
                             "run.on_non_finite: error"});
}

TEST(NonFinite, AHugeRewardWeightStopsTheRunAtTheWeightedReward) {
  const Stopped s = run_with("rewards.0.weight=1e308");
  // The first step whose cost times 1e308 passes the largest double.
  expect_one_line_naming(s, {"training episode 1, step ", ": the weighted reward (Eq. 12", "= -inf"});
}

TEST(NonFinite, AHugeLearningRateStopsTheRunAndKeepsTheEpisodesBeforeIt) {
  const Stopped s = run_with("agent.params.critic_lr=1e300");
  expect_one_line_naming(s, {"training episode 2, step", "agent 'td3'"});
  // Episode 1 (no learning yet) finished and was checkpointed: both are kept, and whole.
  EXPECT_EQ(lines_of(read_file(s.run / "episodes.csv")).size(), 2u);
  EXPECT_TRUE(fs::exists(s.run / "checkpoint.bin"));
}

TEST(NonFinite, WarnGoesOnAndLearnCsvSaysNanWhereItLearned) {
  const Stopped s = run_with("agent.params.critic_lr=1e300 --set run.on_non_finite=warn");
  ASSERT_EQ(s.outcome.exit_code, 0) << s.outcome.err;
  EXPECT_NE((s.outcome.out + s.outcome.err).find("(run.on_non_finite: warn, going on)"), std::string::npos);
  const auto rows = lines_of(read_file(s.run / "learn.csv"));
  ASSERT_EQ(rows.size(), 5u);
  // Episode 1 did not learn: blank. Later episodes learned into NaN: "nan", never blank.
  EXPECT_EQ(rows[1], "1,20,,,,,");
  for (std::size_t i = 2; i < rows.size(); ++i) {
    EXPECT_NE(rows[i].find("nan"), std::string::npos) << rows[i];
    EXPECT_EQ(rows[i].find(",,"), std::string::npos) << rows[i];
  }
}

}  // namespace
