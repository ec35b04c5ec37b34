// vn::nn::ConcatLinear: a fully connected layer over the concatenation of several inputs,
// the layer where Figure 5's streams meet (FC4). It computes Σᵢ Wᵢ·xᵢ + b, which equals a
// Linear on [x₁; x₂; ...] with W = [W₁ W₂ ...], without building the concatenation.
#pragma once

#include <span>
#include <vector>

#include "layer.hpp"

namespace vn::nn {

class ConcatLinear {
 public:
  ConcatLinear(std::vector<int> inputs, int outputs);

  int outputs() const { return outputs_; }

  // One view per input, all with the same batch size; kept for backward as Layer::forward.
  View forward(std::span<const View> xs);

  // From dL/dy of the last forward: parameter grads when `param_grads`; dL/dxᵢ, read with
  // input_grad(i), for every i with input_grads[i].
  void backward(View dy, bool param_grads, const std::vector<bool>& input_grads);
  View input_grad(std::size_t i) const { return dxs_[i].view(); }

  std::vector<Parameter*> parameters();

 private:
  std::vector<int> inputs_;
  int outputs_;
  std::vector<Parameter> weights_;
  Parameter bias_;
  std::vector<View> xs_;
  Buffer y_, weight_t_;  // weight_t_: a block's Wᵀ, for its input gradient
  std::vector<Buffer> dxs_;
};

}  // namespace vn::nn
