// Bad input: one clear line on stderr (what, where, what to do), a non-zero exit, and no
// run folder written.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include <vn/loader.hpp>

#include "run_vnhost.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::lines_of;
using vn::test::run_vnhost;

const std::string kGood =
    "run: {name: bad, episodes: 2, max_steps: 10}\n"
    "env: {plugin: pendulum}\n"
    "agent: {plugin: random}\n"
    "buffer: {plugin: er}\n"
    "rewards:\n"
    "  - {plugin: env_reward}\n";

struct BadCase {
  std::string name;
  std::string config;               // YAML text; empty: no config file is written
  std::string args;                 // after "run CONFIG"
  std::vector<std::string> expect;  // pieces the one error line must contain
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, OneClearLineNonZeroExitNothingWritten) {
  const BadCase& c = GetParam();
  const fs::path dir = vn::test::test_dir();
  const fs::path config = dir / "experiment.yaml";
  if (!c.config.empty()) std::ofstream(config) << c.config;
  const fs::path out = dir / "run";
  const auto outcome = run_vnhost("run " + config.string() + " --out " + out.string() + " " + c.args);

  EXPECT_NE(outcome.exit_code, 0);
  EXPECT_LT(outcome.exit_code, 128) << "killed by a signal";
  const auto lines = lines_of(outcome.err);
  ASSERT_EQ(lines.size(), 1u) << outcome.err;
  const std::string& line = lines[0];
  EXPECT_EQ(line.rfind("vnhost: error: ", 0), 0u) << line;
  for (const auto& piece : c.expect) {
    EXPECT_NE(line.find(piece), std::string::npos) << "missing '" << piece << "' in: " << line;
  }
  EXPECT_FALSE(fs::exists(out)) << "a run folder was written for bad input";
  EXPECT_LT(line.size(), 1000u) << "the message echoes too much of its input";
}

const std::string fixtures = VN_FIXTURE_DIR;

// Nine levels of ten aliases each: a billion values from a few hundred bytes.
const std::string kBillionLaughs = [] {
  std::string yaml = "l0: &l0 [lol]\n";
  for (int level = 1; level <= 9; ++level) {
    const std::string below = "*l" + std::to_string(level - 1);
    yaml += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) yaml += (i ? ", " : "") + below;
    yaml += "]\n";
  }
  return yaml;
}();

