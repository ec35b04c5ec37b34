// vn::nn::Sequential: layers applied one after another, itself a Layer. Empty, it passes
// its input through.
#pragma once

#include <memory>
#include <vector>

#include "layer.hpp"

namespace vn::nn {

class Sequential final : public Layer {
 public:
  explicit Sequential(Shape input) : input_(input) {}

  // Appends a layer whose input is this sequence's output_shape().
  void add(std::unique_ptr<Layer> layer);

  Shape output_shape() const override { return layers_.empty() ? input_ : layers_.back()->output_shape(); }
  View forward(View x) override;
  // Goes back only as far as a gradient is wanted: below the lowest layer with parameters
  // there is nothing to compute unless `input_grad`.
  View backward(View dy, bool param_grads, bool input_grad) override;
  std::vector<Parameter*> parameters() override;

 private:
  Shape input_;
  std::vector<std::unique_ptr<Layer>> layers_;
  std::vector<bool> parameters_below_;  // [i]: some layer before i learns
};

}  // namespace vn::nn
