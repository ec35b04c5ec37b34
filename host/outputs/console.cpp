#include "outputs/console.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <vn/error.hpp>

#include "files/file_writes.hpp"

namespace vn::host {
namespace {

// log.txt through LineFile, as every run file is written: checked writes, no link followed,
// and continued (not truncated) by a resumed run.
class LineFileSink final : public spdlog::sinks::base_sink<std::mutex> {
 public:
  LineFileSink(const std::filesystem::path& file, bool append) : file_(file, append) {}

 protected:
  void sink_it_(const spdlog::details::log_msg& message) override {
    spdlog::memory_buf_t line;
    formatter_->format(message, line);
    file_.write({line.data(), line.size()});
  }
  void flush_() override {}  // each write is flushed

 private:
  LineFile file_;
};

}  // namespace

RunLog::RunLog() {
  auto console = std::make_shared<spdlog::sinks::stdout_sink_mt>();
  console->set_pattern("%v");
  logger_ = std::make_shared<spdlog::logger>("vnhost", console);
  logger_->set_level(spdlog::level::info);
}

void RunLog::add_file(const std::filesystem::path& file, bool append) {
  auto sink = std::make_shared<LineFileSink>(file, append);
  sink->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  sink->set_level(spdlog::level::debug);
  logger_->sinks().push_back(sink);
  logger_->set_level(spdlog::level::debug);
  logger_->sinks().front()->set_level(spdlog::level::info);
  logger_->flush_on(spdlog::level::info);
  // spdlog's default prints a failed write and goes on; a run that cannot keep its log
  // (a full disk) stops instead, with spdlog's words: the file and the cause.
  logger_->set_error_handler([](const std::string& message) { throw Error(message); });
}

void RunLog::log(Level level, std::string_view message) {
  switch (level) {
    case Level::debug:
      logger_->debug(message);
      break;
    case Level::info:
      logger_->info(message);
      break;
    case Level::warn:
      logger_->warn(message);
      break;
  }
}

Progress::Progress(RunLog& log, std::int64_t total_episodes, std::int64_t total_steps)
    : log_(log),
      total_episodes_(total_episodes),
      total_steps_(total_steps),
      terminal_(isatty(STDOUT_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

double Progress::done(const EpisodeResult& e) const {
  double f = 0;
  if (total_episodes_ > 0) f = std::max(f, static_cast<double>(e.episode) / static_cast<double>(total_episodes_));
  if (total_steps_ > 0) f = std::max(f, static_cast<double>(e.total_steps) / static_cast<double>(total_steps_));
  return std::min(f, 1.0);
}

void Progress::on_episode(const EpisodeResult& e) {
  if (done_at_start_ < 0) {
    EpisodeResult before = e;
    before.episode -= 1;
    before.total_steps -= e.steps;
    done_at_start_ = done(before);
    last_tenth_ = static_cast<int>(done_at_start_ * 10);
  }
  steps_ += e.steps;
  last_returns_.push_back(e.total_return);
  if (last_returns_.size() > 10) last_returns_.pop_front();
  const auto now = std::chrono::steady_clock::now();
  const double fraction = done(e);
  const bool last = fraction >= 1;
  // A terminal gets a fresh line a few times a second; a log gets one line per tenth of the
  // budget, or every 100 episodes when the run has none.
  const bool budget = total_episodes_ > 0 || total_steps_ > 0;
  const bool due = terminal_ ? now - last_print_ > std::chrono::milliseconds(200)
                   : budget  ? static_cast<int>(fraction * 10) > last_tenth_
                             : e.episode % 100 == 0;
  if (!due && !last) return;
  last_print_ = now;
  last_tenth_ = static_cast<int>(fraction * 10);

  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double mean = std::accumulate(last_returns_.begin(), last_returns_.end(), 0.0) / last_returns_.size();
  const double steps_per_s = seconds > 0 ? steps_ / seconds : 0;
  std::string of, eta;
  if (total_episodes_ > 0) of = fmt::format("/{}", total_episodes_);
  if (total_steps_ > 0) of += fmt::format(", step {}/{}", e.total_steps, total_steps_);
  if (budget) of += fmt::format(" ({:.0f}%)", 100 * fraction);
  if (budget && fraction > done_at_start_ && !last) {
    eta = fmt::format("  ETA {:.0f}s", seconds / (fraction - done_at_start_) * (1 - fraction));
  }
  const std::string line = fmt::format("episode {}{}  {:.0f} steps/s  mean return (last {}) {:.2f}  eps {:.3f}{}",
                                       e.episode, of, steps_per_s, last_returns_.size(), mean, e.epsilon, eta);
  if (terminal_) {
    std::fputs(("\r\033[K" + line).c_str(), stdout);
    std::fflush(stdout);
    line_open_ = true;
  } else {
    log_.info(line);
  }
}

void Progress::on_training_end() {
  if (line_open_) std::fputs("\n", stdout);
  line_open_ = false;
}

}  // namespace vn::host
