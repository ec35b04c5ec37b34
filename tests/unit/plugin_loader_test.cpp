// Loading plugins: by name through the search path, by file, and refusing what is not a
// plugin for this vnhost with a message that says what to do.
#include <vn/loader.hpp>

#include <gtest/gtest.h>

#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "plugin_test_support.hpp"

namespace {
using vn::Kind;
using vn::PluginFinder;
using vn::test::error_of;

TEST(PluginLoader, FindsEveryShippedPluginWithItsDescriptor) {
  const auto plugins = PluginFinder::standard().discover();
  std::set<std::pair<Kind, std::string>> found;
  for (const auto* p : plugins) {
    found.insert({p->descriptor->kind, p->descriptor->name});
    EXPECT_EQ(p->descriptor->abi_version, VN_PLUGIN_ABI_VERSION);
    EXPECT_FALSE(std::string(p->descriptor->description).empty());
    EXPECT_EQ(p->file.filename().string(),
              std::string(vn::to_string(p->descriptor->kind)) + "_" + p->descriptor->name + ".so");
  }
  for (auto expected : std::vector<std::pair<Kind, std::string>>{
           {Kind::env, "pendulum"}, {Kind::agent, "random"}, {Kind::buffer, "er"}, {Kind::reward, "env_reward"}}) {
    EXPECT_TRUE(found.count(expected)) << expected.second;
  }
}

TEST(PluginLoader, UnknownNameListsTheSearchPathAndSuggests) {
  const auto finder = PluginFinder::standard();
  const std::string message = error_of([&] { finder.find(Kind::env, "pendulm"); });
  EXPECT_NE(message.find("no env plugin named 'pendulm'"), std::string::npos) << message;
  EXPECT_NE(message.find("env_pendulm.so"), std::string::npos) << message;
  EXPECT_NE(message.find(finder.search_path().back().string()), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'pendulum'?"), std::string::npos) << message;
  EXPECT_NE(message.find("VN_PLUGIN_PATH"), std::string::npos) << message;
}

TEST(PluginLoader, WrongKindIsNamed) {
  const auto finder = PluginFinder::standard();
  const std::string message = error_of([&] { finder.find(Kind::agent, "pendulum"); });
  EXPECT_NE(message.find("'pendulum' is an env plugin"), std::string::npos) << message;
  EXPECT_NE(message.find("not an agent"), std::string::npos) << message;
  const auto file = finder.find(Kind::env, "pendulum").file;
  const std::string by_path = error_of([&] { finder.find(Kind::buffer, file.string()); });
  EXPECT_NE(by_path.find("holds an env plugin ('pendulum'), not a buffer"), std::string::npos) << by_path;
}

TEST(PluginLoader, RefusesFilesThatAreNotPluginsOfThisApi) {
  const std::string dir = VN_FIXTURE_DIR;
  const std::string abi = error_of([&] { vn::load_plugin(dir + "/agent_abi_mismatch.so"); });
  EXPECT_NE(abi.find("built against plugin API 999"), std::string::npos) << abi;
  EXPECT_NE(abi.find("rebuild the plugin against plugin API " + std::to_string(VN_PLUGIN_ABI_VERSION)),
            std::string::npos)
      << abi;
  const std::string not_plugin = error_of([&] { vn::load_plugin(dir + "/agent_not_a_plugin.so"); });
  EXPECT_NE(not_plugin.find("not a VizNav plugin"), std::string::npos) << not_plugin;
  const std::string text = error_of([&] { vn::load_plugin(dir + "/agent_text_file.so"); });
  EXPECT_NE(text.find("not a loadable shared library"), std::string::npos) << text;
  const std::string missing = error_of([&] { vn::load_plugin(dir + "/agent_nothing.so"); });
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
}

TEST(PluginLoader, PluginPathAndVnPluginPathComeBeforeTheShippedFolder) {
  ::setenv("VN_PLUGIN_PATH", "/first:/second", 1);
  const auto finder = PluginFinder::standard({"/from_config"});
  ::unsetenv("VN_PLUGIN_PATH");
  ASSERT_EQ(finder.search_path().size(), 4u);
  EXPECT_EQ(finder.search_path()[0], "/from_config");
  EXPECT_EQ(finder.search_path()[1], "/first");
  EXPECT_EQ(finder.search_path()[2], "/second");
  EXPECT_EQ(finder.search_path()[3].filename(), "plugins");

  const auto with_fixtures = PluginFinder::standard({VN_FIXTURE_DIR});
  EXPECT_EQ(with_fixtures.find(Kind::env, "counter").descriptor->name, std::string("counter"));
}

// The probe that refuses such a file runs in a process of its own, also where this process
// has other threads (a Python interpreter, OpenBLAS's pool): the exception would otherwise
// come out of dlopen, or end this test binary in std::terminate.
TEST(PluginLoader, AFileWhoseGlobalObjectThrowsIsRefusedWhileOtherThreadsRun) {
  std::mutex mutex;
  std::condition_variable done;
  bool finished = false;
  std::thread other([&] {
    std::unique_lock lock(mutex);
    done.wait(lock, [&] { return finished; });
  });
  const std::string message =
      error_of([] { vn::load_plugin(std::string(VN_FIXTURE_DIR) + "/throwing/agent_throws_when_loaded.so"); });
  {
    std::lock_guard lock(mutex);
    finished = true;
  }
  done.notify_one();
  other.join();
  EXPECT_NE(message.find("agent_throws_when_loaded.so: the plugin's global objects throw or abort as it loads"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("it was not loaded"), std::string::npos) << message;
}

TEST(PluginLoader, ObjectsKeepTheirLibraryAndWork) {
  auto env = vn::test::make_plugin<vn::Environment>("pendulum");
  vn::EnvStep step;
  env->prepare_step(step);
  env->reset(1, step);
  EXPECT_EQ(step.obs.features.size(), 3);
}

}  // namespace
