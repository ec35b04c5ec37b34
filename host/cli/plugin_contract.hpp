// What a plugin promises once it is built, beyond the params its descriptor lists: an
// env's specs and signals, the signals a reward term reads, whether an agent learns,
// whether a buffer is prioritised. `vnhost plugins show` prints it.
#pragma once

#include <optional>
#include <string>
#include <vector>
#include <vn/loader.hpp>

namespace vn::host {

struct PluginContract {
  Params params;  // what it was built with: the defaults with the --set values
  // env: its specs and the signals it publishes. reward: the signals it reads.
  ObservationSpec observation;
  ActionSpec action;
  std::vector<std::string> signals;
  // agent: the statistics learn() reports; none means it learns nothing (a run writes no
  // learn.csv for it). buffer: whether it samples by priority.
  std::vector<std::string> learn_stats;
  bool prioritized = false;
  // agents and buffers are built for an env's specs: which env; and, when the plugin
  // refused those specs, why (the rest of the contract is then unknown).
  std::string specs_env;
  std::string build_error;
};

// Reads `sets` (key=value, the value YAML) against the plugin's schema; a bad one throws
// vn::Error naming it.
Params params_from_sets(const LoadedPlugin& plugin, const std::vector<std::string>& sets);

// Builds the plugin with `params` and reads its contract. Agents and buffers are built
// with the specs of `specs_env` (an env plugin's name or file, built with its defaults),
// found through `finder`.
PluginContract read_contract(const LoadedPlugin& plugin, const Params& params, const PluginFinder& finder,
                             const std::string& specs_env);

}  // namespace vn::host
