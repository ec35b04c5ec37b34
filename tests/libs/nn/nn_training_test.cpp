// What trains the networks besides the gradients: Adam against its formula, the Polyak
// update and copy of targets, PyTorch's initial distribution, the threaded product, and
// the checkpoint file with its checks.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vn/nn/adam.hpp>
#include <vn/nn/conv2d.hpp>
#include <vn/nn/gemm.hpp>
#include <vn/nn/init.hpp>
#include <vn/nn/linear.hpp>
#include <vn/nn/parallel.hpp>
#include <vn/nn/polyak.hpp>
#include <vn/nn/serialize.hpp>

#include "gradient_check.hpp"
#include "plugin_test_support.hpp"

namespace {

using vn::nn::Matrix;
using vn::nn::Parameter;

TEST(Adam, FollowsKingmaAndBaWithBiasCorrection) {
  Parameter p(2, 2, 1);
  p.value << 1, -2, 0.5, 3;
  const Matrix start = p.value;
  vn::nn::Adam adam({&p}, {.lr = 0.01, .beta1 = 0.9, .beta2 = 0.999, .eps = 1e-8});
  // Gradients of three steps, and the same algorithm in double by hand.
  const std::vector<Matrix> grads = {(Matrix(2, 2) << 0.5, -1, 2, 0.001).finished(),
                                     (Matrix(2, 2) << -0.5, -1, 1, 0).finished(),
                                     (Matrix(2, 2) << 0.25, 3, -2, 0.002).finished()};
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2, 2), v = m, theta = start.cast<double>();
  for (int t = 1; t <= 3; ++t) {
    p.grad = grads[t - 1];
    adam.step();
    const Eigen::MatrixXd g = grads[t - 1].cast<double>();
    m = 0.9 * m + 0.1 * g;
    v = 0.999 * v + 0.001 * g.cwiseProduct(g);
    const Eigen::MatrixXd m_hat = m / (1 - std::pow(0.9, t)), v_hat = v / (1 - std::pow(0.999, t));
    theta.array() -= 0.01 * m_hat.array() / (v_hat.array().sqrt() + 1e-8);
    EXPECT_LT((p.value.cast<double>() - theta).cwiseAbs().maxCoeff(), 1e-6) << "step " << t;
    if (t == 1) {
      // Bias correction makes the first step lr·sign(g), whatever the gradient's size.
      EXPECT_NEAR(p.value(0, 0), 1 - 0.01, 1e-6);
      EXPECT_NEAR(p.value(1, 1), 3 - 0.01 * 0.001 / (0.001 + 1e-8), 1e-6);
    }
  }
  EXPECT_EQ(adam.steps(), 3);
}

TEST(Polyak, SoftUpdateMixesByTauAndCopyMakesEqual) {
  Parameter a(2, 3, 1), b(2, 3, 1);
  a.value.setConstant(1.0f);
  b.value.setConstant(3.0f);
  vn::nn::polyak_update({&b}, {&a}, 0.25f);
  EXPECT_TRUE(b.value.isApproxToConstant(0.25f * 1 + 0.75f * 3));  // θ′ ← τθ + (1 − τ)θ′
  vn::nn::copy_parameters({&b}, {&a});
  EXPECT_EQ(b.value, a.value);
  Parameter wrong(3, 2, 1);
  EXPECT_NE(vn::test::error_of([&] { vn::nn::polyak_update({&wrong}, {&a}, 0.5f); }).find("architecture"),
            std::string::npos);
}

TEST(Init, UniformInPlusMinusOneOverRootFanInAsPyTorch) {
  vn::Rng rng(21);
  vn::nn::Linear linear(400, 300);
  vn::nn::Conv2d conv({32, 10, 10}, {64, 4, 2, 0});
  vn::nn::init_default(linear.parameters(), rng);
  vn::nn::init_default(conv.parameters(), rng);
  const auto check = [](const Matrix& w, double fan_in) {
    const double bound = 1 / std::sqrt(fan_in);
    EXPECT_LE(w.cwiseAbs().maxCoeff(), bound);
    EXPECT_GT(w.cwiseAbs().maxCoeff(), 0.99 * bound);
    const double mean = w.cast<double>().mean();
    const double variance = (w.cast<double>().array() - mean).square().mean();
    EXPECT_NEAR(mean, 0, 0.02 * bound);
    EXPECT_NEAR(variance, bound * bound / 3, 0.03 * bound * bound / 3);  // U(−b, b) has variance b²/3
  };
  check(linear.weight().value, 400);
  check(conv.weight().value, 4 * 4 * 32);
  EXPECT_LE(linear.bias().value.cwiseAbs().maxCoeff(), 1 / std::sqrt(400.0));
  EXPECT_LE(conv.bias().value.cwiseAbs().maxCoeff(), 1 / std::sqrt(512.0));
}

