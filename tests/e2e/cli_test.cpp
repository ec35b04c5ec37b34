// The vnhost command line: plugin listing and documentation, usage errors.
#include <gtest/gtest.h>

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

TEST(Cli, HelpAndVersion) {
  const auto help = run_vnhost("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("run"), std::string::npos);
  EXPECT_NE(help.out.find("plugins"), std::string::npos);
  const auto version = run_vnhost("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("plugin API 2"), std::string::npos) << version.out;
}

}  // namespace
