#include "experiment/experiment.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <set>

#include "experiment/seed_streams.hpp"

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

struct Built {
  const LoadedPlugin* plugin = nullptr;
  Params params;
};

Built load_component(const Config& config, const PluginFinder& finder, Kind kind, const ComponentConfig& component) {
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
  return {&plugin, std::move(params)};
}

// A plugin's messages, prefixed with which plugin wrote them.
class PrefixedLogger final : public Logger {
 public:
  PrefixedLogger(Logger& target, std::string prefix) : target_(target), prefix_(std::move(prefix)) {}
  void log(Level level, std::string_view message) override { target_.log(level, prefix_ + std::string(message)); }

 private:
  Logger& target_;
  std::string prefix_;
};

// Plugin loggers live as long as the process: plugins may keep the reference.
Logger& logger_for(Logger& log, Kind kind, const std::string& name) {
  static std::vector<std::unique_ptr<PrefixedLogger>> loggers;
  loggers.push_back(std::make_unique<PrefixedLogger>(log, "[" + std::string(to_string(kind)) + ":" + name + "] "));
  return *loggers.back();
}

template <class Interface>
std::shared_ptr<Interface> make(const Built& built, Logger& log, std::uint64_t seed, const ObservationSpec& obs,
                                const ActionSpec& action, const std::string& key_path) {
  const Descriptor& d = *built.plugin->descriptor;
  Context context{logger_for(log, d.kind, d.name), seed, obs, action};
  try {
    return create<Interface>(*built.plugin, built.params, context);
  } catch (const std::bad_alloc&) {
    const double gib = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE) / (1 << 30);
    throw Error(fmt::format("{}: {} '{}' ran out of memory while it was built (this machine has {:.1f} GiB): a size in "
                            "its params is too large for it; `vnhost plugins show {}` lists them",
                            key_path, to_string(d.kind), d.name, gib, d.name));
  } catch (const std::exception& e) {
    throw Error(key_path + ": " + to_string(d.kind) + " '" + d.name + "' could not be built: " + e.what());
  }
}

}  // namespace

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

PluginFinder plugin_finder(const Config& config) { return PluginFinder::standard(config_plugin_path(config)); }

std::shared_ptr<Environment> build_env(const Config& config, Logger& log) {
  check_top_level(config);
  const RunSettings run = read_run(config);
  const Built env = load_component(config, plugin_finder(config), Kind::env, read_component(config, "env"));
  return make<Environment>(env, log, derive_seed(run.seed, seed_stream::env), {}, {}, "env");
}

namespace {

// The reward terms of a config, found and their params validated, not yet built.
struct RewardPlan {
  std::vector<RewardConfig> configs;
  std::vector<Built> terms;
  std::vector<std::string> names;  // the r_<name> columns
};

// Reads rewards:, loads each term's plugin, and names each term's column: an identifier,
// and one of its kind.
RewardPlan plan_rewards(const Config& config, const PluginFinder& finder) {
  RewardPlan p;
  p.configs = read_rewards(config);
  std::set<std::string> names;
  for (const RewardConfig& r : p.configs) {
    p.terms.push_back(load_component(config, finder, Kind::reward, r.component));
    const Descriptor& d = *p.terms.back().plugin->descriptor;
    const std::string name = r.name.empty() ? d.name : r.name;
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
                  d.name + ", name: NAME}");
    }
    if (!names.insert(name).second) {
      throw Error(config.where(r.component.key_path) + ": two reward terms are called '" + name +
                  "'; give one its own column name: - {plugin: " + d.name + ", name: OTHER}");
    }
    p.names.push_back(name);
  }
  return p;
}

// The reward terms built, each bound to the positions of the signals it reads among
// `signals`, which `publisher` ("env 'city'") publishes.
std::vector<WeightedTerm> make_rewards(const Config& config, const RewardPlan& p, const std::vector<std::string>& signals,
                                       const std::string& publisher, const ObservationSpec& obs,
                                       const ActionSpec& action, Logger& log, std::uint64_t seed) {
  std::vector<WeightedTerm> rewards;
  for (std::size_t i = 0; i < p.terms.size(); ++i) {
    const RewardConfig& r = p.configs[i];
    const std::string& name = p.names[i];
    auto term = make<RewardTerm>(p.terms[i], log, derive_seed(seed, seed_stream::reward_terms, i), obs, action,
                                 r.component.key_path);
    std::vector<std::size_t> positions;
    for (const auto& needed : term->required_signals()) {
      auto it = std::find(signals.begin(), signals.end(), needed);
      if (it == signals.end()) {
        std::string published;
        for (const auto& s : signals) published += (published.empty() ? "" : ", ") + s;
        throw Error(config.where(r.component.key_path) + ": reward term '" + name + "' needs the signal '" + needed +
                    "', which " + publisher + " does not publish (it publishes: " + published + ")");
      }
      positions.push_back(static_cast<std::size_t>(it - signals.begin()));
    }
    term->bind(std::move(positions));
    rewards.push_back({name, r.weight, std::move(term)});
  }
  return rewards;
}

