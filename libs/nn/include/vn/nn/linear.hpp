// vn::nn::Linear: y = W·x + b, a fully connected layer.
#pragma once

#include "layer.hpp"

namespace vn::nn {

class Linear final : public Layer {
 public:
  Linear(int inputs, int outputs);

  Shape output_shape() const override { return {outputs_, 1, 1}; }
  View forward(View x) override;
  View backward(View dy, bool param_grads, bool input_grad) override;
  std::vector<Parameter*> parameters() override { return {&weight_, &bias_}; }

  Parameter& weight() { return weight_; }
  Parameter& bias() { return bias_; }

 private:
  int inputs_, outputs_;
  Parameter weight_, bias_;
  View x_{nullptr, 0, 0};
  Buffer y_, dx_, weight_t_;
};

}  // namespace vn::nn
