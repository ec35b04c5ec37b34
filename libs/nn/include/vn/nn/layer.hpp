// vn::nn::Layer: one step of a network, with a hand-written forward and backward pass on
// a batch (one column per sample), and the parameters it learns.
#pragma once

#include <vector>

#include "matrix.hpp"

namespace vn::nn {

// A learned tensor and the gradient of the last backward pass with respect to it.
struct Parameter {
  Matrix value;  // weights: outputs × inputs; biases: outputs × 1
  Matrix grad;   // same shape; written, not accumulated, by backward
  int fan_in;    // inputs each output sums over, for initialisation (init.hpp)

  Parameter(Eigen::Index rows, Eigen::Index cols, int fan_in)
      : value(Matrix::Zero(rows, cols)), grad(Matrix::Zero(rows, cols)), fan_in(fan_in) {}
};

class Layer {
 public:
  virtual ~Layer() = default;

  virtual Shape output_shape() const = 0;

  // y = f(x) for a batch x (input size × n). The layer keeps x's address for backward, so
  // x must stay as it is until then. The result lives in the layer until its next forward.
  virtual View forward(View x) = 0;

  // From dL/dy of the last forward: writes dL/dθ into every parameter's grad when
  // `param_grads`, and returns dL/dx when `input_grad` (otherwise an empty view).
  virtual View backward(View dy, bool param_grads, bool input_grad) = 0;

  virtual std::vector<Parameter*> parameters() { return {}; }

 protected:
  static View none() { return View(nullptr, 0, 0); }
};

}  // namespace vn::nn
