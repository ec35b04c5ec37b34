#include "sweep/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <vn/error.hpp>
#include <vn/params_yaml.hpp>

#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "experiment/settings.hpp"
#include "files/file_writes.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

const Schema& sweep_schema() {
  static const Schema schema =
      Schema{}
          .string("name", "", "the sweep folder's name; empty: the sweep file's name")
          .string("output", "sweeps", "folder that holds sweep folders")
          .string("config", "", "the experiment config every run starts from, relative to the sweep file")
          .integer_list("seeds", {1}, "seeds; every variant runs once per seed", {.min = 0})
          .string("ablate", "", "rewards: add one variant per reward term, with that term removed",
                  {"", "rewards"});
  return schema;
}

const Schema& report_schema() {
  static const Schema schema =
      Schema{}
          .integer("last_episodes", 100, "final performance: mean over each run's last K episodes", {.min = 1})
          .integer("smooth", 10, "moving-average window of the learning curves (episodes)", {.min = 1})
          .string("band", "min_max", "band around each curve across seeds", {"min_max", "std", "none"})
          .string("x", "episodes", "the learning curves' axis: episodes, or environment steps", {"episodes", "steps"});
  return schema;
}

// A value as it reads in a variant name and on a --set line.
std::string flow(const YAML::Node& value) {
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

// buffer.plugin -> buffer: the plugin is what a section is known by.
std::string short_key(const std::string& key) {
  return key.ends_with(".plugin") ? key.substr(0, key.size() - 7) : key;
}

std::string folder_name(std::string variant) {
  for (char& c : variant) {
    if (c == '/' || c == ' ') c = '_';
  }
  return variant;
}

struct Variant {
  std::string name;
  fs::path config;  // the experiment: the sweep's, or the grid's `config` value
  std::vector<std::string> sets;
};

// The sweep's own settings: its name and folder, seeds and report.
Sweep read_settings(const Config& config, const Params& p, const fs::path& file) {
  const Params report = read_params(config, "report", report_schema(), "the sweep's report", "see docs/config.md");
  Sweep sweep;
  sweep.name = p.string("name").empty() ? file.stem().string() : p.string("name");
  check_folder_name(config, "name", sweep.name);
  sweep.folder = fs::path(p.string("output")) / sweep.name;
  sweep.seeds = p.integer_list("seeds");
  sweep.report = {report.integer("last_episodes"), report.integer("smooth"), report.string("band"),
                  report.string("x")};
  const bool grid_of_configs = config.root()["grid"] && config.root()["grid"]["config"];
  if (p.string("config").empty() && !grid_of_configs) {
    throw Error(config.where("") + ": a sweep names the experiment it runs: config: path/to/experiment.yaml (or a "
                "grid over config: [a.yaml, b.yaml])");
  }
  if (sweep.seeds.empty()) throw Error(config.where("seeds") + ": seeds is empty: name at least one");
  return sweep;
}

// `set:` as --set values, the overrides every run shares.
std::vector<std::string> fixed_sets(const Config& config) {
  std::vector<std::string> fixed;
  if (const YAML::Node set = config.root()["set"]) {
    if (!set.IsMap()) throw Error(config.where("set") + ": set must be a map of key paths to values");
    for (const auto& entry : set) fixed.push_back(entry.first.Scalar() + "=" + flow(entry.second));
  }
  return fixed;
}

// The grid's combinations, the first key varying slowest.
std::vector<Variant> expand_grid(const Config& config, std::vector<Variant> variants) {
  const YAML::Node grid = config.root()["grid"];
  if (!grid) return variants;
  if (!grid.IsMap()) throw Error(config.where("grid") + ": grid must map key paths to lists of values");
  for (const auto& entry : grid) {
    const std::string key = entry.first.Scalar();
    if (!entry.second.IsSequence() || entry.second.size() == 0) {
      throw Error(config.where("grid." + key) + ": grid." + key + " must be a list of values, e.g. [er, per]");
    }
    std::vector<Variant> expanded;
    for (const auto& v : variants) {
      for (const auto& value : entry.second) {
        Variant next = v;
        if (key == "config") {
          // A grid over experiment files: the variant is named by the file's folder and
          // name (paper/city/td3_per_drgb.yaml -> city/td3_per_drgb).
          const fs::path file = fs::path(value.Scalar());
          next.config = (config.directory() / file).lexically_normal();
          next.name += (next.name.empty() ? "" : ",") + (file.parent_path().filename() / file.stem()).string();
        } else {
          next.name += (next.name.empty() ? "" : ",") + short_key(key) + "=" + flow(value);
          next.sets.push_back(key + "=" + flow(value));
        }
        expanded.push_back(std::move(next));
      }
    }
    variants = std::move(expanded);
  }
  return variants;
}

// A term of weight 0 adds nothing to the reward: leaving it out would repeat the full
// reward's runs bit for bit (the quickstart's time_step did, docs/results.md), hours of a
// vision recipe's runs that can show nothing but the spread of the seeds.
bool weighs_nothing(const YAML::Node& term) {
  double weight = 1;
  return term["weight"] && YAML::convert<double>::decode(term["weight"], weight) && weight == 0;
}

// Reward ablation: the full reward, then each term of some weight left out, for every grid
// variant; the names of the weightless terms go to `weightless`.
std::vector<Variant> ablate_rewards(const Config& config, const std::vector<Variant>& variants,
                                    std::vector<std::string>& weightless) {
  std::vector<Variant> expanded;
  for (const auto& v : variants) {
    Config resolved = Config::load(v.config);
    for (const auto& s : v.sets) resolved.set(s);
    const YAML::Node rewards = resolved.root()["rewards"];
    if (!rewards.IsSequence() || rewards.size() < 2) {
      throw Error(config.where("ablate") + ": ablating rewards needs at least two reward terms in " +
                  v.config.string());
    }
    const std::string prefix = v.name.empty() ? "" : v.name + ",";
    expanded.push_back({prefix + "full_reward", v.config, v.sets});
    for (std::size_t i = 0; i < rewards.size(); ++i) {
      const YAML::Node term = rewards[i];
      const std::string name = term["name"] ? term["name"].Scalar() : fs::path(term["plugin"].Scalar()).stem().string();
      if (weighs_nothing(term)) {
        if (std::find(weightless.begin(), weightless.end(), name) == weightless.end()) weightless.push_back(name);
        continue;
      }
      YAML::Node without(YAML::NodeType::Sequence);
      for (std::size_t j = 0; j < rewards.size(); ++j) {
        if (j != i) without.push_back(rewards[j]);
      }
      Variant ablated{prefix + "no_" + name, v.config, v.sets};
      ablated.sets.push_back("rewards=" + flow(without));
      expanded.push_back(std::move(ablated));
    }
  }
  return expanded;
}

// compare: key → [a, b], both among the grid's values of that key.
std::vector<ComparePair> read_compare(const Config& config) {
  std::vector<ComparePair> pairs;
  const YAML::Node compare = config.root()["compare"];
  if (!compare) return pairs;
  if (!compare.IsMap()) {
    throw Error(config.where("compare") + ": compare must map grid keys to two values, e.g. {buffer: [per, er]}");
  }
  const YAML::Node grid = config.root()["grid"];
  for (const auto& entry : compare) {
    const std::string key = entry.first.Scalar(), where = config.where("compare." + key);
    if (!entry.second.IsSequence() || entry.second.size() != 2) {
      throw Error(where + ": compare." + key + " must be two values of the grid's " + key + ", e.g. [per, er]");
    }
    YAML::Node values;
    bool in_grid = false;
    if (grid && grid.IsMap()) {
      for (const auto& g : grid) {
        if (short_key(g.first.Scalar()) != short_key(key)) continue;
        values = g.second;
        in_grid = true;
      }
    }
    if (!in_grid) throw Error(where + ": " + key + " is not a key of the grid; compare pairs grid values");
    ComparePair pair{short_key(key), flow(entry.second[0]), flow(entry.second[1])};
    for (const std::string* v : {&pair.a, &pair.b}) {
      bool found = false;
      for (const auto& g : values) found = found || flow(g) == *v;
      if (!found) {
        throw Error(where + ": " + *v + " is not among the grid's values of " + key + " (" + flow(values) + ")");
      }
    }
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

// One run per variant and seed, variant-major, each in its own folder.
void add_runs(Sweep& sweep, const std::vector<Variant>& variants) {
  for (const auto& v : variants) {
    const std::string name = v.name.empty() ? "base" : v.name;
    sweep.variants.push_back(name);
    for (std::int64_t seed : sweep.seeds) {
      SweepRun run{name, seed, v.config, v.sets,
                   sweep.folder / folder_name(name) / ("seed_" + std::to_string(seed))};
      run.sets.push_back("run.seed=" + std::to_string(seed));
      sweep.runs.push_back(std::move(run));
    }
  }
}

// Every run must be valid before the first starts: a typo in a grid key or a value out
// of range in set: fails here, not hours into the sweep.
void check_runs(const Sweep& sweep, const fs::path& file) {
  for (const auto& run : sweep.runs) {
    try {
      Config c = Config::load(run.config);
      for (const auto& s : run.sets) c.set(s);
      read_spec(c);
    } catch (const Error& e) {
      throw Error(file.string() + ": run " + run.variant + " seed " + std::to_string(run.seed) + ": " + e.what());
    }
  }
}

}  // namespace

Sweep plan_sweep(const fs::path& file) {
  const Config config = Config::load(file);
  const Params p = read_params(config, "", sweep_schema(), "the sweep", "see docs/config.md", {"set", "grid", "report", "compare"});
  Sweep sweep = read_settings(config, p, file);
  const Variant base{"", (config.directory() / p.string("config")).lexically_normal(), fixed_sets(config)};
  std::vector<Variant> variants = expand_grid(config, {base});
  if (p.string("ablate") == "rewards") variants = ablate_rewards(config, variants, sweep.weightless_terms);
  sweep.compare = read_compare(config);
  add_runs(sweep, variants);
  check_runs(sweep, file);
  return sweep;
}

void write_manifest(const Sweep& sweep) {
  YAML::Node root;
  root["name"] = sweep.name;
  for (const auto& v : sweep.variants) root["variants"].push_back(v);
  for (auto seed : sweep.seeds) root["seeds"].push_back(seed);
  root["report"]["last_episodes"] = sweep.report.last_episodes;
  root["report"]["smooth"] = sweep.report.smooth;
  root["report"]["band"] = sweep.report.band;
  root["report"]["x"] = sweep.report.x;
  for (const auto& c : sweep.compare) {
    YAML::Node pair;
    pair["key"] = c.key;
    pair["a"] = c.a;
    pair["b"] = c.b;
    root["compare"].push_back(pair);
  }
  for (const auto& run : sweep.runs) {
    YAML::Node r;
    r["variant"] = run.variant;
    r["seed"] = run.seed;
    r["config"] = fs::absolute(run.config).lexically_normal().string();
    for (const auto& s : run.sets) r["set"].push_back(s);
    r["folder"] = fs::relative(run.folder, sweep.folder).string();
    root["runs"].push_back(r);
  }
  fs::create_directories(sweep.folder);
  YAML::Emitter out;
  out << root;
  write_atomically(sweep.folder / "sweep.yaml",
                   std::string("# The runs of this sweep, as vnhost sweep planned them.\n") + out.c_str() + "\n");
}

Sweep read_manifest(const fs::path& folder) {
  const fs::path file = folder / "sweep.yaml";
  if (!fs::exists(file)) throw Error(folder.string() + " is not a sweep folder (it has no sweep.yaml)");
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    Sweep sweep;
    sweep.name = root["name"].as<std::string>();
    sweep.folder = folder;
    sweep.variants = root["variants"].as<std::vector<std::string>>();
    sweep.seeds = root["seeds"].as<std::vector<std::int64_t>>();
    sweep.report = {root["report"]["last_episodes"].as<std::int64_t>(), root["report"]["smooth"].as<std::int64_t>(),
                    root["report"]["band"].as<std::string>(),
                    root["report"]["x"] ? root["report"]["x"].as<std::string>() : "episodes"};
    for (const auto& c : root["compare"]) {
      sweep.compare.push_back({c["key"].as<std::string>(), c["a"].as<std::string>(), c["b"].as<std::string>()});
    }
    for (const auto& r : root["runs"]) {
      SweepRun run{r["variant"].as<std::string>(), r["seed"].as<std::int64_t>(), r["config"].as<std::string>(),
                   r["set"] ? r["set"].as<std::vector<std::string>>() : std::vector<std::string>{},
                   folder / r["folder"].as<std::string>()};
      sweep.runs.push_back(std::move(run));
    }
    return sweep;
  } catch (const YAML::Exception& e) {
    throw Error(file.string() + " is damaged (" + e.what() + "); run the sweep again to rewrite it");
  }
}

}  // namespace vn::host
