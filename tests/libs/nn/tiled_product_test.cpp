// The conv layer's products over a patch table (GatheredProduct) against Eigen's product of
// the patch matrix built out: on 32 rows, where the AVX-512 tile runs, and on 5, where a
// plain loop computes it; with each epilogue a conv layer uses.
#include "tiled_product.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>
#include <vector>

namespace {
using vn::nn::detail::Epilogue;
using vn::nn::detail::GatheredProduct;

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

}  // namespace
