#include "experiment/spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <set>

namespace vn::host {
namespace fs = std::filesystem;
namespace {

// A string is put in as it is: read back from quoted text, `"` would end it and `\_` would
// turn into a byte that is not UTF-8. Numbers and lists go through their text, which keeps a
// number's decimal point (1.0 stays a number, not an integer).
YAML::Node to_yaml(const ParamValue& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return YAML::Node(*text);
  return YAML::Load(to_string(value));
}

YAML::Node to_yaml(const Params& params) {
  YAML::Node node(YAML::NodeType::Map);
  for (const auto& [name, value] : params.values()) node[name] = to_yaml(value);
  return node;
}

// "run" -> {name: ..., seed: ...} with every key of the schema.
YAML::Node resolved_section(const Params& params, const Schema& schema) {
  YAML::Node node(YAML::NodeType::Map);
  for (const auto& spec : schema.specs()) node[spec.name] = to_yaml(params.values().at(spec.name));
  return node;
}

// The config's plugin_path as absolute folders (entries are relative to the config file).
std::vector<fs::path> config_plugin_path(const Config& config) {
  std::vector<fs::path> folders;
  const YAML::Node list = config.root()["plugin_path"];
  if (!list) return folders;
  if (!list.IsSequence()) {
    throw Error(config.where("plugin_path") + ": plugin_path must be a list of folders, e.g. [../my_plugins]");
  }
  for (const auto& folder : list) {
    const fs::path p = folder.Scalar();
    folders.push_back(p.is_relative() ? fs::absolute(config.directory() / p).lexically_normal() : p);
  }
  return folders;
}

// The plugin a section names, found, and its params read against the plugin's schema.
ComponentSpec read_plugin(const Config& config, const PluginFinder& finder, Kind kind,
                          const ComponentConfig& component) {
  const LoadedPlugin& plugin = [&]() -> const LoadedPlugin& {
    try {
      return finder.find(kind, component.plugin, config.directory());
    } catch (const Error& e) {
      throw Error(config.where(component.key_path + ".plugin") + ": " + component.key_path + ": " + e.what());
    }
  }();
  const std::string name = plugin.descriptor->name;
  Params params = read_params(config, component.key_path + ".params", plugin.schema,
                              std::string(to_string(kind)) + " '" + name + "'", "vnhost plugins show " + name);
  return {component.key_path, component.plugin, &plugin, std::move(params)};
}

// Reads rewards:, finds each term's plugin, and names each term's column: an identifier,
// and one of its kind.
std::vector<RewardSpec> read_reward_terms(const Config& config, const PluginFinder& finder) {
  std::vector<RewardSpec> rewards;
  std::set<std::string> names;
  for (const RewardConfig& r : read_rewards(config)) {
    ComponentSpec term = read_plugin(config, finder, Kind::reward, r.component);
    const std::string name = r.name.empty() ? term.name() : r.name;
    // The name heads a column of episodes.csv: a comma, quote or newline in it would break
    // every reader of the file.
    const bool identifier = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    });
    if (!identifier) {
      const std::string where = config.where(r.component.key_path + (r.name.empty() ? ".plugin" : ".name"));
      throw Error(where + ": the reward term name '" + shorten(name) +
                  "' must be lower-case letters, digits and _ (it heads the column r_<name> of episodes.csv); "
                  "give it one: - {plugin: " +
                  term.name() + ", name: NAME}");
    }
    if (!names.insert(name).second) {
      throw Error(config.where(r.component.key_path) + ": two reward terms are called '" + name +
                  "'; give one its own column name: - {plugin: " + term.name() + ", name: OTHER}");
    }
    rewards.push_back({std::move(term), name, r.weight});
  }
  return rewards;
}

