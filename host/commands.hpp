// The vnhost subcommands; main.cpp parses the command line and calls one of these.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vn::host {

struct RunOptions {
  std::filesystem::path config;
  std::vector<std::string> sets;           // --set key.path=value, in order
  std::optional<std::filesystem::path> out;  // the run folder; default run.output/run.name
  bool overwrite = false;
};

// vnhost run: train, evaluate, write the run folder, and say where it is.
void run_command(const RunOptions& options);

// vnhost plugins [show NAME]
void plugins_command(const std::vector<std::filesystem::path>& plugin_path);
void plugins_show_command(const std::string& name, const std::vector<std::filesystem::path>& plugin_path);

}  // namespace vn::host
