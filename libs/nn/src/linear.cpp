#include "vn/nn/linear.hpp"

#include "vn/nn/gemm.hpp"

namespace vn::nn {

Linear::Linear(int inputs, int outputs)
    : inputs_(inputs), outputs_(outputs), weight_(outputs, inputs, inputs), bias_(outputs, 1, inputs) {}

View Linear::forward(View x) {
  rebind(x_, x);
  MutableView y = y_.resize(outputs_, x.cols());
  y.colwise() = bias_.value.col(0);  // then W·x is added: one pass over y, not a zeroing and a bias pass
  gemm(y, weight_.value, x, true);
  return y_.view();
}

View Linear::backward(View dy, bool param_grads, bool input_grad) {
  if (param_grads) {
    gemm(weight_.grad, dy, x_.transpose());  // dL/dW = dy·xᵀ
    bias_.grad = dy.rowwise().sum();
  }
  if (!input_grad) return none();
  gemm(dx_.resize(inputs_, dy.cols()), weight_.value.transpose(), dy);  // dL/dx = Wᵀ·dy
  return dx_.view();
}

}  // namespace vn::nn
