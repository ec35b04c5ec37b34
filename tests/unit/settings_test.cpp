// The host's settings, each declared once (settings.hpp's Declared), and the spec a config
// is read into (spec.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vn/error.hpp>

#include "experiment/settings.hpp"
#include "experiment/spec.hpp"

namespace {
namespace fs = std::filesystem;
using vn::host::Config;
using vn::host::Declared;

struct Knobs {
  std::int64_t count = -1;
  std::uint64_t seed = 0;
  double rate = -1;
  bool loud = false, fast = false;
  std::string label;
};

const Declared<Knobs>& knobs() {
  static const Declared<Knobs> d = Declared<Knobs>{}
                                       .integer("count", &Knobs::count, 3, "how many", {.min = 1})
                                       .integer("seed", &Knobs::seed, 7, "a seed")
                                       .number("rate", &Knobs::rate, 0.25, "how fast", {.max = 1})
                                       .boolean("loud", &Knobs::loud, true, "whether loud")
                                       .choice("pace", &Knobs::fast, "slow", "slow or fast", {"slow", "fast"}, "fast")
                                       .string("label", &Knobs::label, "none", "a name");
  return d;
}

TEST(Declared, EachDeclarationMakesItsSchemaEntryAndFillsItsField) {
  const vn::Schema& schema = knobs().schema();
  ASSERT_EQ(schema.names(), (std::vector<std::string>{"count", "seed", "rate", "loud", "pace", "label"}));
  EXPECT_EQ(schema.find("count")->doc, "how many");
  EXPECT_EQ(schema.find("seed")->range.min, 0.0);  // a seed is unsigned
  const Config config = Config::parse("{}", "knobs.yaml");
  Knobs k;
  knobs().read(schema.defaults(), config, k);
  EXPECT_EQ(k.count, 3);
  EXPECT_EQ(k.seed, 7u);
  EXPECT_EQ(k.rate, 0.25);
  EXPECT_TRUE(k.loud);
  EXPECT_FALSE(k.fast);
  EXPECT_EQ(k.label, "none");
  vn::Params p = schema.defaults();
  p.set("count", std::int64_t{12});
  p.set("seed", std::int64_t{1} << 40);
  p.set("pace", std::string("fast"));
  p.set("loud", false);
  knobs().read(p, config, k);
  EXPECT_EQ(k.count, 12);
  EXPECT_EQ(k.seed, std::uint64_t{1} << 40);
  EXPECT_TRUE(k.fast);
  EXPECT_FALSE(k.loud);
}

// The rows "| `key` | default | what |" of docs/config.md's section `heading`.
std::map<std::string, std::string> docs_table(const std::string& heading) {
  std::ifstream in(fs::path(VN_SOURCE_DIR) / "docs" / "config.md");
  std::map<std::string, std::string> rows;
  bool inside = false;
  const std::regex row(R"(^\| `([a-z_.]+)` \| ([^|]*) \|)");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) inside = line == "## " + heading;
    std::smatch m;
    if (inside && std::regex_search(line, m, row)) rows[m[1]] = std::regex_replace(m[2].str(), std::regex("`| +$"), "");
  }
  return rows;
}

