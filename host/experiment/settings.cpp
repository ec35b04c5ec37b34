#include "experiment/settings.hpp"

#include <algorithm>
#include <cmath>
#include <vn/error.hpp>
#include <vn/params_yaml.hpp>

namespace vn::host {
namespace {

YAML::Node lookup(const Config& config, const std::string& key_path) {
  YAML::Node node = config.root();  // a handle: reset() rebinds it and never writes the tree
  std::string rest = key_path;
  while (!rest.empty()) {
    const auto dot = rest.find('.');
    const std::string key = rest.substr(0, dot);
    rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
    const YAML::Node& parent = node;
    const bool index = parent.IsSequence() && !key.empty() && key.find_first_not_of("0123456789") == std::string::npos;
    if (!parent.IsMap() && !index) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node child = index ? parent[std::stoul(key)] : parent[key];
    if (!child.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(child);
  }
  return node;
}

// run.train_worlds or run.eval_worlds: [] or [first, last].
WorldRange read_worlds(const Config& config, const Params& p, const std::string& key) {
  const IntList& list = p.integer_list(key);
  if (list.empty()) return {};
  if (list.size() != 2 || list[0] > list[1]) {
    const std::string path = "run." + key;
    throw Error(config.where(path) + ": " + path +
                " must be [first, last], two world seeds with first <= last, e.g. [1, 10000]; [] flies the env's "
                "own world");
  }
  const auto first = static_cast<std::uint64_t>(list[0]);
  return {first, static_cast<std::uint64_t>(list[1]) - first + 1};
}

std::string range_text(const WorldRange& r) { return "[" + std::to_string(r.first) + ", " + std::to_string(r.last()) + "]"; }

}  // namespace

void check_keys(const Config& config, const std::string& key_path, const std::vector<std::string>& allowed) {
  const YAML::Node node = lookup(config, key_path);
  if (!node || node.IsNull()) return;
  if (!node.IsMap()) {
    throw Error(config.where(key_path) + ": " + key_path + " must be a map of keys, not " + describe(node));
  }
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      const std::string path = join_path(key_path, key);
      throw Error(config.where(path) + ": unknown key '" + shorten(path) + "'" + unknown_key_hint(key, allowed));
    }
  }
}

Params read_params(const Config& config, const std::string& key_path, const Schema& schema, const std::string& owner,
                   const std::string& help, const std::vector<std::string>& sections) {
  return params_from_yaml(
      lookup(config, key_path), key_path, schema, [&](const std::string& path) { return config.where(path); }, owner,
      help, sections);
}

