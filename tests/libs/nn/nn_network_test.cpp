// The multi-stream network of Figure 5 as a whole: its streams follow the observation,
// every parameter and the feature input match finite differences, and a backward for
// dQ/da alone gives the same input gradient without touching the parameter gradients.
#include <gtest/gtest.h>

#include <vn/nn/init.hpp>
#include <vn/nn/multi_stream.hpp>

#include "gradient_check.hpp"
#include "plugin_test_support.hpp"

namespace {

using vn::nn::Matrix;
using vn::nn::MultiStreamNet;
using vn::test::random_matrix;

vn::nn::Architecture small_architecture() {
  vn::nn::Architecture a;
  a.conv = {{4, 3, 2, 0}, {6, 3, 1, 1}};
  a.image_fc = {5};
  a.feature_fc = {4};
  a.hidden = {6, 5};
  return a;
}

struct Inputs {
  Matrix rgb, depth, features;
  MultiStreamNet::Input views() const {
    MultiStreamNet::Input in;
    if (rgb.size()) vn::nn::rebind(in.rgb, vn::nn::view(rgb));
    if (depth.size()) vn::nn::rebind(in.depth, vn::nn::view(depth));
    if (features.size()) vn::nn::rebind(in.features, vn::nn::view(features));
    return in;
  }
};

// ReLUs make the loss piecewise linear: a step that carries a unit across its kink gives a
// difference quotient that is neither side's slope. Steps of 1e-3 leave these small nets
// clear of kinks (the worst entry uses under half its tolerance), so every entry must match.
void expect_gradients_match(MultiStreamNet& net, Inputs& in, vn::Rng& rng) {
  const Matrix c = random_matrix(net.outputs(), in.features.cols(), rng);
  net.forward(in.views());
  net.backward(vn::nn::view(c), false, true);  // as the actor update asks
  const Matrix dfeatures = net.feature_grad();
  net.backward(vn::nn::view(c), true, false);  // as the critic update asks
  const auto loss = [&] { return vn::test::weighted_sum(net.forward(in.views()), c); };
  int tensor = 0;
  for (vn::nn::Parameter* p : net.parameters()) {
    const Matrix grad = p->grad;
    const auto r = vn::test::check_gradient(p->value, grad, loss, 1e-3f, 2e-3, 2e-2);
    EXPECT_EQ(r.mismatches, 0) << "parameter tensor " << tensor << " (" << p->value.rows() << "×" << p->value.cols()
                               << "): worst " << r.worst;
    ++tensor;
  }
  const auto r = vn::test::check_gradient(in.features, dfeatures, loss, 1e-3f, 2e-3, 2e-2);
  EXPECT_EQ(r.mismatches, 0) << "feature input: worst " << r.worst;
}

TEST(MultiStreamNet, RgbDepthAndFeatureStreamsMatchFiniteDifferences) {
  vn::Rng rng(11);
  const vn::nn::NetworkInputs shapes{{3, 8, 8}, {1, 8, 8}, 5};
  MultiStreamNet net(shapes, small_architecture(), 2, vn::nn::OutputActivation::tanh);
  vn::nn::init_default(net.parameters(), rng);
  // conv 2 + fc 1 per image stream (3 tensors... ×2 each), feature fc, FC4 (3 inputs + bias), 2 head layers.
  EXPECT_EQ(net.parameters().size(), 2u * (4 + 2) + 2 + 4 + 4);
  Inputs in{random_matrix(8 * 8 * 3, 3, rng, 0, 1), random_matrix(8 * 8, 3, rng, 0, 1), random_matrix(5, 3, rng)};
  expect_gradients_match(net, in, rng);
}

TEST(MultiStreamNet, WithoutImagesItIsAnMlpOnTheFeatures) {
  vn::Rng rng(12);
  vn::nn::Architecture arch = small_architecture();
  arch.feature_fc = {};
  MultiStreamNet net({{0, 0, 0}, {0, 0, 0}, 4}, arch, 1, vn::nn::OutputActivation::none);
  vn::nn::init_default(net.parameters(), rng);
  // FC4 (4 → 6), 6 → 5, 5 → 1: weights and biases.
  ASSERT_EQ(net.parameters().size(), 6u);
  EXPECT_EQ(net.parameters()[0]->value.cols(), 4);
  EXPECT_EQ(net.parameters()[4]->value.rows(), 1);
  Inputs in{Matrix(), Matrix(), random_matrix(4, 6, rng)};
  expect_gradients_match(net, in, rng);
}

TEST(MultiStreamNet, WithoutDepthItHasNoDmiStream) {
  const vn::nn::Architecture arch = small_architecture();
  MultiStreamNet rgb_only({{3, 8, 8}, {0, 0, 0}, 5}, arch, 2, vn::nn::OutputActivation::tanh);
  MultiStreamNet both({{3, 8, 8}, {1, 8, 8}, 5}, arch, 2, vn::nn::OutputActivation::tanh);
  EXPECT_EQ(both.parameters().size() - rgb_only.parameters().size(), 6u + 1);  // a stream and its FC4 block
  vn::Rng rng(13);
  vn::nn::init_default(rgb_only.parameters(), rng);
  Inputs in{random_matrix(8 * 8 * 3, 2, rng, 0, 1), Matrix(), random_matrix(5, 2, rng)};
  expect_gradients_match(rgb_only, in, rng);
}

TEST(MultiStreamNet, TheActionGradientAloneLeavesParameterGradientsAlone) {
  vn::Rng rng(14);
  MultiStreamNet net({{3, 8, 8}, {1, 8, 8}, 5}, small_architecture(), 1, vn::nn::OutputActivation::none);
  vn::nn::init_default(net.parameters(), rng);
  Inputs in{random_matrix(8 * 8 * 3, 4, rng, 0, 1), random_matrix(8 * 8, 4, rng, 0, 1), random_matrix(5, 4, rng)};
  const Matrix c = random_matrix(1, 4, rng);
  net.forward(in.views());
  net.backward(vn::nn::view(c), true, true);
  const Matrix full = net.feature_grad();
  for (vn::nn::Parameter* p : net.parameters()) p->grad.setConstant(123.0f);
  net.forward(in.views());
  net.backward(vn::nn::view(c), false, true);
  EXPECT_EQ(Matrix(net.feature_grad()), full);
  for (vn::nn::Parameter* p : net.parameters()) EXPECT_TRUE((p->grad.array() == 123.0f).all());
}

TEST(MultiStreamNet, ConvLayersThatDoNotFitTheImageAreAnErrorNamingTheLayer) {
  vn::nn::Architecture arch = small_architecture();
  arch.conv = {{8, 3, 2, 0}, {8, 3, 2, 0}, {8, 3, 1, 0}};  // 8 → 3 → 1 → nothing
  const std::string message = vn::test::error_of([&] {
    MultiStreamNet({{3, 8, 8}, {0, 0, 0}, 2}, arch, 1, vn::nn::OutputActivation::none);
  });
  EXPECT_NE(message.find("conv layer 3 of the rgb stream: a kernel of 3 does not fit its 1×1 input"), std::string::npos)
      << message;
}

}  // namespace
