// vn::nn::Flatten: an image activation (height × width × channels) as a plain vector,
// where a conv stream meets fully connected layers. Activations are already stored one
// sample per column in HWC order, so flattening renames the shape and copies nothing.
#pragma once

#include "layer.hpp"

namespace vn::nn {

class Flatten final : public Layer {
 public:
  explicit Flatten(Shape input) : size_(input.size()) {}
  Shape output_shape() const override { return {size_, 1, 1}; }
  View forward(View x) override { return x; }
  View backward(View dy, bool, bool input_grad) override { return input_grad ? dy : none(); }

 private:
  int size_;
};

}  // namespace vn::nn
