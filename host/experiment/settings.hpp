// The host's own sections of a config (run:, exploration:), the shape of the plugin
// sections (env:, agent:, buffer:, rewards:), and the one validator that checks a map of
// values against a vn::Schema — used for plugin params and host sections alike.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>
#include <vn/params.hpp>

#include "experiment/config.hpp"

namespace vn::host {

// Reads the map at `key_path` into Params: every key must be in `schema` (else an error
// with a "did you mean"), every value of its declared type and range; missing keys take
// their defaults. `owner` names what the map configures in messages ("agent 'td3'"),
// `help` says where to read the schema ("vnhost plugins show td3"). Keys in `sections`
// are sub-sections read on their own, and skipped here.
Params read_params(const Config& config, const std::string& key_path, const Schema& schema,
                   const std::string& owner, const std::string& help,
                   const std::vector<std::string>& sections = {});

// Whether the config gives a value at `key_path` (null is none).
bool given(const Config& config, const std::string& key_path);

// Throws unless every key of the map at `key_path` is one of `allowed`.
void check_keys(const Config& config, const std::string& key_path, const std::vector<std::string>& allowed);

// World seeds first, first + 1, ..., first + count - 1; count 0: none, the env's own world.
struct WorldRange {
  std::uint64_t first = 0;
  std::uint64_t count = 0;

  bool empty() const { return count == 0; }
  std::uint64_t last() const { return first + count - 1; }
};

struct RunSettings {
  std::string name;
  std::string output;
  std::uint64_t seed;
  std::int64_t episodes;     // 0: no limit
  std::int64_t total_steps;  // 0: no limit
  std::int64_t max_steps;    // per episode (truncation)
  bool time_limit_ends_task;  // run.time_limit: terminal (stored as terminated), else bootstrap
  std::int64_t frame_stack;  // the env's last N camera frames make one observation of the agent's
  std::int64_t learn_start;  // buffer size before learn() is called
  std::int64_t train_freq;      // learn every train_freq training steps
  std::int64_t gradient_steps;  // learn() calls each time
  std::int64_t eval_episodes;
  std::int64_t eval_every;  // training episodes between evaluations during training; 0: none
  bool keep_best;           // the best-evaluated policy in best/checkpoint.bin (SB3's best_model)
  double discount;                // γ of the discounted_return column (Eq. 1)
  std::int64_t checkpoint_every;  // episodes; 0: only at the end
  std::int64_t trajectories;      // the last N training episodes' flight paths kept; 0: none
  std::int64_t video_every;       // film every N-th training episode; 0: none
  bool tensorboard;               // the scalars in events.out.tfevents.vnhost too
  bool stop_on_non_finite;        // run.on_non_finite: error (true) or warn
  WorldRange train_worlds;        // a world per training episode, drawn from these
  WorldRange eval_worlds;         // evaluation episode i flies first + i mod count
  std::vector<double> curriculum;  // the difficulty of each stage, ascending; empty: none, the task throughout
  double curriculum_promote;       // the success rate of a window of training episodes that moves a stage on
  std::int64_t curriculum_window;  // training episodes a stage is judged by, window after window
};

struct ExplorationSettings {
  double epsilon_start;
  double epsilon_end;
  std::int64_t epsilon_decay_episodes;
  std::string epsilon_schedule;
  double noise_sigma;   // fraction of half the action range
  double random_scale;  // ε-random actions within the middle ± random_scale × half the range
  bool per_episode;     // ε chooses whole episodes (the guide's or random), not single steps
};

struct ComponentConfig {
  std::string key_path;  // "agent", "rewards.1"
  std::string plugin;    // a name, or a path to a .so
};

struct RewardConfig {
  ComponentConfig component;
  std::string name;  // its column is r_<name>; empty: the plugin's name
  double weight;
};

// A host section's settings, each declared once: its key, the field of S it fills, its
// default, range and help, side by side. The declarations make the section's Schema (what
// checks a config, fills config.yaml's defaults, and docs/config.md's table is tested
// against) and read checked Params into S, so a new setting is its field and one line.
template <class S>
class Declared {
 public:
  Declared& integer(const char* key, std::int64_t S::*field, std::int64_t value, const char* help, Range range = {}) {
    schema_.integer(key, value, help, range);
    return fill([=](const Params& p, const Config&, S& s) { s.*field = p.integer(key); });
  }
  Declared& integer(const char* key, std::uint64_t S::*field, std::int64_t value, const char* help) {
    schema_.integer(key, value, help, {.min = 0});
    return fill([=](const Params& p, const Config&, S& s) { s.*field = static_cast<std::uint64_t>(p.integer(key)); });
  }
  Declared& number(const char* key, double S::*field, double value, const char* help, Range range = {}) {
    schema_.number(key, value, help, range);
    return fill([=](const Params& p, const Config&, S& s) { s.*field = p.number(key); });
  }
  Declared& boolean(const char* key, bool S::*field, bool value, const char* help) {
    schema_.boolean(key, value, help);
    return fill([=](const Params& p, const Config&, S& s) { s.*field = p.boolean(key); });
  }
  Declared& string(const char* key, std::string S::*field, const char* value, const char* help,
                   std::vector<std::string> choices = {}) {
    schema_.string(key, value, help, std::move(choices));
    return fill([=](const Params& p, const Config&, S& s) { s.*field = p.string(key); });
  }
  // A word of `choices` that the code reads as a yes or no: the field is true for `yes`.
  Declared& choice(const char* key, bool S::*field, const char* value, const char* help,
                   std::vector<std::string> choices, std::string yes) {
    schema_.string(key, value, help, std::move(choices));
    return fill([=](const Params& p, const Config&, S& s) { s.*field = p.string(key) == yes; });
  }
  // Anything else: a value of the schema's own, read by `read`.
  Declared& custom(const std::function<void(Schema&)>& declare,
                   std::function<void(const Params&, const Config&, S&)> read) {
    declare(schema_);
    return fill(std::move(read));
  }

  const Schema& schema() const { return schema_; }
  void read(const Params& p, const Config& config, S& into) const {
    for (const auto& f : fills_) f(p, config, into);
  }

 private:
  Declared& fill(std::function<void(const Params&, const Config&, S&)> f) {
    fills_.push_back(std::move(f));
    return *this;
  }
  Schema schema_;
  std::vector<std::function<void(const Params&, const Config&, S&)>> fills_;
};

const Schema& run_schema();
const Schema& exploration_schema();
const Schema& epsilon_schema();

// The run's settings from its checked params (read_params of run: against run_schema()),
// with the checks across settings (the worlds, the run's name, a limit on training).
RunSettings read_run(const Config& config, const Params& run);
// The exploration settings from exploration: and exploration.epsilon:, read likewise.
ExplorationSettings read_exploration(const Config& config, const Params& exploration, const Params& epsilon);
ComponentConfig read_component(const Config& config, const std::string& section);
std::vector<RewardConfig> read_rewards(const Config& config);

// Throws unless `name`, the value at `key_path`, is one plain folder name. A run or sweep
// folder is made under its output folder: a name such as "..", "." or "a/b" would put it
// somewhere else, and --overwrite would then delete files there.
void check_folder_name(const Config& config, const std::string& key_path, const std::string& name);

// The top level holds no section but plugin_path, run, exploration, env, agent, buffer and
// rewards (what builds only an env and its rewards needs no more).
void check_top_level_keys(const Config& config);

// The top level: those sections and no others, env, agent, buffer and rewards among them.
void check_top_level(const Config& config);

}  // namespace vn::host
