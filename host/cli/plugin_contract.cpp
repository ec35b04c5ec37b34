#include "cli/plugin_contract.hpp"

#include <iostream>
#include <vn/params_yaml.hpp>

namespace vn::host {
namespace {

// Plugins say what they do while they are built (a world's size, a warning); a listing
// keeps only the warnings, on stderr, so that stdout stays the listing (or its JSON).
class WarningsToStderr final : public Logger {
 public:
  explicit WarningsToStderr(std::string name) : name_(std::move(name)) {}
  void log(Level level, std::string_view message) override {
    if (level == Level::warn) std::cerr << "[" << name_ << "] " << message << "\n";
  }

 private:
  std::string name_;
};

}  // namespace

Params params_from_sets(const LoadedPlugin& plugin, const std::vector<std::string>& sets) {
  const std::string name = plugin.descriptor->name;
  YAML::Node map(YAML::NodeType::Map);
  for (const std::string& set : sets) {
    auto [key, value] = parse_assignment(
        set, "expected key=value, a parameter of " + name + " (vnhost plugins show " + name + " lists them)");
    map[key] = value;
  }
  // "params" makes the messages say "parameter"; the --set itself names the bare key.
  const Locate where = [](const std::string& path) { return "--set " + path.substr(path.find('.') + 1); };
  return params_from_yaml(map, "params", plugin.schema, where,
                          std::string(to_string(plugin.descriptor->kind)) + " '" + name + "'",
                          "vnhost plugins show " + name);
}

PluginContract read_contract(const LoadedPlugin& plugin, const Params& params, const PluginFinder& finder,
                             const std::string& specs_env) {
  PluginContract c{.params = params};
  WarningsToStderr log(plugin.descriptor->name);
  const Kind kind = plugin.descriptor->kind;
  if (kind == Kind::env) {
    const auto env = create<Environment>(plugin, params, Context{log, 1, {}, {}});
    c.observation = env->observation_spec();
    c.action = env->action_spec();
    c.signals = env->signal_names();
  } else if (kind == Kind::reward) {
    c.signals = create<RewardTerm>(plugin, params, Context{log, 1, {}, {}})->required_signals();
  } else {
    // An agent or buffer is made for an env's specs, and may refuse them (the pilot flies
    // only drone worlds): that is a fact about the pair, reported, not an error of the
    // command.
    const LoadedPlugin& env_plugin = finder.find(Kind::env, specs_env);
    WarningsToStderr env_log(env_plugin.descriptor->name);
    const auto env = create<Environment>(env_plugin, env_plugin.schema.defaults(), Context{env_log, 1, {}, {}});
    c.specs_env = env_plugin.descriptor->name;
    const Context context{log, 1, env->observation_spec(), env->action_spec()};
    try {
      if (kind == Kind::agent) c.learn_stats = create<Agent>(plugin, params, context)->stat_names();
      else c.prioritized = create<ReplayBuffer>(plugin, params, context)->prioritized();
    } catch (const Error& e) {
      c.build_error = e.what();
    }
  }
  return c;
}

}  // namespace vn::host
