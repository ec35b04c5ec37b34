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

// A copy of the random agent's .so, named `name`, to damage.
fs::path copy_of_the_random_agent(const std::string& name) {
  const fs::path file = fs::temp_directory_path() / ("vn_bad_plugins_" + std::to_string(::getpid())) / name;
  fs::create_directories(file.parent_path());
  fs::copy_file(vn::PluginFinder::standard().find(vn::Kind::agent, "random").file, file,
                fs::copy_options::overwrite_existing);
  return file;
}

// The random agent's .so cut to half its size, as an interrupted copy leaves it.
std::string truncated_plugin() {
  const fs::path file = copy_of_the_random_agent("agent_cut.so");
  fs::resize_file(file, fs::file_size(file) / 2);
  return file.string();
}

// The random agent's .so with its ELF header saying aarch64, as a plugin built on an ARM
// machine and copied here reads.
std::string foreign_machine_plugin() {
  const fs::path file = copy_of_the_random_agent("agent_arm.so");
  std::fstream elf(file, std::ios::in | std::ios::out | std::ios::binary);
  elf.seekp(18);  // e_machine, little-endian
  const unsigned char aarch64[2] = {183, 0};
  elf.write(reinterpret_cast<const char*>(aarch64), 2);
  return file.string();
}

// A config nested `levels` deep in block style: "x:\n k0:\n  k1:\n ..."
std::string deep_block(int levels) {
  std::string yaml = "x:\n";
  for (int i = 0; i < levels; ++i)
    yaml += std::string(static_cast<std::size_t>(i) + 1, ' ') + "k" + std::to_string(i) + ":\n";
  return yaml;
}

