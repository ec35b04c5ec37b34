#include "outputs/console.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <unistd.h>

#include <cstdio>
#include <mutex>
#include <numeric>
#include <vn/error.hpp>

#include "outputs/file_writes.hpp"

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

Progress::Progress(RunLog& log, std::int64_t total_episodes)
    : log_(log),
      total_(total_episodes),
      terminal_(isatty(STDOUT_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void Progress::on_episode(const EpisodeResult& e) {
  steps_ += e.steps;
  last_returns_.push_back(e.total_return);
  if (last_returns_.size() > 10) last_returns_.pop_front();
  const auto now = std::chrono::steady_clock::now();
  const bool last = total_ > 0 && e.episode >= total_;
  // A terminal gets a fresh line a few times a second; a log gets one line per tenth
  // of the run (or every 100 episodes when the run stops on steps).
  const std::int64_t every = total_ > 0 ? std::max<std::int64_t>(1, total_ / 10) : 100;
  const bool due =
      terminal_ ? now - last_print_ > std::chrono::milliseconds(200) : e.episode - last_line_episode_ >= every;
  if (!due && !last) return;
  last_print_ = now;
  last_line_episode_ = e.episode;

  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double mean = std::accumulate(last_returns_.begin(), last_returns_.end(), 0.0) / last_returns_.size();
  const double steps_per_s = seconds > 0 ? steps_ / seconds : 0;
  std::string eta = "";
  if (total_ > 0 && e.episode > 0) {
    eta = fmt::format("  ETA {:.0f}s", seconds / e.episode * (total_ - e.episode));
  }
  const std::string of = total_ > 0 ? fmt::format("/{}", total_) : "";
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
