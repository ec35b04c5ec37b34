#include "cli/plugin_contract.hpp"

#include <iostream>
#include <vn/params_yaml.hpp>

#include "experiment/experiment.hpp"

namespace vn::host {
namespace {

// Plugins say what they do while they are built (a world's size, a warning); a listing
// keeps only the warnings, on stderr, so that stdout stays the listing (or its JSON).
// build_plugin prefixes each line with the plugin's kind and name, as in a run's log.
class WarningsToStderr final : public Logger {
 public:
  void log(Level level, std::string_view message) override {
    if (level == Level::warn) std::cerr << message << "\n";
  }
};

// A plugin with the params given, as a spec's section: what build_plugin makes.
ComponentSpec section_of(const LoadedPlugin& plugin, const Params& params) {
  return {.key_path = "", .written = plugin.descriptor->name, .plugin = &plugin, .params = params};
}

}  // namespace

Params params_from_sets(const LoadedPlugin& plugin, const std::vector<std::string>& sets) {
  const std::string name = plugin.descriptor->name;
  return params_from_assignments(sets, "--set", plugin.schema, std::string(to_string(plugin.descriptor->kind)) + " '" + name + "'",
                                 "vnhost plugins show " + name);
}

PluginContract read_contract(const LoadedPlugin& plugin, const Params& params, const PluginFinder& finder,
                             const std::string& specs_env) {
  PluginContract c{.params = params};
  WarningsToStderr log;
  const Kind kind = plugin.descriptor->kind;
  const ComponentSpec section = section_of(plugin, params);
  if (kind == Kind::env) {
    const auto env = build_plugin<Environment>(section, log, 1, {}, {});
    c.observation = env->observation_spec();
    c.action = env->action_spec();
    c.signals = env->signal_names();
  } else if (kind == Kind::reward) {
    c.signals = build_plugin<RewardTerm>(section, log, 1, {}, {})->required_signals();
  } else {
    // An agent or buffer is made for an env's specs, and may refuse them (the pilot flies
    // only drone worlds): that is a fact about the pair, reported, not an error of the
    // command.
    const LoadedPlugin& env_plugin = finder.find(Kind::env, specs_env);
    const auto env = build_plugin<Environment>(section_of(env_plugin, env_plugin.schema.defaults()), log, 1, {}, {});
    c.specs_env = env_plugin.descriptor->name;
    try {
      if (kind == Kind::agent) {
        c.learn_stats = build_plugin<Agent>(section, log, 1, env->observation_spec(), env->action_spec())->stat_names();
      } else {
        c.prioritized =
            build_plugin<ReplayBuffer>(section, log, 1, env->observation_spec(), env->action_spec())->prioritized();
      }
    } catch (const Error& e) {
      c.build_error = e.what();
    }
  }
  return c;
}

}  // namespace vn::host
