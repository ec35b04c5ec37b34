#include "vn/nn/activations.hpp"

namespace vn::nn {

View ReLU::forward(View x) {
  y_.resize(x.rows(), x.cols()) = x.cwiseMax(0.0f);
  return y_.view();
}

// The derivative is taken as 0 at 0, as PyTorch does.
View ReLU::backward(View dy, bool, bool input_grad) {
  if (!input_grad) return none();
  const View y = y_.view();
  dx_.resize(dy.rows(), dy.cols()) = (y.array() > 0.0f).select(dy, 0.0f);
  return dx_.view();
}

View Tanh::forward(View x) {
  if (input_penalty_ > 0) x_.resize(x.rows(), x.cols()) = x;
  y_.resize(x.rows(), x.cols()) = x.array().tanh();
  return y_.view();
}

View Tanh::backward(View dy, bool, bool input_grad) {
  if (!input_grad) return none();
  const View y = y_.view();
  dx_.resize(dy.rows(), dy.cols()) = dy.array() * (1.0f - y.array().square());  // tanh' = 1 − tanh²
  if (input_penalty_ > 0) dx_.map() += (2 * input_penalty_ / static_cast<float>(dy.cols())) * x_.view();
  return dx_.view();
}

}  // namespace vn::nn
