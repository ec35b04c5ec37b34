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

// With an input_penalty λ > 0, Tanh also adds λ·N⁻¹·Σₙ‖xₙ‖² (N: the batch's columns) to the
// loss, through its backward pass: it keeps the inputs out of tanh's flat ends, where
// tanh′ ≈ 0 and whatever feeds the layer stops learning. The gradient 2λx/N does not pass
// through tanh′, so it pulls back inputs that are already deep in a flat end.
class Tanh final : public Layer {
 public:
  explicit Tanh(Shape shape, float input_penalty = 0) : shape_(shape), input_penalty_(input_penalty) {}
  Shape output_shape() const override { return shape_; }
  View forward(View x) override;
  View backward(View dy, bool param_grads, bool input_grad) override;

 private:
  Shape shape_;
  float input_penalty_;
  Buffer x_, y_, dx_;
};

}  // namespace vn::nn
