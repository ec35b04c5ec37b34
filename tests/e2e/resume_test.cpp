// Checkpoint and resume: a run killed with SIGKILL part way resumes from its last
// checkpoint and ends with the rows an uninterrupted run writes, none lost or repeated.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <set>

#include "run_vnhost.hpp"


namespace {
namespace fs = std::filesystem;
using vn::test::lines_of;
using vn::test::read_file;
using vn::test::run_vnhost;
using vn::test::split;

const std::string kConfig =
    "plugin_path: [" VN_FIXTURE_DIR
    "]\n"
    "run: {name: resume, seed: 3, episodes: 60, max_steps: 20, learn_start: 1, checkpoint_every: 10,"
    " eval_episodes: 2, eval_every: 5, tensorboard: true}\n"
    "env: {plugin: pendulum}\n"
    "agent: {plugin: slow, params: {learn_ms: 0.5}}\n"
    "buffer: {plugin: er, params: {capacity: 5000}}\n"
    "rewards:\n"
    "  - {plugin: env_reward}\n";

// The rows without wall_time_s, the one column that differs between two runs.
std::vector<std::string> rows_without_time(const fs::path& csv) {
  std::vector<std::string> rows;
  for (const auto& line : lines_of(read_file(csv))) {
    auto f = split(line, ',');
    f.erase(f.begin() + 7);
    std::string row;
    for (const auto& x : f) row += x + ",";
    rows.push_back(row);
  }
  return rows;
}

// The events of a TensorBoard event file, each without its wall_time (the first field
// vnhost writes: a key and 8 bytes), the one field that differs between two runs.
std::vector<std::string> events_without_time(const fs::path& file) {
  const std::string bytes = read_file(file);
  std::vector<std::string> events;
  for (std::size_t at = 0; at + 16 <= bytes.size();) {
    std::uint64_t length;
    std::memcpy(&length, bytes.data() + at, 8);
    events.push_back(bytes.substr(at + 12 + 9, length - 9));
    at += 16 + length;
  }
  return events;
}

// Runs `config` into `killed` and kills it with SIGKILL once it has checkpointed (every
// `checkpoint_every` episodes) and written 3 or more rows past the checkpoint.
void kill_past_a_checkpoint(const fs::path& config, const fs::path& killed, std::size_t checkpoint_every) {
  const auto [past_checkpoint, status] = vn::test::stop_when(
      {VNHOST, "run", config.string(), "--out", killed.string()}, "",
      [&] {
        return fs::exists(killed / "checkpoint.bin") &&
               lines_of(read_file(killed / "episodes.csv")).size() % checkpoint_every >= 3;
      },
      SIGKILL);
  ASSERT_TRUE(past_checkpoint) << "the run never got past a checkpoint";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  ASSERT_FALSE(fs::exists(killed / "summary.json"));
}

// Runs `config` into `out`, sends `signal` once `rows` episodes are written (with `again`,
// a second one once the first is handled), and returns the exit status; stdout goes to out.stdout.
int signal_a_run(const fs::path& config, const fs::path& out, int signal, std::size_t rows = 5, bool again = false) {
  fs::create_directories(out.parent_path());
  const auto stopped = vn::test::stop_when(
      {VNHOST, "run", config.string(), "--out", out.string()}, out.string() + ".stdout",
      [&] { return lines_of(read_file(out / "episodes.csv")).size() >= rows + 1; }, signal, 4000, again);
  EXPECT_NE(stopped.status, -1) << "vnhost did not start";
  return stopped.status;
}

// Ctrl-C (a real SIGINT) and SIGTERM: the run ends its episode, writes its checkpoint and
// rows, says how to go on, and exits 130 / 143; resumed, it ends with the rows of a run that
// was never interrupted. A second Ctrl-C ends it at once.
TEST(Resume, CtrlCKeepsTheRunAndItsResumeEndsAsAnUninterruptedOne) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = dir / "experiment.yaml";
  std::ofstream(config) << kConfig;
  const auto reference =
      run_vnhost("run " + config.string() + " --set agent.params.learn_ms=0 --out " + (dir / "reference").string());
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  for (const int signal : {SIGINT, SIGTERM}) {
    const fs::path out = dir / ("stopped_" + std::to_string(signal));
    const int status = signal_a_run(config, out, signal);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    const std::string said = read_file(out.string() + ".stdout");
    EXPECT_NE(said.find("go on with: vnhost run " + out.string() + " --resume"), std::string::npos) << said;
    // The checkpoint counts every row written: nothing to cut on resume.
    const std::size_t rows = lines_of(read_file(out / "episodes.csv")).size() - 1;
    EXPECT_NE(said.find("after episode " + std::to_string(rows) + ":"), std::string::npos) << said;
    EXPECT_LT(rows, 60u);
    const auto resumed = run_vnhost("run " + out.string() + " --resume");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_NE(resumed.out.find("resumed after episode " + std::to_string(rows)), std::string::npos) << resumed.out;
    EXPECT_EQ(rows_without_time(out / "episodes.csv"), rows_without_time(dir / "reference/episodes.csv"));
    EXPECT_EQ(rows_without_time(out / "eval.csv"), rows_without_time(dir / "reference/eval.csv"));
    EXPECT_EQ(read_file(out / "learn.csv"), read_file(dir / "reference/learn.csv"));
  }
  // Episodes of 1 s (50 ms a step), so that the second Ctrl-C comes within the first's.
  const fs::path slow = dir / "slow.yaml";
  std::string text = kConfig;
  text.replace(text.find("learn_ms: 0.5"), 13, "learn_ms: 50.");
  std::ofstream(slow) << text;
  const int twice = signal_a_run(slow, dir / "twice", SIGINT, 1, true);
  ASSERT_TRUE(WIFSIGNALED(twice)) << "a second Ctrl-C must end the run at once; it exited " << WEXITSTATUS(twice);
  EXPECT_EQ(WTERMSIG(twice), SIGINT);
}

