// Runs the vnhost executable as a user would, and captures what it printed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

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

std::string read_file(const std::filesystem::path& file);
std::vector<std::string> lines_of(const std::string& text);
std::vector<std::string> split(const std::string& line, char separator);

// A temporary folder named after the running test, made empty.
std::filesystem::path test_dir();

}  // namespace vn::test
