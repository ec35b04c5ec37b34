// vnhost: reads an experiment config and runs it with the plugins it names.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <vn/plugin.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vnhost: train vision-based drone navigation agents with off-policy deep RL"};
  app.set_version_flag("--version", "vnhost 0.1.0 (plugin API " + std::to_string(VN_PLUGIN_ABI_VERSION) + ")");
  app.require_subcommand(1);

  vn::host::RunOptions run;
  std::string out;
  auto* run_cmd = app.add_subcommand("run", "train an agent as a config says, then evaluate it");
  run_cmd->add_option("config", run.config, "experiment config (YAML)")->required();
  run_cmd->add_option("--set", run.sets, "override a config value: --set agent.params.gamma=0.98 (repeatable)");
  run_cmd->add_option("--out", out, "run folder (default: run.output/run.name)");
  run_cmd->add_flag("--overwrite", run.overwrite, "replace a run folder that already holds a run");

  std::vector<std::filesystem::path> plugin_path;
  auto* plugins_cmd = app.add_subcommand("plugins", "list the plugins found, or show one's parameters");
  plugins_cmd->add_option("--plugin-path", plugin_path, "extra plugin folder, searched first (repeatable)");
  std::string show_name;
  auto* show_cmd = plugins_cmd->add_subcommand("show", "a plugin's parameters: types, defaults, docs");
  show_cmd->add_option("name", show_name, "plugin name, or path to its .so")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << app.version() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "vnhost: error: " << e.what() << " (vnhost --help lists the commands and options)\n";
    return 2;
  }

  try {
    if (*run_cmd) {
      if (!out.empty()) run.out = out;
      vn::host::run_command(run);
    } else if (*show_cmd) {
      vn::host::plugins_show_command(show_name, plugin_path);
    } else if (*plugins_cmd) {
      vn::host::plugins_command(plugin_path);
    }
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::cerr << "vnhost: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