TEST(Resume, AKilledRunResumesToTheRowsOfAnUninterruptedOne) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = dir / "experiment.yaml";
  std::ofstream(config) << kConfig;
  const fs::path killed = dir / "killed";
  kill_past_a_checkpoint(config, killed, 10);
  if (HasFatalFailure()) return;
  const std::string log_before = read_file(killed / "log.txt");
  ASSERT_NE(log_before.find("run resume:"), std::string::npos) << log_before;

  const auto resumed = run_vnhost("run " + killed.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resumed after episode"), std::string::npos) << resumed.out;
  // log.txt goes on: the killed process's lines, then the resumed one's.
  const std::string log_after = read_file(killed / "log.txt");
  EXPECT_EQ(log_after.rfind(log_before, 0), 0u) << log_after;
  EXPECT_NE(log_after.find("resumed after episode", log_before.size()), std::string::npos) << log_after;

  const auto reference =
      run_vnhost("run " + config.string() + " --set agent.params.learn_ms=0 --out " + (dir / "reference").string());
  ASSERT_EQ(reference.exit_code, 0) << reference.err;

  const auto rows = rows_without_time(killed / "episodes.csv");
  ASSERT_EQ(rows.size(), 61u);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(std::stoi(split(rows[i], ',')[0]), static_cast<int>(i));
  EXPECT_EQ(rows, rows_without_time(dir / "reference/episodes.csv"));
  EXPECT_EQ(rows_without_time(killed / "eval.csv"), rows_without_time(dir / "reference/eval.csv"));
  // The evaluations during training after the checkpoint are redone, not doubled.
  const auto evals = lines_of(read_file(killed / "eval_during_training.csv"));
  ASSERT_EQ(evals.size(), 13u);  // the header and episodes 5, 10, ..., 60
  EXPECT_EQ(split(evals[12], ',')[1], "60");
  EXPECT_EQ(read_file(killed / "eval_during_training.csv"), read_file(dir / "reference/eval_during_training.csv"));
  const auto learn_rows = lines_of(read_file(killed / "learn.csv"));
  ASSERT_EQ(learn_rows.size(), 61u);
  EXPECT_EQ(learn_rows[0], "episode,step,sampled_reward");
  EXPECT_EQ(learn_rows[60].rfind("60,1200,", 0), 0u) << learn_rows[60];  // 20 steps an episode
  EXPECT_EQ(read_file(killed / "learn.csv"), read_file(dir / "reference/learn.csv"));
  const YAML::Node a = YAML::LoadFile((killed / "summary.json").string());
  const YAML::Node b = YAML::LoadFile((dir / "reference/summary.json").string());
  EXPECT_EQ(a["learn_calls"].as<int>(), b["learn_calls"].as<int>());
  EXPECT_EQ(a["learn_calls"].as<int>(), 60 * 20);
  // The event file too: the killed run's events past the checkpoint went, and were written again.
  const auto events = events_without_time(killed / "events.out.tfevents.vnhost");
  EXPECT_EQ(events.size(), 1u + 60 + 12 + 1);  // the version, the episodes, the evaluations, the last one
  EXPECT_EQ(events, events_without_time(dir / "reference/events.out.tfevents.vnhost"));

  // A finished run is left alone.
  const std::string before = read_file(killed / "episodes.csv");
  const auto again = run_vnhost("run " + killed.string() + " --resume");
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("finished already"), std::string::npos) << again.out;
  EXPECT_EQ(read_file(killed / "episodes.csv"), before);
}

