#include "run_vnhost.hpp"

#include "plugin_test_support.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace vn::test {
namespace fs = std::filesystem;

fs::path test_dir() { return fresh_dir("e2e"); }

namespace {

// Whether process `pid` has a handler installed for `signal` (its SigCgt mask in /proc): a
// handler installed with SA_RESETHAND is gone once it has run.
bool catches(pid_t pid, int signal) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (signal - 1)) & 1U;
  }
  return false;  // gone
}

}  // namespace

Stopped stop_when(std::vector<std::string> args, const fs::path& printed, const std::function<bool()>& ready,
                  int signal, int polls, bool again) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out = printed.empty() ? "/dev/null" : printed.string();
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid;
  const bool started = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0;
  posix_spawn_file_actions_destroy(&actions);
  if (!started) return {false, -1};
  bool was_ready = false;
  for (int i = 0; i < polls && !(was_ready = ready()); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, signal);
  if (again) {
    // Two signals sent before the program runs are one pending signal: wait until the first
    // has reached its handler, however long a loaded machine keeps the program off the CPU.
    for (int i = 0; i < polls && catches(pid, signal); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ::kill(pid, signal);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {was_ready, status};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> parts;
  std::stringstream s(line);
  for (std::string part; std::getline(s, part, separator);) parts.push_back(part);
  return parts;
}

Outcome run_vnhost(const std::string& args, const std::string& env) { return run_program(VNHOST, args, env); }

Outcome run_program(const std::string& program, const std::string& args, const std::string& env) {
  static int calls = 0;
  const fs::path dir = fs::temp_directory_path() /
                       ("vn_e2e_capture_" + std::to_string(::getpid()) + "_" + std::to_string(++calls));
  fs::create_directories(dir);
  const std::string command = env + " " + program + " " + args + " >" + (dir / "out").string() + " 2>" +
                              (dir / "err").string() + " </dev/null";
  const int status = std::system(command.c_str());
  Outcome outcome{WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), read_file(dir / "out"),
                  read_file(dir / "err")};
  fs::remove_all(dir);
  return outcome;
}

}  // namespace vn::test
