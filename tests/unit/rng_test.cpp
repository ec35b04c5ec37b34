#include <gtest/gtest.h>

#include <cmath>
#include <vector>
#include <vn/rng.hpp>

namespace {

TEST(Rng, Splitmix64MatchesItsReferenceOutput) {
  // Vigna's splitmix64.c from seed 0: first output 0xe220a8397b1dcdaf.
  std::uint64_t state = 0;
  EXPECT_EQ(vn::splitmix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(vn::splitmix64(state), 0x6e789e6aa1b965f4ULL);
}

TEST(Rng, Xoshiro256StarStarMatchesHandComputedOutput) {
  // From state {1, 2, 3, 4}: rotl(2·5, 7)·9 = 1280·9 = 11520. The state then becomes
  // {7, 0, 262146, 211106232532992}, whose output is rotl(0·5, 7)·9 = 0.
  vn::Rng rng;
  rng.set_state({1, 2, 3, 4});
  EXPECT_EQ(rng.next(), 11520u);
  EXPECT_EQ(rng.state()[0], 7u);
  EXPECT_EQ(rng.state()[2], 262146u);
  EXPECT_EQ(rng.state()[3], 211106232532992u);
  EXPECT_EQ(rng.next(), 0u);
}

TEST(Rng, UniformAndNormalHaveTheirMoments) {
  vn::Rng rng(42);
  const int n = 200000;
  double sum = 0, squares = 0, nsum = 0, nsquares = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    squares += u * u;
    const double z = rng.normal();
    nsum += z;
    nsquares += z * z;
  }
  // Standard errors: uniform mean 0.00065, normal mean 0.0022.
  EXPECT_NEAR(sum / n, 0.5, 0.004);
  EXPECT_NEAR(squares / n - 0.25, 1.0 / 12, 0.002);
  EXPECT_NEAR(nsum / n, 0.0, 0.012);
  EXPECT_NEAR(nsquares / n, 1.0, 0.015);
}

TEST(Rng, BelowIsUniformOverItsRange) {
  vn::Rng rng(7);
  std::vector<int> counts(10, 0);
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const auto k = rng.below(10);
    ASSERT_LT(k, 10u);
    ++counts[k];
  }
  double chi2 = 0;
  for (int c : counts) chi2 += (c - n / 10.0) * (c - n / 10.0) / (n / 10.0);
  EXPECT_LT(chi2, 27.9);  // 99.9th percentile of chi-square with 9 degrees of freedom
}

TEST(Rng, SameSeedSameNumbersAndStreamsDiffer) {
  vn::Rng a(5), b(5), c(6);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(a.next(), c.next());
  EXPECT_NE(vn::derive_seed(1, 5, 0), vn::derive_seed(1, 5, 1));
  EXPECT_NE(vn::derive_seed(1, 5, 0), vn::derive_seed(1, 6, 0));
  EXPECT_NE(vn::derive_seed(1, 5, 0), vn::derive_seed(2, 5, 0));
  EXPECT_EQ(vn::derive_seed(1, 5, 3), vn::derive_seed(1, 5, 3));
}

}  // namespace
