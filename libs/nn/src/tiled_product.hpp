// The conv and dense layers' products, C = A·B over strided operands, computed by a
// register tile of our own rather than Eigen's general product.
//
// Why: a conv layer's products have one short side, the 32 or 64 output channels, and
// Eigen's kernel (48-row tiles, with both operands packed first) reaches 40-60% of this
// AVX-512 core's FMA peak on them. Here a tile is 32 rows × 12 columns of C held in 24
// vector registers for the whole of the sum; A's column for each step of the sum is two
// vector loads and B's entries are broadcast where they lie, so neither operand is packed:
// the part of B a tile reads (depth × 12 floats) and A's 32 rows stay in the L1 and L2
// caches. Measured on the paper network's shapes: 1.3-2.3× Eigen's speed (the note of
// issue 13 has the figures); on the MLP's 256-wide layers a TD3 update takes a fifth less
// (bench_agents' Sfujim rows, 3.1 → 2.4 ms).
//
// Without AVX-512, or when the rows are not a multiple of 32, it is Eigen's product on the
// same operands.
#pragma once

#include "vn/nn/matrix.hpp"

namespace vn::nn::detail {

// Operands as pointers and strides: A(i, r) = a[i + r·lda], B(r, j) = b[j·b_col + r·b_row],
// C(i, j) = c[i + j·ldc]; i < rows, j < cols, r < depth.
struct StridedProduct {
  int rows, cols, depth;
  const float* a;
  long lda;
  const float* b;
  long b_col, b_row;
  float* c;
  long ldc;
};

// What is stored: C = A·B, or C += A·B (accumulate), or C = max(0, bias + A·B) (a conv
// layer's forward with its ReLU: bias per row, relu optional).
struct Epilogue {
  bool accumulate = false;
  const float* bias = nullptr;
  bool relu = false;
};

void product(const StridedProduct& p, Epilogue e);

// The same with B gathered rather than strided: B(r, j) = b[column[j] + row[r]]. A conv
// layer's patch matrix read straight from its input image (column: where patch j starts,
// row: entry r's place in a patch), so that no patch matrix is built; or its transpose, with
// the two tables swapped. The tile runs on rows a multiple of 32 with AVX-512
// (tiled_product_runs); otherwise a plain loop computes it, slowly.
struct GatheredProduct {
  int rows, cols, depth;
  const float* a;
  long lda;
  const float* b;
  const int* column;
  const int* row;
  float* c;
  long ldc;
};

bool tiled_product_runs(int rows);
void product(const GatheredProduct& p, Epilogue e);

// A fully connected layer's products on the tile, C = A·B or C = A·Bᵀ (b_transposed) for
// contiguous column-major operands, split across threads by columns where gemm() would
// split (kParallelProductWork). Its forward W·x and weight gradient dy·xᵀ read A down its
// columns as the tile wants; its input gradient Wᵀ·dy needs Wᵀ stored (as Conv2d keeps it).
void dense_product(MutableView c, View a, View b, bool b_transposed, Epilogue e);

}  // namespace vn::nn::detail
