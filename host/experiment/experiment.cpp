#include "experiment/experiment.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

#include "experiment/frame_stack.hpp"
#include "experiment/seed_streams.hpp"

namespace vn::host {
namespace {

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

// The reward terms built, each bound to the positions of the signals it reads among
// `signals`, which `publisher` ("env 'city'") publishes.
std::vector<WeightedTerm> make_rewards(const ExperimentSpec& spec, const std::vector<std::string>& signals,
                                       const std::string& publisher, const ObservationSpec& obs,
                                       const ActionSpec& action, Logger& log) {
  std::vector<WeightedTerm> rewards;
  for (std::size_t i = 0; i < spec.rewards.size(); ++i) {
    const RewardSpec& r = spec.rewards[i];
    auto term =
        build_plugin<RewardTerm>(r.term, log, derive_seed(spec.run.seed, seed_stream::reward_terms, i), obs, action);
    std::vector<std::size_t> positions;
    for (const auto& needed : term->required_signals()) {
      auto it = std::find(signals.begin(), signals.end(), needed);
      if (it == signals.end()) {
        std::string published;
        for (const auto& s : signals) published += (published.empty() ? "" : ", ") + s;
        throw Error(spec.where(r.term.key_path) + ": reward term '" + r.name + "' needs the signal '" + needed +
                    "', which " + publisher + " does not publish (it publishes: " + published + ")");
      }
      positions.push_back(static_cast<std::size_t>(it - signals.begin()));
    }
    term->bind(std::move(positions));
    rewards.push_back({r.name, r.weight, std::move(term)});
  }
  return rewards;
}

std::string env_called(const ExperimentSpec& spec) { return "env '" + spec.env.name() + "'"; }

}  // namespace

template <class Interface>
std::shared_ptr<Interface> build_plugin(const ComponentSpec& c, Logger& log, std::uint64_t seed,
                                        const ObservationSpec& obs, const ActionSpec& action) {
  const Descriptor& d = *c.plugin->descriptor;
  Context context{logger_for(log, d.kind, d.name), seed, obs, action};
  const std::string at = c.key_path.empty() ? "" : c.key_path + ": ";
  try {
    return create<Interface>(*c.plugin, c.params, context);
  } catch (const std::bad_alloc&) {
    const double gib = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE) / (1 << 30);
    throw Error(fmt::format("{}{} '{}' ran out of memory while it was built (this machine has {:.1f} GiB): a size in "
                            "its params is too large for it; `vnhost plugins show {}` lists them",
                            at, to_string(d.kind), d.name, gib, d.name));
  } catch (const std::exception& e) {
    if (c.key_path.empty()) throw;  // a section of no config: the caller says what was built
    throw Error(at + to_string(d.kind) + " '" + d.name + "' could not be built: " + e.what());
  }
}

template std::shared_ptr<Environment> build_plugin(const ComponentSpec&, Logger&, std::uint64_t,
                                                   const ObservationSpec&, const ActionSpec&);
template std::shared_ptr<Agent> build_plugin(const ComponentSpec&, Logger&, std::uint64_t, const ObservationSpec&,
                                             const ActionSpec&);
template std::shared_ptr<ReplayBuffer> build_plugin(const ComponentSpec&, Logger&, std::uint64_t,
                                                    const ObservationSpec&, const ActionSpec&);
template std::shared_ptr<RewardTerm> build_plugin(const ComponentSpec&, Logger&, std::uint64_t,
                                                  const ObservationSpec&, const ActionSpec&);

std::shared_ptr<Environment> build_env(const ExperimentSpec& spec, Logger& log) {
  return build_plugin<Environment>(spec.env, log, derive_seed(spec.run.seed, seed_stream::env), {}, {});
}

