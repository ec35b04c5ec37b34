// vnhost sweep and report as a user runs them: parallel runs into their own folders, a
// restarted sweep skips what finished, and the same sweep over MPI ranks reports the same.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "run_vnhost.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::lines_of;
using vn::test::read_file;
using vn::test::run_vnhost;
using vn::test::split;
extern "C" char** environ;

// 2 variants × 2 seeds of a small pendulum run.
void write_sweep(const fs::path& dir, const std::string& output) {
  std::ofstream(dir / "experiment.yaml")
      << "run: {episodes: 12, max_steps: 50, learn_start: 100000, eval_episodes: 2}\n"
         "env: {plugin: pendulum}\n"
         "agent: {plugin: random}\n"
         "buffer: {plugin: er, params: {capacity: 1000}}\n"
         "rewards:\n"
         "  - {plugin: env_reward}\n";
  std::ofstream(dir / "sweep.yaml") << "name: small\noutput: " << output
                                    << "\nconfig: experiment.yaml\nseeds: [1, 2]\n"
                                       "grid: {exploration.noise_sigma: [0.0, 0.3]}\n"
                                       "compare: {exploration.noise_sigma: [0.3, 0.0]}\n"
                                       "report: {last_episodes: 5, smooth: 3}\n";
}

// The return column of a run's episodes.csv.
std::vector<std::string> returns_of(const fs::path& run) {
  std::vector<std::string> returns;
  for (const auto& line : lines_of(read_file(run / "episodes.csv"))) returns.push_back(split(line, ',')[2]);
  return returns;
}

// summary.csv without its wall-time column, the one that differs from run to run.
std::vector<std::string> summary_without_time(const fs::path& csv) {
  std::vector<std::string> rows;
  for (const auto& line : lines_of(read_file(csv))) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

TEST(Sweep, RunsInParallelIntoTheirOwnFoldersAndReports) {
  const fs::path dir = vn::test::test_dir();
  write_sweep(dir, (dir / "out").string());
  const auto first = run_vnhost("sweep " + (dir / "sweep.yaml").string() + " --jobs 2");
  ASSERT_EQ(first.exit_code, 0) << first.err << first.out;
  EXPECT_NE(first.out.find("2 variant(s) × 2 seed(s) = 4 runs, 0 finished already; 2 at a time"), std::string::npos)
      << first.out;
  const fs::path sweep = dir / "out/small";
  // The closing line names every file the report wrote, the comparisons and their figure too.
  EXPECT_NE(first.out.find("report in " + sweep.string() +
                           "/: comparisons.csv summary.csv summary.md compare_exploration.noise_sigma_return.png "),
            std::string::npos)
      << first.out;
  EXPECT_NE(first.out.find(" learning_curves.png"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("sweep: 1/4 runs done, ETA "), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("sweep: 4/4 runs done\n"), std::string::npos) << first.out;
  for (const char* variant : {"exploration.noise_sigma=0.0", "exploration.noise_sigma=0.3"}) {
    for (const char* seed : {"seed_1", "seed_2"}) {
      const fs::path run = sweep / variant / seed;
      ASSERT_TRUE(fs::exists(run / "summary.json")) << run;
      EXPECT_EQ(lines_of(read_file(run / "episodes.csv")).size(), 13u) << run;
    }
  }
  // Seeds differ, so their runs do.
  EXPECT_NE(returns_of(sweep / "exploration.noise_sigma=0.0/seed_1"),
            returns_of(sweep / "exploration.noise_sigma=0.0/seed_2"));

  const auto summary = lines_of(read_file(sweep / "summary.csv"));
  ASSERT_EQ(summary.size(), 3u);
  EXPECT_EQ(
      summary[0],
      "variant,seeds,unfinished,final_discounted_return_mean,final_discounted_return_std,final_discounted_return_ci95,"
      "success_rate,success_rate_ci95,collision_rate,eval_success_rate,eval_success_rate_ci95,"
      "episodes_to_50pct_success,episodes_to_50pct_success_ci95,reached_50pct_success,eval_return_mean,"
      "eval_return_ci95,wall_time_s");
  EXPECT_EQ(summary[1].rfind("\"exploration.noise_sigma=0.0\",2,0,", 0), 0u) << summary[1];
  // Pendulum publishes no success or collisions: those cells are empty, not 0, and the
  // eval return, which every run has, is there.
  const auto cells = split(summary[1].substr(summary[1].find("\",") + 2), ',');
  ASSERT_EQ(cells.size(), 16u) << summary[1];
  for (std::size_t i = 5; i <= 12; ++i) EXPECT_EQ(cells[i], "") << "cell " << i << " of " << summary[1];
  EXPECT_NE(cells[13], "") << summary[1];
  EXPECT_LT(std::stod(cells[13]), 0) << "a pendulum's eval return";
  // The one pair, 0.3 against 0.0, in each of the four figures.
  const auto compared = lines_of(read_file(sweep / "comparisons.csv"));
  ASSERT_EQ(compared.size(), 5u);
  EXPECT_GT(fs::file_size(sweep / "compare_exploration.noise_sigma_return.png"), 5000u);
  EXPECT_EQ(compared[1].rfind("exploration.noise_sigma,0.3,0.0,\"-\",final_discounted_return,", 0), 0u) << compared[1];
  EXPECT_TRUE(fs::exists(sweep / "summary.md"));
  EXPECT_GT(fs::file_size(sweep / "learning_curves.png"), 5000u);

  // Started again: nothing to run, the same report.
  const std::string before = read_file(sweep / "exploration.noise_sigma=0.3/seed_2/episodes.csv");
  const auto again = run_vnhost("sweep " + (dir / "sweep.yaml").string() + " --jobs 2");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("4 finished already"), std::string::npos) << again.out;
  EXPECT_EQ(read_file(sweep / "exploration.noise_sigma=0.3/seed_2/episodes.csv"), before);

  // vnhost report writes the same numbers again on demand.
  const auto expected = summary_without_time(sweep / "summary.csv");
  fs::remove(sweep / "summary.csv");
  ASSERT_EQ(run_vnhost("report " + sweep.string()).exit_code, 0);
  EXPECT_EQ(summary_without_time(sweep / "summary.csv"), expected);

  // Made by: one build per variant, the run's own plugin hashes; a run whose plugin build
  // differs from its variant's other run is warned about.
  const std::string md = read_file(sweep / "summary.md");
  EXPECT_NE(md.find("| variant | seeds | unfinished | discounted return | eval return | wall time (s) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- exploration.noise_sigma=0.0: vnhost " VN_VERSION " (source "), std::string::npos) << md;
  const fs::path changed = sweep / "exploration.noise_sigma=0.3/seed_2/summary.json";
  std::string json = read_file(changed);
  const auto hash = json.find("\"xxh3\": \"") + 9;
  json[hash] = json[hash] == '0' ? '1' : '0';
  std::ofstream(changed) << json;
  const auto warned = run_vnhost("report " + sweep.string());
  ASSERT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.err.find("warning: the runs of variant exploration.noise_sigma=0.3 were made by 2 different builds"),
            std::string::npos)
      << warned.err;
  EXPECT_NE(read_file(sweep / "summary.md").find("**its runs were made by 2 different builds**"), std::string::npos);

  // vnhost plot draws any runs.
  const auto plot = run_vnhost("plot " + (sweep / "exploration.noise_sigma=0.0/seed_1").string() + " " +
                               (sweep / "exploration.noise_sigma=0.3/seed_1").string() + " -o " +
                               (dir / "curves.png").string() + " --metric return");
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_GT(fs::file_size(dir / "curves.png"), 5000u);
  // And against steps, as the report can.
  const auto steps = run_vnhost("plot " + (sweep / "exploration.noise_sigma=0.0/seed_1").string() + " -o " +
                                (dir / "steps.png").string() + " --x steps");
  ASSERT_EQ(steps.exit_code, 0) << steps.err;
  EXPECT_GT(fs::file_size(dir / "steps.png"), 5000u);
  const std::string curves_before = read_file(sweep / "learning_curves.png");
  ASSERT_EQ(run_vnhost("report " + sweep.string() + " --x steps").exit_code, 0);
  EXPECT_NE(read_file(sweep / "learning_curves.png"), curves_before);
  EXPECT_NE(run_vnhost("report " + sweep.string() + " --x step").exit_code, 0);
}

