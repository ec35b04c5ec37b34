// dst = lhs · rhs (or dst += lhs · rhs) for any Eigen operands, transposes included,
// split across threads.
#pragma once

#include <Eigen/Core>

#include "parallel.hpp"

namespace vn::nn {

// Below this many multiply-adds (about half a millisecond of one core) a product is not
// split: between products a second thread sleeps, and waking it takes tens of
// microseconds, far more on a busy or virtual machine. An MLP's products (256³ and less)
// stay on one thread; a conv layer's chunks are split by parallel_for instead.
inline constexpr double kParallelProductWork = 1 << 25;

// Splits dst along its longer side into one block per thread, each an ordinary Eigen
// product (which packs into stack buffers); blocks are multiples of the kernel's
// register tile. Not for use inside parallel_for: there, assign the product directly.
template <class Dst, class Lhs, class Rhs>
void gemm(Dst&& dst, const Lhs& lhs, const Rhs& rhs, bool accumulate = false) {
  const auto product = [accumulate](auto&& to, const auto& a, const auto& b) {
    if (accumulate)
      to.noalias() += a * b;
    else
      to.noalias() = a * b;
  };
  const Eigen::Index rows = dst.rows(), cols = dst.cols();
  const double work = double(rows) * double(cols) * double(lhs.cols());
  const int team = work < kParallelProductWork ? 1 : threads();
  if (team <= 1) {
    product(dst, lhs, rhs);
    return;
  }
  const auto block = [&](Eigen::Index extent, Eigen::Index multiple) {
    const Eigen::Index share = (extent + team - 1) / team;
    return (share + multiple - 1) / multiple * multiple;
  };
  if (cols >= rows) {
    const Eigen::Index step = block(cols, 8);
    parallel_for(team, [&](int i, int) {
      const Eigen::Index first = i * step, count = std::min(step, cols - first);
      if (count > 0) product(dst.middleCols(first, count), lhs, rhs.middleCols(first, count));
    });
  } else {
    const Eigen::Index step = block(rows, 16);
    parallel_for(team, [&](int i, int) {
      const Eigen::Index first = i * step, count = std::min(step, rows - first);
      if (count > 0) product(dst.middleRows(first, count), lhs.middleRows(first, count), rhs);
    });
  }
}

}  // namespace vn::nn
