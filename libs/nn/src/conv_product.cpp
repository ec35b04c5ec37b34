#include "conv_product.hpp"

#include <Eigen/Core>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace vn::nn::detail {
namespace {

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

constexpr int kTileRows = 32;     // two 16-float vectors
constexpr int kTileColumns = 12;  // 24 accumulators of the 32 vector registers

// One 32 × Columns tile of C, whose A rows start at a and B columns at b.
template <int Columns>
void tile(const StridedProduct& p, const float* a, const float* b, float* c, const float* bias, Epilogue e) {
  __m512 top[Columns], bottom[Columns];
  const __m512 top_init = bias ? _mm512_loadu_ps(bias) : _mm512_setzero_ps();
  const __m512 bottom_init = bias ? _mm512_loadu_ps(bias + 16) : _mm512_setzero_ps();
  for (int j = 0; j < Columns; ++j) {
    top[j] = top_init;
    bottom[j] = bottom_init;
  }
  for (int r = 0; r < p.depth; ++r) {
    const float* a_r = a + r * p.lda;
    const __m512 a_top = _mm512_loadu_ps(a_r), a_bottom = _mm512_loadu_ps(a_r + 16);
    const float* b_r = b + r * p.b_row;
#pragma GCC unroll 12
    for (int j = 0; j < Columns; ++j) {
      const __m512 bj = _mm512_set1_ps(b_r[j * p.b_col]);
      top[j] = _mm512_fmadd_ps(a_top, bj, top[j]);
      bottom[j] = _mm512_fmadd_ps(a_bottom, bj, bottom[j]);
    }
  }
  const __m512 zero = _mm512_setzero_ps();
  for (int j = 0; j < Columns; ++j) {
    float* c_j = c + j * p.ldc;
    if (e.accumulate) {
      top[j] = _mm512_add_ps(top[j], _mm512_loadu_ps(c_j));
      bottom[j] = _mm512_add_ps(bottom[j], _mm512_loadu_ps(c_j + 16));
    }
    if (e.relu) {
      top[j] = _mm512_max_ps(top[j], zero);
      bottom[j] = _mm512_max_ps(bottom[j], zero);
    }
    _mm512_storeu_ps(c_j, top[j]);
    _mm512_storeu_ps(c_j + 16, bottom[j]);
  }
}

// The last, narrower tile of a row of tiles: Columns, then Columns − 1, … down to the one that fits.
template <int Columns>
void last_tile(int columns, const StridedProduct& p, const float* a, const float* b, float* c, const float* bias,
               Epilogue e) {
  if constexpr (Columns > 0) {
    if (columns == Columns) return tile<Columns>(p, a, b, c, bias, e);
    last_tile<Columns - 1>(columns, p, a, b, c, bias, e);
  }
}

void tiled_product(const StridedProduct& p, Epilogue e) {
  for (int i = 0; i < p.rows; i += kTileRows) {
    const float* a = p.a + i;
    const float* bias = e.bias ? e.bias + i : nullptr;
    int j = 0;
    for (; j + kTileColumns <= p.cols; j += kTileColumns) {
      tile<kTileColumns>(p, a, p.b + j * p.b_col, p.c + i + j * p.ldc, bias, e);
    }
    if (j < p.cols) last_tile<kTileColumns - 1>(p.cols - j, p, a, p.b + j * p.b_col, p.c + i + j * p.ldc, bias, e);
  }
}

#endif

}  // namespace

void product(const StridedProduct& p, Epilogue e) {
#if defined(__AVX512F__)
  if (p.rows % kTileRows == 0) return tiled_product(p, e);
#endif
  eigen_product(p, e);
}

}  // namespace vn::nn::detail
