#include "vn/nn/concat_linear.hpp"

#include <numeric>
#include <vn/error.hpp>

#include "tiled_product.hpp"

namespace vn::nn {

ConcatLinear::ConcatLinear(std::vector<int> inputs, int outputs)
    : inputs_(std::move(inputs)),
      outputs_(outputs),
      bias_(outputs, 1, std::accumulate(inputs_.begin(), inputs_.end(), 0)),
      xs_(inputs_.size(), View(nullptr, 0, 0)),
      dxs_(inputs_.size()) {
  // Every block is initialised as part of one layer: its fan-in is the whole concatenation.
  for (int in : inputs_) weights_.emplace_back(outputs, in, bias_.fan_in);
}

View ConcatLinear::forward(std::span<const View> xs) {
  if (xs.size() != inputs_.size())
    throw Error("ConcatLinear: got " + std::to_string(xs.size()) + " inputs for " + std::to_string(inputs_.size()));
  MutableView y = y_.resize(outputs_, xs[0].cols());
  for (std::size_t i = 0; i < xs.size(); ++i) {  // b + W₀·x₀ + W₁·x₁ + …, on Linear's products
    rebind(xs_[i], xs[i]);
    detail::dense_product(y, view(weights_[i].value), xs[i], false,
                          i == 0 ? detail::Epilogue{.bias = bias_.value.data()} : detail::Epilogue{.accumulate = true});
  }
  return y_.view();
}

void ConcatLinear::backward(View dy, bool param_grads, const std::vector<bool>& input_grads) {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    if (param_grads) detail::dense_product(mutable_view(weights_[i].grad), dy, xs_[i], true, {});
    if (input_grads[i]) {
      weight_t_.resize(inputs_[i], outputs_) = weights_[i].value.transpose();
      detail::dense_product(dxs_[i].resize(inputs_[i], dy.cols()), weight_t_.view(), dy, false, {});
    }
  }
  if (param_grads) bias_.grad = dy.rowwise().sum();
}

std::vector<Parameter*> ConcatLinear::parameters() {
  std::vector<Parameter*> all;
  for (Parameter& w : weights_) all.push_back(&w);
  all.push_back(&bias_);
  return all;
}

}  // namespace vn::nn