// Eq. (1)'s γ and the TD target's are one number in the paper: run.discount follows the
// agent's gamma unless the config sets it, and a config that sets the two apart is refused.
void one_discount(const Config& config, ExperimentSpec& spec) {
  const Params& agent = spec.agent.params;
  if (!agent.contains("gamma") || !std::holds_alternative<double>(agent.values().at("gamma"))) return;
  const double gamma = agent.number("gamma");
  if (!given(config, "run.discount")) {
    spec.run.discount = gamma;
  } else if (gamma != spec.run.discount) {
    throw Error(config.where("run.discount") + ": run.discount " + fmt::format("{}", spec.run.discount) +
                " and agent.params.gamma " + fmt::format("{}", gamma) +
                " disagree, but they are the one γ of Eq. (1) and the TD target; set one of them (run.discount "
                "follows the agent's gamma when it is not set)");
  }
}

}  // namespace

std::string ComponentSpec::resolved_plugin() const {
  return is_plugin_path(written) ? plugin->file.string() : std::string(plugin->descriptor->name);
}

ExperimentSpec read_spec(const Config& config, Sections sections) {
  const bool whole = sections == Sections::experiment;
  if (whole || sections == Sections::env) {
    check_top_level(config);
  } else {
    check_top_level_keys(config);
  }
  ExperimentSpec spec;
  spec.run_params = read_params(config, "run", run_schema(), "the run", "see docs/config.md");
  spec.run = read_run(config, spec.run_params);
  if (whole) {
    spec.epsilon_params = read_params(config, "exploration.epsilon", epsilon_schema(), "the epsilon-greedy schedule",
                                      "see docs/config.md");
    spec.exploration_params = read_params(config, "exploration", exploration_schema(), "exploration",
                                          "see docs/config.md", {"epsilon", "guide"});
    spec.exploration = read_exploration(config, spec.exploration_params, spec.epsilon_params);
  }
  spec.plugin_path = config_plugin_path(config);
  const PluginFinder finder = PluginFinder::standard(spec.plugin_path);
  if (whole) {
    // Every section's shape first, then every plugin found and its params checked, before
    // anything is built.
    const ComponentConfig env = read_component(config, "env"), agent = read_component(config, "agent"),
                          buffer = read_component(config, "buffer");
    const std::optional<ComponentConfig> guide =
        given(config, "exploration.guide") ? std::optional(read_component(config, "exploration.guide")) : std::nullopt;
    spec.env = read_plugin(config, finder, Kind::env, env);
    spec.agent = read_plugin(config, finder, Kind::agent, agent);
    spec.buffer = read_plugin(config, finder, Kind::buffer, buffer);
    if (guide) spec.guide = read_plugin(config, finder, Kind::agent, *guide);
  } else if (sections != Sections::rewards) {
    spec.env = read_plugin(config, finder, Kind::env, read_component(config, "env"));
  }
  if (sections != Sections::env) spec.rewards = read_reward_terms(config, finder);
  if (whole) one_discount(config, spec);
  spec.run_params.set("name", spec.run.name);
  spec.run_params.set("discount", spec.run.discount);
  spec.where = [located = std::make_shared<const Config>(config)](const std::string& key_path) {
    return located->where(key_path);
  };
  return spec;
}

YAML::Node resolved_config(const ExperimentSpec& spec) {
  YAML::Node out;
  for (const auto& folder : spec.plugin_path) out["plugin_path"].push_back(folder.string());
  out["run"] = resolved_section(spec.run_params, run_schema());
  out["exploration"] = resolved_section(spec.exploration_params, exploration_schema());
  out["exploration"]["epsilon"] = resolved_section(spec.epsilon_params, epsilon_schema());
  auto component = [](const ComponentSpec& c) {
    YAML::Node node;
    node["plugin"] = c.resolved_plugin();
    node["params"] = to_yaml(c.params);
    return node;
  };
  out["env"] = component(spec.env);
  out["agent"] = component(spec.agent);
  out["buffer"] = component(spec.buffer);
  if (spec.guide) out["exploration"]["guide"] = component(*spec.guide);
  for (const RewardSpec& r : spec.rewards) {
    YAML::Node node = component(r.term);
    node["name"] = r.name;
    node["weight"] = to_yaml(ParamValue(r.weight));
    out["rewards"].push_back(node);
  }
  return out;
}

}  // namespace vn::host
