// An experiment: a config turned into settings and live plugin objects, everything
// checked before a single file of the run is written.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>
#include <vn/plugin.hpp>

#include "experiment/config.hpp"
#include <vn/loader.hpp>
#include "experiment/settings.hpp"

namespace vn::host {

struct WeightedTerm {
  std::string name;  // column r_<name> in episodes.csv
  double weight;     // w_i of Eq. (12)
  std::shared_ptr<RewardTerm> term;
};

struct Experiment {
  RunSettings run;
  ExplorationSettings exploration;
  std::shared_ptr<Environment> env;
  std::shared_ptr<Agent> agent;
  std::shared_ptr<Agent> guide;  // exploration.guide: acts on ε-steps instead of uniform actions; may be null
  std::shared_ptr<ReplayBuffer> buffer;
  std::vector<WeightedTerm> rewards;
  YAML::Node resolved;  // the merged config with every default filled in: config.yaml
  Logger* log = nullptr;  // where the plugins write, and the training loop's warnings
  // Each plugin loaded, by its role: env, agent, buffer, exploration.guide, rewards.<i>.
  std::vector<std::pair<std::string, const LoadedPlugin*>> plugins;
};

// What build_experiment's Experiment::resolved would be, without building a plugin: the
// config with every default of this vnhost and its plugins filled in.
YAML::Node resolve_config(const Config& config);

// The reward terms' names in the config's order: episodes.csv's r_<name> columns.
std::vector<std::string> reward_names(const Experiment& ex);

// Validates `config`, loads its plugins and builds them in the order the data flows:
// env (whose specs the rest needs), agent, buffer, reward terms (bound to the env's
// signals). `log` receives the plugins' messages.
Experiment build_experiment(const Config& config, Logger& log);

// What build_experiment checks before it builds anything: every section, every plugin
// found with its params validated, the reward terms' names. A sweep checks each of its
// runs so before the first one starts.
void check_experiment(const Config& config);

// The env of `config` and its reward terms bound to its signals, built as build_experiment
// builds them (the same seeds), with the run's settings: what the Python module's env steps.
// The config needs env: and rewards:; agent:, buffer: and exploration: are not looked at.
struct EnvWithRewards {
  RunSettings run;
  std::string env_name;
  std::shared_ptr<Environment> env;
  std::vector<WeightedTerm> rewards;
};
EnvWithRewards build_env_with_rewards(const Config& config, Logger& log);

// Only the reward terms of `config` (its rewards: list, the same seeds), bound to `signals`,
// the names some other source publishes (`publisher` names it in messages): reward terms
// for a world that is not a plugin.
std::vector<WeightedTerm> build_rewards(const Config& config, const std::vector<std::string>& signals,
                                        const std::string& publisher, Logger& log);

// Only the env of `config`, as build_experiment builds it (the same seed), for pictures of
// its world: the rest of the config is not looked at beyond its run section.
std::shared_ptr<Environment> build_env(const Config& config, Logger& log);

// The config's plugin_path as absolute folders (entries are relative to the config file).
std::vector<std::filesystem::path> config_plugin_path(const Config& config);

// The PluginFinder for a config: its plugin_path first.
PluginFinder plugin_finder(const Config& config);

}  // namespace vn::host