const std::string throwing = fixtures + "/throwing";

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInput,
    ::testing::Values(
        BadCase{"missing_config", "", "", {"config file", "experiment.yaml not found"}},
        BadCase{"yaml_syntax", "run: {episodes: 2\nenv: x\n", "", {"experiment.yaml:2:", "YAML syntax error"}},
        BadCase{"unknown_top_level_key",
                kGood + "learner: {plugin: td3}\n",
                "",
                {"experiment.yaml:7:10", "unknown key 'learner'"}},
        BadCase{"unknown_run_key",
                replace(kGood, "max_steps", "max_stpes"),
                "",
                {"experiment.yaml:1:", "unknown key 'max_stpes' at run.max_stpes", "did you mean 'max_steps'?"}},
        BadCase{"unknown_epsilon_key",
                kGood + "exploration: {epsilon: {strat: 1}}\n",
                "",
                {"unknown key 'strat' at exploration.epsilon.strat", "did you mean 'start'?"}},
        BadCase{"unknown_section_key",
                replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: er, parms: {}}"),
                "",
                {"experiment.yaml:4:", "unknown key 'buffer.parms'", "did you mean 'params'?"}},
        BadCase{"unknown_plugin_param",
                replace(kGood, "env: {plugin: pendulum}", "env: {plugin: pendulum, params: {max_sped: 4}}"),
                "",
                {"experiment.yaml:2:", "unknown parameter 'max_sped' at env.params.max_sped", "env 'pendulum'",
                 "did you mean 'max_speed'?", "vnhost plugins show pendulum"}},
        BadCase{"wrong_value_type",
                replace(kGood, "episodes: 2", "episodes: two"),
                "",
                {"experiment.yaml:1:", "run.episodes must be of type int, not 'two'"}},
        BadCase{"wrong_param_type",
                replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: er, params: {capacity: [1]}}"),
                "",
                {"experiment.yaml:4:", "buffer.params.capacity must be of type int, not a list"}},
        BadCase{"out_of_range",
                replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: er, params: {capacity: 0}}"),
                "",
                {"experiment.yaml:4:", "buffer.params.capacity = 0 must be >= 1"}},
        BadCase{"plugin_not_found",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: td4}"),
                "",
                {"experiment.yaml:3:17: agent: no agent plugin named 'td4'", "agent_td4.so", "lib/viznav/plugins",
                 "VN_PLUGIN_PATH"}},
        BadCase{"not_a_plugin",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + fixtures + "/agent_not_a_plugin.so}"),
                "",
                {"agent_not_a_plugin.so is a shared library but not a VizNav plugin", "VN_PLUGIN"}},
        BadCase{"not_a_library",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + fixtures + "/agent_text_file.so}"),
                "",
                {"agent_text_file.so is not a loadable shared library"}},
        BadCase{"abi_mismatch",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + fixtures + "/agent_abi_mismatch.so}"),
                "",
                {"built against plugin API 999", "rebuild the plugin against plugin API 5"}},
        BadCase{"wrong_kind",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: pendulum}"),
                "",
                {"experiment.yaml:3:17: agent: 'pendulum' is an env plugin", "not an agent"}},
        BadCase{"missing_signal",
                replace(kGood, "{plugin: env_reward}", "{plugin: env_reward, params: {signal: speed}}"),
                "",
                {"experiment.yaml:6:", "reward term 'env_reward' needs the signal 'speed'", "env 'pendulum'",
                 "publishes: reward, theta, theta_dot"}},
        BadCase{"missing_section", replace(kGood, "buffer: {plugin: er}\n", ""), "", {"no 'buffer' section"}},
        BadCase{"worlds_not_a_range",
                kGood,
                "--set run.train_worlds=[5] --set run.eval_worlds=[9,10]",
                {"run.train_worlds must be [first, last], two world seeds with first <= last"}},
        BadCase{"worlds_backwards",
                kGood,
                "--set run.train_worlds=[10,1] --set run.eval_worlds=[20,30]",
                {"run.train_worlds must be [first, last]"}},
        BadCase{"train_worlds_alone",
                kGood,
                "--set run.train_worlds=[1,100]",
                {"run.train_worlds needs run.eval_worlds too"}},
        BadCase{"worlds_overlap",
                kGood,
                "--set run.train_worlds=[1,100] --set run.eval_worlds=[100,200]",
                {"run.train_worlds [1, 100] and run.eval_worlds [100, 200] overlap",
                 "evaluation must fly worlds no training episode saw"}},
        BadCase{"worlds_of_an_env_with_one",
                kGood,
                "--set run.train_worlds=[1,100] --set run.eval_worlds=[101,200]",
                {"env 'pendulum' has one world", "run.train_worlds asks for a world per episode"}},
        BadCase{"set_without_value", kGood, "--set run.episodes", {"--set 'run.episodes'", "KEY.PATH=VALUE"}},
        BadCase{"set_unknown_key",
                kGood,
                "--set agent.params.gamma=0.9",
                {"--set agent.params.gamma=0.9", "unknown parameter 'gamma'", "agent 'random'"}},
        BadCase{"set_into_a_value", kGood, "--set run.episodes.x=1", {"run.episodes is a value, not a section"}},
        BadCase{"set_new_section",
                kGood,
                "--set run.seed.x=1",
                {"--set run.seed.x=1: run.seed must be of type int, not a map"}},
        BadCase{"no_limits",
                replace(kGood, "episodes: 2", "episodes: 0"),
                "",
                {"run.episodes and run.total_steps are both 0"}},
        BadCase{"duplicate_reward_names",
                kGood + "  - {plugin: env_reward}\n",
                "",
                {"two reward terms are called 'env_reward'", "name: OTHER"}},
        // Each a crash, a hang or a hidden fault once; now one line.
        BadCase{"yaml_alias_of_itself", "a: &a [*a]\n", "", {"experiment.yaml:1:", "nested deeper than 32 levels"}},
        BadCase{"yaml_alias_bomb", kBillionLaughs, "", {"experiment.yaml:", "more than 100000 values"}},
        BadCase{"yaml_nested_too_deep",
                kGood + "x: " + std::string(40, '[') + std::string(40, ']') + "\n",
                "",
                {"experiment.yaml:7:", "nested deeper than 32 levels"}},
        BadCase{"run_name_up",
                replace(kGood, "name: bad", "name: '..'"),
                "",
                {"experiment.yaml:1:", "run.name '..' must be one plain folder name"}},
        BadCase{"reward_name_with_comma",
                replace(kGood, "{plugin: env_reward}", "{plugin: env_reward, name: 'a,b'}"),
                "",
                {"experiment.yaml:6:", "reward term name 'a,b' must be lower-case letters, digits and _"}},
        BadCase{"reward_name_with_newline",
                replace(kGood, "{plugin: env_reward}", "{plugin: env_reward, name: \"a\\nb\"}"),
                "",
                {"experiment.yaml:6:", "reward term name 'a\\nb' must be lower-case letters, digits and _"}},
        BadCase{"per_alpha_not_finite",
                replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: per, params: {alpha: 1e300}}"),
                "",
                {"experiment.yaml:4:", "buffer.params.alpha = 1e+300 must be <= 1"}},
        // Sizes a machine cannot hold: refused with the figures before anything is allocated.
        BadCase{"buffer_larger_than_memory",
                replace(kGood, "buffer: {plugin: er}", "buffer: {plugin: er, params: {capacity: 1000000000000}}"),
                "",
                {"buffer: buffer 'er' could not be built: er: capacity 1000000000000", "GiB when full (",
                 "more than this machine's", "lower its capacity"}},
        BadCase{"camera_too_large",
                replace(kGood, "env: {plugin: pendulum}", "env: {plugin: neighborhood, params: {width: 4096}}"),
                "",
                {"env.params.width = 4096 must be <= 1024"}},
        BadCase{"long_value",
                replace(kGood, "episodes: 2", "episodes: " + std::string(100000, 'v')),
                "",
                {"experiment.yaml:1:", "run.episodes must be of type int, not 'vvvv", "…", "vvvv'"}},
        BadCase{"long_set", kGood, "--set run." + std::string(100000, 's') + "=1", {"unknown key 'ssss", "…"}},
        BadCase{"world_file_is_a_folder",
                replace(kGood, "env: {plugin: pendulum}",
                        "env: {plugin: neighborhood, params: {world_file: " + fixtures + "}}"),
                "",
                {"world file " + fixtures + " is a folder, not a file"}},
        // Found by the second hardening pass; each a crash, a hang or an unhelpful line once.
        BadCase{"set_not_utf8",
                kGood,
                "--set 'run.name=n\xff'",
                {"--set 'run.name=n\\xff' is not UTF-8 text (byte 0xff at position 11)", "write it in UTF-8"}},
        BadCase{"value_not_utf8",
                replace(kGood, "name: bad",
                        "name: \"b\xe9"
                        "d\""),
                "",
                {"experiment.yaml:1:", "the value at run.name 'b\\xe9d' is not UTF-8 text (byte 0xe9 at position 2)"}},
        BadCase{"key_not_utf8", kGood + "\xc3x: 1\n", "", {"experiment.yaml:7:", "the key '\\xc3x' is not UTF-8 text"}},
        BadCase{"flow_nested_1000",
                kGood + "x: " + std::string(1000, '[') + std::string(1000, ']') + "\n",
                "",
                {"experiment.yaml:7:", "nested deeper than 32 levels"}},
        BadCase{"flow_nested_100000",
                kGood + "x: " + std::string(100000, '[') + std::string(100000, ']') + "\n",
                "",
                {"experiment.yaml:7:", "nested deeper than 32 levels"}},
        BadCase{
            "block_nested_1000", kGood + deep_block(1000), "", {"experiment.yaml:", "nested deeper than 32 levels"}},
        BadCase{"long_plugin_name",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + std::string(300, 'a') + "}"),
                "",
                {"no agent plugin named 'aaaa", "…", "agent_aaaa"}},
        BadCase{"plugin_of_another_machine",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + foreign_machine_plugin() + "}"),
                "",
                {"agent_arm.so is built for 64-bit ARM (aarch64), but this vnhost runs on x86-64",
                 "build the plugin on this machine"}},
        BadCase{
            "world_file_is_a_device",
            replace(kGood, "env: {plugin: pendulum}", "env: {plugin: neighborhood, params: {world_file: /dev/zero}}"),
            "",
            {"world file /dev/zero is not a regular file (a device or a pipe?)"}},
        BadCase{"world_size_unbounded",
                replace(kGood, "env: {plugin: pendulum}", "env: {plugin: neighborhood, params: {size: 1e9}}"),
                "",
                {"env.params.size = 1000000000.0 must be <= 5000"}},
        BadCase{
            "world_of_too_many_bodies",
            replace(kGood, "env: {plugin: pendulum}", "env: {plugin: neighborhood, params: {size: 5000, block: 10}}"),
            "",
            {"neighborhood: a world of size 5000.0 m with block 10.0 m has 2.5e+05 blocks, about 4.7e+06 bodies",
             "more than the 100000 a world may hold", "lower size, or raise block"}},
        BadCase{"city_of_too_many_bodies",
                replace(kGood, "env: {plugin: pendulum}", "env: {plugin: city, params: {size: 5000, block: 10}}"),
                "",
                {"city: a world of size 5000.0 m with block 10.0 m has 2.5e+05 blocks, about 1.9e+06 bodies",
                 "lower size, or raise block"}},
        BadCase{"constructor_throws_an_int",
                replace(kGood, "agent: {plugin: random}",
                        "agent: {plugin: " + throwing + "/agent_throwing.so, params: {throws_in: constructor}}"),
                "",
                {"agent_throwing.so: plugin 'throwing' threw something that is not a std::exception from its "
                 "constructor",
                 "a plugin throws vn::Error with a message"}},
        BadCase{
            "global_object_throws_as_it_loads",
            replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + throwing + "/agent_throws_when_loaded.so}"),
            "",
            {"agent_throws_when_loaded.so: the plugin's global objects throw or abort as it loads (a child "
             "process that loaded it",
             "it was not loaded"}},
        BadCase{"truncated_plugin",
                replace(kGood, "agent: {plugin: random}", "agent: {plugin: " + truncated_plugin() + "}"),
                "",
                {"agent_cut.so is cut short: its segments end at byte", "rebuild or reinstall it"}}),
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