// docs/config.md's default for a setting says the declared one: the same word or number,
// or, where the default is empty, what it stands for ("the config file's name").
void expect_documented(const std::map<std::string, std::string>& rows, const std::string& key,
                       const vn::ParamSpec& spec) {
  const auto row = rows.find(key);
  ASSERT_NE(row, rows.end()) << key << " is declared but docs/config.md has no row for it";
  const std::string& cell = row->second;
  const vn::ParamValue& value = spec.default_value;
  if (const auto* s = std::get_if<std::string>(&value)) {
    if (!s->empty()) EXPECT_EQ(cell, *s) << key;
  } else if (const auto* d = std::get_if<double>(&value)) {
    const std::regex number(R"([0-9]+(\.[0-9]+)?)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(cell, m, number)) << key << ": " << cell;
    EXPECT_EQ(std::stod(m[0]), *d) << key << ": " << cell;
  } else {
    EXPECT_EQ(cell, vn::to_string(value)) << key;
  }
}

TEST(Declared, DocsConfigListsEveryRunSettingWithItsDefaultAndNoOther) {
  const auto rows = docs_table("`run`");
  for (const vn::ParamSpec& spec : vn::host::run_schema().specs()) expect_documented(rows, spec.name, spec);
  EXPECT_EQ(rows.size(), vn::host::run_schema().specs().size());
}

TEST(Declared, DocsConfigListsEveryExplorationSettingWithItsDefault) {
  const auto rows = docs_table("`exploration`");
  for (const vn::ParamSpec& spec : vn::host::exploration_schema().specs()) expect_documented(rows, spec.name, spec);
  for (const vn::ParamSpec& spec : vn::host::epsilon_schema().specs()) {
    expect_documented(rows, "epsilon." + spec.name, spec);
  }
  // ... and the guide, a plugin section of its own.
  EXPECT_EQ(rows.size(), vn::host::exploration_schema().specs().size() + vn::host::epsilon_schema().specs().size() + 1);
}

const char* kPendulum = R"(
run: {name: p, seed: 5, episodes: 3}
env: {plugin: pendulum}
agent: {plugin: td3, params: {gamma: 0.9}}
buffer: {plugin: er}
exploration: {epsilon: {start: 0.5}, guide: null}
rewards: [{plugin: env_reward, weight: 2}]
)";

TEST(ExperimentSpec, HoldsTheConfigReadOnceWithEveryDefault) {
  const vn::host::ExperimentSpec spec = vn::host::read_spec(Config::parse(kPendulum, "p.yaml"));
  EXPECT_EQ(spec.run.seed, 5u);
  EXPECT_EQ(spec.run.episodes, 3);
  EXPECT_EQ(spec.run.max_steps, 1000);
  EXPECT_EQ(spec.run.discount, 0.9);  // follows the agent's gamma (Eq. 1)
  EXPECT_EQ(spec.exploration.epsilon_start, 0.5);
  EXPECT_EQ(spec.exploration.epsilon_end, 0.05);
  EXPECT_FALSE(spec.guide);  // null is none
  EXPECT_EQ(spec.env.name(), "pendulum");
  EXPECT_EQ(spec.agent.params.number("gamma"), 0.9);
  EXPECT_EQ(spec.agent.params.integer("batch_size"), 256);
  ASSERT_EQ(spec.rewards.size(), 1u);
  EXPECT_EQ(spec.rewards[0].name, "env_reward");
  EXPECT_EQ(spec.rewards[0].weight, 2.0);
  // config.yaml says the same, and reads back to itself.
  const YAML::Node resolved = vn::host::resolved_config(spec);
  EXPECT_EQ(resolved["run"]["discount"].as<double>(), 0.9);
  EXPECT_EQ(resolved["agent"]["params"]["batch_size"].as<int>(), 256);
  std::stringstream text;
  text << resolved;
  std::stringstream again;
  again << vn::host::resolved_config(vn::host::read_spec(Config::parse(text.str(), "config.yaml")));
  EXPECT_EQ(again.str(), text.str());
}

TEST(ExperimentSpec, ReadsOnlyTheSectionsACommandNeeds) {
  // An agent no plugin provides: the whole experiment is refused, its env and rewards are not.
  Config config = Config::parse(kPendulum, "p.yaml");
  config.set("agent.plugin=no_such_agent");
  try {
    vn::host::read_spec(config);
    ADD_FAILURE() << "an unknown agent plugin was read";
  } catch (const vn::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no agent plugin named 'no_such_agent'"), std::string::npos) << e.what();
  }
  const auto env_only = vn::host::read_spec(config, vn::host::Sections::env_and_rewards);
  EXPECT_EQ(env_only.env.name(), "pendulum");
  EXPECT_EQ(env_only.rewards.size(), 1u);
  EXPECT_EQ(env_only.agent.plugin, nullptr);
}

}  // namespace