Experiment build_experiment(ExperimentSpec spec, Logger& log) {
  Experiment ex;
  ex.log = &log;
  ex.spec = std::move(spec);
  const ExperimentSpec& s = ex.spec;
  const RunSettings& run = s.run;

  ex.env = build_env(s, log);
  ex.observed = stacked_spec(ex.env->observation_spec(), static_cast<int>(run.frame_stack));
  const ObservationSpec& obs = ex.observed;
  const ActionSpec& action = ex.env->action_spec();
  if (action.low.size() != action.size() || action.high.size() != action.size() ||
      !(action.low.array() < action.high.array()).all()) {
    throw Error(env_called(s) + " declares invalid action bounds (each low must be below its high)");
  }
  if (!run.train_worlds.empty() && !ex.env->select_world(run.train_worlds.first)) {
    throw Error(s.where("run.train_worlds") + ": " + env_called(s) +
                " has one world, and run.train_worlds asks for a world per episode: use an env that generates its "
                "world from a seed (neighborhood, city) with no world_file, or leave train_worlds and eval_worlds "
                "empty");
  }
  if (!run.curriculum.empty()) {
    if (run.train_worlds.empty()) {
      throw Error(s.where("run.curriculum") +
                  ": run.curriculum changes the worlds training flies, which needs a world per episode: set "
                  "run.train_worlds and run.eval_worlds too, e.g. train_worlds: [1, 10000], eval_worlds: [100001, "
                  "100100]");
    }
    if (!plugin_call(env_called(s), "set_difficulty()", [&] { return ex.env->set_difficulty(run.curriculum.front()); })) {
      throw Error(s.where("run.curriculum") + ": " + env_called(s) +
                  " has one difficulty (it does not override set_difficulty), so run.curriculum cannot make it "
                  "easier: use an env that has (neighborhood, city) or leave run.curriculum empty");
    }
  }
  ex.agent = build_plugin<Agent>(s.agent, log, derive_seed(run.seed, seed_stream::agent), obs, action);
  // An agent that samples batch_size transitions (td3's and ddpg's Algorithm 2, line 2)
  // learns nothing from its calls before the buffer holds a batch, and learn.csv would show
  // them as zeros: say so rather than count them as learning.
  if (const auto it = s.agent.params.values().find("batch_size"); it != s.agent.params.values().end()) {
    if (const auto* batch = std::get_if<std::int64_t>(&it->second); batch && run.learn_start < *batch) {
      log.warn(fmt::format("run.learn_start {} is below agent.params.batch_size {}: the agent's first learn() calls, "
                           "until the buffer holds a batch, change nothing (learn.csv shows 0 for them); set "
                           "run.learn_start to {} or more",
                           run.learn_start, *batch, *batch));
    }
  }
  ex.buffer = build_plugin<ReplayBuffer>(s.buffer, log, derive_seed(run.seed, seed_stream::buffer), obs, action);
  if (s.guide) ex.guide = build_plugin<Agent>(*s.guide, log, derive_seed(run.seed, seed_stream::guide), obs, action);
  ex.rewards = make_rewards(s, ex.env->signal_names(), env_called(s), ex.env->observation_spec(), action, log);
  return ex;
}

EnvWithRewards build_env_with_rewards(ExperimentSpec spec, Logger& log) {
  EnvWithRewards out{.spec = std::move(spec)};
  out.env = build_env(out.spec, log);
  out.rewards = make_rewards(out.spec, out.env->signal_names(), env_called(out.spec), out.env->observation_spec(),
                             out.env->action_spec(), log);
  return out;
}

std::vector<WeightedTerm> build_rewards(const ExperimentSpec& spec, const std::vector<std::string>& signals,
                                        const std::string& publisher, Logger& log) {
  return make_rewards(spec, signals, publisher, {}, {}, log);
}

std::vector<std::pair<std::string, const LoadedPlugin*>> plugins_by_role(const ExperimentSpec& spec) {
  std::vector<std::pair<std::string, const LoadedPlugin*>> plugins = {
      {"env", spec.env.plugin}, {"agent", spec.agent.plugin}, {"buffer", spec.buffer.plugin}};
  if (spec.guide) plugins.emplace_back("exploration.guide", spec.guide->plugin);
  for (std::size_t i = 0; i < spec.rewards.size(); ++i) {
    plugins.emplace_back("rewards." + std::to_string(i), spec.rewards[i].term.plugin);
  }
  return plugins;
}

std::vector<std::string> reward_names(const Experiment& ex) {
  std::vector<std::string> names;
  for (const auto& r : ex.rewards) names.push_back(r.name);
  return names;
}

}  // namespace vn::host
