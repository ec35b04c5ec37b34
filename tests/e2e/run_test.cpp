// vnhost run end to end, checked through the files it writes: pendulum with the random
// agent, whose numbers are known in closed form, and the quickstart as `make run` runs it.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>

#include "run_vnhost.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::lines_of;
using vn::test::read_file;
using vn::test::run_vnhost;
using vn::test::split;

constexpr double kWorstStepReward = -16.2736044;  // -(π² + 0.1·8² + 0.001·2²)

TEST(PendulumRun, WritesEveryOutputWithSaneNumbers) {
  const fs::path dir = vn::test::test_dir() / "run";
  const auto outcome = run_vnhost("run " VN_SOURCE_DIR
                                  "/configs/pendulum.yaml --set run.episodes=50 "
                                  "--set run.eval_episodes=5 --set exploration.epsilon.schedule=linear "
                                  "--set exploration.epsilon.decay_episodes=40 --set exploration.epsilon.end=0.05 "
                                  "--out " +
                                  dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(outcome.err, "");
  EXPECT_NE(outcome.out.find("outputs in " + dir.string()), std::string::npos) << outcome.out;
  for (const char* file : {"config.yaml", "episodes.csv", "eval.csv", "summary.json", "log.txt"}) {
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }

  const auto rows = lines_of(read_file(dir / "episodes.csv"));
  ASSERT_EQ(rows.size(), 51u);  // header + 50 episodes
  EXPECT_EQ(rows[0],
            "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s,world_seed,r_env_reward");
  std::vector<double> returns;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = split(rows[i], ',');
    ASSERT_EQ(f.size(), 10u) << rows[i];
    EXPECT_EQ(f[8], "") << "the pendulum flies no world: world_seed is empty";
    EXPECT_EQ(std::stoi(f[0]), static_cast<int>(i));
    EXPECT_EQ(std::stoi(f[1]), 200);
    const double ret = std::stod(f[2]), discounted = std::stod(f[3]);
    EXPECT_LE(ret, 0.0);
    EXPECT_GE(ret, kWorstStepReward * 200);
    // Discounted with γ = 0.99 over 200 negative rewards: between the return and 0.
    EXPECT_GE(discounted, ret);
    EXPECT_LE(discounted, 0.0);
    EXPECT_DOUBLE_EQ(std::stod(f[9]), ret);  // one term, weight 1
    // Linear ε from 1 to 0.05 over 40 episodes.
    EXPECT_NEAR(std::stod(f[6]), std::max(0.05, 1.0 - 0.95 * (i - 1) / 40.0), 1e-6);
    returns.push_back(ret);
  }

  const YAML::Node summary = YAML::LoadFile((dir / "summary.json").string());  // JSON is YAML
  EXPECT_EQ(summary["episodes"].as<int>(), 50);
  EXPECT_EQ(summary["total_steps"].as<int>(), 10000);
  EXPECT_EQ(summary["learn_calls"].as<int>(), 10000 - 1000 + 1);
  const double last10 = std::accumulate(returns.end() - 10, returns.end(), 0.0) / 10;
  EXPECT_NEAR(summary["train_return_mean_last10"].as<double>(), last10, 1e-3);
  EXPECT_EQ(summary["eval_episodes"].as<int>(), 5);

  const auto eval = lines_of(read_file(dir / "eval.csv"));
  ASSERT_EQ(eval.size(), 6u);
  double eval_sum = 0;
  for (std::size_t i = 1; i < eval.size(); ++i) eval_sum += std::stod(split(eval[i], ',')[2]);
  EXPECT_NEAR(summary["eval_return_mean"].as<double>(), eval_sum / 5, 1e-3);
}