TEST(Gemm, SplitOverThreadsGivesTheWholeProduct) {
  vn::Rng rng(22);
  // Each above kParallelProductWork multiply-adds, so each is split.
  const Matrix a = vn::test::random_matrix(250, 400, rng), b = vn::test::random_matrix(400, 371, rng);
  const Matrix tall_a = vn::test::random_matrix(1500, 400, rng), tall_b = vn::test::random_matrix(400, 90, rng);
  vn::nn::set_threads(2);
  Matrix wide(250, 371), tall(1500, 90), acc = Matrix::Ones(1500, 90);
  vn::nn::gemm(wide, a, b);
  vn::nn::gemm(tall, tall_a, tall_b);  // split by rows
  vn::nn::gemm(acc, tall_a, tall_b, true);
  vn::nn::set_threads(0);
  const Eigen::MatrixXd exact = a.cast<double>() * b.cast<double>();
  const Eigen::MatrixXd exact_tall = tall_a.cast<double>() * tall_b.cast<double>();
  EXPECT_LT((wide.cast<double>() - exact).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((tall.cast<double>() - exact_tall).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(((acc.cast<double>() - exact_tall).array() - 1).abs().maxCoeff(), 1e-3);
}

std::string checkpoint(const Matrix& m, std::uint64_t counter) {
  std::stringstream out;
  vn::nn::StateWriter w(out, "td3", 1);
  w.put(counter);
  w.put(m);
  w.finish();
  return out.str();
}

TEST(Checkpoint, RoundTripsAndRejectsTruncatedCorruptedAndForeignFiles) {
  vn::Rng rng(23);
  const Matrix m = vn::test::random_matrix(4, 3, rng);
  const std::string bytes = checkpoint(m, 77);
  {
    std::stringstream in(bytes);
    vn::nn::StateReader r(in, "td3", 1);
    Matrix back(4, 3);
    EXPECT_EQ(r.u64(), 77u);
    r.get(back);
    r.finish();
    EXPECT_EQ(back, m);
  }
  const auto error = [](const std::string& data, const char* name, std::uint32_t version) {
    return vn::test::error_of([&] {
      std::stringstream in(data);
      vn::nn::StateReader r(in, name, version);
      Matrix back(4, 3);
      r.u64();
      r.get(back);
      r.finish();
    });
  };
  for (std::size_t cut : {bytes.size() - 1, bytes.size() - 9, bytes.size() / 2}) {
    EXPECT_NE(error(bytes.substr(0, cut), "td3", 1).find("td3: the checkpoint is truncated"), std::string::npos)
        << "cut at " << cut;
  }
  for (std::size_t at : {bytes.size() - 20, bytes.size() - 1}) {
    std::string flipped = bytes;
    flipped[at] ^= 0x10;
    EXPECT_NE(error(flipped, "td3", 1).find("td3: the checkpoint is corrupted"), std::string::npos) << "byte " << at;
  }
  EXPECT_NE(error("not a checkpoint at all", "td3", 1).find("td3: not a VizNav checkpoint"), std::string::npos);
  EXPECT_NE(error(bytes, "ddpg", 1).find("written by 'td3', not 'ddpg'"), std::string::npos);
  EXPECT_NE(error(bytes, "td3", 2)
                .find("holds td3 version 1, written by an older version of it; this td3 reads "
                      "version 2"),
            std::string::npos);
  const std::string other_shape = vn::test::error_of([&] {
    std::stringstream in(bytes);
    vn::nn::StateReader r(in, "td3", 1);
    Matrix back(3, 4);
    r.u64();
    r.get(back);
  });
  EXPECT_NE(other_shape.find("holds a 4×3 matrix where this agent has 3×4"), std::string::npos) << other_shape;
}

}  // namespace
