// Checks of a reward term: it declares its signals, gives finite values for finite
// signals, is pure, and reads only the signals it declared.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "conform.hpp"

namespace vn::conform {
namespace {

// Signals where the term's own sit among decoys at positions it cannot guess.
struct Bound {
  std::shared_ptr<RewardTerm> term;
  std::vector<std::size_t> positions;
  std::size_t size;
};

Bound bind_term() {
  Bound b{make<RewardTerm>(params()), {}, 0};
  const auto names = b.term->required_signals();
  b.size = 3 * names.size() + 2;
  for (std::size_t k = 0; k < names.size(); ++k) b.positions.push_back(3 * k + 1);
  b.term->bind(b.positions);
  return b;
}

Signals signals(const Bound& b, Rng& rng, double decoy) {
  Signals s(b.size, decoy);
  // Plausible ranges for what envs publish: distances, angles, flags, counts.
  for (std::size_t p : b.positions) s[p] = rng.below(4) == 0 ? static_cast<double>(rng.below(2)) : rng.uniform(0.05, 50);
  return s;
}

TEST(Reward, RequiredSignalsAreDeclared) {
  const auto names = make<RewardTerm>(params())->required_signals();
  EXPECT_FALSE(names.empty()) << "a reward term reads at least one signal";
  std::set<std::string> seen;
  for (const auto& n : names) {
    EXPECT_FALSE(n.empty());
    EXPECT_TRUE(seen.insert(n).second) << "'" << n << "' is required twice";
  }
}

TEST(Reward, FiniteForFiniteSignals) {
  Bound b = bind_term();
  Rng rng(1);
  for (int i = 0; i < 2000; ++i) {
    const Signals now = signals(b, rng, 0), before = signals(b, rng, 0);
    const double r = b.term->compute(now, before);
    ASSERT_TRUE(std::isfinite(r)) << "reward " << r << " for finite signals (draw " << i << ")";
  }
}

TEST(Reward, SameInputsSameOutput) {
  Bound b = bind_term();
  Rng rng(2);
  for (int i = 0; i < 200; ++i) {
    const Signals now = signals(b, rng, 0), before = signals(b, rng, 0);
    b.term->reset();
    const double first = b.term->compute(now, before);
    b.term->reset();
    ASSERT_EQ(b.term->compute(now, before), first) << "the same signals gave another reward";
  }
}

TEST(Reward, ReadsOnlyTheSignalsItDeclared) {
  Bound b = bind_term();
  Rng a(3), c(3);
  for (int i = 0; i < 200; ++i) {
    const Signals now = signals(b, a, 0), before = signals(b, a, 0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Signals now_poisoned = signals(b, c, nan), before_poisoned = signals(b, c, nan);
    const double r = b.term->compute(now_poisoned, before_poisoned);
    ASSERT_TRUE(std::isfinite(r)) << "the term read a signal it did not declare (undeclared signals were NaN)";
    ASSERT_EQ(r, b.term->compute(now, before));
  }
}

}  // namespace
}  // namespace vn::conform