TEST(Sweep, OverMpiRanksReportsWhatALocalSweepReports) {
  const fs::path dir = vn::test::test_dir();
  write_sweep(dir, (dir / "local").string());
  ASSERT_EQ(run_vnhost("sweep " + (dir / "sweep.yaml").string() + " --jobs 2").exit_code, 0);
  std::ofstream(dir / "mpi.yaml") << read_file(dir / "sweep.yaml")
                                         .replace(read_file(dir / "sweep.yaml").find((dir / "local").string()),
                                                  (dir / "local").string().size(), (dir / "mpi").string());

  // Rank 0 deals, ranks 1 and 2 run.
  const std::string command = "mpirun --allow-run-as-root --oversubscribe -n 3 " VNHOST " sweep " +
                              (dir / "mpi.yaml").string() + " > " + (dir / "mpi.out").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_file(dir / "mpi.out");
  // Rank 0 prints the progress, as a local sweep does.
  const std::string printed = read_file(dir / "mpi.out");
  EXPECT_NE(printed.find("sweep: 1/4 runs done, ETA "), std::string::npos) << printed;
  EXPECT_NE(printed.find("sweep: 4/4 runs done\n"), std::string::npos) << printed;
  EXPECT_EQ(summary_without_time(dir / "mpi/small/summary.csv"), summary_without_time(dir / "local/small/summary.csv"));
  for (const char* run : {"exploration.noise_sigma=0.0/seed_1", "exploration.noise_sigma=0.3/seed_2"}) {
    EXPECT_EQ(returns_of(dir / "mpi/small" / run), returns_of(dir / "local/small" / run)) << run;
  }
}

