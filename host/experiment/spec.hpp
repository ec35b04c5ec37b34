// An experiment config read once into typed values: the host's sections as settings, each
// plugin section found on the plugin path with its params checked against the plugin's
// schema, the reward terms named. Nothing is built yet, so a typo anywhere is reported
// before a slow env is made. What builds the run (experiment.hpp), config.yaml, resume's
// comparison and every command read this, not the YAML.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>
#include <vn/loader.hpp>
#include <vn/params_yaml.hpp>

#include "experiment/config.hpp"
#include "experiment/settings.hpp"

namespace vn::host {

// A plugin section (env:, agent:, buffer:, exploration.guide:, an entry of rewards:).
struct ComponentSpec {
  std::string key_path;                 // "agent", "rewards.1"
  std::string written;                  // the plugin as the config names it: a name or a .so path
  const LoadedPlugin* plugin = nullptr;  // found on the plugin path
  Params params;                        // checked, every default filled in

  std::string name() const { return plugin->descriptor->name; }
  // What config.yaml names: the plugin's name, or its file where the config gave a path.
  std::string resolved_plugin() const;
};

struct RewardSpec {
  ComponentSpec term;
  std::string name;  // the column r_<name> of episodes.csv
  double weight;     // w_i of Eq. (12)
};

struct ExperimentSpec {
  std::vector<std::filesystem::path> plugin_path;  // the config's plugin_path, absolute
  RunSettings run;
  ExplorationSettings exploration;
  ComponentSpec env, agent, buffer;
  std::optional<ComponentSpec> guide;  // exploration.guide
  std::vector<RewardSpec> rewards;
  // The host sections as read, every default filled in: config.yaml's run and exploration.
  Params run_params, exploration_params, epsilon_params;
  // Where a key path was written ("configs/x.yaml:12:5"), for what is found wrong only as
  // the plugins are built (a signal a reward term needs, an env with one world).
  Locate where;
};

// How much of a config a command reads. Each reads run: (its seed seeds every plugin).
enum class Sections {
  experiment,       // everything: vnhost run, eval, sweep's checks
  env_and_rewards,  // env: and rewards:, the rest not looked at (the Python module's env)
  env,              // env: alone, in a whole experiment config (pictures of its world)
  rewards,          // rewards: alone (reward terms for a world that is not a plugin)
};

ExperimentSpec read_spec(const Config& config, Sections sections = Sections::experiment);

// config.yaml: the spec as a config, with every default of this vnhost and its plugins
// filled in, readable by vnhost run as it is.
YAML::Node resolved_config(const ExperimentSpec& spec);

}  // namespace vn::host
