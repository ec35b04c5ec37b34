// An experiment: a config's spec (spec.hpp) turned into live plugin objects, everything
// checked before a single file of the run is written.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>
#include <vn/plugin.hpp>

#include "experiment/spec.hpp"

namespace vn::host {

struct WeightedTerm {
  std::string name;  // column r_<name> in episodes.csv
  double weight;     // w_i of Eq. (12)
  std::shared_ptr<RewardTerm> term;
};

struct Experiment {
  ExperimentSpec spec;  // the config as read: settings, plugins, params, reward terms
  std::shared_ptr<Environment> env;
  ObservationSpec observed;  // what the agent, guide and buffer are built for: the env's, stacked by run.frame_stack
  std::shared_ptr<Agent> agent;
  std::shared_ptr<Agent> guide;  // exploration.guide: acts on ε-steps instead of uniform actions; may be null
  std::shared_ptr<ReplayBuffer> buffer;
  std::vector<WeightedTerm> rewards;
  Logger* log = nullptr;  // where the plugins write, and the training loop's warnings
};

// Each plugin of a spec by its role: env, agent, buffer, exploration.guide, rewards.<i>.
std::vector<std::pair<std::string, const LoadedPlugin*>> plugins_by_role(const ExperimentSpec& spec);

// The reward terms' names in the config's order: episodes.csv's r_<name> columns.
std::vector<std::string> reward_names(const Experiment& ex);

// Builds the spec's plugins in the order the data flows: env (whose specs the rest needs;
// the agent, buffer and guide see its observations as run.frame_stack stacks them),
// agent, buffer, guide, reward terms (bound to the env's signals). `log` receives the
// plugins' messages.
Experiment build_experiment(ExperimentSpec spec, Logger& log);
inline Experiment build_experiment(const Config& config, Logger& log) { return build_experiment(read_spec(config), log); }

// The env of a spec (Sections::env_and_rewards is enough) and its reward terms bound to its
// signals, built as build_experiment builds them (the same seeds), with the run's settings:
// what the Python module's env steps.
struct EnvWithRewards {
  ExperimentSpec spec;
  std::shared_ptr<Environment> env;
  std::vector<WeightedTerm> rewards;
};
EnvWithRewards build_env_with_rewards(ExperimentSpec spec, Logger& log);

// Only the reward terms of a spec (Sections::rewards; the same seeds), bound to `signals`,
// the names some other source publishes (`publisher` names it in messages): reward terms
// for a world that is not a plugin.
std::vector<WeightedTerm> build_rewards(const ExperimentSpec& spec, const std::vector<std::string>& signals,
                                        const std::string& publisher, Logger& log);

// Only the env of a spec (Sections::env), as build_experiment builds it (the same seed),
// for pictures of its world.
std::shared_ptr<Environment> build_env(const ExperimentSpec& spec, Logger& log);

// The one place a plugin is made from its section: its logger prefixed with the plugin's
// kind and name, a constructor that throws or runs out of memory reported with the
// section's key path (a section of no config, key path "", rethrows the plugin's own
// message). `obs` and `action` are the env's specs (empty for the env itself).
template <class Interface>
std::shared_ptr<Interface> build_plugin(const ComponentSpec& c, Logger& log, std::uint64_t seed,
                                        const ObservationSpec& obs, const ActionSpec& action);

}  // namespace vn::host
