// vn-conform PLUGIN.so [--set key=value]... [--env NAME [--env-set key=value]...] [--deterministic]
//            [--never-terminates] [--fixed-policy] [--random-policy] [--episodes N] [--max-steps N]
//            [gtest flags]
//
// Loads the plugin, finds its kind, and runs the checks of that kind (and those of every
// plugin) with GoogleTest: its output, and a non-zero exit when a check fails.
#include "conform.hpp"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstring>
#include <iostream>
#include <vn/params_yaml.hpp>

namespace vn::conform {
namespace {

Options g_options;
const LoadedPlugin* g_plugin = nullptr;
ObservationSpec g_observation;
ActionSpec g_action;
std::shared_ptr<Environment> g_env;  // the --env, kept for env_recording()
std::string g_env_name;

class StderrLogger final : public Logger {
 public:
  void log(Level level, std::string_view message) override {
    if (level != Level::debug) std::cerr << "[" << plugin().descriptor->name << "] " << message << "\n";
  }
};

void synthetic_specs(Kind kind) {
  g_observation.feature_names = {"f0", "f1", "f2", "f3"};
  if (kind == Kind::buffer) {
    g_observation.rgb = {6, 4, 3};
    g_observation.depth = {6, 4, 1};
    g_observation.depth_max = 20;
  }
  g_action.names = {"a0", "a1"};
  g_action.low = Eigen::Vector2f(-1, 0);
  g_action.high = Eigen::Vector2f(1, 2);
}

void specs_from_env(const std::string& env) {
  const PluginFinder finder = PluginFinder::standard({g_options.plugin.parent_path()});
  const LoadedPlugin& p = finder.find(Kind::env, env);
  g_env_name = p.descriptor->name;
  const Params env_params =
      params_from_assignments(g_options.env_sets, "--env-set", p.schema, "env '" + std::string(p.descriptor->name) + "'",
                              "vnhost plugins show " + std::string(p.descriptor->name));
  g_env = create<Environment>(p, env_params, Context{logger(), 1, {}, {}});
  g_observation = g_env->observation_spec();
  g_action = g_env->action_spec();
}

}  // namespace

const Options& options() { return g_options; }
const LoadedPlugin& plugin() { return *g_plugin; }
const ObservationSpec& observation_spec() { return g_observation; }
const ActionSpec& action_spec() { return g_action; }

Logger& logger() {
  static StderrLogger log;
  return log;
}

Params params(const std::vector<std::string>& extra) {
  const std::string name = plugin().descriptor->name;
  const std::string owner = std::string(to_string(plugin().descriptor->kind)) + " '" + name + "'";
  const std::string help = "vnhost plugins show " + name;
  // The --set values, then each of `extra` whose key the plugin takes and no --set gave.
  std::vector<std::string> sets = g_options.sets;
  auto key_of = [&](const std::string& s) {
    return parse_assignment(s, "expected key=value, a parameter of " + owner + " (" + help + " lists them)").key;
  };
  std::vector<std::string> given;
  for (const auto& s : g_options.sets) given.push_back(key_of(s));
  for (const auto& s : extra) {
    const std::string key = key_of(s);
    if (!plugin().schema.find(key) || std::find(given.begin(), given.end(), key) != given.end()) continue;
    sets.push_back(s);
    given.push_back(key);
  }
  return params_from_assignments(sets, "--set", plugin().schema, owner, help);
}

Observation random_observation(const ObservationSpec& spec, Rng& rng) {
  Observation o;
  o.resize(spec);
  for (auto& v : o.rgb.data) v = static_cast<std::uint8_t>(rng.below(256));
  for (auto& v : o.depth.data) v = static_cast<float>(rng.uniform(0, spec.depth_max));
  for (Eigen::Index i = 0; i < o.features.size(); ++i) o.features[i] = static_cast<float>(rng.uniform(-1, 1));
  return o;
}

void random_action(const ActionSpec& spec, Rng& rng, Eigen::VectorXf& action) {
  action.resize(spec.size());
  for (int i = 0; i < spec.size(); ++i) action[i] = static_cast<float>(rng.uniform(spec.low[i], spec.high[i]));
}

const EnvRecording& env_recording() {
  static const EnvRecording recording = [] {
    EnvRecording r;
    if (!g_env) return r;
    r.env = g_env_name;
    r.signal_names = g_env->signal_names();
    Rng rng(2000);
    EnvStep step;
    Eigen::VectorXf action;
    int recorded = 0;
    for (int e = 0; e < g_options.episodes && recorded < kMaxRecordedSteps; ++e) {
      auto& episode = r.episodes.emplace_back();
      g_env->prepare_step(step);
      g_env->reset(1000 + static_cast<std::uint64_t>(e), step);
      episode.push_back(step);
      for (int t = 0; t < g_options.max_steps && !step.terminated && recorded < kMaxRecordedSteps; ++t, ++recorded) {
        random_action(g_env->action_spec(), rng, action);
        g_env->step(action, step);
        episode.push_back(step);
      }
    }
    return r;
  }();
  return recording;
}

}  // namespace vn::conform