// A sweep of slow runs (six seconds each, an episode every half second) in `dir`.
void write_slow_sweep(const fs::path& dir) {
  write_sweep(dir, (dir / "out").string());
  std::ofstream(dir / "experiment.yaml") << "plugin_path: [" VN_FIXTURE_DIR
                                            "]\n"
                                            "run: {episodes: 12, max_steps: 50, learn_start: 1}\n"
                                            "env: {plugin: pendulum}\n"
                                            "agent: {plugin: slow, params: {learn_ms: 10}}\n"
                                            "buffer: {plugin: er, params: {capacity: 1000}}\n"
                                            "rewards:\n"
                                            "  - {plugin: env_reward}\n";
}

// Starts `args` (its stdout into `printed`), waits until a run under dir/out has written two
// episodes, and sends the process `signal`; returns that run's folder and the exit status.
std::pair<fs::path, int> stop_a_sweep(const fs::path& dir, std::vector<std::string> args, const fs::path& printed,
                                      int signal) {
  auto first_run = [&]() -> fs::path {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir / "out", ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (it->path().filename() == "episodes.csv") return it->path().parent_path();
    }
    return {};
  };
  fs::path run;
  const auto stopped = vn::test::stop_when(
      std::move(args), printed,
      [&] {
        run = first_run();
        return !run.empty() && lines_of(read_file(run / "episodes.csv")).size() >= 3;
      },
      signal, 10000);
  return {run, stopped.status};
}

// SIGTERM to a sweep alone is passed on to its runs: each stops at its checkpoint, no new
// one starts, and the sweep exits 143 saying how to go on; the same command then finishes it.
TEST(Sweep, ASigtermStopsTheRunsAtTheirCheckpointsAndTheSweepGoesOnLater) {
  const fs::path dir = vn::test::test_dir();
  write_slow_sweep(dir);
  const fs::path printed = dir / "sweep.stdout";
  const auto [run, status] = stop_a_sweep(dir, {VNHOST, "sweep", (dir / "sweep.yaml").string(), "--jobs", "1"},
                                          printed, SIGTERM);
  ASSERT_FALSE(run.empty());
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_NE(read_file(printed).find("sweep stopped by SIGTERM: each run stopped at its checkpoint; go on with: vnhost "
                                    "sweep " +
                                    (dir / "sweep.yaml").string()),
            std::string::npos)
      << read_file(printed);
  // The stopped run is not a failed one (it was, in the progress line, once).
  EXPECT_NE(read_file(printed).find("sweep: 0/4 runs done, 1 stopped at its checkpoint\n"), std::string::npos)
      << read_file(printed);
  EXPECT_EQ(read_file(printed).find("failed"), std::string::npos) << read_file(printed);
  EXPECT_TRUE(fs::exists(run / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(run / "summary.json")) << "the run stopped before its end";
  EXPECT_LT(lines_of(read_file(run / "episodes.csv")).size(), 13u);
  EXPECT_NE(read_file(run.string() + ".log").find("stopped by SIGTERM after episode"), std::string::npos);

  const auto again = run_vnhost("sweep " + (dir / "sweep.yaml").string() + " --jobs 2");
  ASSERT_EQ(again.exit_code, 0) << again.err << again.out;
  EXPECT_NE(again.out.find("4 runs, 0 finished already"), std::string::npos) << again.out;
  EXPECT_EQ(lines_of(read_file(run / "episodes.csv")).size(), 13u);
  EXPECT_TRUE(fs::exists(run / "summary.json"));
}

// Over MPI the same: mpirun, stopped, tears its ranks down, and each rank's run, in a
// process group of its own, gets the signal from its rank and writes its checkpoint first.
TEST(Sweep, OverMpiASigtermStopsEachRankAtItsRunsCheckpoint) {
  const fs::path dir = vn::test::test_dir();
  write_slow_sweep(dir);
  const auto [run, status] = stop_a_sweep(
      dir, {"mpirun", "--allow-run-as-root", "--oversubscribe", "-n", "3", VNHOST, "sweep", (dir / "sweep.yaml").string()},
      dir / "mpi.out", SIGTERM);
  ASSERT_FALSE(run.empty()) << read_file(dir / "mpi.out");
  // Each started run says so in its log once its checkpoint is on disk (it may outlive its rank).
  const fs::path other = run.parent_path() / (run.filename() == "seed_1" ? "seed_2" : "seed_1");
  const auto stopped = [](const fs::path& r) {
    return read_file(r.string() + ".log").find("stopped by SIGTERM after episode") != std::string::npos;
  };
  for (int i = 0; i < 1000 && !(stopped(run) && stopped(other)); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (const fs::path& r : {run, other}) {
    EXPECT_TRUE(stopped(r)) << r << ": " << read_file(r.string() + ".log");
    EXPECT_TRUE(fs::exists(r / "checkpoint.bin")) << r;
    EXPECT_FALSE(fs::exists(r / "summary.json")) << r;
  }
  const auto again = run_vnhost("sweep " + (dir / "sweep.yaml").string() + " --jobs 2");
  ASSERT_EQ(again.exit_code, 0) << again.err << again.out;
  EXPECT_EQ(lines_of(read_file(run / "episodes.csv")).size(), 13u);
}

}  // namespace
