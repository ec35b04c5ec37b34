// Runs the vnhost executable as a user would, and captures what it printed.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "plugin_test_support.hpp"  // read_file

namespace vn::test {

struct Outcome {
  int exit_code;
  std::string out;
  std::string err;
};

// `args` are passed through the shell as they are (quote them yourself); `env` is
// prefixed, e.g. "VN_PLUGIN_PATH=/x".
Outcome run_vnhost(const std::string& args, const std::string& env = "");

// The same for another program of the project (VN_CONFORM, ...).
Outcome run_program(const std::string& program, const std::string& args, const std::string& env = "");

// Starts `args` (args[0] a path, or a name on PATH) with its stdout into `printed`
// (/dev/null when empty), polls `ready` every 2 ms, at most `polls` times, then sends it
// `signal` (with `again`, a second time once the program's handler has taken the first: a
// handler installed with SA_RESETHAND, as vnhost's) and waits for it to end.
struct Stopped {
  bool was_ready;  // ready() came true before the polls ran out
  int status;      // as waitpid gives it; -1: the program did not start
};
Stopped stop_when(std::vector<std::string> args, const std::filesystem::path& printed,
                  const std::function<bool()>& ready, int signal, int polls = 4000, bool again = false);

std::vector<std::string> lines_of(const std::string& text);
std::vector<std::string> split(const std::string& line, char separator);

// A temporary folder named after the running test, made empty.
std::filesystem::path test_dir();

}  // namespace vn::test
