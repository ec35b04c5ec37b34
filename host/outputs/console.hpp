// What a run tells the person watching it: log lines (console and log.txt, through
// spdlog) and a progress line — updated in place on a terminal, plain periodic lines
// otherwise (CI logs, files).
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <vn/logger.hpp>

#include "train/run_observer.hpp"
#include "train/trainer.hpp"

namespace vn::host {

// The host's logger; also the vn::Logger plugins write to.
class RunLog final : public Logger {
 public:
  RunLog();
  void log(Level level, std::string_view message) override;
  // log.txt, once the run folder exists; `append` for a resumed run, whose log goes on.
  void add_file(const std::filesystem::path& file, bool append);
  spdlog::logger& spd() { return *logger_; }

 private:
  std::shared_ptr<spdlog::logger> logger_;
};

// Progress about every tenth of the run's budget, episodes or steps, whichever ends it
// first (run.episodes, run.total_steps; 0: none), with an ETA from this process's pace.
class Progress final : public RunObserver {
 public:
  Progress(RunLog& log, std::int64_t total_episodes, std::int64_t total_steps);
  void on_episode(const EpisodeResult& episode) override;
  void on_training_end() override;

 private:
  double done(const EpisodeResult& e) const;  // the fraction of the budget spent, in [0, 1]

  RunLog& log_;
  std::int64_t total_episodes_, total_steps_;
  bool terminal_;
  std::deque<double> last_returns_;
  std::chrono::steady_clock::time_point start_, last_print_;
  std::int64_t steps_ = 0;     // taken since it started: a resumed run's speed is this process's
  double done_at_start_ = -1;  // the budget spent before this process's first episode
  int last_tenth_ = 0;
  bool line_open_ = false;
};

}  // namespace vn::host
