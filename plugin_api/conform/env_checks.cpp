// Checks of an environment, after Gymnasium's check_env and OpenSpiel's RandomSimTest:
// specs agree with what reset and step write, reset and step write every field whatever
// the EnvStep held, a seed decides an episode (and a world seed its world, for an env
// that draws worlds), random episodes run, and a terminated episode cannot be stepped.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include "conform.hpp"

namespace vn::conform {
namespace {

std::shared_ptr<Environment> make_env() { return make<Environment>(params()); }

// What one rollout produced, to compare rollouts exactly.
struct Rollout {
  std::vector<Observation> observations;
  std::vector<Signals> signals;
  std::vector<bool> terminated;
};

// `handed_in`, when given, sets what the EnvStep holds before each reset and step.
Rollout rollout(Environment& env, std::uint64_t seed, std::uint64_t action_seed, int steps,
                void (*handed_in)(EnvStep&) = nullptr) {
  Rollout r;
  EnvStep step;
  env.prepare_step(step);
  if (handed_in) handed_in(step);
  env.reset(seed, step);
  Rng rng(action_seed);
  Eigen::VectorXf action;
  for (int t = 0;; ++t) {
    r.observations.push_back(step.obs);
    r.signals.push_back(step.signals);
    r.terminated.push_back(step.terminated);
    if (t == steps || step.terminated) break;
    random_action(env.action_spec(), rng, action);
    if (handed_in) handed_in(step);
    env.step(action, step);
  }
  return r;
}

// The host hands reset and step an EnvStep it used before (it keeps two and alternates
// them), still holding an earlier step's values. This is such a step at its worst: NaN
// where numbers were, `terminated` set, garbage pixels.
void poison(EnvStep& s) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  s.obs.features.setConstant(nan);
  std::fill(s.obs.rgb.data.begin(), s.obs.rgb.data.end(), std::uint8_t{0xA5});
  std::fill(s.obs.depth.data.begin(), s.obs.depth.data.end(), nan);
  std::fill(s.signals.begin(), s.signals.end(), std::numeric_limits<double>::quiet_NaN());
  s.terminated = true;
}

// And at its best: every number 0, `terminated` false.
void clear(EnvStep& s) {
  s.obs.features.setZero();
  std::fill(s.obs.rgb.data.begin(), s.obs.rgb.data.end(), std::uint8_t{0});
  std::fill(s.obs.depth.data.begin(), s.obs.depth.data.end(), 0.0f);
  std::fill(s.signals.begin(), s.signals.end(), 0.0);
  s.terminated = false;
}

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Where an episode whose EnvSteps were handed in poisoned differs from the same episode
// handed cleared ones: a field that reset or step left as it was, or one they read.
::testing::AssertionResult same_episode(const Environment& env, const Rollout& cleared, const Rollout& poisoned) {
  const char* rule =
      ": reset and step must write every field of `out` and read none, since the host hands in "
      "an EnvStep of an earlier step";
  const std::size_t n = std::min(cleared.observations.size(), poisoned.observations.size());
  for (std::size_t t = 0; t < n; ++t) {
    const std::string when = t == 0 ? "after reset" : "after step " + std::to_string(t);
    const Observation &c = cleared.observations[t], &p = poisoned.observations[t];
    if (cleared.terminated[t] != poisoned.terminated[t]) {
      return ::testing::AssertionFailure()
             << when << ", `terminated` is " << poisoned.terminated[t] << " when the EnvStep handed in had it set, "
             << cleared.terminated[t] << " when not" << rule << "; `terminated` left set makes every later "
             << "episode of a run last one step";
    }
    for (Eigen::Index i = 0; i < c.features.size(); ++i) {
      if (!same_bits(c.features[i], p.features[i])) {
        return ::testing::AssertionFailure()
               << when << ", feature '" << env.observation_spec().feature_names[static_cast<std::size_t>(i)] << "' is "
               << p.features[i] << " when the EnvStep handed in held NaN, " << c.features[i] << " when it held 0"
               << rule;
      }
    }
    for (std::size_t i = 0; i < c.rgb.data.size(); ++i) {
      if (c.rgb.data[i] != p.rgb.data[i]) {
        return ::testing::AssertionFailure()
               << when << ", rgb byte " << i << " is " << int{p.rgb.data[i]}
               << " when the EnvStep handed in held 165 there, " << int{c.rgb.data[i]} << " when it held 0" << rule;
      }
    }
    for (std::size_t i = 0; i < c.depth.data.size(); ++i) {
      if (!same_bits(c.depth.data[i], p.depth.data[i])) {
        return ::testing::AssertionFailure()
               << when << ", depth value " << i << " is " << p.depth.data[i]
               << " when the EnvStep handed in held NaN there, " << c.depth.data[i] << " when it held 0" << rule;
      }
    }
    for (std::size_t i = 0; i < cleared.signals[t].size(); ++i) {
      if (!same_bits(cleared.signals[t][i], poisoned.signals[t][i])) {
        return ::testing::AssertionFailure()
               << when << ", signal '" << env.signal_names()[i] << "' is " << poisoned.signals[t][i]
               << " when the EnvStep handed in held NaN, " << cleared.signals[t][i] << " when it held 0" << rule;
      }
    }
  }
  if (cleared.observations.size() != poisoned.observations.size()) {
    return ::testing::AssertionFailure() << "the episode lasted " << poisoned.observations.size() - 1
                                         << " steps when handed poisoned EnvSteps, " << cleared.observations.size() - 1
                                         << " when handed cleared ones" << rule;
  }
  return ::testing::AssertionSuccess();
}

bool same(const Observation& a, const Observation& b) {
  return a.rgb.data == b.rgb.data && a.depth.data == b.depth.data && a.features.size() == b.features.size() &&
         std::memcmp(a.features.data(), b.features.data(), sizeof(float) * a.features.size()) == 0;
}

::testing::AssertionResult matches_spec(const Environment& env, const EnvStep& step) {
  const ObservationSpec& spec = env.observation_spec();
  auto image_ok = [](const auto& image, const ImageSpec& s) {
    return image.width == s.width && image.height == s.height && image.channels == s.channels &&
           image.data.size() == s.size();
  };
  if (!image_ok(step.obs.rgb, spec.rgb)) return ::testing::AssertionFailure() << "rgb image differs from its spec";
  if (!image_ok(step.obs.depth, spec.depth)) return ::testing::AssertionFailure() << "depth image differs from its spec";
  if (step.obs.features.size() != spec.features()) {
    return ::testing::AssertionFailure() << step.obs.features.size() << " features, the spec declares "
                                         << spec.features();
  }
  for (Eigen::Index i = 0; i < step.obs.features.size(); ++i) {
    if (!std::isfinite(step.obs.features[i])) {
      return ::testing::AssertionFailure() << "feature '" << spec.feature_names[static_cast<std::size_t>(i)]
                                           << "' is " << step.obs.features[i];
    }
  }
  for (float d : step.obs.depth.data) {
    if (!(d >= 0 && d <= spec.depth_max)) {
      return ::testing::AssertionFailure() << "depth " << d << " outside [0, depth_max = " << spec.depth_max << "]";
    }
  }
  if (step.signals.size() != env.signal_names().size()) {
    return ::testing::AssertionFailure() << step.signals.size() << " signals, " << env.signal_names().size()
                                         << " declared";
  }
  for (std::size_t i = 0; i < step.signals.size(); ++i) {
    if (!std::isfinite(step.signals[i])) {
      return ::testing::AssertionFailure() << "signal '" << env.signal_names()[i] << "' is " << step.signals[i];
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(Env, SpecsAreConsistent) {
  auto env = make_env();
  const ActionSpec& a = env->action_spec();
  ASSERT_GT(a.size(), 0) << "no actions";
  ASSERT_EQ(a.low.size(), a.size()) << "low bounds and action names differ in number";
  ASSERT_EQ(a.high.size(), a.size()) << "high bounds and action names differ in number";
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(std::isfinite(a.low[i]) && std::isfinite(a.high[i])) << "bounds of '" << a.names[i] << "'";
    EXPECT_LT(a.low[i], a.high[i]) << "bounds of '" << a.names[i] << "'";
  }
  const ObservationSpec& o = env->observation_spec();
  if (o.rgb.present()) EXPECT_EQ(o.rgb.channels, 3) << "an RGB image has 3 channels";
  if (o.depth.present()) {
    EXPECT_EQ(o.depth.channels, 1) << "a depth image has 1 channel";
    EXPECT_GT(o.depth_max, 0) << "depth_max must be set with a depth image";
  }
  EXPECT_TRUE(o.features() > 0 || o.rgb.present() || o.depth.present()) << "the observation is empty";
  auto unique_and_named = [](const std::vector<std::string>& names, const char* what) {
    std::set<std::string> seen;
    for (const auto& n : names) {
      EXPECT_FALSE(n.empty()) << "an unnamed " << what;
      EXPECT_TRUE(seen.insert(n).second) << what << " '" << n << "' is declared twice";
    }
  };
  unique_and_named(o.feature_names, "feature");
  unique_and_named(a.names, "action");
  unique_and_named(env->signal_names(), "signal");
}

TEST(Env, ResetAndStepWriteWhatTheSpecsDeclare) {
  auto env = make_env();
  EnvStep step;
  env->prepare_step(step);
  env->reset(3, step);
  ASSERT_TRUE(matches_spec(*env, step)) << "after reset";
  Rng rng(5);
  Eigen::VectorXf action;
  for (int t = 0; t < options().max_steps && !step.terminated; ++t) {
    random_action(env->action_spec(), rng, action);
    env->step(action, step);
    ASSERT_TRUE(matches_spec(*env, step)) << "after step " << t + 1;
  }
}

TEST(Env, ResetAndStepOverwriteEveryField) {
  // Two instances, given the same episodes in the same order, so that only what was
  // handed in differs, even for an env whose seed does not decide its episodes (that is
  // Env.TheSameSeedGivesTheSameEpisode's to report).
  auto for_cleared = make_env(), for_poisoned = make_env();
  for (std::uint64_t seed = 21; seed < 24; ++seed) {
    const Rollout cleared = rollout(*for_cleared, seed, seed, options().max_steps, clear);
    const Rollout poisoned = rollout(*for_poisoned, seed, seed, options().max_steps, poison);
    ASSERT_TRUE(same_episode(*for_cleared, cleared, poisoned)) << "(seed " << seed << ")";
  }
}

TEST(Env, TheSameSeedGivesTheSameEpisode) {
  auto env = make_env();
  const int k = options().max_steps;
  const Rollout a = rollout(*env, 11, 1, k);
  rollout(*env, 12, 2, k);  // something else in between
  const Rollout b = rollout(*env, 11, 1, k);
  ASSERT_EQ(a.observations.size(), b.observations.size()) << "the repeat ended at another step";
  for (std::size_t t = 0; t < a.observations.size(); ++t) {
    ASSERT_TRUE(same(a.observations[t], b.observations[t])) << "observations differ at step " << t;
    ASSERT_EQ(a.signals[t], b.signals[t]) << "signals differ at step " << t;
    ASSERT_EQ(a.terminated[t], b.terminated[t]) << "termination differs at step " << t;
  }
  auto other = make_env();  // a second instance too
  const Rollout c = rollout(*other, 11, 1, k);
  ASSERT_EQ(a.observations.size(), c.observations.size());
  for (std::size_t t = 0; t < a.observations.size(); ++t) {
    ASSERT_TRUE(same(a.observations[t], c.observations[t])) << "a new instance differs at step " << t;
  }
}

// For an env that draws its world from a seed (select_world true): the world is its seed's
// alone, whatever world came before and in any instance, and another seed is another world.
TEST(Env, AWorldIsItsSeedsAlone) {
  auto env = make_env();
  if (!env->select_world(101)) GTEST_SKIP() << "the env has one world (select_world returns false)";
  const int k = options().max_steps;
  const Rollout a = rollout(*env, 11, 1, k);
  ASSERT_TRUE(env->select_world(102)) << "select_world(101) returned true, select_world(102) false";
  const Rollout other = rollout(*env, 11, 1, k);
  ASSERT_TRUE(env->select_world(101));
  const Rollout again = rollout(*env, 11, 1, k);
  auto fresh = make_env();
  ASSERT_TRUE(fresh->select_world(101));
  const Rollout first = rollout(*fresh, 11, 1, k);
  for (const auto& [b, what] : {std::pair{&again, "after world 102"}, std::pair{&first, "in a new instance"}}) {
    ASSERT_EQ(a.observations.size(), b->observations.size()) << "world 101 " << what << " ended at another step";
    for (std::size_t t = 0; t < a.observations.size(); ++t) {
      ASSERT_TRUE(same(a.observations[t], b->observations[t]))
          << "world 101 " << what << " gives other observations at step " << t
          << ": a world must be its seed's alone, whatever the env flew before";
      ASSERT_EQ(a.signals[t], b->signals[t]) << "world 101 " << what << " gives other signals at step " << t;
    }
  }
  EXPECT_FALSE(same(a.observations.front(), other.observations.front()) && a.signals.front() == other.signals.front())
      << "worlds 101 and 102 begin with the same observation and signals: select_world returned true but the world "
         "did not change";
}

TEST(Env, DifferentSeedsGiveDifferentEpisodes) {
  if (options().deterministic_env) GTEST_SKIP() << "--deterministic: the env does not depend on its seed";
  auto env = make_env();
  const Rollout a = rollout(*env, 1, 1, 5);
  bool differs = false;
  for (std::uint64_t seed = 2; seed < 10 && !differs; ++seed) {
    const Rollout b = rollout(*env, seed, 1, 5);
    differs = a.observations.size() != b.observations.size() || !same(a.observations.front(), b.observations.front()) ||
              a.signals.front() != b.signals.front();
  }
  EXPECT_TRUE(differs) << "eight seeds gave the same first observation; if the env is deterministic by design, "
                          "pass --deterministic";
}

TEST(Env, RandomEpisodesRun) {
  auto env = make_env();
  for (int e = 0; e < options().episodes; ++e) {
    const Rollout r = rollout(*env, 100 + static_cast<std::uint64_t>(e), 200 + static_cast<std::uint64_t>(e),
                              options().max_steps);
    EXPECT_GE(r.observations.size(), 1u);
  }
}

TEST(Env, SteppingATerminatedEpisodeIsAnError) {
  auto env = make_env();
  EnvStep step;
  env->prepare_step(step);
  Rng rng(9);
  Eigen::VectorXf action;
  for (int e = 0; e < options().episodes * 4; ++e) {
    env->reset(300 + static_cast<std::uint64_t>(e), step);
    for (int t = 0; t < options().max_steps && !step.terminated; ++t) {
      random_action(env->action_spec(), rng, action);
      env->step(action, step);
    }
    if (step.terminated) {
      EXPECT_THROW(env->step(action, step), Error) << "a step after termination must throw vn::Error";
      return;
    }
  }
  const std::string why = "no random episode of " + std::to_string(options().episodes * 4) +
                          " terminated within --max-steps " + std::to_string(options().max_steps);
  if (options().never_terminates) GTEST_SKIP() << why << " (--never-terminates)";
  FAIL() << why << ", so stepping a terminated episode went unchecked: raise --max-steps, or pass "
         << "--never-terminates if the env has no terminal state (this check then skips)";
}

}  // namespace
}  // namespace vn::conform
