#include "tiled_product.hpp"

#include <Eigen/Core>

#include <algorithm>

#include "vn/nn/gemm.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace vn::nn::detail {
namespace {

constexpr int kTileRows = 32;     // two 16-float vectors
constexpr int kTileColumns = 12;  // 24 accumulators of the 32 vector registers

// Eigen's product on the same operands: the fallback, and the reference the tests hold
// the tile to.
void eigen_product(const StridedProduct& p, Epilogue e) {
  using Strided = Eigen::Map<const Eigen::MatrixXf, 0, Eigen::OuterStride<>>;
  const Strided a(p.a, p.rows, p.depth, Eigen::OuterStride<>(p.lda));
  Eigen::Map<Eigen::MatrixXf, 0, Eigen::OuterStride<>> c(p.c, p.rows, p.cols, Eigen::OuterStride<>(p.ldc));
  const auto store = [&](const auto& b) {
    if (e.bias) {
      c.colwise() = Eigen::Map<const Eigen::VectorXf>(e.bias, p.rows);
      c.noalias() += a * b;
    } else if (e.accumulate) {
      c.noalias() += a * b;
    } else {
      c.noalias() = a * b;
    }
    if (e.relu) c = c.cwiseMax(0.0f);
  };
  if (p.b_row == 1) {
    store(Strided(p.b, p.depth, p.cols, Eigen::OuterStride<>(p.b_col)));
  } else {  // B's rows lie together: B is the transpose of a column-major cols × depth
    store(Strided(p.b, p.cols, p.depth, Eigen::OuterStride<>(p.b_row)).transpose());
  }
}

#if defined(__AVX512F__)

// B's two kinds: column(j) points at B(0, j), offset(r) is how far B(r, j) lies from it.
struct StridedB {
  const float* b;
  long col, row;
  const float* column(int j) const { return b + j * col; }
  long offset(int r) const { return r * row; }
};
struct GatheredB {
  const float* b;
  const int* col;
  const int* row;
  const float* column(int j) const { return b + col[j]; }
  long offset(int r) const { return row[r]; }
};

// One 32 × Columns tile of C: rows from a, columns from j of B.
template <int Columns, class B>
void tile(int depth, const float* a, long lda, const B& b, int j, float* c, long ldc, const float* bias, Epilogue e) {
  __m512 top[Columns], bottom[Columns];
  const float* column[Columns];
  const __m512 top_init = bias ? _mm512_loadu_ps(bias) : _mm512_setzero_ps();
  const __m512 bottom_init = bias ? _mm512_loadu_ps(bias + 16) : _mm512_setzero_ps();
  for (int k = 0; k < Columns; ++k) {
    top[k] = top_init;
    bottom[k] = bottom_init;
    column[k] = b.column(j + k);
  }
  for (int r = 0; r < depth; ++r) {
    const float* a_r = a + r * lda;
    const __m512 a_top = _mm512_loadu_ps(a_r), a_bottom = _mm512_loadu_ps(a_r + 16);
    const long at = b.offset(r);
#pragma GCC unroll 12
    for (int k = 0; k < Columns; ++k) {
      const __m512 b_rk = _mm512_set1_ps(column[k][at]);
      top[k] = _mm512_fmadd_ps(a_top, b_rk, top[k]);
      bottom[k] = _mm512_fmadd_ps(a_bottom, b_rk, bottom[k]);
    }
  }
  const __m512 zero = _mm512_setzero_ps();
  for (int k = 0; k < Columns; ++k) {
    float* c_k = c + k * ldc;
    if (e.accumulate) {
      top[k] = _mm512_add_ps(top[k], _mm512_loadu_ps(c_k));
      bottom[k] = _mm512_add_ps(bottom[k], _mm512_loadu_ps(c_k + 16));
    }
    if (e.relu) {
      top[k] = _mm512_max_ps(top[k], zero);
      bottom[k] = _mm512_max_ps(bottom[k], zero);
    }
    _mm512_storeu_ps(c_k, top[k]);
    _mm512_storeu_ps(c_k + 16, bottom[k]);
  }
}

// The last, narrower tile of a row of tiles: Columns, then Columns − 1, … down to the one that fits.
template <int Columns, class B>
void last_tile(int columns, int depth, const float* a, long lda, const B& b, int j, float* c, long ldc,
               const float* bias, Epilogue e) {
  if constexpr (Columns > 0) {
    if (columns == Columns) return tile<Columns>(depth, a, lda, b, j, c, ldc, bias, e);
    last_tile<Columns - 1>(columns, depth, a, lda, b, j, c, ldc, bias, e);
  }
}

template <class B>
void tiled_product(int rows, int cols, int depth, const float* a, long lda, const B& b, float* c, long ldc,
                   Epilogue e) {
  for (int i = 0; i < rows; i += kTileRows) {
    const float* bias = e.bias ? e.bias + i : nullptr;
    int j = 0;
    for (; j + kTileColumns <= cols; j += kTileColumns) {
      tile<kTileColumns>(depth, a + i, lda, b, j, c + i + j * ldc, ldc, bias, e);
    }
    if (j < cols) last_tile<kTileColumns - 1>(cols - j, depth, a + i, lda, b, j, c + i + j * ldc, ldc, bias, e);
  }
}

#endif

}  // namespace