std::string env_called(const Built& env) { return "env '" + std::string(env.plugin->descriptor->name) + "'"; }

// A config read and checked as far as it can be without building a plugin: every section,
// every plugin found and its params validated, the reward terms' names.
struct Plan {
  RunSettings run;
  ExplorationSettings exploration;
  ComponentConfig env_config, agent_config, buffer_config, guide_config;
  bool guided = false;
  Built env, agent, buffer, guide;
  RewardPlan rewards;
};

Plan plan_experiment(const Config& config) {
  check_top_level(config);
  Plan p;
  p.run = read_run(config);
  p.exploration = read_exploration(config);
  const PluginFinder finder = plugin_finder(config);

  p.env_config = read_component(config, "env");
  p.agent_config = read_component(config, "agent");
  p.buffer_config = read_component(config, "buffer");
  const YAML::Node& root = config.root();
  p.guided = root["exploration"] && root["exploration"]["guide"] && !root["exploration"]["guide"].IsNull();
  if (p.guided) p.guide_config = read_component(config, "exploration.guide");

  // Load and validate every plugin before building any, so a typo anywhere is found
  // before the (possibly slow) env is built.
  p.env = load_component(config, finder, Kind::env, p.env_config);
  p.agent = load_component(config, finder, Kind::agent, p.agent_config);
  p.buffer = load_component(config, finder, Kind::buffer, p.buffer_config);
  if (p.guided) p.guide = load_component(config, finder, Kind::agent, p.guide_config);
  p.rewards = plan_rewards(config, finder);

  // Eq. (1)'s γ and the TD target's are one number in the paper: run.discount follows the
  // agent's gamma unless the config sets it, and a config that sets the two apart is refused.
  const bool discount_set = root["run"] && root["run"]["discount"];
  if (p.agent.params.contains("gamma") && std::holds_alternative<double>(p.agent.params.values().at("gamma"))) {
    const double gamma = p.agent.params.number("gamma");
    if (!discount_set) {
      p.run.discount = gamma;
    } else if (gamma != p.run.discount) {
      throw Error(config.where("run.discount") + ": run.discount " + fmt::format("{}", p.run.discount) +
                  " and agent.params.gamma " + fmt::format("{}", gamma) +
                  " disagree, but they are the one γ of Eq. (1) and the TD target; set one of them (run.discount "
                  "follows the agent's gamma when it is not set)");
    }
  }

  return p;
}

}  // namespace

void check_experiment(const Config& config) { plan_experiment(config); }

namespace {

// The resolved config: what runs, with every default, readable by vnhost run as is.
YAML::Node resolved_config(const Config& config, const Plan& p) {
  YAML::Node out;
  for (const auto& folder : config_plugin_path(config)) out["plugin_path"].push_back(folder.string());
  Params run = read_params(config, "run", run_schema(), "the run", "");
  run.set("name", p.run.name);
  run.set("discount", p.run.discount);
  out["run"] = resolved_section(run, run_schema());
  out["exploration"] = resolved_section(
      read_params(config, "exploration", exploration_schema(), "exploration", "", {"epsilon", "guide"}),
      exploration_schema());
  out["exploration"]["epsilon"] =
      resolved_section(read_params(config, "exploration.epsilon", epsilon_schema(), "", ""), epsilon_schema());
  auto component = [](const Built& b, const std::string& named) {
    YAML::Node node;
    node["plugin"] = is_plugin_path(named) ? b.plugin->file.string() : std::string(b.plugin->descriptor->name);
    node["params"] = to_yaml(b.params);
    return node;
  };
  out["env"] = component(p.env, p.env_config.plugin);
  out["agent"] = component(p.agent, p.agent_config.plugin);
  out["buffer"] = component(p.buffer, p.buffer_config.plugin);
  if (p.guided) out["exploration"]["guide"] = component(p.guide, p.guide_config.plugin);
  const RewardPlan& r = p.rewards;
  for (std::size_t i = 0; i < r.terms.size(); ++i) {
    YAML::Node node = component(r.terms[i], r.configs[i].component.plugin);
    node["name"] = r.names[i];
    node["weight"] = to_yaml(ParamValue(r.configs[i].weight));
    out["rewards"].push_back(node);
  }
  return out;
}

}  // namespace

