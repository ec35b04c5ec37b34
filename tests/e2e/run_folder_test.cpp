// The run folder is the one place vnhost writes and deletes: a name never leads it out of
// run.output, it deletes only what it wrote, a full disk is an error and never a finished
// run, two processes never share a folder, and every CSV it writes reads back.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "outputs/run_files.hpp"
#include "run_vnhost.hpp"

extern char** environ;

namespace {
namespace fs = std::filesystem;
using vn::test::lines_of;
using vn::test::read_file;
using vn::test::run_vnhost;

const std::string kConfig =
    "run: {name: folder, episodes: 3, max_steps: 10, eval_episodes: 2}\n"
    "env: {plugin: pendulum}\n"
    "agent: {plugin: random}\n"
    "buffer: {plugin: er}\n"
    "rewards:\n"
    "  - {plugin: env_reward}\n";

fs::path write_config(const fs::path& dir, const std::string& text = kConfig) {
  std::ofstream(dir / "experiment.yaml") << text;
  return dir / "experiment.yaml";
}

// The one line of a refusal, checked for its pieces.
void expect_refusal(const vn::test::Outcome& outcome, const std::vector<std::string>& pieces) {
  EXPECT_NE(outcome.exit_code, 0);
  EXPECT_LT(outcome.exit_code, 128) << "killed by a signal";
  const auto lines = lines_of(outcome.err);
  ASSERT_EQ(lines.size(), 1u) << outcome.err;
  for (const auto& piece : pieces) EXPECT_NE(lines[0].find(piece), std::string::npos) << piece << " in " << lines[0];
}

class RunNames : public ::testing::TestWithParam<std::string> {};

TEST_P(RunNames, ANameThatIsNotOnePlainFolderNameIsRefusedAndNothingIsWritten) {
  // A working folder holding someone's file, and run.output inside it: "--overwrite" with
  // run.name ".." once deleted everything here.
  const fs::path dir = vn::test::test_dir();
  std::ofstream(dir / "precious.txt") << "keep me";
  const fs::path config =
      write_config(dir, "run: {name: '" + GetParam() + "', output: " + (dir / "runs/deep").string() +
                            ", episodes: 2, max_steps: 5}\n" + kConfig.substr(kConfig.find('\n') + 1));
  for (const char* flags : {"", " --overwrite"}) {
    expect_refusal(run_vnhost("run " + config.string() + flags),
                   {"experiment.yaml:1:", "run.name '" + GetParam() + "' must be one plain folder name"});
  }
  EXPECT_EQ(read_file(dir / "precious.txt"), "keep me");
  std::vector<fs::path> written;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) written.push_back(entry.path());
  EXPECT_EQ(written.size(), 2u) << "only experiment.yaml and precious.txt";
}

INSTANTIATE_TEST_SUITE_P(Names, RunNames, ::testing::Values("..", ".", "../../escaped", "a/b/c"),
                         [](const auto& info) { return "case_" + std::to_string(info.index); });

TEST(RunFolder, ASweepNameThatLeavesTheOutputFolderIsRefused) {
  const fs::path dir = vn::test::test_dir();
  write_config(dir);
  std::ofstream(dir / "sweep.yaml") << "name: ../../../x\noutput: " << (dir / "sweeps").string()
                                    << "\nconfig: experiment.yaml\n";
  expect_refusal(run_vnhost("sweep " + (dir / "sweep.yaml").string()),
                 {"sweep.yaml:1:", "name '../../../x' must be one plain folder name"});
  EXPECT_FALSE(fs::exists(dir / "sweeps"));
}

TEST(RunFolder, AFolderThatIsNotARunIsNeitherResumedNorOverwritten) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = write_config(dir);
  const fs::path theirs = dir / "theirs";
  fs::create_directories(theirs);
  std::ofstream(theirs / "config.yaml") << "someone's config\n";
  std::ofstream(theirs / "notes.txt") << "someone's notes\n";
  for (const char* flags : {"--resume", "--overwrite", ""}) {
    expect_refusal(run_vnhost("run " + config.string() + " --out " + theirs.string() + " " + flags),
                   {"holds config.yaml but is not a vnhost run folder", "nothing in it was changed"});
  }
  expect_refusal(run_vnhost("run " + theirs.string() + " --resume"), {"is not a vnhost run folder"});
  EXPECT_EQ(read_file(theirs / "config.yaml"), "someone's config\n");
  EXPECT_EQ(read_file(theirs / "notes.txt"), "someone's notes\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(theirs)) ++files;
  EXPECT_EQ(files, 2u);
}

TEST(RunFolder, OverwriteDeletesOnlyTheFilesTheRunWrote) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = write_config(dir);
  const fs::path out = dir / "run";
  ASSERT_EQ(run_vnhost("run " + config.string() + " --out " + out.string()).exit_code, 0);
  std::ofstream(out / "notes.txt") << "my notes on this run\n";
  const auto again = run_vnhost("run " + config.string() + " --out " + out.string() + " --overwrite --set run.seed=2");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_file(out / "notes.txt"), "my notes on this run\n");
  EXPECT_TRUE(vn::host::run_finished(out));
}