void product(const StridedProduct& p, Epilogue e) {
#if defined(__AVX512F__)
  if (p.rows % kTileRows == 0) {
    return tiled_product(p.rows, p.cols, p.depth, p.a, p.lda, StridedB{p.b, p.b_col, p.b_row}, p.c, p.ldc, e);
  }
#endif
  eigen_product(p, e);
}

void dense_product(MutableView c, View a, View b, bool b_transposed, Epilogue e) {
  const int rows = static_cast<int>(c.rows()), cols = static_cast<int>(c.cols()), depth = static_cast<int>(a.cols());
  // B(r, j) = b(r, j) = b[r + j·depth], or b(j, r) = b[j + r·cols] when b is Bᵀ.
  const StridedProduct whole{.rows = rows, .cols = cols, .depth = depth, .a = a.data(), .lda = rows,
                             .b = b.data(), .b_col = b_transposed ? 1 : depth, .b_row = b_transposed ? cols : 1,
                             .c = c.data(), .ldc = rows};
  const double work = double(rows) * double(cols) * double(depth);
  const int team = work < kParallelProductWork ? 1 : std::min(threads(), cols);
  if (team <= 1) return product(whole, e);
  // Blocks of whole register tiles; on the tile a column's sum runs in the same order in
  // any block, so the split changes no result.
  const int share = (cols + team - 1) / team;
  const int step = (share + kTileColumns - 1) / kTileColumns * kTileColumns;
  parallel_for(team, [&](int i, int) {
    const int first = i * step, count = std::min(step, cols - first);
    if (count <= 0) return;
    StridedProduct part = whole;
    part.cols = count;
    part.b += first * whole.b_col;
    part.c += long(first) * whole.ldc;
    product(part, e);
  });
}

bool tiled_product_runs(int rows) {
#if defined(__AVX512F__)
  return rows % kTileRows == 0;
#else
  (void)rows;
  return false;
#endif
}

void product(const GatheredProduct& p, Epilogue e) {
#if defined(__AVX512F__)
  if (p.rows % kTileRows == 0) {
    return tiled_product(p.rows, p.cols, p.depth, p.a, p.lda, GatheredB{p.b, p.column, p.row}, p.c, p.ldc, e);
  }
#endif
  // Conv2d reads its patches in place only where the tile runs (tiled_product_runs), so
  // this is not reached there; it computes all the same, so that no caller gets C unwritten.
  for (int j = 0; j < p.cols; ++j) {
    for (int i = 0; i < p.rows; ++i) {
      float sum = 0;
      for (int r = 0; r < p.depth; ++r) sum += p.a[i + r * p.lda] * p.b[p.column[j] + p.row[r]];
      float& c = p.c[i + j * p.ldc];
      c = e.bias ? e.bias[i] + sum : e.accumulate ? c + sum : sum;
      if (e.relu) c = std::max(c, 0.0f);
    }
  }
}

}  // namespace vn::nn::detail