namespace {

// An int thrown from a call during training or from load() on --resume: one line naming the
// plugin and the call, exit 1, never std::terminate's abort.
TEST(BadInput, APluginThatThrowsAnIntIsNamedWithItsCall) {
  const fs::path dir = vn::test::test_dir();
  const fs::path config = dir / "experiment.yaml";
  std::ofstream(config) << replace(kGood, "agent: {plugin: random}",
                                   "agent: {plugin: " + throwing + "/agent_throwing.so}");
  for (const char* call : {"policy", "learn"}) {
    const auto outcome =
        run_vnhost("run " + config.string() + " --out " + (dir / call).string() +
                   " --set agent.params.throws_in=" + call + " --set run.learn_start=1 --set run.eval_episodes=1");
    EXPECT_EQ(outcome.exit_code, 1) << call;
    const auto lines = lines_of(outcome.err);
    ASSERT_EQ(lines.size(), 1u) << outcome.err;
    EXPECT_NE(lines[0].find("agent '" + throwing +
                            "/agent_throwing.so' threw something that is not a std::exception from " + call + "()"),
              std::string::npos)
        << lines[0];
  }
  // load(): called only by a resumed run.
  const fs::path out = dir / "load";
  const std::string run = "run " + config.string() + " --out " + out.string() + " --set agent.params.throws_in=load";
  ASSERT_EQ(run_vnhost(run).exit_code, 0);
  fs::remove(out / "summary.json");
  const auto resumed = run_vnhost(run + " --resume");
  EXPECT_EQ(resumed.exit_code, 1);
  const auto lines = lines_of(resumed.err);
  ASSERT_EQ(lines.size(), 1u) << resumed.err;
  EXPECT_NE(lines[0].find("the agent threw something that is not a std::exception from load()"), std::string::npos)
      << lines[0];
}

// In the plugin path, the file whose global object throws is skipped with its reason and
// the rest are listed (vnhost plugins once aborted there).
TEST(BadInput, APluginThatEndsItsLoadingIsSkippedInTheListing) {
  const auto outcome = run_vnhost("plugins", "VN_PLUGIN_PATH=" + throwing);
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("throwing"), std::string::npos) << outcome.out;
  EXPECT_NE(
      outcome.out.find("skipped: " + throwing + "/agent_throws_when_loaded.so: the plugin's global objects throw"),
      std::string::npos)
      << outcome.out;
  EXPECT_NE(outcome.out.find("td3"), std::string::npos) << "the shipped plugins are listed too";
}

TEST(BadInput, AHugePluginPathIsCutShortInTheMessage) {
  const auto outcome =
      run_vnhost("run " + std::string(VN_SOURCE_DIR) + "/configs/pendulum.yaml --set agent.plugin=nothere",
                 "VN_PLUGIN_PATH=/" + std::string(100000, 'p'));
  EXPECT_EQ(outcome.exit_code, 1);
  const auto lines = lines_of(outcome.err);
  ASSERT_EQ(lines.size(), 1u) << outcome.err.substr(0, 300);
  EXPECT_LT(lines[0].size(), 1000u) << lines[0].substr(0, 1200);
  EXPECT_NE(lines[0].find("no agent plugin named 'nothere'"), std::string::npos) << lines[0].substr(0, 1200);
}

}  // namespace