// A run an earlier vnhost wrote has no marker: its episodes.csv, with the header only
// vnhost writes, is taken as its mark, so that it resumes and is replaced as a marked one,
// and an old sweep carries on.
TEST(RunFolder, ARunOfAnEarlierVersionWithoutAMarkerIsAdopted) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = write_config(dir);
  const fs::path out = dir / "run";
  ASSERT_EQ(run_vnhost("run " + config.string() + " --out " + out.string()).exit_code, 0);
  fs::remove(out / ".vnrun");
  std::ofstream(out / "summary.json", std::ios::trunc).close();  // killed before its end
  const auto resumed = run_vnhost("run " + out.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(vn::host::is_run_folder(out));
  EXPECT_TRUE(vn::host::run_finished(out));
  std::ofstream(out / "notes.txt") << "mine\n";
  fs::remove(out / ".vnrun");
  const auto replaced = run_vnhost("run " + config.string() + " --out " + out.string() + " --overwrite");
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_EQ(read_file(out / "notes.txt"), "mine\n");
}

// A full disk, without root: the file the run writes is a link to /dev/full, whose every
// write fails with ENOSPC.
// A full disk, made here by the file size limit (prlimit --fsize): vnhost ignores SIGXFSZ,
// so a write past the limit fails with EFBIG where one past a full disk's end fails with
// ENOSPC, and takes the same path. (Links to /dev/full, which once made the full disk, are
// refused now as every link where a run file belongs is; tests/unit/file_writes_test.cpp
// writes to /dev/full itself.)
TEST(RunFolder, AFullDiskStopsTheRunWithOneLineAndNeverLooksFinished) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = write_config(dir);
  const fs::path out = dir / "run";
  ASSERT_EQ(run_vnhost("run " + config.string() + " --out " + out.string()).exit_code, 0);
  ASSERT_GT(fs::file_size(out / "summary.json"), 1300u);

  // The summary, written last: the run resumes from its final checkpoint to write it.
  fs::remove(out / "summary.json");
  const auto full = run_vnhost("run " + out.string() + " --resume", "prlimit --fsize=1300");
  expect_refusal(full, {"cannot write " + out.string() + "/", ": File too large"});
  EXPECT_FALSE(vn::host::run_finished(out));

  // Not "finished already": --resume writes the summary once there is room.
  const auto resumed = run_vnhost("run " + out.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.out.find("finished already"), std::string::npos) << resumed.out;
  EXPECT_TRUE(vn::host::run_finished(out));

  // The rows of episodes.csv: the first one that does not fit stops the run.
  const fs::path rows = dir / "rows";
  const auto stopped = run_vnhost("run " + config.string() + " --out " + rows.string() + " --set run.episodes=300",
                                  "prlimit --fsize=3000");
  expect_refusal(stopped, {"cannot write " + rows.string() + "/", ": File too large"});
  EXPECT_FALSE(vn::host::run_finished(rows));
  EXPECT_LE(fs::file_size(rows / "episodes.csv"), 3000u);
}

TEST(RunFolder, AnEmptySummaryIsAnUnfinishedRunThatResumes) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = write_config(dir);
  const fs::path out = dir / "run";
  ASSERT_EQ(run_vnhost("run " + config.string() + " --out " + out.string()).exit_code, 0);
  std::ofstream(out / "summary.json", std::ios::trunc).close();
  const auto resumed = run_vnhost("run " + out.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.out.find("finished already"), std::string::npos) << resumed.out;
  EXPECT_NE(read_file(out / "summary.json").find("\"eval_episodes\": 2"), std::string::npos);
}

TEST(RunFolder, ACheckpointThatIsAFolderIsNamedAsSuch) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = write_config(dir);
  const fs::path out = dir / "run";
  ASSERT_EQ(run_vnhost("run " + config.string() + " --out " + out.string()).exit_code, 0);
  fs::remove(out / "summary.json");
  fs::remove(out / "checkpoint.bin");
  fs::create_directories(out / "checkpoint.bin");
  expect_refusal(run_vnhost("run " + out.string() + " --resume"),
                 {(out / "checkpoint.bin").string() + " is a folder, not a checkpoint file"});
}

