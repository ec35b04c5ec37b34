// Helpers for tests that use the real shipped plugins, loaded as vnhost loads them.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <functional>
#include <memory>
#include <string>
#include <vector>
#include <vn/plugin.hpp>

#include <vn/loader.hpp>

namespace vn::test {

class NullLogger final : public Logger {
 public:
  void log(Level, std::string_view) override {}
};

inline Logger& null_logger() {
  static NullLogger logger;
  return logger;
}

// Keeps what a plugin logs, one "LEVEL message" line each (LEVEL: debug, info, warn).
class RecordingLogger final : public Logger {
 public:
  void log(Level level, std::string_view message) override {
    const char* names[] = {"debug", "info", "warn"};
    lines.push_back(std::string(names[static_cast<int>(level)]) + " " + std::string(message));
  }
  std::vector<std::string> lines;
};

// The shipped plugin of `kind` called `name`, built with its defaults overridden by `set`.
template <class Interface>
std::shared_ptr<Interface> make_plugin(const std::string& name, const std::function<void(Params&)>& set = {},
                                       const ObservationSpec& obs = {}, const ActionSpec& action = {},
                                       std::uint64_t seed = 1, Logger& log = null_logger()) {
  const auto finder = PluginFinder::standard({VN_FIXTURE_DIR});
  const LoadedPlugin& plugin = finder.find(kind_of_interface<Interface>(), name);
  Params params = plugin.schema.defaults();
  if (set) set(params);
  return create<Interface>(plugin, params, Context{log, seed, obs, action});
}

// The message of the vn::Error `f` throws, or "(no error)".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Removes the folders a test made with fresh_dir() when it passed; a failed test keeps
// them to look into.
class RemoveFoldersOfPassedTests : public ::testing::EmptyTestEventListener {
 public:
  static RemoveFoldersOfPassedTests& instance() {
    static RemoveFoldersOfPassedTests* listener = [] {
      auto* l = new RemoveFoldersOfPassedTests;
      ::testing::UnitTest::GetInstance()->listeners().Append(l);  // gtest owns it
      return l;
    }();
    return *listener;
  }
  void OnTestEnd(const ::testing::TestInfo& info) override {
    if (info.result()->Passed()) {
      for (const auto& dir : folders) std::filesystem::remove_all(dir);
    }
    folders.clear();
  }
  std::vector<std::filesystem::path> folders;
};

// A file's bytes as they are on disk ("" when it cannot be read).
inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// An empty temporary folder named after the running test and `name`.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : test) c = c == '/' ? '_' : c;
  const auto dir =
      std::filesystem::temp_directory_path() / ("vn_test_" + std::to_string(::getpid()) + "_" + name + "_" + test);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RemoveFoldersOfPassedTests::instance().folders.push_back(dir);
  return dir;
}

}  // namespace vn::test
