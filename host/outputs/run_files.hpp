// The files of a run folder: config.yaml, episodes.csv (and eval.csv), summary.json, and
// the folder itself: its marker and its lock. log.txt is written by the logger (console.hpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "files/file_writes.hpp"
#include "train/run_observer.hpp"
#include "train/trainer.hpp"

namespace vn::host {

// A folder that vnhost made for a run holds a marker, .vnrun, that names the files the run
// wrote there. Only those files are ever deleted, and only such a folder is resumed, so a
// mistyped --out never costs anyone their files.
bool is_run_folder(const std::filesystem::path& folder);

// Throws when `folder` holds a file a run writes (config.yaml, episodes.csv, ...) but no
// marker: those files are someone else's, and the run must not mix with or delete them.
void refuse_foreign_folder(const std::filesystem::path& folder);

// Makes the run folder and its marker. An existing run is an error unless `overwrite`, so
// an earlier run's results are never replaced by accident; with it, the files its marker
// names are removed, and anything else in the folder is left.
void make_run_folder(const std::filesystem::path& folder, bool overwrite);

// Adds `name` to the files the marker names: a file known only when it is written (a video).
void add_run_file(const std::filesystem::path& folder, const std::string& name);

// An exclusive lock on a run folder (flock on its .vnrun.lock) for as long as it lives, so
// that two vnhost processes never write one run. The second one is refused with the pid of
// the first. The lock goes with the process, however it ends.
class RunFolderLock {
 public:
  explicit RunFolderLock(const std::filesystem::path& folder);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_;
};

// True once the run wrote its summary.json, which it writes last and whole; a missing or
// empty summary is an unfinished run, to be resumed.
bool run_finished(const std::filesystem::path& folder);

// config.yaml: the resolved config, under a comment saying what it is and, from
// `provenance` ("# ..." lines), what made it.
void write_config(const std::filesystem::path& file, const YAML::Node& resolved, const std::string& provenance);

// episodes.csv (and eval.csv): a row per episode, flushed as it is written, so a killed
// run keeps its rows. The header is a contract:
//   episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s,world_seed,r_<term>...
// world_seed is empty where the run flies the env's own world (no run.train_worlds).
class EpisodeCsv final : public RunObserver {
 public:
  // append: continue a file that holds a header already (a resumed run).
  EpisodeCsv(const std::filesystem::path& file, const std::vector<std::string>& term_names, bool append = false);
  void on_episode(const EpisodeResult& episode) override;
  void sync() override { file_.sync(); }

 private:
  LineFile file_;
};

// Cuts a CSV file down to its header and first `rows` rows (a resumed run redoes the rest).
// An episodes.csv or eval_during_training.csv of an earlier vnhost, without world_seed,
// gets the column (empty: the env's own world), so that the rows a resumed run appends
// match its header.
void add_world_seed_column(const std::filesystem::path& file);

void keep_first_rows(const std::filesystem::path& file, std::size_t rows);

// An episodes.csv or eval_during_training.csv of an earlier vnhost, without world_seed,
// gets the column (empty: the env's own world), so that the rows a resumed run appends
// match its header. Files that have it are left as they are.
void add_world_seed_column(const std::filesystem::path& file);

// learn.csv: per training episode, the mean of each statistic the agent's learn() reports
// (critic_loss, ...): empty where it did not learn in that episode, `nan` or `inf` where it
// did and a statistic was not finite. Header: episode,step,<stat names>, where step is the
// training steps taken by the end of the episode, for plots against steps.
class LearnCsv final : public RunObserver {
 public:
  LearnCsv(const std::filesystem::path& file, const std::vector<std::string>& stat_names, bool append);
  void on_episode(const EpisodeResult& episode) override;
  void sync() override { file_.sync(); }

 private:
  LineFile file_;
};

// One evaluation during training (run.eval_every): run.eval_episodes deterministic episodes
// after training episode `episode`, `step` training steps in.
struct EvalPoint {
  std::int64_t step = 0, episode = 0;
  double return_mean = 0, return_std = 0;
  double success_rate = 0, collision_rate = 0, out_of_bounds_rate = 0;
  std::string world_seed;  // the worlds its episodes flew, "first-last" (run.eval_worlds); empty: the env's own
};

// The order of evaluations, one for summary.json's best_eval_* and run.keep_best's best/:
// the higher success first, then the higher return. True where `a` ranks below `b`.
inline bool ranks_below(const EvalPoint& a, const EvalPoint& b) {
  return std::tie(a.success_rate, a.return_mean) < std::tie(b.success_rate, b.return_mean);
}

// eval_during_training.csv: a row per evaluation during training. The header:
//   step,episode,return_mean,return_std,success_rate,collision_rate,out_of_bounds_rate,world_seed
class EvalDuringTrainingCsv {
 public:
  EvalDuringTrainingCsv(const std::filesystem::path& file, bool append);
  void write(const EvalPoint& point);
  void sync() { file_.sync(); }

 private:
  LineFile file_;
};

// Its rows; throws on a file that is not one.
std::vector<EvalPoint> read_evals_during_training(const std::filesystem::path& file);

// The rows of an episodes.csv (or eval.csv) written by EpisodeCsv; throws on a file that
// is not one.
std::vector<EpisodeResult> read_episodes(const std::filesystem::path& file);

}  // namespace vn::host
