// PriorityTree: a sum-tree and a min-tree over the same leaves (the priorities p^α of
// Schaul et al. 2016): the sum-tree draws leaf i with probability v_i / Σ_k v_k (their
// Appendix B.2.1), the min-tree gives the least v, which the largest importance weight
// belongs to (their Section 3.4).
//
// A node has 16 children. It holds each child's total and, in the cache line before them,
// the running sums of those totals (prefix sums); beside each level, the least positive
// value under each node. A descent compares the mass left with a node's 16 running sums at
// once, so 2^20 leaves take 5 levels, where a binary tree takes 20, each a dependent cache
// miss. An update rewrites a leaf and then, on the path up, each node's running sums from
// its children's totals (never by adding differences, so float rounding does not pile up
// over millions of updates) and its minimum; the sums and the minima of a leaf's node sit
// in lines the update touches anyway.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "cache_aligned.hpp"
#include "node_simd.hpp"

namespace vn::per {

class PriorityTree {
 public:
  static constexpr std::size_t kFanout = 16;
  static constexpr float kNone = std::numeric_limits<float>::infinity();  // min() of no positive leaf

  // `leaves` leaves, all 0 (empty: they are never drawn and count for no minimum).
  explicit PriorityTree(std::size_t leaves) : leaves_(leaves) {
    for (std::size_t n = round_up(leaves);; n = round_up(n / kFanout)) {
      sums_.emplace_back(2 * n, 0.0f);
      mins_.emplace_back(round_up(n / kFanout), kNone);
      if (n == kFanout) break;
    }
  }

  std::size_t leaves() const { return leaves_; }
  float total() const { return sums_.back()[kFanout - 1]; }
  float min() const { return mins_.back()[0]; }
  float leaf(std::size_t i) const { return *total_of(0, i); }

  void set(std::size_t leaf, float value) {
    *total_of(0, leaf) = value;
    for (std::size_t level = 0, node = leaf / kFanout; level < sums_.size(); ++level, node /= kFanout) {
      refresh(level, node);
    }
  }

  // Many leaves at once, level by level, so the cache misses of different leaves overlap.
  // A leaf given twice gets its last value.
  void set(std::span<const std::size_t> leaves, std::span<const float> values) {
    nodes_.resize(leaves.size());
    for (std::size_t k = 0; k < leaves.size(); ++k) {
      *total_of(0, leaves[k]) = values[k];
      nodes_[k] = leaves[k] / kFanout;
    }
    for (std::size_t level = 0; level < sums_.size(); ++level) {
      const std::size_t level_nodes = sums_[level].size() / (2 * kFanout);
      if (level_nodes <= nodes_.size()) {
        // No more nodes than updates (near the top, and so every level above): each once, in order.
        for (std::size_t node = 0; node < level_nodes; ++node) refresh(level, node);
        continue;
      }
      for (std::size_t& node : nodes_) {
        refresh(level, node);
        node /= kFanout;
        if (level + 1 < sums_.size()) __builtin_prefetch(prefix(level + 1, node));
      }
    }
  }

  // The first values.size() leaves, the rest 0, rebuilding the tree bottom-up.
  void set_all(std::span<const float> values) {
    for (std::size_t i = 0; i < sums_[0].size() / 2; ++i) *total_of(0, i) = i < values.size() ? values[i] : 0.0f;
    for (std::size_t level = 0; level < sums_.size(); ++level) {
      for (std::size_t node = 0; node < sums_[level].size() / (2 * kFanout); ++node) refresh(level, node);
    }
  }

  // For each mass u in [0, total()): the leaf i with Σ_{j<i} v_j <= u < Σ_{j<=i} v_j, which
  // has v_i > 0. `masses` is used up as scratch. Level by level over the whole batch, so the
  // memory system fetches the nodes of many descents at once.
  void find(std::span<float> masses, std::span<std::size_t> leaves) const {
    std::fill(leaves.begin(), leaves.end(), std::size_t{0});
    for (std::size_t level = sums_.size(); level-- > 0;) {
      for (std::size_t k = 0; k < masses.size(); ++k) {
        const float* sums = prefix(level, leaves[k]);
        float u = masses[k];
        int child = count_at_most(sums, u);
        if (child == static_cast<int>(kFanout)) {
          // u is past the node's total by float rounding: take its last child with mass,
          // and the last one with mass at every level below.
          child = kFanout - 1;
          while (child > 0 && sums[child] == sums[child - 1]) --child;
          u = kNone;
        } else if (child > 0) {
          u -= sums[child - 1];
        }
        masses[k] = u;
        leaves[k] = leaves[k] * kFanout + static_cast<std::size_t>(child);
        // The next node's running sums; at the bottom, the leaf's value beside them.
        __builtin_prefetch(level > 0 ? prefix(level - 1, leaves[k]) : total_of(0, leaves[k]));
      }
    }
  }

 private:
  static std::size_t round_up(std::size_t n) { return std::max((n + kFanout - 1) / kFanout, std::size_t{1}) * kFanout; }

  // sums_[L] holds level L's nodes in blocks of 32 floats: the node's 16 running sums, then
  // its children's 16 totals (for level 0, the leaves; above, the totals of the nodes below).
  float* prefix(std::size_t level, std::size_t node) { return sums_[level].data() + node * 2 * kFanout; }
  const float* prefix(std::size_t level, std::size_t node) const { return sums_[level].data() + node * 2 * kFanout; }
  float* total_of(std::size_t level, std::size_t entry) {
    return prefix(level, entry / kFanout) + kFanout + entry % kFanout;
  }
  const float* total_of(std::size_t level, std::size_t entry) const {
    return prefix(level, entry / kFanout) + kFanout + entry % kFanout;
  }

  // Node `node` of `level`: its running sums from its children's totals, its own total into
  // the level above, and its minimum.
  void refresh(std::size_t level, std::size_t node) {
    float* __restrict sums = prefix(level, node);
    const float* __restrict t = sums + kFanout;
    // Running sums within 4 groups of 4 (independent chains), then each group offset by
    // the running sum before it: a quarter of the dependent additions of one long chain,
    // and still non-decreasing, which find() relies on.
    float q[kFanout];
    for (std::size_t g = 0; g < kFanout; g += 4) {
      q[g] = t[g];
      q[g + 1] = q[g] + t[g + 1];
      q[g + 2] = q[g + 1] + t[g + 2];
      q[g + 3] = q[g + 2] + t[g + 3];
    }
    for (std::size_t j = 0; j < 4; ++j) sums[j] = q[j];
    for (std::size_t g = 4; g < kFanout; g += 4) {
      const float offset = sums[g - 1];
      for (std::size_t j = g; j < g + 4; ++j) sums[j] = offset + q[j];
    }
    if (level + 1 < sums_.size()) *total_of(level + 1, node) = sums[kFanout - 1];
    mins_[level][node] = level == 0 ? positive_min(t) : node_min(mins_[level - 1].data() + node * kFanout);
  }

  std::size_t leaves_;
  // One entry per level, level 0 the leaves, each padded with empty entries to whole nodes;
  // the top level is one node. mins_[L][m] is the least positive leaf under node m of level L.
  std::vector<AlignedVector<float>> sums_, mins_;
  std::vector<std::size_t> nodes_;  // scratch of set()
};

}  // namespace vn::per
