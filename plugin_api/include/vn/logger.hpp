// vn::Logger: how a plugin writes to the run's log (console and log.txt).
// A small interface rather than a logging library's type, so a plugin's ABI does not
// depend on which logging library, or which version of it, the host uses.
#pragma once

#include <string_view>

namespace vn {

class Logger {
 public:
  enum class Level { debug, info, warn };
  virtual ~Logger() = default;
  virtual void log(Level level, std::string_view message) = 0;

  void debug(std::string_view message) { log(Level::debug, message); }
  void info(std::string_view message) { log(Level::info, message); }
  void warn(std::string_view message) { log(Level::warn, message); }
};

}  // namespace vn