Experiment build_experiment(const Config& config, Logger& log) {
  const Plan p = plan_experiment(config);
  Experiment ex;
  ex.log = &log;
  ex.run = p.run;
  ex.exploration = p.exploration;

  const std::uint64_t seed = ex.run.seed;
  ex.env = make<Environment>(p.env, log, derive_seed(seed, seed_stream::env), {}, {}, "env");
  const ObservationSpec& obs = ex.env->observation_spec();
  const ActionSpec& action = ex.env->action_spec();
  if (action.low.size() != action.size() || action.high.size() != action.size() ||
      !(action.low.array() < action.high.array()).all()) {
    throw Error("env '" + std::string(p.env.plugin->descriptor->name) +
                "' declares invalid action bounds (each low must be below its high)");
  }
  if (!ex.run.train_worlds.empty() && !ex.env->select_world(ex.run.train_worlds.first)) {
    throw Error(config.where("run.train_worlds") + ": env '" + p.env.plugin->descriptor->name +
                "' has one world, and run.train_worlds asks for a world per episode: use an env that generates its "
                "world from a seed (neighborhood, city) with no world_file, or leave train_worlds and eval_worlds "
                "empty");
  }
  ex.agent = make<Agent>(p.agent, log, derive_seed(seed, seed_stream::agent), obs, action, "agent");
  // An agent that samples batch_size transitions (td3's and ddpg's Algorithm 2, line 2)
  // learns nothing from its calls before the buffer holds a batch, and learn.csv would show
  // them as zeros: say so rather than count them as learning.
  if (const auto it = p.agent.params.values().find("batch_size"); it != p.agent.params.values().end()) {
    if (const auto* batch = std::get_if<std::int64_t>(&it->second); batch && ex.run.learn_start < *batch) {
      log.warn(fmt::format("run.learn_start {} is below agent.params.batch_size {}: the agent's first learn() calls, "
                           "until the buffer holds a batch, change nothing (learn.csv shows 0 for them); set "
                           "run.learn_start to {} or more",
                           ex.run.learn_start, *batch, *batch));
    }
  }
  ex.buffer = make<ReplayBuffer>(p.buffer, log, derive_seed(seed, seed_stream::buffer), obs, action, "buffer");
  if (p.guided) ex.guide = make<Agent>(p.guide, log, derive_seed(seed, seed_stream::guide), obs, action, "exploration.guide");

  ex.rewards = make_rewards(config, p.rewards, ex.env->signal_names(), env_called(p.env), obs, action, log, seed);

  ex.resolved = resolved_config(config, p);
  ex.plugins = {{"env", p.env.plugin}, {"agent", p.agent.plugin}, {"buffer", p.buffer.plugin}};
  if (p.guided) ex.plugins.emplace_back("exploration.guide", p.guide.plugin);
  for (std::size_t i = 0; i < p.rewards.terms.size(); ++i) {
    ex.plugins.emplace_back("rewards." + std::to_string(i), p.rewards.terms[i].plugin);
  }
  return ex;
}

EnvWithRewards build_env_with_rewards(const Config& config, Logger& log) {
  check_top_level_keys(config);
  EnvWithRewards out;
  out.run = read_run(config);
  const PluginFinder finder = plugin_finder(config);
  const Built env = load_component(config, finder, Kind::env, read_component(config, "env"));
  const RewardPlan rewards = plan_rewards(config, finder);
  out.env_name = env.plugin->descriptor->name;
  out.env = make<Environment>(env, log, derive_seed(out.run.seed, seed_stream::env), {}, {}, "env");
  out.rewards = make_rewards(config, rewards, out.env->signal_names(), env_called(env), out.env->observation_spec(),
                             out.env->action_spec(), log, out.run.seed);
  return out;
}

std::vector<WeightedTerm> build_rewards(const Config& config, const std::vector<std::string>& signals,
                                        const std::string& publisher, Logger& log) {
  check_top_level_keys(config);
  const RunSettings run = read_run(config);
  const RewardPlan rewards = plan_rewards(config, plugin_finder(config));
  return make_rewards(config, rewards, signals, publisher, {}, {}, log, run.seed);
}

YAML::Node resolve_config(const Config& config) { return resolved_config(config, plan_experiment(config)); }

std::vector<std::string> reward_names(const Experiment& ex) {
  std::vector<std::string> names;
  for (const auto& r : ex.rewards) names.push_back(r.name);
  return names;
}

}  // namespace vn::host