// Provenance: config.yaml and summary.json say which vnhost and which plugin files made
// the run, each file with its XXH3-128 hash.
TEST(PendulumRun, SaysWhatMadeIt) {
  const fs::path dir = vn::test::test_dir() / "run";
  ASSERT_EQ(
      run_vnhost("run " VN_SOURCE_DIR "/configs/pendulum.yaml --set run.episodes=2 --out " + dir.string()).exit_code,
      0);
  const auto summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  const auto& p = summary.at("provenance");
  EXPECT_EQ(p.at("vnhost"), VN_VERSION);
  EXPECT_FALSE(p.at("source_commit").get<std::string>().empty());
  std::vector<std::string> roles, names;
  for (const auto& plugin : p.at("plugins")) {
    roles.push_back(plugin.at("role"));
    names.push_back(plugin.at("name"));
    EXPECT_TRUE(fs::exists(plugin.at("file").get<std::string>())) << plugin;
    EXPECT_EQ(plugin.at("xxh3").get<std::string>().size(), 32u) << plugin;
  }
  EXPECT_EQ(roles, (std::vector<std::string>{"env", "agent", "buffer", "rewards.0"}));
  EXPECT_EQ(names, (std::vector<std::string>{"pendulum", "random", "er", "env_reward"}));
  const std::string config = read_file(dir / "config.yaml");
  EXPECT_NE(config.find("\n# made by vnhost " VN_VERSION " (source "), std::string::npos) << config;
  EXPECT_NE(config.find("#   env: pendulum 1.0.0, "), std::string::npos) << config;
}

