// The vnhost command line: plugin listing and documentation, usage errors.
#include <gtest/gtest.h>

#include <vn/loader.hpp>

#include "run_vnhost.hpp"

namespace {
using vn::test::lines_of;
using vn::test::run_vnhost;

TEST(Cli, PluginsListsEveryShippedPluginWithKindVersionFileAndDescription) {
  const auto outcome = run_vnhost("plugins");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  for (const char* row : {"env     pendulum", "agent   random", "buffer  er", "reward  env_reward"}) {
    EXPECT_NE(outcome.out.find(row), std::string::npos) << row << "\n" << outcome.out;
  }
  EXPECT_NE(outcome.out.find("env_pendulum.so"), std::string::npos);
  EXPECT_NE(outcome.out.find("Gymnasium Pendulum-v1"), std::string::npos);
  EXPECT_NE(outcome.out.find("searched: "), std::string::npos);
}

TEST(Cli, PluginsFindsFoldersFromVnPluginPath) {
  const auto outcome = run_vnhost("plugins", "VN_PLUGIN_PATH=" VN_FIXTURE_DIR);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("env     counter"), std::string::npos) << outcome.out;
  // The broken fixtures are reported, not fatal.
  EXPECT_NE(outcome.out.find("skipped: "), std::string::npos);
  EXPECT_NE(outcome.out.find("plugin API 999"), std::string::npos);
}

TEST(Cli, PluginsShowPrintsParametersWithTypesDefaultsAndDocs) {
  const auto outcome = run_vnhost("plugins show er");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("buffer er "), std::string::npos) << outcome.out;
  EXPECT_NE(outcome.out.find("capacity"), std::string::npos);
  EXPECT_NE(outcome.out.find("int"), std::string::npos);
  EXPECT_NE(outcome.out.find("default 100000"), std::string::npos);
  EXPECT_NE(outcome.out.find("the oldest is overwritten"), std::string::npos);
}

TEST(Cli, UnknownPluginAndUsageErrorsAreOneLine) {
  const auto show = run_vnhost("plugins show nothing_here");
  EXPECT_EQ(show.exit_code, 1);
  EXPECT_EQ(lines_of(show.err).size(), 1u) << show.err;
  EXPECT_NE(show.err.find("no plugin named 'nothing_here'"), std::string::npos);

  const auto usage = run_vnhost("fly");
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_EQ(lines_of(usage.err).size(), 1u) << usage.err;
  EXPECT_NE(usage.err.find("vnhost --help"), std::string::npos);

  const auto no_config = run_vnhost("run");
  EXPECT_EQ(no_config.exit_code, 2);
  EXPECT_EQ(lines_of(no_config.err).size(), 1u) << no_config.err;
}

// Counts out of range, of the wrong type or too big for their type: once a hang, a run
// "until killed", a silent default or an uncaught exception; now one line and exit 2.
TEST(Cli, EveryNumericOptionHasARangeAndAOneLineRefusal) {
  const std::string run_folder = "/nonexistent";  // never reached: the options are refused first
  for (const std::string& args :
       {"eval " + run_folder + " --checkpoint " + run_folder + " --episodes 0",
        "eval " + run_folder + " --checkpoint " + run_folder + " --episodes -1",
        "eval " + run_folder + " --checkpoint " + run_folder + " --episodes 99999999999999999999",
        "eval " + run_folder + " --checkpoint " + run_folder + " --episodes 99999999999",
        std::string("sweep x.yaml --jobs 0"), std::string("sweep x.yaml --jobs -1"),
        std::string("plot " + run_folder + " --smooth 0"), std::string("trajectories " + run_folder + " --last 0")}) {
    const auto outcome = run_vnhost(args);
    EXPECT_EQ(outcome.exit_code, 2) << args << "\n" << outcome.err;
    EXPECT_EQ(lines_of(outcome.err).size(), 1u) << args << "\n" << outcome.err;
  }
}

TEST(Cli, ConformRefusesBadCountsAsVnhostDoes) {
  const std::string plugin = VN_FIXTURE_DIR "/env_counter.so";
  for (const std::string& args : {plugin + " --episodes abc", plugin + " --max-steps 99999999999",
                                  plugin + " --max-steps -5", plugin + " --episodes 0", plugin + " --frobnicate"}) {
    const auto outcome = vn::test::run_program(VN_CONFORM, args);
    EXPECT_EQ(outcome.exit_code, 2) << args << "\n" << outcome.out << outcome.err;
    const auto lines = lines_of(outcome.err);
    ASSERT_EQ(lines.size(), 1u) << args << "\n" << outcome.err;
    EXPECT_EQ(lines[0].rfind("vn-conform: error: ", 0), 0u) << lines[0];
  }
  // GoogleTest's flags still pass through.
  const auto listed = vn::test::run_program(VN_CONFORM, plugin + " --gtest_list_tests");
  EXPECT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_NE(listed.out.find("Env."), std::string::npos) << listed.out;
}

// One --set parser serves the three commands that take --set: each says of a value that is
// not YAML the same one line.
TEST(Cli, ASetValueThatIsNotYamlIsOneLineInEveryCommand) {
  const std::string quickstart = VN_SOURCE_DIR "/configs/quickstart.yaml";
  const vn::test::Outcome outcomes[] = {
      run_vnhost("run " + quickstart + " --set 'run.seed=[1,'"),
      run_vnhost("plugins show collision --set 'rho=['"),
      vn::test::run_program(VN_CONFORM, VN_FIXTURE_DIR "/env_counter.so --set 'terminate_at=['"),
  };
  for (const auto& outcome : outcomes) {
    EXPECT_NE(outcome.exit_code, 0) << outcome.err;
    const auto lines = lines_of(outcome.err);
    ASSERT_EQ(lines.size(), 1u) << outcome.err;
    EXPECT_NE(lines[0].find("': the value is not valid YAML: end of sequence flow not found"), std::string::npos)
        << lines[0];
  }
}

TEST(Cli, ACutShortPluginIsSkippedInTheListingAndTheRestAreListed) {
  const auto dir = vn::test::test_dir();
  const auto& random = vn::PluginFinder::standard().find(vn::Kind::agent, "random").file;
  std::filesystem::copy_file(random, dir / "agent_cut.so");
  std::filesystem::resize_file(dir / "agent_cut.so", std::filesystem::file_size(random) / 2);
  const auto outcome = run_vnhost("plugins --plugin-path " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("agent   random"), std::string::npos) << outcome.out;
  EXPECT_NE(outcome.out.find("skipped: " + (dir / "agent_cut.so").string() + " is cut short"), std::string::npos)
      << outcome.out;
}

TEST(Cli, HelpAndVersion) {
  const auto help = run_vnhost("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("run"), std::string::npos);
  EXPECT_NE(help.out.find("plugins"), std::string::npos);
  const auto version = run_vnhost("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("plugin API 5"), std::string::npos) << version.out;
  // The version a user cites is the one vnhost prints.
  const std::string citation = vn::test::read_file(VN_SOURCE_DIR "/CITATION.cff");
  const auto at = citation.find("\nversion: ");
  ASSERT_NE(at, std::string::npos);
  const std::string cited = citation.substr(at + 10, citation.find('\n', at + 1) - at - 10);
  EXPECT_EQ(version.out.rfind("vnhost " + cited + " (", 0), 0u) << version.out << " against CITATION.cff's " << cited;
}

}  // namespace