// The random agent's .so cut to half its size, as an interrupted copy leaves it.
std::string truncated_plugin() {
  const fs::path file = fs::temp_directory_path() / ("vn_truncated_" + std::to_string(::getpid())) / "agent_cut.so";
  fs::create_directories(file.parent_path());
  fs::copy_file(vn::PluginFinder::standard().find(vn::Kind::agent, "random").file, file,
                fs::copy_options::overwrite_existing);
  fs::resize_file(file, fs::file_size(file) / 2);
  return file.string();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInput,
    ::testing::Values(
        BadCase{"missing_config", "", "", {"config file", "experiment.yaml not found"}},
        BadCase{"yaml_syntax", "run: {episodes: 2\nenv: x\n", "", {"experiment.yaml:2:", "YAML syntax error"}},
        BadCase{"unknown_top_level_key", kGood + "learner: {plugin: td3}\n", "",
                {"experiment.yaml:7:10", "unknown key 'learner'"}},
        BadCase{"unknown_run_key", replace(kGood, "max_steps", "max_stpes"), "",
                {"experiment.yaml:1:", "unknown key 'max_stpes' at run.max_stpes", "did you mean 'max_steps'?"}},
        BadCase{"unknown_epsilon_key", kGood + "exploration: {epsilon: {strat: 1}}\n", "",
                {"unknown key 'strat' at exploration.epsilon.strat", "did you mean 'start'?"}},
        BadCase{"unknown_section_key", replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: er, parms: {}}"), "",
                {"experiment.yaml:4:", "unknown key 'buffer.parms'", "did you mean 'params'?"}},
        BadCase{"unknown_plugin_param",
                replace(kGood, "env: {plugin: pendulum}", "env: {plugin: pendulum, params: {max_sped: 4}}"), "",
                {"experiment.yaml:2:", "unknown parameter 'max_sped' at env.params.max_sped", "env 'pendulum'",
                 "did you mean 'max_speed'?", "vnhost plugins show pendulum"}},
        BadCase{"wrong_value_type", replace(kGood, "episodes: 2", "episodes: two"), "",
                {"experiment.yaml:1:", "run.episodes must be of type int, not 'two'"}},
        BadCase{"wrong_param_type", replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: er, params: {capacity: [1]}}"),
                "", {"experiment.yaml:4:", "buffer.params.capacity must be of type int, not a list"}},
        BadCase{"out_of_range", replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: er, params: {capacity: 0}}"),
                "", {"experiment.yaml:4:", "buffer.params.capacity = 0 must be >= 1"}},
        BadCase{"plugin_not_found", replace(kGood, "agent: {plugin: random}", "agent: {plugin: td4}"), "",
                {"experiment.yaml:3:17: agent: no agent plugin named 'td4'", "agent_td4.so", "lib/viznav/plugins", "VN_PLUGIN_PATH"}},
        BadCase{"not_a_plugin",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + fixtures + "/agent_not_a_plugin.so}"),
                "", {"agent_not_a_plugin.so is a shared library but not a VizNav plugin", "VN_PLUGIN"}},
        BadCase{"not_a_library",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + fixtures + "/agent_text_file.so}"),
                "", {"agent_text_file.so is not a loadable shared library"}},
        BadCase{"abi_mismatch",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + fixtures + "/agent_abi_mismatch.so}"),
                "", {"built against plugin API 999", "rebuild the plugin against plugin API 4"}},
        BadCase{"wrong_kind", replace(kGood, "agent: {plugin: random}", "agent: {plugin: pendulum}"), "",
                {"experiment.yaml:3:17: agent: 'pendulum' is an env plugin", "not an agent"}},
        BadCase{"missing_signal", replace(kGood, "{plugin: env_reward}", "{plugin: env_reward, params: {signal: speed}}"),
                "", {"experiment.yaml:6:", "reward term 'env_reward' needs the signal 'speed'", "env 'pendulum'",
                     "publishes: reward, theta, theta_dot"}},
        BadCase{"missing_section", replace(kGood, "buffer: {plugin: er}\n", ""), "", {"no 'buffer' section"}},
        BadCase{"worlds_not_a_range", kGood, "--set run.train_worlds=[5] --set run.eval_worlds=[9,10]",
                {"run.train_worlds must be [first, last], two world seeds with first <= last"}},
        BadCase{"worlds_backwards", kGood, "--set run.train_worlds=[10,1] --set run.eval_worlds=[20,30]",
                {"run.train_worlds must be [first, last]"}},
        BadCase{"train_worlds_alone", kGood, "--set run.train_worlds=[1,100]",
                {"run.train_worlds needs run.eval_worlds too"}},
        BadCase{"worlds_overlap", kGood, "--set run.train_worlds=[1,100] --set run.eval_worlds=[100,200]",
                {"run.train_worlds [1, 100] and run.eval_worlds [100, 200] overlap",
                 "evaluation must fly worlds no training episode saw"}},
        BadCase{"worlds_of_an_env_with_one", kGood, "--set run.train_worlds=[1,100] --set run.eval_worlds=[101,200]",
                {"env 'pendulum' has one world", "run.train_worlds asks for a world per episode"}},
        BadCase{"set_without_value", kGood, "--set run.episodes", {"--set 'run.episodes'", "KEY.PATH=VALUE"}},
        BadCase{"set_unknown_key", kGood, "--set agent.params.gamma=0.9",
                {"--set agent.params.gamma=0.9", "unknown parameter 'gamma'", "agent 'random'"}},
        BadCase{"set_into_a_value", kGood, "--set run.episodes.x=1", {"run.episodes is a value, not a section"}},
        BadCase{"set_new_section", kGood, "--set run.seed.x=1",
                {"--set run.seed.x=1: run.seed must be of type int, not a map"}},
        BadCase{"no_limits", replace(kGood, "episodes: 2", "episodes: 0"), "",
                {"run.episodes and run.total_steps are both 0"}},
        BadCase{"duplicate_reward_names", kGood + "  - {plugin: env_reward}\n", "",
                {"two reward terms are called 'env_reward'", "name: OTHER"}},
        // Each a crash, a hang or a hidden fault once; now one line.
        BadCase{"yaml_alias_of_itself", "a: &a [*a]\n", "", {"experiment.yaml:1:", "nested deeper than 32 levels"}},
        BadCase{"yaml_alias_bomb", kBillionLaughs, "", {"experiment.yaml:", "more than 100000 values"}},
        BadCase{"yaml_nested_too_deep", kGood + "x: " + std::string(40, '[') + std::string(40, ']') + "\n", "",
                {"experiment.yaml:7:", "nested deeper than 32 levels"}},
        BadCase{"run_name_up", replace(kGood, "name: bad", "name: '..'"), "",
                {"experiment.yaml:1:", "run.name '..' must be one plain folder name"}},
        BadCase{"reward_name_with_comma", replace(kGood, "{plugin: env_reward}", "{plugin: env_reward, name: 'a,b'}"),
                "", {"experiment.yaml:6:", "reward term name 'a,b' must be lower-case letters, digits and _"}},
        BadCase{"reward_name_with_newline",
                replace(kGood, "{plugin: env_reward}", "{plugin: env_reward, name: \"a\\nb\"}"), "",
                {"experiment.yaml:6:", "reward term name 'a\\nb' must be lower-case letters, digits and _"}},
        BadCase{"per_alpha_not_finite", replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: per, params: {alpha: 1e300}}"),
                "", {"experiment.yaml:4:", "buffer.params.alpha = 1e+300 must be <= 1"}},
        // Sizes a machine cannot hold: refused with the figures before anything is allocated.
        BadCase{"buffer_larger_than_memory", replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: er, params: {capacity: 1000000000000}}"),
                "", {"buffer: buffer 'er' could not be built: er: capacity 1000000000000", "GiB when full (",
                     "more than this machine's", "lower its capacity"}},
        BadCase{"camera_too_large", replace(kGood, "env: {plugin: pendulum}", "env: {plugin: neighborhood, params: {width: 4096}}"),
                "", {"env.params.width = 4096 must be <= 1024"}},
        BadCase{"long_value", replace(kGood, "episodes: 2", "episodes: " + std::string(100000, 'v')), "",
                {"experiment.yaml:1:", "run.episodes must be of type int, not 'vvvv", "…", "vvvv'"}},
        BadCase{"long_set", kGood, "--set run." + std::string(100000, 's') + "=1",
                {"unknown key 'ssss", "…"}},
        BadCase{"world_file_is_a_folder",
                replace(kGood, "env: {plugin: pendulum}", "env: {plugin: neighborhood, params: {world_file: " +
                                                              fixtures + "}}"),
                "", {"world file " + fixtures + " is a folder, not a file"}},
        BadCase{"truncated_plugin", replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + truncated_plugin() + "}"),
                "", {"agent_cut.so is cut short: its segments end at byte", "rebuild or reinstall it"}}),
    [](const auto& info) { return info.param.name; });

