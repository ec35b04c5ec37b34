#include "vn/nn/linear.hpp"

#include "tiled_product.hpp"

namespace vn::nn {

Linear::Linear(int inputs, int outputs)
    : inputs_(inputs), outputs_(outputs), weight_(outputs, inputs, inputs), bias_(outputs, 1, inputs) {}

// The three products on the register tile (tiled_product.hpp): a TD3 update of the 256-256
// MLP takes a fifth less than on Eigen's product. A product whose rows are no multiple of
// 32 (an output layer's, the input gradient of a layer fed the features) takes Eigen's.
View Linear::forward(View x) {
  rebind(x_, x);
  MutableView y = y_.resize(outputs_, x.cols());
  detail::dense_product(y, view(weight_.value), x, false, {.bias = bias_.value.data()});  // b + W·x
  return y_.view();
}

View Linear::backward(View dy, bool param_grads, bool input_grad) {
  if (param_grads) {
    detail::dense_product(mutable_view(weight_.grad), dy, x_, true, {});  // dL/dW = dy·xᵀ
    bias_.grad = dy.rowwise().sum();
  }
  if (!input_grad) return none();
  weight_t_.resize(inputs_, outputs_) = weight_.value.transpose();  // Wᵀ column-major, as the tile reads A
  detail::dense_product(dx_.resize(inputs_, dy.cols()), weight_t_.view(), dy, false, {});  // dL/dx = Wᵀ·dy
  return dx_.view();
}

}  // namespace vn::nn