int main(int argc, char** argv) {
  using namespace vn::conform;
  // The same parsing as vnhost's: types and ranges checked, one line and exit 2 when wrong.
  CLI::App app{"vn-conform: run the conformance checks of a plugin's kind against the plugin"};
  app.allow_extras();  // GoogleTest's own flags (--gtest_filter=...) pass through
  app.add_option("plugin", g_options.plugin, "the plugin .so to check")->required();
  app.add_option("--set", g_options.sets, "a plugin parameter, key=value (repeatable)");
  app.add_option("--env", g_options.env,
                 "agents and buffers: take the specs from this env (name or .so); agents and reward terms are "
                 "also checked on its observations and signals");
  app.add_option("--env-set", g_options.env_sets, "a parameter of the --env, key=value (repeatable)");
  app.add_flag("--deterministic", g_options.deterministic_env, "envs: the episode does not depend on the seed");
  app.add_flag("--never-terminates", g_options.never_terminates,
               "envs: no terminal state (only a step limit ends an episode), so the checks that need one skip");
  app.add_flag("--fixed-policy", g_options.fixed_policy,
               "agents: learns nothing (a scripted or random policy), so the checks of learning skip; its policy "
               "is still checked to be a function of the observation and of its episode's seed");
  app.add_flag("--random-policy", g_options.random_policy,
               "agents: its actions are draws from its seed, not a function of the observation (the random "
               "agent), so those two checks skip; the same seed must still give the same actions");
  app.add_option("--episodes", g_options.episodes, "envs, and the --env's recording: random episodes to run")
      ->check(CLI::Range(1, 10000));
  app.add_option("--max-steps", g_options.max_steps, "envs, and the --env's recording: steps per episode")
      ->check(CLI::Range(1, 1000000));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "vn-conform: error: " << e.what() << " (vn-conform --help lists the options)\n";
    return 2;
  }
  std::vector<std::string> extras = app.remaining();
  std::vector<char*> rest{argv[0]};
  for (auto& extra : extras) {
    if (!extra.starts_with("--gtest")) {
      std::cerr << "vn-conform: error: unknown argument '" << vn::shorten(extra)
                << "' (vn-conform --help lists the options)\n";
      return 2;
    }
    rest.push_back(extra.data());
  }
  // InitGoogleTest reads argv[argc] as it removes the flags it took: a null, as main's argv.
  rest.push_back(nullptr);

  try {
    g_plugin = &vn::load_plugin(g_options.plugin);
    const vn::Kind kind = g_plugin->descriptor->kind;
    synthetic_specs(kind);
    if (!g_options.env.empty()) specs_from_env(g_options.env);
    params();  // a bad --set is a usage error, before any check runs
  } catch (const std::exception& e) {
    std::cerr << "vn-conform: error: " << e.what() << "\n";
    return 1;
  }

  int rest_argc = static_cast<int>(rest.size()) - 1;
  ::testing::InitGoogleTest(&rest_argc, rest.data());
  // The checks of every plugin and those of this plugin's kind; a --gtest_filter narrows.
  const std::string suite = std::string(vn::to_string(g_plugin->descriptor->kind));
  std::string filter = "Plugin.*:" + std::string(1, static_cast<char>(std::toupper(suite[0]))) + suite.substr(1) + ".*";
  const std::string user = ::testing::GTEST_FLAG(filter);
  if (user != "*") {
    // A user filter of only exclusions ("-Agent.X") applies to the kind's checks.
    filter = user.front() == '-' ? filter + user : user;
  }
  ::testing::GTEST_FLAG(filter) = filter;
  std::cout << "vn-conform: " << suite << " plugin '" << g_plugin->descriptor->name << "' "
            << g_plugin->descriptor->version << " from " << g_plugin->file.string() << "\n";
  return RUN_ALL_TESTS();
}
