// The paper's four reward terms, Eqs. (8)-(11), loaded as vnhost loads them, against
// values worked out by hand from the formulas and the constants of Section 6.1.3.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/experiment.hpp"
#include "plugin_test_support.hpp"

namespace {

using vn::Params;
using vn::Signals;

// A term bound to signals laid out as the host would: `signals` in the env's order, the
// term's required signals found in it by name.
struct Term {
  std::shared_ptr<vn::RewardTerm> term;
  std::vector<std::string> env_signals;

  Term(const std::string& name, std::vector<std::string> env, const std::function<void(Params&)>& set = {})
      : term(vn::test::make_plugin<vn::RewardTerm>(name, set)), env_signals(std::move(env)) {
    std::vector<std::size_t> positions;
    for (const auto& needed : term->required_signals()) {
      const auto it = std::find(env_signals.begin(), env_signals.end(), needed);
      if (it == env_signals.end()) throw vn::Error("test env lacks " + needed);
      positions.push_back(static_cast<std::size_t>(it - env_signals.begin()));
    }
    term->bind(positions);
  }

  // The term for a step whose signals are `values` (by name; others 0).
  double operator()(const std::map<std::string, double>& values) {
    Signals now(env_signals.size(), 0.0);
    for (const auto& [name, v] : values)
      now[static_cast<std::size_t>(std::find(env_signals.begin(), env_signals.end(), name) - env_signals.begin())] = v;
    return term->compute(now, Signals(env_signals.size(), 0.0));
  }
};

// The drone env's signal order, with the ones a term reads not first, to catch a term
// that reads by position rather than by name.
const std::vector<std::string> kDroneSignals = {"altitude", "min_depth",     "step",
                                                "angle_to_goal", "collided", "prev_remaining_distance",
                                                "reached",  "out_of_bounds", "remaining_distance"};

TEST(CollisionReward, IsEquationEight) {
  Term collision("collision", kDroneSignals);
  EXPECT_EQ(collision.term->required_signals(),
            (std::vector<std::string>{"collided", "min_depth", "out_of_bounds"}));
  EXPECT_EQ(collision({{"collided", 1}, {"min_depth", 0.3}}), -100);  // ρc
  EXPECT_DOUBLE_EQ(collision({{"min_depth", 0.5}}), -2);              // −1/0.5
  EXPECT_DOUBLE_EQ(collision({{"min_depth", 1.6}}), -0.625);          // −1/1.6
  EXPECT_EQ(collision({{"min_depth", 2}}), 1);                        // ζc = 2 is safe: λc
  EXPECT_EQ(collision({{"min_depth", 80}}), 1);

  Term custom("collision", kDroneSignals, [](Params& p) {
    p.set("lambda", 0.5);
    p.set("rho", -7.0);
    p.set("zeta", 4.0);
  });
  EXPECT_EQ(custom({{"collided", 1}, {"min_depth", 9}}), -7);
  EXPECT_DOUBLE_EQ(custom({{"min_depth", 3.2}}), -0.3125);
  EXPECT_EQ(custom({{"min_depth", 4}}), 0.5);
}

// Leaving the world pays ρc by default; out_of_bounds=false is Eq. (8) as printed, which
// then needs no out_of_bounds signal.
TEST(CollisionReward, LeavingTheWorldPaysAsACrashUnlessAskedNotTo) {
  Term collision("collision", kDroneSignals);
  EXPECT_EQ(collision({{"out_of_bounds", 1}, {"min_depth", 80}}), -100);
  Term printed("collision", kDroneSignals, [](Params& p) { p.set("out_of_bounds", false); });
  EXPECT_EQ(printed.term->required_signals(), (std::vector<std::string>{"collided", "min_depth"}));
  EXPECT_EQ(printed({{"out_of_bounds", 1}, {"min_depth", 80}}), 1);
  EXPECT_EQ(printed({{"collided", 1}, {"min_depth", 80}}), -100);
}

TEST(CollisionReward, ASurfaceTouchingTheCameraIsACollisionNotAnInfiniteReward) {
  Term collision("collision", kDroneSignals);
  EXPECT_EQ(collision({{"min_depth", 0}}), -100);
}

TEST(DistanceReward, IsEquationNineWithThePrintedConstants) {
  Term distance("distance", kDroneSignals);
  EXPECT_EQ(distance.term->required_signals(),
            (std::vector<std::string>{"remaining_distance", "prev_remaining_distance"}));
  EXPECT_EQ(distance({{"remaining_distance", 15}, {"prev_remaining_distance", 10}}), 200);  // D ≤ γd: λd
  EXPECT_EQ(distance({{"remaining_distance", 3}, {"prev_remaining_distance", 20}}), 200);
  // 100·e^(0.1·50) = 100·e^5
  EXPECT_NEAR(distance({{"remaining_distance", 50}, {"prev_remaining_distance", 60}}), 14841.315910257660, 1e-8);
  EXPECT_NEAR(distance({{"remaining_distance", 50}, {"prev_remaining_distance", 40}}), -14841.315910257660, 1e-8);
  EXPECT_NEAR(distance({{"remaining_distance", 50}, {"prev_remaining_distance", 50}}), -14841.315910257660, 1e-8);
  // As printed, 100 m out: 100·e^10.
  EXPECT_NEAR(distance({{"remaining_distance", 100}, {"prev_remaining_distance", 101}}), 2202646.5794806718, 1e-6);
}

TEST(DistanceReward, WithTheShippedNegativeBeta) {
  Term distance("distance", kDroneSignals, [](Params& p) { p.set("beta", -0.1); });
  // 100·e^(−5) and −100·e^(−10)
  EXPECT_NEAR(distance({{"remaining_distance", 50}, {"prev_remaining_distance", 60}}), 0.67379469990854671, 1e-12);
  EXPECT_NEAR(distance({{"remaining_distance", 100}, {"prev_remaining_distance", 90}}), -0.0045399929762484854, 1e-15);
  EXPECT_NEAR(distance({{"remaining_distance", 15.5}, {"prev_remaining_distance", 16}}), 100 * std::exp(-1.55), 1e-12);
}

TEST(OrientationReward, IsEquationTenInDegreesAsPrinted) {
  Term orientation("orientation", kDroneSignals);
  EXPECT_EQ(orientation.term->required_signals(), (std::vector<std::string>{"angle_to_goal"}));
  // 0.005 rad = 0.286479°, within ζo = 0.349066: 10·e^0.286479
  EXPECT_NEAR(orientation({{"angle_to_goal", 0.005}}), 13.317300648511061, 1e-12);
  // 0.2 rad = 11.459156°, beyond: −10·e^(0.01·11.459156)
  EXPECT_NEAR(orientation({{"angle_to_goal", 0.2}}), -11.21415312057561, 1e-12);
  EXPECT_EQ(orientation({{"angle_to_goal", 0}}), 10);
}

TEST(OrientationReward, InRadiansAsTheShippedConfigReadsIt) {
  Term literal("orientation", kDroneSignals, [](Params& p) { p.set("unit", std::string("rad")); });
  EXPECT_NEAR(literal({{"angle_to_goal", 0.2}}), 12.214027581601699, 1e-12);       // 10·e^0.2
  EXPECT_NEAR(literal({{"angle_to_goal", 0.349066}}), 14.177427582762565, 1e-12);  // ζo itself is within
  EXPECT_NEAR(literal({{"angle_to_goal", 1.0}}), -10.100501670841679, 1e-12);      // −10·e^0.01
  EXPECT_NEAR(literal({{"angle_to_goal", 3.14159}}), -10.31914587929431, 1e-12);   // −10·e^0.0314159

  Term shipped("orientation", kDroneSignals, [](Params& p) {
    p.set("unit", std::string("rad"));
    p.set("beta1", -1.0);
  });
  EXPECT_NEAR(shipped({{"angle_to_goal", 0.2}}), 8.1873075307798186, 1e-12);  // 10·e^(−0.2)
  EXPECT_NEAR(shipped({{"angle_to_goal", 0.349066}}), 7.05346575859669, 1e-12);
}

TEST(TimeStepReward, IsEquationElevenCountedFromOne) {
  Term printed("time_step", kDroneSignals);
  EXPECT_EQ(printed.term->required_signals(), (std::vector<std::string>{"step"}));
  EXPECT_EQ(printed({{"step", 1}}), 0);
  EXPECT_NEAR(printed({{"step", 10}}), 23.025850929940457, 1e-12);  // 10·ln 10
  Term shipped("time_step", kDroneSignals, [](Params& p) { p.set("alpha", -10.0); });
  EXPECT_NEAR(shipped({{"step", 2}}), -6.9314718055994531, 1e-12);
  EXPECT_NEAR(shipped({{"step", 10}}), -23.025850929940457, 1e-12);
  EXPECT_EQ(shipped({{"step", 0}}), 0);  // reset's step 0 counts as the first
}

TEST(PaperRewardTerms, AnEnvWithoutTheirSignalsIsRefusedBeforeTheRunStarts) {
  // Pendulum publishes reward, theta and theta_dot; the collision term needs collided.
  vn::host::Config config = vn::host::Config::parse(
      "run: {episodes: 1}\nenv: {plugin: pendulum}\nagent: {plugin: random}\nbuffer: {plugin: er}\n"
      "rewards:\n  - {plugin: collision}\n",
      "pendulum_collision.yaml");
  const std::string m = vn::test::error_of([&] { vn::host::build_experiment(config, vn::test::null_logger()); });
  EXPECT_NE(m.find("needs the signal 'collided', which env 'pendulum' does not publish"), std::string::npos) << m;
}

// Not one of the paper's terms: potential-based shaping with Φ = −k·D.
TEST(ProgressReward, PaysKPerMetreGainedAndTheDiscountedPotentialDifference) {
  Term progress("progress", kDroneSignals, [](Params& p) { p.set("k", 2.0); });
  EXPECT_EQ(progress.term->required_signals(),
            (std::vector<std::string>{"remaining_distance", "prev_remaining_distance"}));
  // γ = 1: 2 per metre closer, −2 per metre farther, 0 standing still.
  EXPECT_DOUBLE_EQ(progress({{"prev_remaining_distance", 100}, {"remaining_distance", 92.5}}), 15.0);
  EXPECT_DOUBLE_EQ(progress({{"prev_remaining_distance", 40}, {"remaining_distance", 43}}), -6.0);
  EXPECT_DOUBLE_EQ(progress({{"prev_remaining_distance", 60}, {"remaining_distance", 60}}), 0.0);
  // γ = 0.9: F = γΦ(s′) − Φ(s) = 2·(100 − 0.9·95) = 29.
  Term discounted("progress", kDroneSignals, [](Params& p) {
    p.set("k", 2.0);
    p.set("gamma", 0.9);
  });
  EXPECT_DOUBLE_EQ(discounted({{"prev_remaining_distance", 100}, {"remaining_distance", 95}}), 29.0);
}

}  // namespace