// A world per episode (run.train_worlds): the resumed run flies the worlds the uninterrupted
// one flies, episode for episode, and so ends with its rows; evaluation flies the held-out
// worlds in turn.
TEST(Resume, AKilledRunOnAWorldPerEpisodeResumesToTheRowsOfAnUninterruptedOne) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = dir / "worlds.yaml";
  std::ofstream(config) << "plugin_path: [" VN_FIXTURE_DIR
                           "]\n"
                           "run: {name: worlds, seed: 3, episodes: 40, max_steps: 10, learn_start: 1,"
                           " checkpoint_every: 10, eval_episodes: 3, eval_every: 20, trajectories: 5,"
                           " train_worlds: [1, 1000], eval_worlds: [5001, 5010]}\n"
                           "env: {plugin: neighborhood, params: {images: false, start_jitter: 5}}\n"
                           "agent: {plugin: slow, params: {learn_ms: 3}}\n"
                           "buffer: {plugin: er, params: {capacity: 5000}}\n"
                           "rewards: [{plugin: collision}, {plugin: distance}]\n";
  const fs::path killed = dir / "killed";
  kill_past_a_checkpoint(config, killed, 10);
  if (HasFatalFailure()) return;
  const auto resumed = run_vnhost("run " + killed.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto reference =
      run_vnhost("run " + config.string() + " --set agent.params.learn_ms=0 --out " + (dir / "reference").string());
  ASSERT_EQ(reference.exit_code, 0) << reference.err;

  const auto rows = rows_without_time(killed / "episodes.csv");
  ASSERT_EQ(rows.size(), 41u);
  EXPECT_EQ(rows, rows_without_time(dir / "reference/episodes.csv"));
  EXPECT_EQ(rows_without_time(killed / "eval.csv"), rows_without_time(dir / "reference/eval.csv"));
  EXPECT_EQ(read_file(killed / "eval_during_training.csv"), read_file(dir / "reference/eval_during_training.csv"));
  EXPECT_EQ(read_file(killed / "trajectories.csv"), read_file(dir / "reference/trajectories.csv"));
  // world_seed, the 9th column (the 8th once wall_time_s is cut): a training world each,
  // from the training range, not all one; the held-out worlds in turn at evaluation.
  std::set<std::uint64_t> worlds;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::uint64_t w = std::stoull(split(rows[i], ',')[7]);
    EXPECT_TRUE(w >= 1 && w <= 1000) << rows[i];
    worlds.insert(w);
  }
  EXPECT_GE(worlds.size(), 35u);
  const auto evals = lines_of(read_file(killed / "eval.csv"));
  ASSERT_EQ(evals.size(), 4u);
  for (std::size_t i = 1; i < evals.size(); ++i) EXPECT_EQ(split(evals[i], ',')[8], std::to_string(5000 + i));
  EXPECT_EQ(split(lines_of(read_file(killed / "eval_during_training.csv"))[1], ',').back(), "5001-5003");
}