namespace {

// run.train_worlds or run.eval_worlds: [] or [first, last].
Declared<RunSettings>& worlds(Declared<RunSettings>& d, const char* key, WorldRange RunSettings::*field,
                              const char* help) {
  return d.custom([=](Schema& s) { s.integer_list(key, {}, help, {.min = 0}); },
                  [=](const Params& p, const Config& config, RunSettings& run) {
                    run.*field = read_worlds(config, p, key);
                  });
}

const Declared<RunSettings>& run_settings() {
  static const Declared<RunSettings> declared = [] {
    using R = RunSettings;
    Declared<R> d;
    d.string("name", &R::name, "", "run folder name under output; empty: the config file's name")
        .string("output", &R::output, "runs", "folder that holds the run folders")
        .integer("seed", &R::seed, 1, "seed of everything random in the run")
        .integer("episodes", &R::episodes, 100, "training episodes; 0: no limit (then total_steps must be set)",
                 {.min = 0})
        .integer("total_steps", &R::total_steps, 0,
                 "training steps; 0: no limit; the run stops on whichever limit comes first", {.min = 0})
        .integer("max_steps", &R::max_steps, 1000, "steps per episode before it is truncated (the paper's tau)",
                 {.min = 1})
        // Pardo et al. 2018: a time limit that belongs to the task (the paper's ten steps) ends
        // it, and bootstrapping through it values a flight that ran out as one that goes on.
        .choice("time_limit", &R::time_limit_ends_task, "bootstrap",
                "what reaching max_steps stores in the buffer: bootstrap, a cut-off the agent's target bootstraps "
                "through (sfujim/TD3, SB3); terminal, the end of the task, worth nothing after (pair it with the "
                "env's observe_step, so that the policy knows the time left)",
                {"bootstrap", "terminal"}, "terminal")
        // Not in the paper (1: Eq. 5's one frame). See experiment/frame_stack.hpp.
        .integer("frame_stack", &R::frame_stack, 1,
                 "the agent, its guide and the buffer observe the env's last N camera frames, stacked along the "
                 "channels (oldest first; an episode starts with its first frame N times) with the newest "
                 "features; 1: the env's observation as it is",
                 {.min = 1, .max = 16})
        .integer("learn_start", &R::learn_start, 256, "transitions in the buffer before agent.learn() is called",
                 {.min = 1})
        // Stable-Baselines3's names and meaning; 1 and 1 are Algorithm 1's one update per step.
        .integer("train_freq", &R::train_freq, 1,
                 "learn every train_freq training steps (once the buffer holds learn_start)", {.min = 1})
        .integer("gradient_steps", &R::gradient_steps, 1, "agent.learn() calls each time it learns", {.min = 1})
        .integer("eval_episodes", &R::eval_episodes, 0,
                 "deterministic episodes after training, reported in summary.json", {.min = 0})
        // sfujim/TD3's eval_freq and SB3's EvalCallback, counted in episodes as the rest
        // of the run's settings are.
        .integer("eval_every", &R::eval_every, 0,
                 "every N training episodes, run.eval_episodes deterministic episodes into "
                 "eval_during_training.csv (best and last in summary.json); 0: none",
                 {.min = 0})
        // SB3's EvalCallback(best_model_save_path): the final policy is not always the best
        // one a run had, and what the run is judged by is chosen on its evaluation worlds.
        .boolean("keep_best", &R::keep_best, false,
                 "at each evaluation during training that beats every earlier one (the highest success, then "
                 "return), the policy into best/checkpoint.bin of the run folder (vnhost eval RUN --checkpoint "
                 "RUN/best flies it); needs run.eval_every")
        .number("discount", &R::discount, 0.99, "gamma of the discounted_return column (Eq. 1)", {.min = 0, .max = 1})
        .integer("checkpoint_every", &R::checkpoint_every, 100,
                 "episodes between checkpoints (agent, buffer, counters) in the run folder; 0: only at the end",
                 {.min = 0})
        .integer("trajectories", &R::trajectories, 20,
                 "the last N training episodes whose flight paths trajectories.png and trajectories.csv show; 0: none",
                 {.min = 0})
        .integer("video_every", &R::video_every, 0,
                 "film every N-th training episode's camera (RGB and depth side by side) into "
                 "video_episode_<n>.avi; 0: none",
                 {.min = 0})
        .boolean("tensorboard", &R::tensorboard, false,
                 "also write the run's scalars (episodes.csv's, learn.csv's, the evaluations') by step into a "
                 "TensorBoard event file, events.out.tfevents.vnhost (tensorboard --logdir runs/)")
        .choice("on_non_finite", &R::stop_on_non_finite, "error",
                "a NaN or infinite feature, depth, signal, action, reward term or learn statistic: error stops "
                "the run with a line naming it (finished episodes and the last checkpoint are kept); warn says "
                "so and goes on",
                {"error", "warn"}, "error");
    // A world per episode, as Aerial Gym, NavRL and VisFly train, and held-out worlds for
    // evaluation: what a policy learns must then be navigation, not one route.
    worlds(d, "train_worlds", &R::train_worlds,
           "[first, last]: each training episode flies a world the env generates from a seed drawn in this range "
           "(by the run's seed and the episode's index), set with eval_worlds; empty: every episode flies the "
           "env's own world (env.params.world_seed or world_file), the paper's setting");
    worlds(d, "eval_worlds", &R::eval_worlds,
           "[first, last]: evaluation episode i (run.eval_episodes, and those of run.eval_every) flies world "
           "first + i mod (last - first + 1), so N episodes fly N distinct worlds while N fits; disjoint from "
           "train_worlds, and set with it");
    // Not in the paper, which trains on the whole task from the first episode. A curriculum
    // (Bengio et al. 2009; Narvekar et al. 2020) that grows the task with the learner's
    // success, as route length or start distance in learnt navigation: on a route the
    // guide's flights rarely finish there is nothing to learn from (docs/results.md).
    d.custom(
         [](Schema& s) {
           s.number_list("curriculum", {},
                         "the difficulty of each stage of a curriculum, ascending in [0, 1] (what a level makes "
                         "easier is the env's: the drone envs' routes run from easiest_route at 0 to route_length at "
                         "1); training starts at the first and moves on when a window of training episodes reaches "
                         "curriculum_promote; evaluation is at 1; empty: none, the task from the first episode",
                         {.min = 0, .max = 1});
         },
         [](const Params& p, const Config& config, RunSettings& run) {
           run.curriculum = p.number_list("curriculum");
           for (std::size_t i = 1; i < run.curriculum.size(); ++i) {
             if (run.curriculum[i] <= run.curriculum[i - 1]) {
               throw Error(config.where("run.curriculum") + ": run.curriculum must rise stage by stage, e.g. [0, 0.5, "
                           "1], but stage " + std::to_string(i + 1) + " is not harder than the one before");
             }
           }
         })
        .number("curriculum_promote", &R::curriculum_promote, 0.5,
                "with run.curriculum, the success rate of a window of training episodes (exploration included) "
                "that moves training to the next stage",
                {.min = 0, .max = 1})
        .integer("curriculum_window", &R::curriculum_window, 100,
                 "with run.curriculum, the training episodes each stage is judged by: window after window until one "
                 "reaches curriculum_promote",
                 {.min = 1});
    return d;
  }();
  return declared;
}

const Declared<ExplorationSettings>& exploration_settings() {
  using E = ExplorationSettings;
  static const Declared<E> declared =
      Declared<E>{}
          .number("noise_sigma", &E::noise_sigma, 0.1,
                  "std of the Gaussian noise added to every action, as a fraction of half the action range", {.min = 0})
          .number("random_scale", &E::random_scale, 1.0,
                  "an epsilon-random action is uniform within the middle of the bounds ± random_scale × half the "
                  "range; 1: anywhere within the bounds (Algorithm 1)",
                  {.min = 0, .max = 1})
          .choice("epsilon_per", &E::per_episode, "step",
                  "step: each step is an epsilon-step with probability epsilon (Algorithm 1, line 14); episode: each "
                  "training episode is, all of it, so that a guide flies whole flights",
                  {"step", "episode"}, "episode");
  return declared;
}

const Declared<ExplorationSettings>& epsilon_settings() {
  using E = ExplorationSettings;
  static const Declared<E> declared =
      Declared<E>{}
          .number("start", &E::epsilon_start, 1.0, "probability of a random action in the first episode",
                  {.min = 0, .max = 1})
          .number("end", &E::epsilon_end, 0.05, "probability of a random action once decayed", {.min = 0, .max = 1})
          .integer("decay_episodes", &E::epsilon_decay_episodes, 1500,
                   "episodes over which epsilon goes from start to end", {.min = 0})
          .string("schedule", &E::epsilon_schedule, "linear",
                  "linear, exponential (geometric, reaching end at decay_episodes), step (start until "
                  "decay_episodes, then end) or constant (always start)",
                  {"linear", "exponential", "step", "constant"});
  return declared;
}

}  // namespace

