// Every layer of the NN toolkit against finite differences of its own forward pass (all
// parameter and input gradients), and Linear and Conv2d forward against direct formulas.
#include <gtest/gtest.h>

#include <memory>

#include <vn/nn/activations.hpp>
#include <vn/nn/concat_linear.hpp>
#include <vn/nn/conv2d.hpp>
#include <vn/nn/flatten.hpp>
#include <vn/nn/init.hpp>
#include <vn/nn/linear.hpp>
#include <vn/nn/parallel.hpp>
#include <vn/nn/sequential.hpp>

#include "gradient_check.hpp"
#include "plugin_test_support.hpp"

namespace {

using vn::nn::Matrix;
using vn::nn::View;
using vn::test::check_gradient;
using vn::test::random_matrix;
using vn::test::weighted_sum;

// Linear and conv layers are linear in each weight and each input, so a central difference
// is exact for any step: a large step leaves only float rounding, and the check is tight.
constexpr float kLinearStep = 0.5f;

void expect_exact_gradients(vn::nn::Layer& layer, Matrix& x, vn::Rng& rng) {
  const View y0 = layer.forward(vn::nn::view(x));
  const Matrix c = random_matrix(y0.rows(), y0.cols(), rng);
  layer.forward(vn::nn::view(x));
  const Matrix dx = layer.backward(vn::nn::view(c), true, true);
  const auto loss = [&] { return weighted_sum(layer.forward(vn::nn::view(x)), c); };
  for (vn::nn::Parameter* p : layer.parameters()) {
    const Matrix grad = p->grad;
    const auto r = check_gradient(p->value, grad, loss, kLinearStep, 1e-4, 1e-4);
    EXPECT_EQ(r.mismatches, 0) << "of " << r.entries << " parameter entries; worst " << r.worst;
  }
  const auto r = check_gradient(x, dx, loss, kLinearStep, 1e-4, 1e-4);
  EXPECT_EQ(r.mismatches, 0) << "of " << r.entries << " input entries; worst " << r.worst;
}

struct LinearCase {
  int inputs, outputs, samples;
};

class LinearCases : public ::testing::TestWithParam<LinearCase> {};

TEST_P(LinearCases, ForwardIsWxPlusBAndGradientsMatchFiniteDifferences) {
  const LinearCase c = GetParam();
  vn::Rng rng(1);
  vn::nn::Linear layer(c.inputs, c.outputs);
  vn::nn::init_default(layer.parameters(), rng);
  Matrix x = random_matrix(c.inputs, c.samples, rng);
  const Matrix y = layer.forward(vn::nn::view(x));
  for (int j = 0; j < c.samples; ++j) {
    for (int o = 0; o < c.outputs; ++o) {
      double sum = layer.bias().value(o);
      for (int i = 0; i < c.inputs; ++i) sum += double(layer.weight().value(o, i)) * x(i, j);
      EXPECT_NEAR(y(o, j), sum, 1e-5);
    }
  }
  expect_exact_gradients(layer, x, rng);
}

// A narrow layer (Eigen's products inside the tile's code), one whose 64 outputs take the
// register tile forward and for its weights, and one whose 64 inputs take it for the input
// gradient too, over batches and inputs that are no multiple of the tile's 12 columns.
INSTANTIATE_TEST_SUITE_P(Sizes, LinearCases,
                         ::testing::Values(LinearCase{5, 3, 4}, LinearCase{40, 64, 7}, LinearCase{64, 32, 13}),
                         [](const ::testing::TestParamInfo<LinearCase>& info) {
                           return std::to_string(info.param.inputs) + "_to_" + std::to_string(info.param.outputs);
                         });

// Direct convolution, one output at a time, with zero padding by bounds checks.
Matrix naive_conv(const Matrix& x, vn::nn::Shape in, vn::nn::ConvSpec s, const Matrix& w, const Matrix& b) {
  const int oh = (in.height + 2 * s.padding - s.kernel) / s.stride + 1;
  const int ow = (in.width + 2 * s.padding - s.kernel) / s.stride + 1;
  Matrix y(oh * ow * s.out_channels, x.cols());
  for (Eigen::Index n = 0; n < x.cols(); ++n) {
    for (int oy = 0; oy < oh; ++oy) {
      for (int ox = 0; ox < ow; ++ox) {
        for (int o = 0; o < s.out_channels; ++o) {
          double sum = b(o);
          for (int ky = 0; ky < s.kernel; ++ky) {
            for (int kx = 0; kx < s.kernel; ++kx) {
              const int iy = oy * s.stride - s.padding + ky, ix = ox * s.stride - s.padding + kx;
              if (iy < 0 || iy >= in.height || ix < 0 || ix >= in.width) continue;
              for (int c = 0; c < in.channels; ++c) {
                sum +=
                    double(w(o, (ky * s.kernel + kx) * in.channels + c)) * x((iy * in.width + ix) * in.channels + c, n);
              }
            }
          }
          y((oy * ow + ox) * s.out_channels + o, n) = static_cast<float>(sum);
        }
      }
    }
  }
  return y;
}

struct ConvCase {
  vn::nn::Shape input;
  vn::nn::ConvSpec spec;
};

class Conv2dCases : public ::testing::TestWithParam<ConvCase> {};

TEST_P(Conv2dCases, ForwardIsTheDirectConvolutionAndGradientsMatchFiniteDifferences) {
  const ConvCase c = GetParam();
  vn::Rng rng(2);
  vn::nn::Conv2d layer(c.input, c.spec);
  vn::nn::init_default(layer.parameters(), rng);
  Matrix x = random_matrix(c.input.size(), 3, rng);
  const Matrix y = layer.forward(vn::nn::view(x));
  const Matrix expected = naive_conv(x, c.input, c.spec, layer.weight().value, layer.bias().value);
  ASSERT_EQ(y.rows(), expected.rows());
  EXPECT_LT((y - expected).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_EQ(layer.output_shape().size(), expected.rows());
  expect_exact_gradients(layer, x, rng);
}

INSTANTIATE_TEST_SUITE_P(Shapes, Conv2dCases,
                         ::testing::Values(ConvCase{{3, 9, 9}, {4, 3, 2, 0}},  // stride 2, RGB-like
                                           ConvCase{{2, 6, 7}, {3, 3, 1, 1}},  // padding 1, not square
                                           ConvCase{{1, 10, 10},
                                                    {2, 4, 3, 2}},              // depth-like, padding beyond the stride
                                           ConvCase{{5, 4, 4}, {6, 4, 1, 0}},  // kernel as large as the image
                                           // 32 and 64 output channels and patches of 32: the
                                           // register tiles of tiled_product (75 columns: six
                                           // tiles of 12 and one of 3), not Eigen's product
                                           ConvCase{{2, 8, 8}, {64, 4, 1, 0}},
                                           ConvCase{{8, 5, 5}, {32, 2, 2, 1}}),
                         [](const ::testing::TestParamInfo<ConvCase>& info) {
                           const ConvCase& c = info.param;
                           return std::to_string(c.input.channels) + "x" + std::to_string(c.input.height) + "x" +
                                  std::to_string(c.input.width) + "_kernel" + std::to_string(c.spec.kernel) +
                                  "_stride" + std::to_string(c.spec.stride) + "_padding" +
                                  std::to_string(c.spec.padding);
                         });

// The fused ReLU is exactly a Conv2d and a ReLU layer one after the other, each checked
// above against its formula and finite differences: the same outputs and, through the
// mask, the same gradients, bit for bit, on inputs where about half the outputs are cut.
TEST(Conv2d, AFusedReluIsTheConvolutionThenTheReluLayer) {
  vn::Rng rng(5);
  const vn::nn::Shape in{3, 11, 11};
  const vn::nn::ConvSpec spec{6, 4, 2, 1};
  vn::nn::Conv2d fused(in, spec, vn::nn::ConvOutput::relu);
  vn::nn::Sequential apart(in);
  apart.add(std::make_unique<vn::nn::Conv2d>(in, spec));
  apart.add(std::make_unique<vn::nn::ReLU>(apart.output_shape()));
  vn::nn::init_default(fused.parameters(), rng);
  for (std::size_t i = 0; i < 2; ++i) apart.parameters()[i]->value = fused.parameters()[i]->value;
  const Matrix x = random_matrix(in.size(), 5, rng);
  const Matrix y = fused.forward(vn::nn::view(x));
  EXPECT_EQ(y, Matrix(apart.forward(vn::nn::view(x))));
  const double cut = (y.array() == 0.0f).cast<double>().mean();
  EXPECT_GT(cut, 0.2);
  EXPECT_LT(cut, 0.8);
  const Matrix c = random_matrix(y.rows(), y.cols(), rng);
  const Matrix dx = fused.backward(vn::nn::view(c), true, true);
  EXPECT_EQ(dx, Matrix(apart.backward(vn::nn::view(c), true, true)));
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(fused.parameters()[i]->grad, apart.parameters()[i]->grad);
  EXPECT_GT(dx.cwiseAbs().maxCoeff(), 0.0f);
}

TEST(Conv2d, AKernelLargerThanItsInputIsAnErrorThatSaysSo) {
  const std::string message = vn::test::error_of([] { vn::nn::Conv2d({3, 4, 4}, {8, 5, 1, 0}); });
  EXPECT_NE(message.find("a kernel of 5 does not fit its 4×4 input"), std::string::npos) << message;
}

// Eigen's product on a padded input, and the tiled one reading its patches in the image.
class Conv2dThreads : public ::testing::TestWithParam<vn::nn::ConvSpec> {};

TEST_P(Conv2dThreads, ManySamplesOnTwoThreadsGiveTheOneThreadResult) {
  vn::Rng rng(3);
  vn::nn::Conv2d layer({3, 16, 16}, GetParam());
  vn::nn::init_default(layer.parameters(), rng);
  const Matrix x = random_matrix(16 * 16 * 3, 37, rng);
  const Matrix c = random_matrix(layer.output_shape().size(), 37, rng);
  auto run = [&](int threads) {
    vn::nn::set_threads(threads);
    Matrix y = layer.forward(vn::nn::view(x));
    Matrix dx = layer.backward(vn::nn::view(c), true, true);
    return std::tuple{y, dx, Matrix(layer.weight().grad), Matrix(layer.bias().grad)};
  };
  const auto [y1, dx1, dw1, db1] = run(1);
  const auto [y2, dx2, dw2, db2] = run(2);
  vn::nn::set_threads(0);
  EXPECT_LT((y1 - y2).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((dx1 - dx2).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((dw1 - dw2).cwiseAbs().maxCoeff() / dw1.cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((db1 - db2).cwiseAbs().maxCoeff() / db1.cwiseAbs().maxCoeff(), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Layers, Conv2dThreads,
                         ::testing::Values(vn::nn::ConvSpec{8, 4, 2, 1}, vn::nn::ConvSpec{32, 4, 2, 0}),
                         [](const ::testing::TestParamInfo<vn::nn::ConvSpec>& info) {
                           return std::to_string(info.param.out_channels) + "_channels_padding" +
                                  std::to_string(info.param.padding);
                         });

TEST(Activations, ReluAndTanhMatchTheirFormulasAndFiniteDifferences) {
  vn::Rng rng(4);
  // ReLU inputs at least 0.05 from its kink, steps of 0.01: the difference is exact.
  Matrix x = vn::test::away_from_zero(6, 5, rng, 0.05, 2);
  const Matrix c = random_matrix(6, 5, rng);
  vn::nn::ReLU relu({6, 1, 1});
  const Matrix y = relu.forward(vn::nn::view(x));
  EXPECT_EQ(y, x.cwiseMax(0.0f));
  Matrix dx = relu.backward(vn::nn::view(c), true, true);
  auto relu_loss = [&] { return weighted_sum(relu.forward(vn::nn::view(x)), c); };
  auto r = check_gradient(x, dx, relu_loss, 0.01f, 1e-4, 1e-4);
  EXPECT_EQ(r.mismatches, 0) << "worst " << r.worst;

  vn::nn::Tanh tanh_layer({6, 1, 1});
  const Matrix t = tanh_layer.forward(vn::nn::view(x));
  for (Eigen::Index i = 0; i < x.size(); ++i) EXPECT_NEAR(t(i), std::tanh(x(i)), 1e-6);
  dx = tanh_layer.backward(vn::nn::view(c), true, true);
  auto tanh_loss = [&] { return weighted_sum(tanh_layer.forward(vn::nn::view(x)), c); };
  r = check_gradient(x, dx, tanh_loss, 1e-2f, 1e-4, 1e-3);
  EXPECT_EQ(r.mismatches, 0) << "worst " << r.worst;
}

// The penalty λ·N⁻¹·Σₙ‖xₙ‖² joins the loss; N is the batch's 5 columns. Inputs as large as
// 4 have tanh′ < 0.0014: there the gradient is almost all penalty.
TEST(Activations, TanhsInputPenaltyAddsItsGradientOutsideTanhPrime) {
  vn::Rng rng(5);
  Matrix x = 4 * random_matrix(6, 5, rng);
  const Matrix c = random_matrix(6, 5, rng);
  const float lambda = 0.3f;
  vn::nn::Tanh penalised({6, 1, 1}, lambda), plain({6, 1, 1});
  EXPECT_EQ(Matrix(penalised.forward(vn::nn::view(x))), Matrix(plain.forward(vn::nn::view(x))));
  const Matrix dx = penalised.backward(vn::nn::view(c), true, true);
  const Matrix dx_plain = plain.backward(vn::nn::view(c), true, true);
  for (Eigen::Index i = 0; i < x.size(); ++i) EXPECT_NEAR(dx(i) - dx_plain(i), 2 * lambda * x(i) / 5, 1e-6);
  auto loss = [&] {
    return weighted_sum(penalised.forward(vn::nn::view(x)), c) + lambda * x.cast<double>().squaredNorm() / 5;
  };
  const auto r = check_gradient(x, dx, loss, 1e-2f, 1e-4, 1e-3);
  EXPECT_EQ(r.mismatches, 0) << "worst " << r.worst;
}

TEST(Flatten, PassesValuesAndGradientsThroughAndRenamesTheShape) {
  vn::Rng rng(5);
  vn::nn::Flatten flatten({4, 3, 2});
  EXPECT_EQ(flatten.output_shape(), (vn::nn::Shape{24, 1, 1}));
  const Matrix x = random_matrix(24, 3, rng);
  EXPECT_EQ(Matrix(flatten.forward(vn::nn::view(x))), x);
  EXPECT_EQ(Matrix(flatten.backward(vn::nn::view(x), false, true)), x);
  EXPECT_EQ(flatten.backward(vn::nn::view(x), true, false).size(), 0);
}

TEST(ConcatLinear, EqualsOneLinearOnTheConcatenationAndMatchesFiniteDifferences) {
  vn::Rng rng(6);
  vn::nn::ConcatLinear fused({3, 4}, 5);
  vn::nn::init_default(fused.parameters(), rng);
  Matrix a = random_matrix(3, 6, rng), b = random_matrix(4, 6, rng);
  const std::vector<View> inputs = {vn::nn::view(a), vn::nn::view(b)};
  const Matrix y = fused.forward(inputs);
  // The same weights as one 5×7 Linear on [a; b].
  vn::nn::Linear whole(7, 5);
  const auto parts = fused.parameters();
  whole.weight().value << parts[0]->value, parts[1]->value;
  whole.bias().value = parts[2]->value;
  Matrix ab(7, 6);
  ab << a, b;
  EXPECT_LT((y - Matrix(whole.forward(vn::nn::view(ab)))).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_EQ(parts[0]->fan_in, 7);  // initialised as one layer

  const Matrix c = random_matrix(5, 6, rng);
  fused.forward(inputs);
  fused.backward(vn::nn::view(c), true, {true, true});
  const Matrix da = fused.input_grad(0), db = fused.input_grad(1);
  const auto loss = [&] { return weighted_sum(fused.forward(inputs), c); };
  for (vn::nn::Parameter* p : parts) {
    const Matrix grad = p->grad;
    EXPECT_EQ(check_gradient(p->value, grad, loss, kLinearStep, 1e-4, 1e-4).mismatches, 0);
  }
  EXPECT_EQ(check_gradient(a, da, loss, kLinearStep, 1e-4, 1e-4).mismatches, 0);
  EXPECT_EQ(check_gradient(b, db, loss, kLinearStep, 1e-4, 1e-4).mismatches, 0);
}

TEST(Sequential, ChainsLayersAndReturnsTheInputGradientOnlyWhenAsked) {
  vn::Rng rng(7);
  vn::nn::Sequential s({4, 1, 1});
  s.add(std::make_unique<vn::nn::Linear>(4, 3));
  s.add(std::make_unique<vn::nn::Tanh>(vn::nn::Shape{3, 1, 1}));
  s.add(std::make_unique<vn::nn::Linear>(3, 2));
  vn::nn::init_default(s.parameters(), rng);
  EXPECT_EQ(s.parameters().size(), 4u);
  EXPECT_EQ(s.output_shape(), (vn::nn::Shape{2, 1, 1}));
  Matrix x = random_matrix(4, 5, rng);
  const Matrix c = random_matrix(2, 5, rng);
  s.forward(vn::nn::view(x));
  EXPECT_EQ(s.backward(vn::nn::view(c), true, false).size(), 0);
  const Matrix dx = s.backward(vn::nn::view(c), true, true);
  const auto loss = [&] { return weighted_sum(s.forward(vn::nn::view(x)), c); };
  const auto r = check_gradient(x, dx, loss, 1e-2f, 1e-4, 1e-3);
  EXPECT_EQ(r.mismatches, 0) << "worst " << r.worst;

  vn::nn::Sequential empty({4, 1, 1});
  EXPECT_EQ(Matrix(empty.forward(vn::nn::view(x))), x);
  EXPECT_EQ(Matrix(empty.backward(vn::nn::view(x), true, true)), x);
}

}  // namespace