TEST(RunFolder, ASecondProcessOnALiveRunFolderIsRefusedWithTheFirstOnesPid) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = write_config(dir, "plugin_path: [" VN_FIXTURE_DIR
                                            "]\n"
                                            "run: {episodes: 100000, max_steps: 10, learn_start: 1}\n"
                                            "env: {plugin: pendulum}\n"
                                            "agent: {plugin: slow, params: {learn_ms: 1}}\n"
                                            "buffer: {plugin: er}\n"
                                            "rewards:\n"
                                            "  - {plugin: env_reward}\n");
  const fs::path out = dir / "run";
  std::vector<std::string> args{VNHOST, "run", config.string(), "--out", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid;
  ASSERT_EQ(posix_spawn(&pid, VNHOST, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  const std::string holder = std::to_string(pid);
  bool live = false;
  for (int i = 0; i < 2500 && !live; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    live = fs::exists(out / "episodes.csv") && read_file(out / ".vnrun.lock") == holder + "\n";
  }
  const auto overwrite = run_vnhost("run " + config.string() + " --out " + out.string() + " --overwrite");
  const auto resume = run_vnhost("run " + out.string() + " --resume");
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  ASSERT_TRUE(live) << "the first run never started";
  for (const auto& second : {overwrite, resume}) {
    expect_refusal(second, {"run folder " + out.string() + " is in use by another vnhost (pid " + holder + ")"});
  }
  // The lock went with the process.
  EXPECT_EQ(run_vnhost("run " + config.string() + " --out " + out.string() +
                       " --overwrite --set run.episodes=2 --set agent.params.learn_ms=0")
                .exit_code,
            0);
}

TEST(RunFolder, EveryCsvOfARunReadsBackWithItsReader) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = write_config(dir);
  const fs::path out = dir / "run";
  ASSERT_EQ(run_vnhost("run " + config.string() + " --out " + out.string() +
                       " --set 'rewards=[{plugin: env_reward, name: swing_up_2}, {plugin: env_reward, name: again}]'")
                .exit_code,
            0);
  EXPECT_EQ(
      lines_of(read_file(out / "episodes.csv"))[0],
      "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s,world_seed,r_swing_up_2,r_again");
  const auto train = vn::host::read_episodes(out / "episodes.csv");
  ASSERT_EQ(train.size(), 3u);
  EXPECT_EQ(train[2].episode, 3);
  EXPECT_EQ(train[2].terms.size(), 2u);
  const auto eval = vn::host::read_episodes(out / "eval.csv");
  ASSERT_EQ(eval.size(), 2u);
  EXPECT_EQ(eval[1].terms.size(), 2u);
}

// A link planted where a run file belongs, to a file of the user's outside the folder: the
// run, starting over or resumed, is refused in one line before it writes anything, and the
// user's file keeps its text (a planted .vnrun.lock once received vnhost's pid).
class LinkedRunFiles : public ::testing::TestWithParam<std::string> {};

TEST_P(LinkedRunFiles, ALinkWhereARunFileBelongsIsRefusedAndItsTargetKeepsItsText) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = write_config(dir);
  const fs::path out = dir / "run";
  ASSERT_EQ(run_vnhost("run " + config.string() + " --out " + out.string()).exit_code, 0);
  fs::remove(out / "summary.json");  // unfinished, so that --resume goes on to write
  const fs::path precious = dir / "precious.txt";
  std::ofstream(precious) << "keep me";
  const fs::path planted = out / GetParam();
  for (const char* flag : {" --overwrite", " --resume"}) {
    fs::remove(planted);
    fs::create_symlink(precious, planted);
    expect_refusal(run_vnhost("run " + config.string() + " --out " + out.string() + flag),
                   {planted.string() + " is a symbolic link (to " + precious.string() + ")", "remove the link"});
    EXPECT_EQ(read_file(precious), "keep me") << flag;
    EXPECT_TRUE(fs::is_symlink(planted)) << flag;
  }
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

INSTANTIATE_TEST_SUITE_P(Files, LinkedRunFiles,
                         ::testing::Values(".vnrun.lock", ".vnrun", "log.txt", "episodes.csv", "config.yaml",
                                           "checkpoint.bin", "checkpoint.bin.tmp", "summary.json.tmp", "eval.csv"),
                         [](const auto& info) { return "case_" + std::to_string(info.index); });

TEST(RunFolder, NoRunFileIsWrittenThroughALinkEvenWhenOneAppearsAfterTheChecks) {
  // What the checks at the start cannot see, the writes themselves refuse: a link by a
  // temporary file's name is removed, never opened; a link at a line file is not followed.
  const fs::path dir = vn::test::test_dir();
  const fs::path precious = dir / "precious.txt";
  std::ofstream(precious) << "keep me";
  fs::create_symlink(precious, dir / "out.json.tmp");
  vn::host::write_atomically(dir / "out.json", "{}\n");
  EXPECT_EQ(read_file(dir / "out.json"), "{}\n");
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "out.json.tmp")));
  fs::create_symlink(precious, dir / "rows.csv");
  for (bool append : {false, true}) {
    try {
      vn::host::LineFile file(dir / "rows.csv", append);
      ADD_FAILURE() << "a LineFile opened through a link";
    } catch (const vn::Error& e) {
      EXPECT_NE(std::string(e.what()).find("is a symbolic link"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(read_file(precious), "keep me");
}

}  // namespace
