// The conv layer's products over a patch table (GatheredProduct) against Eigen's product of
// the patch matrix built out: on 32 rows, where the AVX-512 tile runs, and on 5, where a
// plain loop computes it; with each epilogue a conv layer uses. And the dense layers'
// products (dense_product) against Eigen's, on one thread and split across two.
#include "tiled_product.hpp"

#include <vn/nn/gemm.hpp>
#include <vn/nn/parallel.hpp>

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>
#include <vector>

namespace {
using vn::nn::detail::Epilogue;
using vn::nn::detail::GatheredProduct;
using Matrix = Eigen::MatrixXf;

class Gathered : public ::testing::TestWithParam<int> {};

TEST_P(Gathered, IsTheProductOfThePatchMatrixBuiltOut) {
  const int rows = GetParam(), cols = 17, depth = 9;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  const Eigen::MatrixXf a = Eigen::MatrixXf::NullaryExpr(rows, depth, [&] { return u(rng); });
  std::vector<float> image(200);
  for (float& x : image) x = u(rng);
  // B(r, j) = image[column[j] + row[r]]: 3×3 patches of a 10-wide image.
  std::vector<int> column(cols), row(depth);
  for (int j = 0; j < cols; ++j) column[j] = (j / 8) * 10 + j % 8;
  for (int r = 0; r < depth; ++r) row[r] = (r / 3) * 10 + r % 3;
  Eigen::MatrixXf b(depth, cols);
  for (int j = 0; j < cols; ++j)
    for (int r = 0; r < depth; ++r) b(r, j) = image[column[j] + row[r]];
  Eigen::VectorXf bias = Eigen::VectorXf::NullaryExpr(rows, [&] { return u(rng); });
  const Eigen::MatrixXf before = Eigen::MatrixXf::Constant(rows, cols, 0.5f);

  const auto gathered = [&](Epilogue e) {
    Eigen::MatrixXf c = before;
    vn::nn::detail::product(
        GatheredProduct{rows, cols, depth, a.data(), rows, image.data(), column.data(), row.data(), c.data(), rows}, e);
    return c;
  };
  EXPECT_TRUE(gathered({}).isApprox(a * b, 1e-5f));
  EXPECT_TRUE(gathered({.accumulate = true}).isApprox(before + a * b, 1e-5f));
  const Eigen::MatrixXf relu = ((a * b).colwise() + bias).cwiseMax(0.0f);
  EXPECT_TRUE(gathered({.bias = bias.data(), .relu = true}).isApprox(relu, 1e-5f));
}

INSTANTIATE_TEST_SUITE_P(Rows, Gathered, ::testing::Values(32, 5));

struct DenseCase {
  int rows, cols, depth, threads;
};
class Dense : public ::testing::TestWithParam<DenseCase> {};

// C = A·B and C = A·Bᵀ with each epilogue a dense layer uses. 64 × 257 × 2048 is past
// kParallelProductWork, so on two threads it is split into blocks of whole tiles; 257
// columns end on a narrower tile; 40 rows are no multiple of 32 and take Eigen's product.
TEST_P(Dense, IsEigensProductOnEveryShapeAndSplit) {
  const DenseCase k = GetParam();
  ASSERT_TRUE(k.threads == 1 || double(k.rows) * k.cols * k.depth >= vn::nn::kParallelProductWork);
  vn::nn::set_threads(k.threads);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  const auto random = [&](int r, int c) { return Matrix(Matrix::NullaryExpr(r, c, [&] { return u(rng); })); };
  const Matrix a = random(k.rows, k.depth), b = random(k.depth, k.cols), bt = b.transpose();
  const Eigen::VectorXf bias = random(k.rows, 1);
  const Matrix before = random(k.rows, k.cols), exact = a * b;
  const auto dense = [&](const Matrix& operand, bool transposed, vn::nn::detail::Epilogue e) {
    Matrix c = before;
    vn::nn::detail::dense_product(vn::nn::mutable_view(c), vn::nn::view(a), vn::nn::view(operand), transposed, e);
    return c;
  };
  const float tol = 1e-5f;
  EXPECT_TRUE(dense(b, false, {}).isApprox(exact, tol));
  EXPECT_TRUE(dense(bt, true, {}).isApprox(exact, tol));
  EXPECT_TRUE(dense(b, false, {.accumulate = true}).isApprox(before + exact, tol));
  EXPECT_TRUE(dense(bt, true, {.bias = bias.data()}).isApprox(exact.colwise() + bias, tol));
  vn::nn::set_threads(1);
}

INSTANTIATE_TEST_SUITE_P(Shapes, Dense,
                         ::testing::Values(DenseCase{64, 13, 9, 1}, DenseCase{40, 13, 9, 1},
                                           DenseCase{64, 257, 2048, 2}, DenseCase{64, 257, 2048, 1}),
                         [](const ::testing::TestParamInfo<DenseCase>& info) {
                           const DenseCase& k = info.param;
                           return std::to_string(k.rows) + "x" + std::to_string(k.cols) + "x" +
                                  std::to_string(k.depth) + "_threads" + std::to_string(k.threads);
                         });

}  // namespace
