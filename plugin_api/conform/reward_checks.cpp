// Checks of a reward term: it declares its signals, gives finite values over the range a
// signal can take (and for the --env's real signals), never NaN even for huge ones, is
// pure, and reads only the signals it declared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>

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

// A value a signal can take: a flag (0 or 1) a quarter of the time, otherwise a number of
// either sign from 1e-3 to 1e3, evenly over the decades: distances, counts, and the signed
// angles, rates and errors envs publish too.
double ordinary_value(Rng& rng) {
  if (rng.below(4) == 0) return static_cast<double>(rng.below(2));
  const double magnitude = std::pow(10.0, rng.uniform(-3, 3));
  return rng.below(2) == 0 ? magnitude : -magnitude;
}

Signals signals(const Bound& b, Rng& rng, double decoy) {
  Signals s(b.size, decoy);
  for (std::size_t p : b.positions) s[p] = ordinary_value(rng);
  return s;
}

// The term's signals in `s`, name = value, for messages.
std::string shown(const RewardTerm& term, const std::vector<std::size_t>& positions, const Signals& s) {
  std::ostringstream out;
  const auto names = term.required_signals();
  for (std::size_t k = 0; k < names.size(); ++k) out << (k ? ", " : "") << names[k] << " = " << s[positions[k]];
  return out.str();
}

// With --env: the term over the env's recorded episodes, bound to the env's own positions.
void finite_on_the_envs_signals() {
  const EnvRecording& recording = env_recording();
  if (recording.episodes.empty()) return;
  auto term = make<RewardTerm>(params());
  std::vector<std::size_t> positions;
  for (const auto& name : term->required_signals()) {
    const auto at = std::find(recording.signal_names.begin(), recording.signal_names.end(), name);
    ASSERT_NE(at, recording.signal_names.end()) << "env '" << recording.env << "' publishes no signal '" << name
                                                << "', which the term reads: give an --env that does";
    positions.push_back(static_cast<std::size_t>(at - recording.signal_names.begin()));
  }
  term->bind(positions);
  for (std::size_t e = 0; e < recording.episodes.size(); ++e) {
    const auto& episode = recording.episodes[e];
    term->reset();
    for (std::size_t t = 1; t < episode.size(); ++t) {
      const double r = term->compute(episode[t].signals, episode[t - 1].signals);
      ASSERT_TRUE(std::isfinite(r)) << "reward " << r << " for the signals of " << recording.env << "'s episode "
                                    << e + 1 << " at step " << t << " (" << shown(*term, positions, episode[t].signals)
                                    << "; the step before: " << shown(*term, positions, episode[t - 1].signals) << ")";
    }
  }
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
  finite_on_the_envs_signals();
  if (HasFatalFailure()) return;
  Bound b = bind_term();
  Rng rng(1);
  for (int i = 0; i < 2000; ++i) {
    const Signals now = signals(b, rng, 0), before = signals(b, rng, 0);
    const double r = b.term->compute(now, before);
    ASSERT_TRUE(std::isfinite(r)) << "reward " << r << " for " << shown(*b.term, b.positions, now)
                                  << " (the step before: " << shown(*b.term, b.positions, before) << ")";
  }
}

// Far beyond what an env publishes (±1e6, ±1e9), a term that grows without bound, as
// e^(β·D) does, may overflow to ±inf, which the host stops on; NaN (0·inf, inf − inf, a
// log or root of a negative) is no value at all.
TEST(Reward, NotNanForHugeSignals) {
  Bound b = bind_term();
  Rng rng(4);
  auto draw = [&] {
    Signals s(b.size, 0);
    for (std::size_t p : b.positions) {
      const double huge = rng.below(2) == 0 ? 1e6 : 1e9;
      s[p] = rng.below(3) == 0 ? ordinary_value(rng) : rng.below(2) == 0 ? huge : -huge;
    }
    return s;
  };
  for (int i = 0; i < 500; ++i) {
    const Signals now = draw(), before = draw();
    const double r = b.term->compute(now, before);
    ASSERT_FALSE(std::isnan(r)) << "reward NaN for " << shown(*b.term, b.positions, now)
                                << " (the step before: " << shown(*b.term, b.positions, before) << ")";
  }
}

// These two compare rewards bit for bit, so that a term that is NaN on its own (which
// Reward.FiniteForFiniteSignals reports) is not also reported as impure or as reading decoys.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Reward, SameInputsSameOutput) {
  Bound b = bind_term();
  Rng rng(2);
  for (int i = 0; i < 200; ++i) {
    const Signals now = signals(b, rng, 0), before = signals(b, rng, 0);
    b.term->reset();
    const double first = b.term->compute(now, before);
    b.term->reset();
    const double second = b.term->compute(now, before);
    ASSERT_TRUE(same_bits(first, second))
        << "the same signals gave " << first << ", then " << second << " (" << shown(*b.term, b.positions, now) << ")";
  }
}

TEST(Reward, ReadsOnlyTheSignalsItDeclared) {
  Bound b = bind_term();
  Rng a(3), c(3);
  for (int i = 0; i < 200; ++i) {
    const Signals now = signals(b, a, 0), before = signals(b, a, 0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Signals now_poisoned = signals(b, c, nan), before_poisoned = signals(b, c, nan);
    const double clean = b.term->compute(now, before), poisoned = b.term->compute(now_poisoned, before_poisoned);
    ASSERT_TRUE(same_bits(clean, poisoned)) << "the term read a signal it did not declare: " << clean
                                            << " with undeclared signals 0, " << poisoned << " with them NaN";
  }
}

}  // namespace
}  // namespace vn::conform
