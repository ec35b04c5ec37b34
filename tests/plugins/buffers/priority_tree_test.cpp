// per's priority tree (sum-tree and min-tree) against sums and minima computed directly.
#include "priority_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vn/rng.hpp>

namespace {

using vn::per::PriorityTree;

// Σ_{j<=i} v_j for every i, in double.
std::vector<double> running_sum(const std::vector<float>& v) {
  std::vector<double> sums(v.size());
  double sum = 0;
  for (std::size_t i = 0; i < v.size(); ++i) sums[i] = sum += v[i];
  return sums;
}

std::size_t find_one(const PriorityTree& tree, float mass) {
  std::vector<float> masses{mass};
  std::vector<std::size_t> leaves(1);
  tree.find(masses, leaves);
  return leaves[0];
}

TEST(PriorityTree, FindsTheLeafWhoseRangeHoldsTheMassAndSkipsEmptyLeaves) {
  PriorityTree tree(5);
  const float v[] = {1, 0, 2, 3, 0};
  for (std::size_t i = 0; i < 5; ++i) tree.set(i, v[i]);
  EXPECT_EQ(tree.total(), 6.0f);
  EXPECT_EQ(find_one(tree, 0.0f), 0u);
  EXPECT_EQ(find_one(tree, 0.999f), 0u);
  EXPECT_EQ(find_one(tree, 1.0f), 2u);  // leaf 1 is empty
  EXPECT_EQ(find_one(tree, 2.999f), 2u);
  EXPECT_EQ(find_one(tree, 3.0f), 3u);
  EXPECT_EQ(find_one(tree, 5.999f), 3u);
  EXPECT_EQ(find_one(tree, 6.0f), 3u);  // at or past the total (rounding): the last leaf with mass
}

TEST(PriorityTree, ManyLevelsFindExactlyTheLeafOfARunningSum) {
  // Whole-number priorities: every float sum is exact, so the leaf is known exactly.
  const std::size_t n = 70000;  // 5 levels, the top one partly filled
  PriorityTree tree(n);
  vn::Rng rng(1);
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = static_cast<float>(rng.below(9));  // 0 to 8: about one leaf in nine is empty
    tree.set(i, v[i]);
  }
  const std::vector<double> cumulative = running_sum(v);
  EXPECT_EQ(tree.total(), cumulative.back());

  std::vector<float> masses(5000);
  for (float& m : masses) m = static_cast<float>(rng.below(static_cast<std::uint64_t>(cumulative.back()))) + 0.5f;
  const std::vector<float> asked = masses;
  std::vector<std::size_t> leaves(masses.size());
  tree.find(masses, leaves);
  for (std::size_t k = 0; k < asked.size(); ++k) {
    const auto expected = static_cast<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), double(asked[k])) - cumulative.begin());
    ASSERT_EQ(leaves[k], expected) << "mass " << asked[k];
  }
}

TEST(PriorityTree, RealPrioritiesLandWithinFloatRoundingOfTheirRange) {
  const std::size_t n = 70000;
  PriorityTree tree(n);
  vn::Rng rng(4);
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = i % 7 == 3 ? 0.0f : static_cast<float>(rng.uniform(1e-4, 2.0));
    tree.set(i, v[i]);
  }
  const std::vector<double> cumulative = running_sum(v);
  EXPECT_NEAR(tree.total(), cumulative.back(), cumulative.back() * 1e-6);
  std::vector<float> masses(5000);
  for (float& m : masses) m = static_cast<float>(rng.uniform(0, tree.total()));
  const std::vector<float> asked = masses;
  std::vector<std::size_t> leaves(masses.size());
  tree.find(masses, leaves);
  const double slack = cumulative.back() * 1e-5;  // a few float roundings of the total
  for (std::size_t k = 0; k < asked.size(); ++k) {
    const std::size_t i = leaves[k];
    ASSERT_LT(i, n);
    ASSERT_GT(v[i], 0.0f) << "an empty leaf was found";
    ASSERT_GE(asked[k], (i == 0 ? 0.0 : cumulative[i - 1]) - slack);
    ASSERT_LT(asked[k], cumulative[i] + slack);
  }
}

TEST(PriorityTree, BatchUpdatesEqualSingleOnesAndMillionsOfThemLeaveNoDrift) {
  const std::size_t n = 5000;
  PriorityTree batched(n), single(n);
  vn::Rng rng(2);
  std::vector<float> v(n, 0.0f);
  std::vector<std::size_t> leaves(256);
  std::vector<float> values(256);
  for (int round = 0; round < 4000; ++round) {  // a million leaf updates
    for (std::size_t k = 0; k < 256; ++k) {
      leaves[k] = rng.below(n);
      values[k] = static_cast<float>(rng.uniform(0, 1000) * (round % 2 ? 1e-3 : 1.0));
    }
    batched.set(leaves, values);
    for (std::size_t k = 0; k < 256; ++k) {
      single.set(leaves[k], values[k]);
      v[leaves[k]] = values[k];
    }
  }
  double exact = 0;
  for (float x : v) exact += x;
  EXPECT_NEAR(batched.total(), exact, exact * 1e-6);
  EXPECT_EQ(batched.total(), single.total());
  EXPECT_EQ(batched.min(), single.min());
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(batched.leaf(i), v[i]);

  PriorityTree rebuilt(n);
  rebuilt.set_all(v);
  EXPECT_EQ(rebuilt.total(), batched.total());
}

TEST(PriorityTree, KeepsTheLeastPositiveLeafAsLeavesRiseAndFall) {
  const std::size_t n = 3000;
  PriorityTree tree(n), batched(n);
  EXPECT_EQ(tree.min(), PriorityTree::kNone);  // no leaf holds a priority yet
  vn::Rng rng(3);
  std::vector<float> v(n, 0.0f);
  auto least = [&] {
    float m = PriorityTree::kNone;
    for (float x : v) m = x > 0 ? std::min(m, x) : m;
    return m;
  };
  std::vector<std::size_t> leaves(64);
  std::vector<float> values(64);
  for (int round = 0; round < 300; ++round) {
    for (std::size_t k = 0; k < 64; ++k) {
      leaves[k] = rng.below(n);
      values[k] = static_cast<float>(rng.uniform(1, 100));
      tree.set(leaves[k], values[k]);
      v[leaves[k]] = values[k];
    }
    batched.set(leaves, values);
    ASSERT_EQ(tree.min(), least());
    ASSERT_EQ(batched.min(), least());
  }
  // The least leaf rising again hands the minimum to the next one.
  const auto at = static_cast<std::size_t>(
      std::min_element(v.begin(), v.end(), [](float a, float b) { return a > 0 && (b <= 0 || a < b); }) - v.begin());
  tree.set(at, 1000);
  v[at] = 1000;
  EXPECT_EQ(tree.min(), least());
  PriorityTree rebuilt(n);
  rebuilt.set_all(v);
  EXPECT_EQ(rebuilt.min(), tree.min());
  EXPECT_EQ(rebuilt.total(), tree.total());
}

}  // namespace
