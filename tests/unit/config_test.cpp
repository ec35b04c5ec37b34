#include "experiment/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vn/error.hpp>

namespace {
namespace fs = std::filesystem;
using vn::host::Config;

// A fresh folder of config files for one test.
class ConfigFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vn_config_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }
  std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const vn::Error& e) {
      return e.what();
    }
    return "(no error)";
  }
  fs::path dir_;
};

TEST_F(ConfigFiles, WhereGivesFileLineAndColumn) {
  const fs::path file = write("a.yaml", "run:\n  seed: 3\n  name: x\nagent: {plugin: td3}\n");
  const Config c = Config::load(file);
  EXPECT_EQ(c.where("run.seed"), file.string() + ":2:9");
  EXPECT_EQ(c.where("agent.plugin"), file.string() + ":4:17");
  // A key that is not there: where its section was written.
  EXPECT_EQ(c.where("run.episodes"), c.where("run"));
}

TEST_F(ConfigFiles, YamlSyntaxErrorNamesFileLineAndColumn) {
  const fs::path file = write("bad.yaml", "run:\n  seed: [1, 2\nagent: x\n");
  const std::string message = error_of([&] { Config::load(file); });
  EXPECT_NE(message.find(file.string() + ":3:"), std::string::npos) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

TEST_F(ConfigFiles, DuplicateKeysAreErrors) {
  const fs::path file = write("dup.yaml", "run: {seed: 1}\nenv: {plugin: a}\nrun: {seed: 2}\n");
  EXPECT_EQ(error_of([&] { Config::load(file); }),
            file.string() + ":3:1: key 'run' appears twice in this map; keep one");
}

TEST_F(ConfigFiles, MissingFileIsAnError) {
  EXPECT_EQ(error_of([&] { Config::load(dir_ / "nope.yaml"); }),
            "config file " + (dir_ / "nope.yaml").string() + " not found");
}

TEST_F(ConfigFiles, BaseMergesMapsAndReplacesScalarsAndLists) {
  write("common/base.yaml",
        "run: {seed: 1, episodes: 10, max_steps: 5}\n"
        "agent: {plugin: td3, params: {gamma: 0.9, hidden: [256, 256]}}\n"
        "rewards: [{plugin: a}, {plugin: b}]\n");
  const fs::path file = write("exp/x.yaml",
                              "base: ../common/base.yaml\n"
                              "run: {episodes: 20}\n"
                              "agent: {params: {hidden: [64]}}\n"
                              "rewards: [{plugin: c}]\n");
  const Config c = Config::load(file);
  const YAML::Node& r = c.root();
  EXPECT_EQ(r["run"]["seed"].as<int>(), 1);        // kept from the base
  EXPECT_EQ(r["run"]["episodes"].as<int>(), 20);   // overridden
  EXPECT_EQ(r["run"]["max_steps"].as<int>(), 5);
  EXPECT_EQ(r["agent"]["plugin"].as<std::string>(), "td3");       // nested: kept
  EXPECT_DOUBLE_EQ(r["agent"]["params"]["gamma"].as<double>(), 0.9);
  ASSERT_EQ(r["agent"]["params"]["hidden"].size(), 1u);           // a list is replaced whole
  EXPECT_EQ(r["agent"]["params"]["hidden"][0].as<int>(), 64);
  ASSERT_EQ(r["rewards"].size(), 1u);
  EXPECT_EQ(r["rewards"][0]["plugin"].as<std::string>(), "c");
  EXPECT_FALSE(r["base"]);
  // Each value remembers its own file.
  EXPECT_EQ(c.where("run.seed"), (dir_ / "common/base.yaml").string() + ":1:13");
  EXPECT_EQ(c.where("run.episodes"), file.string() + ":2:17");
}

TEST_F(ConfigFiles, BaseChainsMissingBasesAndCyclesAreErrors) {
  write("a.yaml", "base: b.yaml\nrun: {seed: 1}\n");
  write("b.yaml", "base: c.yaml\nrun: {seed: 2, episodes: 3}\n");
  write("c.yaml", "run: {seed: 3, episodes: 4, max_steps: 5}\n");
  const Config c = Config::load(dir_ / "a.yaml");
  EXPECT_EQ(c.root()["run"]["seed"].as<int>(), 1);
  EXPECT_EQ(c.root()["run"]["episodes"].as<int>(), 3);
  EXPECT_EQ(c.root()["run"]["max_steps"].as<int>(), 5);

  write("m.yaml", "base: missing.yaml\n");
  EXPECT_EQ(error_of([&] { Config::load(dir_ / "m.yaml"); }),
            "config file " + (dir_ / "missing.yaml").string() + " not found (the base of " +
                (dir_ / "m.yaml").string() + ")");

  write("x.yaml", "base: y.yaml\n");
  write("y.yaml", "base: x.yaml\n");
  EXPECT_NE(error_of([&] { Config::load(dir_ / "x.yaml"); }).find("may not include itself"), std::string::npos);
}

TEST_F(ConfigFiles, SetOverridesNestedKeysListEntriesAndAddsKeys) {
  Config c = Config::load(write("s.yaml", "run: {seed: 1}\nrewards: [{plugin: a, weight: 1}]\n"));
  c.set("run.seed=7");
  c.set("agent.params.hidden=[400, 300]");
  c.set("rewards.0.weight=2.5");
  EXPECT_EQ(c.root()["run"]["seed"].as<int>(), 7);
  EXPECT_EQ(c.root()["agent"]["params"]["hidden"][1].as<int>(), 300);
  EXPECT_DOUBLE_EQ(c.root()["rewards"][0]["weight"].as<double>(), 2.5);
  EXPECT_EQ(c.where("run.seed"), "--set run.seed=7");
  EXPECT_EQ(c.where("agent.params.hidden.0"), "--set agent.params.hidden=[400, 300]");
}

TEST_F(ConfigFiles, InvalidSetsSayWhy) {
  Config c = Config::load(write("s.yaml", "run: {seed: 1}\nrewards: [{plugin: a}]\n"));
  EXPECT_NE(error_of([&] { c.set("run.seed"); }).find("expected KEY.PATH=VALUE"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set("=3"); }).find("expected KEY.PATH=VALUE"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set("run..seed=3"); }).find("expected KEY.PATH=VALUE"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set("run.seed.x=3"); }).find("run.seed is a value, not a section"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set("rewards.3.weight=1"); }).find("has 1 entries"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set("rewards.first.weight=1"); }).find("is a list"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set("run.seed=[1,"); }).find("not valid YAML"), std::string::npos);
}

}  // namespace