TEST(BadInput, AHugePathIsCutShortInTheMessage) {
  const fs::path config = vn::test::test_dir() / (std::string(100000, 'p') + ".yaml");
  const auto outcome = run_vnhost("run " + config.string());
  EXPECT_EQ(outcome.exit_code, 1);
  const auto lines = lines_of(outcome.err);
  ASSERT_EQ(lines.size(), 1u) << outcome.err.substr(0, 300);
  EXPECT_LT(lines[0].size(), 200u) << lines[0].substr(0, 300);
  EXPECT_NE(lines[0].find("pppp.yaml not found"), std::string::npos) << lines[0];
}

TEST(BadInputRunFolder, AnEarlierRunIsNeverReplacedWithoutOverwrite) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = dir / "experiment.yaml";
  std::ofstream(config) << kGood;
  const std::string out = (dir / "run").string();
  ASSERT_EQ(run_vnhost("run " + config.string() + " --out " + out).exit_code, 0);
  const std::string first = vn::test::read_file(dir / "run/episodes.csv");

  const auto again = run_vnhost("run " + config.string() + " --out " + out + " --set run.seed=2");
  EXPECT_NE(again.exit_code, 0);
  EXPECT_NE(again.err.find("already holds a run: pass --overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(vn::test::read_file(dir / "run/episodes.csv"), first);

  EXPECT_EQ(run_vnhost("run " + config.string() + " --out " + out + " --set run.seed=2 --overwrite").exit_code, 0);
  EXPECT_NE(vn::test::read_file(dir / "run/episodes.csv"), first);
}

}  // namespace