const Schema& run_schema() { return run_settings().schema(); }
const Schema& exploration_schema() { return exploration_settings().schema(); }
const Schema& epsilon_schema() { return epsilon_settings().schema(); }

void check_folder_name(const Config& config, const std::string& key_path, const std::string& name) {
  const bool control = std::any_of(name.begin(), name.end(), [](unsigned char c) { return c < 0x20; });
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos || control) {
    throw Error(config.where(key_path) + ": " + key_path + " '" + shorten(name) +
                "' must be one plain folder name (no '/', not '.' or '..'): the folder is made under " +
                key_path.substr(0, key_path.rfind('.') + 1) + "output");
  }
}

void check_top_level_keys(const Config& config) {
  check_keys(config, "", {"plugin_path", "run", "exploration", "env", "agent", "buffer", "rewards"});
}

void check_top_level(const Config& config) {
  check_top_level_keys(config);
  for (const char* section : {"env", "agent", "buffer", "rewards"}) {
    if (!config.root()[section]) {
      throw Error(config.file().string() + ": the config has no '" + section + "' section (" +
                  (std::string(section) == "rewards" ? "a list of reward terms, e.g. - {plugin: env_reward}"
                                                     : "e.g. " + std::string(section) + ": {plugin: NAME}") +
                  ")");
    }
  }
}

