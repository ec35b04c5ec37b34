// vn-conform: the checks every plugin of a kind must pass, run by GoogleTest against one
// plugin .so. This header is what the checks share: the plugin under test, its params and
// the specs it is checked with.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>
#include <vn/loader.hpp>
#include <vn/plugin.hpp>

namespace vn::conform {

struct Options {
  std::filesystem::path plugin;
  std::vector<std::string> sets;      // --set key=value, for the plugin's params
  std::string env;                    // --env NAME|PATH: specs for agents and buffers, episodes for agents and rewards
  std::vector<std::string> env_sets;  // --env-set key=value, for the --env's params
  bool deterministic_env = false;     // --deterministic: the env does not depend on its seed
  int episodes = 5;                   // --episodes: random episodes an env must run (and --env's)
  int max_steps = 50;                 // --max-steps: steps per episode in env checks (and --env's)
  bool never_terminates = false;      // --never-terminates: the env has no terminal state
  bool fixed_policy = false;          // --fixed-policy: the agent does not learn
  bool random_policy = false;         // --random-policy: its actions are draws from its seed, not of the observation
};

const Options& options();
const LoadedPlugin& plugin();

// The plugin's schema defaults with the --set values; `extra` (name=value) apply only
// where the user gave no --set for that name (e.g. a small capacity for buffer checks).
Params params(const std::vector<std::string>& extra = {});

// The specs agents and buffers are built with: the --env's, or a small synthetic one
// (buffers get images, agents features only unless --env gives images).
const ObservationSpec& observation_spec();
const ActionSpec& action_spec();

Logger& logger();

// A fresh object of the plugin under test.
template <class Interface>
std::shared_ptr<Interface> make(const Params& p, std::uint64_t seed = 1) {
  return create<Interface>(plugin(), p, Context{logger(), seed, observation_spec(), action_spec()});
}

// Sizes an Observation for the spec and fills it with values drawn from `rng`.
Observation random_observation(const ObservationSpec& spec, Rng& rng);

// An action drawn uniformly within the spec's bounds.
void random_action(const ActionSpec& spec, Rng& rng, Eigen::VectorXf& action);

// What the --env does under random actions (--episodes episodes of at most --max-steps
// steps, at most kMaxRecordedSteps in all), recorded once: the observations and signals
// agents and reward terms meet in a run, beside the synthetic ones. Empty without --env.
struct EnvRecording {
  std::string env;  // the env's name, for messages
  std::vector<std::string> signal_names;
  std::vector<std::vector<EnvStep>> episodes;  // each from its reset on
};
inline constexpr int kMaxRecordedSteps = 1000;
const EnvRecording& env_recording();

}  // namespace vn::conform
