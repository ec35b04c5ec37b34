// After its first learn() call, a td3 or ddpg agent's training step (learn and policy)
// allocates no memory, with the MLP and with a multi-stream conv network alike. Counted
// by interposing malloc for the whole process, plugin and OpenMP runtime included.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "plugin_test_support.hpp"

namespace {
std::atomic<long> g_mallocs{0};

#ifdef __SANITIZE_ADDRESS__
constexpr bool kSanitized = true;  // the sanitizer owns malloc: nothing to count with
#else
constexpr bool kSanitized = false;
#endif
}  // namespace

#ifndef __SANITIZE_ADDRESS__
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t size);

extern "C" void* malloc(std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
#endif

namespace {

vn::ActionSpec two_actions() {
  vn::ActionSpec a;
  a.names = {"u", "v"};
  a.low = Eigen::Vector2f(-2, 0);
  a.high = Eigen::Vector2f(2, 1);
  return a;
}

vn::ObservationSpec spec(bool images) {
  vn::ObservationSpec s;
  s.feature_names = {"x", "y", "z"};
  if (images) {
    s.rgb = {12, 10, 3};
    s.depth = {12, 10, 1};
    s.depth_max = 50;
  }
  return s;
}

// `recipe`: with configs/learnable/'s options: feature statistics, shifted images, a shared encoder.
long allocations_in_training_steps(const std::string& agent_name, bool images, int threads, bool recipe = false) {
  const vn::ObservationSpec obs_spec = spec(images);
  const vn::ActionSpec action_spec = two_actions();
  auto agent = vn::test::make_plugin<vn::Agent>(
      agent_name,
      [&](vn::Params& p) {
        p.set("batch_size", std::int64_t{16});
        p.set("threads", std::int64_t{threads});
        p.set("hidden", vn::IntList{32, 32});
        p.set("image_fc", vn::IntList{16});
        p.set("feature_fc", vn::IntList{8});
        p.set("conv", vn::IntTable{{4, 3, 2}, {8, 3, 1, 1}});
        if (recipe) {
          p.set("normalize_features", true);
          p.set("image_shift", std::int64_t{2});
          p.set("encoder", std::string("shared"));
        }
      },
      obs_spec, action_spec);
  auto buffer = vn::test::make_plugin<vn::ReplayBuffer>(
      "er", [](vn::Params& p) { p.set("capacity", std::int64_t{200}); }, obs_spec, action_spec);
  vn::Rng rng(1);
  vn::Observation obs, next;
  obs.resize(obs_spec);
  next.resize(obs_spec);
  Eigen::VectorXf action(2);
  for (int k = 0; k < 100; ++k) {
    for (auto& v : next.rgb.data) v = static_cast<std::uint8_t>(rng.below(256));
    for (auto& v : next.depth.data) v = static_cast<float>(rng.uniform(0, 50));
    next.features = Eigen::Vector3f::Random();
    action << static_cast<float>(rng.uniform(-2, 2)), static_cast<float>(rng.uniform(0, 1));
    buffer->add({obs, action, static_cast<float>(rng.normal()), next, k % 9 == 8, false});
    std::swap(obs, next);
  }
  std::vector<double> stats(agent->stat_names().size());
  agent->policy(obs, action);
  agent->learn(*buffer, rng, stats);
  agent->learn(*buffer, rng, stats);  // TD3's first actor update
  const long before = g_mallocs.load();
  for (int step = 0; step < 20; ++step) {
    agent->policy(obs, action);
    agent->learn(*buffer, rng, stats);
  }
  return g_mallocs.load() - before;
}

class NoAllocation : public ::testing::Test {
 protected:
  void SetUp() override {
    if (kSanitized) GTEST_SKIP() << "the sanitizer owns malloc";
  }
};

TEST_F(NoAllocation, Td3MlpOneThread) { EXPECT_EQ(allocations_in_training_steps("td3", false, 1), 0); }
TEST_F(NoAllocation, Td3ConvTwoThreads) { EXPECT_EQ(allocations_in_training_steps("td3", true, 2), 0); }
TEST_F(NoAllocation, DdpgConvOneThread) { EXPECT_EQ(allocations_in_training_steps("ddpg", true, 1), 0); }
TEST_F(NoAllocation, DdpgMlpTwoThreads) { EXPECT_EQ(allocations_in_training_steps("ddpg", false, 2), 0); }
TEST_F(NoAllocation, Td3ConvWithTheLearnableRecipesOptions) {
  EXPECT_EQ(allocations_in_training_steps("td3", true, 1, true), 0);
}

// The counter counts: one allocation is seen.
TEST_F(NoAllocation, TheCounterSeesAnAllocation) {
  const long before = g_mallocs.load();
  Eigen::VectorXf v(1000);
  v.setZero();
  EXPECT_GE(g_mallocs.load() - before, 1);
}

}  // namespace