bool given(const Config& config, const std::string& key_path) {
  const YAML::Node node = lookup(config, key_path);
  return node && !node.IsNull();
}

RunSettings read_run(const Config& config, const Params& p) {
  RunSettings run;
  run_settings().read(p, config, run);
  const WorldRange &train = run.train_worlds, &eval = run.eval_worlds;
  // One without the other would fly whichever world the other left the env in.
  if (train.empty() != eval.empty()) {
    const char* set = train.empty() ? "run.eval_worlds" : "run.train_worlds";
    const char* unset = train.empty() ? "run.train_worlds" : "run.eval_worlds";
    throw Error(config.where(set) + ": " + set + " needs " + unset +
                " too (a world per episode in training and held-out worlds for evaluation), e.g. train_worlds: [1, "
                "10000], eval_worlds: [100001, 100100]");
  }
  if (!train.empty() && !eval.empty() && train.first <= eval.last() && eval.first <= train.last()) {
    throw Error(config.where("run.eval_worlds") + ": run.train_worlds " + range_text(train) + " and run.eval_worlds " +
                range_text(eval) + " overlap: evaluation must fly worlds no training episode saw");
  }
  if (run.name.empty()) run.name = config.file().stem().string();
  if (run.eval_every > 0 && run.eval_episodes == 0) {
    throw Error(config.where("run.eval_every") +
                ": run.eval_every evaluates run.eval_episodes episodes, which is 0: "
                "set run.eval_episodes too");
  }
  if (run.keep_best && run.eval_every == 0) {
    throw Error(config.where("run.keep_best") +
                ": run.keep_best keeps the best of the evaluations during training, and run.eval_every is 0: "
                "set run.eval_every too (e.g. 500) and run.eval_worlds to validation worlds");
  }
  check_folder_name(config, "run.name", run.name);
  if (run.episodes == 0 && run.total_steps == 0) {
    throw Error(config.where("run") + ": run.episodes and run.total_steps are both 0: set one of them");
  }
  return run;
}

ExplorationSettings read_exploration(const Config& config, const Params& other, const Params& eps) {
  ExplorationSettings settings;
  epsilon_settings().read(eps, config, settings);
  exploration_settings().read(other, config, settings);
  if (settings.epsilon_schedule == "exponential" && (settings.epsilon_end <= 0 || settings.epsilon_start <= 0)) {
    throw Error(config.where("exploration.epsilon") +
                ": an exponential epsilon schedule needs start and end above 0 (use linear to reach 0)");
  }
  return settings;
}

ComponentConfig read_component(const Config& config, const std::string& section) {
  check_keys(config, section, {"plugin", "params"});
  const YAML::Node node = lookup(config, section);
  if (!node.IsMap() || !node["plugin"] || !node["plugin"].IsScalar() || node["plugin"].Scalar().empty()) {
    throw Error(config.where(section) + ": " + section + " must name its plugin: " + section +
                ": {plugin: NAME, params: {...}}");
  }
  return {section, node["plugin"].Scalar()};
}

std::vector<RewardConfig> read_rewards(const Config& config) {
  const YAML::Node list = config.root()["rewards"];
  if (!list.IsSequence() || list.size() == 0) {
    throw Error(config.where("rewards") +
                ": rewards must be a list of reward terms, e.g. rewards: [{plugin: env_reward, weight: 1}]");
  }
  std::vector<RewardConfig> rewards;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "rewards." + std::to_string(i);
    check_keys(config, path, {"plugin", "params", "weight", "name"});
    const YAML::Node entry = list[i];
    if (!entry.IsMap() || !entry["plugin"] || !entry["plugin"].IsScalar()) {
      throw Error(config.where(path) + ": " + path + " must name its plugin: - {plugin: NAME, weight: 1.0}");
    }
    RewardConfig reward{{path, entry["plugin"].Scalar()}, "", 1.0};
    if (entry["weight"]) {
      ParamValue weight;
      if (!value_from_yaml(entry["weight"], ParamType::number, weight) || !std::isfinite(std::get<double>(weight))) {
        throw Error(config.where(path + ".weight") + ": " + path + ".weight must be a number, not " +
                    describe(entry["weight"]));
      }
      reward.weight = std::get<double>(weight);
    }
    if (entry["name"]) reward.name = entry["name"].Scalar();
    rewards.push_back(std::move(reward));
  }
  return rewards;
}

}  // namespace vn::host
