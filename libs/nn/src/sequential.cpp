#include "vn/nn/sequential.hpp"

namespace vn::nn {

void Sequential::add(std::unique_ptr<Layer> layer) {
  const bool below = !layers_.empty() && (parameters_below_.back() || !layers_.back()->parameters().empty());
  parameters_below_.push_back(below);
  layers_.push_back(std::move(layer));
}

View Sequential::forward(View x) {
  View y = x;
  for (auto& layer : layers_) rebind(y, layer->forward(y));
  return y;
}

View Sequential::backward(View dy, bool param_grads, bool input_grad) {
  View d = dy;
  for (std::size_t i = layers_.size(); i-- > 0;) {
    const bool wanted_below = input_grad || (param_grads && parameters_below_[i]);
    rebind(d, layers_[i]->backward(d, param_grads, wanted_below));
    if (!wanted_below) return none();
  }
  return input_grad ? d : none();
}

std::vector<Parameter*> Sequential::parameters() {
  std::vector<Parameter*> all;
  for (auto& layer : layers_) {
    for (Parameter* p : layer->parameters()) all.push_back(p);
  }
  return all;
}

}  // namespace vn::nn
