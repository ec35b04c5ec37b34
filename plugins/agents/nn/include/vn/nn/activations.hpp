// Element-wise activations: ReLU after hidden layers, Tanh at the end of the actor, whose
// outputs are actions in [-1, 1].
#pragma once

#include "layer.hpp"

namespace vn::nn {

class ReLU final : public Layer {
 public:
  explicit ReLU(Shape shape) : shape_(shape) {}
  Shape output_shape() const override { return shape_; }
  View forward(View x) override;
  View backward(View dy, bool param_grads, bool input_grad) override;

 private:
  Shape shape_;
  Buffer y_, dx_;
};

class Tanh final : public Layer {
 public:
  explicit Tanh(Shape shape) : shape_(shape) {}
  Shape output_shape() const override { return shape_; }
  View forward(View x) override;
  View backward(View dy, bool param_grads, bool input_grad) override;

 private:
  Shape shape_;
  Buffer y_, dx_;
};

}  // namespace vn::nn