TEST(PendulumRun, TheResolvedConfigRepeatsTheRunExactly) {
  const fs::path dir = vn::test::test_dir();
  ASSERT_EQ(run_vnhost("run " VN_SOURCE_DIR "/configs/pendulum.yaml --set run.episodes=6 --out " + (dir / "a").string())
                .exit_code,
            0);
  const YAML::Node resolved = YAML::LoadFile((dir / "a/config.yaml").string());
  EXPECT_EQ(resolved["run"]["episodes"].as<int>(), 6);                          // the --set
  EXPECT_DOUBLE_EQ(resolved["env"]["params"]["max_torque"].as<double>(), 2.0);  // a default
  EXPECT_EQ(resolved["rewards"][0]["name"].as<std::string>(), "env_reward");

  const auto again = run_vnhost("run " + (dir / "a/config.yaml").string() + " --out " + (dir / "b").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  auto without_time = [](const fs::path& csv) {
    std::vector<std::string> rows;
    for (const auto& line : lines_of(read_file(csv))) {
      auto f = split(line, ',');
      f.erase(f.begin() + 7);  // wall_time_s
      std::string row;
      for (const auto& x : f) row += x + ",";
      rows.push_back(row);
    }
    return rows;
  };
  EXPECT_EQ(without_time(dir / "a/episodes.csv"), without_time(dir / "b/episodes.csv"));
}

// learn() calls before the buffer holds a batch change nothing: a learn_start below the
// agent's batch_size says so, once; the shipped pendulum_td3 (10,000 ≥ 256) says nothing.
TEST(PendulumRun, ALearnStartBelowTheBatchSizeSaysItsFirstCallsLearnNothing) {
  const fs::path dir = vn::test::test_dir();
  const std::string run = "run " VN_SOURCE_DIR "/configs/pendulum_td3.yaml --set run.episodes=1 --set run.eval_episodes=0 ";
  const auto early = run_vnhost(run + "--set run.learn_start=60 --out " + (dir / "early").string());
  ASSERT_EQ(early.exit_code, 0) << early.err;
  const std::string said = "run.learn_start 60 is below agent.params.batch_size 256";
  EXPECT_NE(early.out.find(said), std::string::npos) << early.out;
  EXPECT_EQ(early.out.find(said), early.out.rfind(said)) << "once";
  const auto shipped = run_vnhost(run + "--out " + (dir / "shipped").string());
  ASSERT_EQ(shipped.exit_code, 0) << shipped.err;
  EXPECT_EQ(shipped.out.find("is below agent.params.batch_size"), std::string::npos) << shipped.out;
}

// config.yaml once wrote a string param by reading '"' + text + '"' back as YAML: a name
// with a quote was cut at it, and one with `\_` came back as the byte 0xA0, which the
// re-read then refused as not UTF-8.
TEST(PendulumRun, TheResolvedConfigKeepsAStringWithQuotesAndBackslashesAsWritten) {
  const fs::path dir = vn::test::test_dir();
  const auto outcome = run_vnhost("run " VN_SOURCE_DIR
                                  "/configs/pendulum.yaml --set run.episodes=1 --set run.eval_episodes=0 "
                                  "--set 'run.name=a\"b\\_c' --out " +
                                  (dir / "a").string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const YAML::Node resolved = YAML::LoadFile((dir / "a/config.yaml").string());
  EXPECT_EQ(resolved["run"]["name"].as<std::string>(), "a\"b\\_c");
  const auto again = run_vnhost("run " + (dir / "a/config.yaml").string() + " --out " + (dir / "b").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(YAML::LoadFile((dir / "b/config.yaml").string())["run"]["name"].as<std::string>(), "a\"b\\_c");
}

}  // namespace

namespace {

// The quickstart as `make run` runs it, shortened: a drone run with every reward term.
// Eq. (1)'s discount and the TD target's γ are one number: the discounted_return column
// follows agent.params.gamma, and a config that sets the two apart gets one line.
TEST(PendulumRun, TheDiscountIsTheAgentsGamma) {
  const fs::path dir = vn::test::test_dir() / "discount";
  const std::string run = "run " VN_SOURCE_DIR
                          "/configs/pendulum_td3.yaml --set run.episodes=1 --set run.eval_episodes=0 "
                          "--set agent.params.gamma=0.9 --out " +
                          dir.string();
  const auto followed = run_vnhost(run);
  ASSERT_EQ(followed.exit_code, 0) << followed.err;
  EXPECT_DOUBLE_EQ(YAML::LoadFile((dir / "config.yaml").string())["run"]["discount"].as<double>(), 0.9);
  // Rewards lie in [−16.3, 0], so Σ 0.9^t r_t is at least 1/(1 − 0.9) = 10 worst rewards;
  // at the default 0.99 the swinging pendulum's first episode is far below that.
  const auto row = split(lines_of(read_file(dir / "episodes.csv"))[1], ',');
  EXPECT_GE(std::stod(row[3]), 10 * kWorstStepReward);

  const auto apart = run_vnhost(run + "_apart --set run.discount=0.95");
  EXPECT_NE(apart.exit_code, 0);
  EXPECT_EQ(lines_of(apart.err).size(), 1u) << apart.err;
  EXPECT_NE(apart.err.find("run.discount 0.95 and agent.params.gamma 0.9 disagree"), std::string::npos) << apart.err;
  EXPECT_FALSE(fs::exists(dir.string() + "_apart"));
}

// Evaluation during training (run.eval_every) leaves training as it was: the same
// episodes, row for row; its rows come every N episodes, the last equals the final
// evaluation (same policy, same seeds), and summary.json keeps the best and the last.
TEST(PendulumRun, EvaluationDuringTrainingLeavesTrainingAsItWas) {
  const fs::path dir = vn::test::test_dir() / "eval_every";
  const std::string run = "run " VN_SOURCE_DIR
                          "/configs/pendulum_td3.yaml --set run.total_steps=0 "
                          "--set run.episodes=6 --set run.learn_start=200 --set run.eval_episodes=2 --out ";
  ASSERT_EQ(run_vnhost(run + (dir / "plain").string()).exit_code, 0);
  const auto evaluated = run_vnhost(run + (dir / "evaluated").string() + " --set run.eval_every=2");
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
  const auto plain_rows = lines_of(read_file(dir / "plain/episodes.csv"));
  ASSERT_EQ(plain_rows.size(), 7u);
  EXPECT_EQ(read_file(dir / "plain/learn.csv"), read_file(dir / "evaluated/learn.csv"));
  for (std::size_t i = 1; i < plain_rows.size(); ++i) {
    const auto a = split(plain_rows[i], ','), b = split(lines_of(read_file(dir / "evaluated/episodes.csv"))[i], ',');
    EXPECT_EQ(a[2], b[2]) << "episode " << i << "'s return";
  }
  const auto evals = lines_of(read_file(dir / "evaluated/eval_during_training.csv"));
  ASSERT_EQ(evals.size(), 4u);
  EXPECT_EQ(evals[0], "step,episode,return_mean,return_std,success_rate,collision_rate,out_of_bounds_rate,world_seed");
  EXPECT_EQ(evals[1].rfind("400,2,", 0), 0u) << evals[1];  // 200 steps an episode
  EXPECT_EQ(evals[3].rfind("1200,6,", 0), 0u) << evals[3];
  const YAML::Node summary = YAML::LoadFile((dir / "evaluated/summary.json").string());
  EXPECT_NEAR(std::stod(split(evals[3], ',')[2]), summary["eval_return_mean"].as<double>(), 1e-3);
  EXPECT_EQ(summary["evals_during_training"].as<int>(), 3);
  double best = -1e9;
  int best_episode = 0;
  for (std::size_t i = 1; i < evals.size(); ++i) {  // pendulum has no success: the best return
    const double r = std::stod(split(evals[i], ',')[2]);
    if (r > best) best = r, best_episode = std::stoi(split(evals[i], ',')[1]);
  }
  EXPECT_EQ(summary["best_eval_episode"].as<int>(), best_episode);
  EXPECT_NEAR(summary["best_eval_return_mean"].as<double>(), best, 1e-3);
  EXPECT_FALSE(fs::exists(dir / "plain/eval_during_training.csv"));
  const auto plot =
      run_vnhost("plot " + (dir / "evaluated").string() + " --metric eval_return -o " + (dir / "eval.png").string());
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_GT(fs::file_size(dir / "eval.png"), 5000u);
  EXPECT_NE(run_vnhost("plot " + (dir / "plain").string() + " --metric eval_success")
                .err.find("has no eval_during_training.csv"),
            std::string::npos);
  // Any column of learn.csv, episodes.csv or eval_during_training.csv plots, into a folder
  // the plot makes (critic_loss was refused, and a missing plots/ failed the write).
  for (const std::string metric : {"critic_loss", "actor_loss", "epsilon", "eval_return_std", "eval_collision_rate"}) {
    const fs::path png = dir / "plots" / metric / "curve.png";
    const auto plotted =
        run_vnhost("plot " + (dir / "evaluated").string() + " --metric " + metric + " -o " + png.string());
    EXPECT_EQ(plotted.exit_code, 0) << metric << ": " << plotted.err;
    EXPECT_GT(fs::exists(png) ? fs::file_size(png) : 0, 5000u) << metric;
  }
  const auto unknown = run_vnhost("plot " + (dir / "evaluated").string() + " --metric critic_los");
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(
      unknown.err.find("--metric critic_los: " + (dir / "evaluated").string() + " has no such column; choose one of"),
      std::string::npos)
      << unknown.err;
  EXPECT_NE(unknown.err.find("critic_loss"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("eval_collision_rate"), std::string::npos) << unknown.err;

  const auto refused =
      run_vnhost(run + (dir / "refused").string() + " --set run.eval_every=2 --set run.eval_episodes=0");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("set run.eval_episodes too"), std::string::npos) << refused.err;
}

// run.keep_best: best/checkpoint.bin holds the policy of the best evaluation during training
// (the highest success, then return; pendulum has no success), which vnhost eval flies back
// to that row's return over the same seeds; training is as it was without it.
TEST(PendulumRun, KeepBestKeepsThePolicyOfTheBestEvaluation) {
  const fs::path dir = vn::test::test_dir() / "keep_best";
  const std::string run = "run " VN_SOURCE_DIR
                          "/configs/pendulum_td3.yaml --set run.total_steps=0 --set run.episodes=6 "
                          "--set run.learn_start=200 --set run.eval_episodes=2 --set run.eval_every=1 --out ";
  ASSERT_EQ(run_vnhost(run + (dir / "plain").string()).exit_code, 0);
  const auto kept = run_vnhost(run + (dir / "kept").string() + " --set run.keep_best=true");
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  EXPECT_EQ(read_file(dir / "plain/learn.csv"), read_file(dir / "kept/learn.csv"));
  EXPECT_FALSE(fs::exists(dir / "plain/best"));
  const auto evals = lines_of(read_file(dir / "kept/eval_during_training.csv"));
  ASSERT_EQ(evals.size(), 7u);
  double best = -1e9, last = 0;
  int best_episode = 0;
  for (std::size_t i = 1; i < evals.size(); ++i) {
    last = std::stod(split(evals[i], ',')[2]);
    if (last > best) best = last, best_episode = std::stoi(split(evals[i], ',')[1]);
  }
  const auto flown = run_vnhost("eval " + (dir / "kept").string() + " --checkpoint " + (dir / "kept/best").string() +
                                " --episodes 2 --out " + (dir / "flown").string());
  ASSERT_EQ(flown.exit_code, 0) << flown.err;
  const YAML::Node json = YAML::LoadFile((dir / "flown/eval.json").string());
  EXPECT_EQ(json["trained_episodes"].as<int>(), best_episode);
  EXPECT_NEAR(json["return_mean"].as<double>(), best, 1e-3);
  // The best is not the last here: the file is the best's, not the run's end.
  EXPECT_GT(std::abs(best - last), 1.0) << "best " << best << " at " << best_episode << ", last " << last;
  EXPECT_NE(kept.out.find("the best so far: its policy in best/"), std::string::npos) << kept.out;

  const auto refused = run_vnhost(run + (dir / "refused").string() + " --set run.eval_every=0 --set run.keep_best=true");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("run.keep_best keeps the best of the evaluations during training, and run.eval_every is 0"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir / "refused"));
}

// docs/config.md's rule for relative paths: what makes up the experiment (base) is read
// from the config's folder, what the run writes (run.output) lands where vnhost runs; and a
// run's config.yaml runs again from anywhere.
TEST(PendulumRun, RelativePathsFollowTheDocumentedRule) {
  const fs::path dir = vn::test::test_dir() / "paths";
  fs::create_directories(dir / "configs");
  fs::create_directories(dir / "elsewhere");
  fs::create_directories(dir / "third");
  std::ofstream(dir / "configs/base.yaml") << "env: {plugin: pendulum}\nagent: {plugin: random}\n"
                                              "buffer: {plugin: er}\nrewards:\n  - {plugin: env_reward}\n";
  std::ofstream(dir / "configs/exp.yaml")
      << "base: base.yaml\nrun: {name: rel, episodes: 1, max_steps: 5, output: out}\n";
  const auto ran = run_vnhost("run ../configs/exp.yaml", "cd " + (dir / "elsewhere").string() + " &&");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_TRUE(fs::exists(dir / "elsewhere/out/rel/summary.json"));
  EXPECT_FALSE(fs::exists(dir / "configs/out"));
  const auto again =
      run_vnhost("run ../elsewhere/out/rel/config.yaml --out again", "cd " + (dir / "third").string() + " &&");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto first = split(lines_of(read_file(dir / "third/again/episodes.csv"))[1], ',');
  const auto second = split(lines_of(read_file(dir / "elsewhere/out/rel/episodes.csv"))[1], ',');
  EXPECT_EQ(first[2], second[2]) << "the same run, the same return";
}

TEST(Quickstart, FliesTheDroneAndWritesEveryOutput) {
  const fs::path dir = vn::test::test_dir() / "run";
  const auto outcome = run_vnhost("run " VN_SOURCE_DIR
                                  "/configs/quickstart.yaml --set run.episodes=12 "
                                  "--set run.learn_start=16 --set agent.params.batch_size=8 --out " +
                                  dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("outputs in " + dir.string()), std::string::npos) << outcome.out;
  const auto rows = lines_of(read_file(dir / "episodes.csv"));
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(
      rows[0],
      "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s,world_seed,r_collision,r_distance,"
      "r_orientation,r_time_step,r_progress");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = split(rows[i], ',');
    const int steps = std::stoi(f[1]);
    EXPECT_GE(steps, 1);
    EXPECT_LE(steps, 10);  // the paper's step limit
    EXPECT_TRUE(f[4] == "0" || f[4] == "1");
    EXPECT_TRUE(f[5] == "0" || f[5] == "1");
    // Eq. (12) with the learnable recipe's weights: 1 each, time_step 0.
    const double sum = std::stod(f[9]) + std::stod(f[10]) + std::stod(f[11]) + std::stod(f[13]);
    EXPECT_NEAR(std::stod(f[2]), sum, 1e-4 * std::max(1.0, std::abs(sum)));
    EXPECT_LT(std::stod(f[12]), 0) << "time_step is still computed and logged at weight 0";
  }
  const auto learn = lines_of(read_file(dir / "learn.csv"));
  ASSERT_EQ(learn.size(), 13u);
  EXPECT_EQ(learn[0].rfind("episode,", 0), 0u);
  const YAML::Node summary = YAML::LoadFile((dir / "summary.json").string());
  EXPECT_GT(summary["learn_calls"].as<int>(), 0);
  EXPECT_EQ(summary["eval_episodes"].as<int>(), 20);
  const double rates = summary["eval_success_rate"].as<double>() + summary["eval_collision_rate"].as<double>() +
                       summary["eval_out_of_bounds_rate"].as<double>();
  EXPECT_LE(rates, 1.0 + 1e-12);  // each episode ends one way at most (or times out)
}

// Learning in the drone world, CI-sized: the whole quickstart (1500 episodes on the
// features, a minute or two) must leave a policy that reaches the destination from jittered
// starts in 90% of the eval flights, at seed 1 and at seed 4 (which reached 50% when the
// quickstart trained 1000 episodes), where the random agent never does.
TEST(Quickstart, TheDroneLearnsToReachTheDestination) {
  for (const int seed : {1, 4}) {
    const fs::path dir = vn::test::test_dir() / ("learned_" + std::to_string(seed));
    const auto learned =
        run_vnhost("run " VN_SOURCE_DIR "/configs/quickstart.yaml --set run.seed=" + std::to_string(seed) + " --out " +
                   dir.string());
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    const YAML::Node summary = YAML::LoadFile((dir / "summary.json").string());
    EXPECT_GE(summary["eval_success_rate"].as<double>(), 0.9) << "seed " << seed;  // 100% each (docs/results.md)
  }

  const fs::path random = vn::test::test_dir() / "random";
  const auto baseline = run_vnhost("run " VN_SOURCE_DIR
                                   "/configs/quickstart.yaml --set agent='{plugin: random}' "
                                   "--set exploration.guide=null --set run.episodes=1 --out " +
                                   random.string());
  ASSERT_EQ(baseline.exit_code, 0) << baseline.err;
  EXPECT_EQ(YAML::LoadFile((random / "summary.json").string())["eval_success_rate"].as<double>(), 0.0);
}

// A run limited by steps reports its progress every tenth of its steps, as one limited by
// episodes does every tenth of its episodes (it printed one line, or none, before).
TEST(PendulumRun, ProgressComesEveryTenthOfTheBudgetEpisodesOrSteps) {
  const fs::path dir = vn::test::test_dir();
  for (const std::string budget : {"--set run.episodes=0 --set run.total_steps=4000", "--set run.episodes=30"}) {
    const auto outcome = run_vnhost("run " VN_SOURCE_DIR "/configs/pendulum.yaml " + budget + " --out " +
                                    (dir / "run").string() + " --overwrite");
    ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
    std::vector<std::string> progress;
    for (const auto& line : lines_of(outcome.out)) {
      if (line.rfind("episode ", 0) == 0 && line.find("steps/s") != std::string::npos) progress.push_back(line);
    }
    ASSERT_EQ(progress.size(), 10u) << outcome.out;
    for (int tenth = 1; tenth <= 10; ++tenth) {
      EXPECT_NE(progress[static_cast<std::size_t>(tenth - 1)].find("(" + std::to_string(10 * tenth) + "%)"),
                std::string::npos)
          << progress[static_cast<std::size_t>(tenth - 1)];
    }
    EXPECT_NE(progress[0].find("ETA"), std::string::npos) << progress[0];
  }
}

}  // namespace