TEST(Resume, ADamagedCheckpointIsAClearError) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = dir / "experiment.yaml";
  std::ofstream(config) << kConfig;
  ASSERT_EQ(run_vnhost("run " + config.string() + " --set run.episodes=12 --set agent.params.learn_ms=0 --out " +
                       (dir / "run").string())
                .exit_code,
            0);
  fs::remove(dir / "run/summary.json");
  {
    std::fstream f(dir / "run/checkpoint.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  const auto corrupted = run_vnhost("run " + (dir / "run").string() + " --resume");
  EXPECT_NE(corrupted.exit_code, 0);
  EXPECT_EQ(lines_of(corrupted.err).size(), 1u) << corrupted.err;
  EXPECT_NE(corrupted.err.find("is corrupted (checksum mismatch)"), std::string::npos) << corrupted.err;

  fs::resize_file(dir / "run/checkpoint.bin", 40);
  const auto truncated = run_vnhost("run " + (dir / "run").string() + " --resume");
  EXPECT_NE(truncated.exit_code, 0);
  EXPECT_NE(truncated.err.find("truncated"), std::string::npos) << truncated.err;

  const auto changed = run_vnhost("run " + config.string() +
                                  " --set run.episodes=13 --set agent.params.learn_ms=0 "
                                  "--resume --out " +
                                  (dir / "run").string());
  EXPECT_NE(changed.exit_code, 0);
  EXPECT_NE(changed.err.find("the config differs"), std::string::npos) << changed.err;
}

// A run folder of an earlier vnhost, whose config.yaml lacks a setting added since, resumes:
// its config is resolved again by this vnhost, the new setting taking its default.
TEST(Resume, ARunOfAnEarlierVnhostWithoutANewerSettingResumes) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = dir / "experiment.yaml";
  std::ofstream(config) << kConfig;
  const std::string sets = " --set run.episodes=12 --set agent.params.learn_ms=0 --out " + (dir / "run").string();
  ASSERT_EQ(run_vnhost("run " + config.string() + sets).exit_code, 0);
  fs::remove(dir / "run/summary.json");  // as if killed after its last checkpoint
  std::string saved = read_file(dir / "run/config.yaml");
  const auto line = saved.find("  on_non_finite: error\n");
  ASSERT_NE(line, std::string::npos) << saved;
  std::ofstream(dir / "run/config.yaml") << saved.erase(line, std::string("  on_non_finite: error\n").size());
  // Nor had it the world_seed column, empty in a pendulum run: the 9th cell of
  // episodes.csv, the last of eval_during_training.csv.
  const auto drop_world_seed = [&](const fs::path& csv) {
    std::string text;
    for (auto row : lines_of(read_file(csv))) {
      const auto at = row.find(",world_seed");
      if (at != std::string::npos) row.erase(at, std::string(",world_seed").size());
      const auto empty = row.find(",,");
      if (empty != std::string::npos)
        row.erase(empty, 1);
      else if (!row.empty() && row.back() == ',')
        row.pop_back();
      text += row + "\n";
    }
    std::ofstream(csv) << text;
  };
  drop_world_seed(dir / "run/episodes.csv");
  drop_world_seed(dir / "run/eval_during_training.csv");
  ASSERT_EQ(lines_of(read_file(dir / "run/episodes.csv"))[0].find("world_seed"), std::string::npos);

  const auto resumed = run_vnhost("run " + config.string() + sets + " --resume");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(fs::exists(dir / "run/summary.json"));
  // The column is back, empty, and the rows the resumed run wrote fit the header.
  for (const char* csv : {"run/episodes.csv", "run/eval_during_training.csv"}) {
    const auto rows = lines_of(read_file(dir / csv));
    ASSERT_GE(rows.size(), 3u) << csv;
    EXPECT_NE(rows[0].find("world_seed"), std::string::npos) << csv << ": " << rows[0];
    const std::size_t cells = std::count(rows[0].begin(), rows[0].end(), ',');
    for (const auto& row : rows) EXPECT_EQ(std::count(row.begin(), row.end(), ','), cells) << csv << ": " << row;
  }
  EXPECT_EQ(lines_of(read_file(dir / "run/episodes.csv")).size(), 13u);
  // A setting that differs still refuses.
  fs::remove(dir / "run/summary.json");
  const auto other = run_vnhost("run " + config.string() + sets + " --set run.on_non_finite=warn --resume");
  EXPECT_NE(other.exit_code, 0);
  EXPECT_NE(other.err.find("the config differs"), std::string::npos) << other.err;
}

TEST(Eval, ACheckpointEvaluatesDeterministically) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = dir / "experiment.yaml";
  std::ofstream(config) << kConfig;
  const fs::path run = dir / "run";
  ASSERT_EQ(
      run_vnhost("run " + config.string() + " --set run.episodes=5 --set agent.params.learn_ms=0 --out " + run.string())
          .exit_code,
      0);
  const auto eval = run_vnhost("eval " + run.string() + " --checkpoint " + run.string() + " --episodes 3");
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_NE(eval.out.find("evaluated 3 episodes after 5 trained"), std::string::npos) << eval.out;
  const auto rows = rows_without_time(run / "evaluation/eval.csv");
  ASSERT_EQ(rows.size(), 4u);
  // The run's own evaluation after training started from the same checkpointed agent.
  const auto own = rows_without_time(run / "eval.csv");
  EXPECT_EQ(rows[1], own[1]);
  EXPECT_EQ(rows[2], own[2]);
  const YAML::Node json = YAML::LoadFile((run / "evaluation/eval.json").string());
  EXPECT_EQ(json["episodes"].as<int>(), 3);
  double sum = 0;
  for (int i = 1; i <= 3; ++i) sum += std::stod(split(rows[static_cast<std::size_t>(i)], ',')[2]);
  EXPECT_NEAR(json["return_mean"].as<double>(), sum / 3, 1e-3);

  // A second evaluation does not replace the first without --overwrite (it once did, silently).
  const std::string first = read_file(run / "evaluation/eval.json");
  const auto again = run_vnhost("eval " + run.string() + " --checkpoint " + run.string() + " --episodes 2");
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(
      again.err.find((run / "evaluation").string() + " already holds an evaluation (eval.json): pass --overwrite"),
      std::string::npos)
      << again.err;
  EXPECT_EQ(read_file(run / "evaluation/eval.json"), first);
  const auto replaced =
      run_vnhost("eval " + run.string() + " --checkpoint " + run.string() + " --episodes 2 --overwrite");
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_EQ(YAML::LoadFile((run / "evaluation/eval.json").string())["episodes"].as<int>(), 2);

  const auto missing = run_vnhost("eval " + run.string() + " --checkpoint " + dir.string() + " --episodes 3");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("holds no checkpoint.bin"), std::string::npos) << missing.err;
}

}  // namespace
