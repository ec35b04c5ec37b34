#include "run_vnhost.hpp"

#include "plugin_test_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace vn::test {
namespace fs = std::filesystem;

fs::path test_dir() { return fresh_dir("e2e"); }

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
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
