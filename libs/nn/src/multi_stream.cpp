#include "vn/nn/multi_stream.hpp"

#include <string>
#include <vn/error.hpp>

#include "vn/nn/activations.hpp"
#include "vn/nn/flatten.hpp"
#include "vn/nn/linear.hpp"

namespace vn::nn {
namespace {

void add_fc(Sequential& s, const std::vector<int>& sizes) {
  for (int size : sizes) {
    s.add(std::make_unique<Linear>(s.output_shape().size(), size));
    s.add(std::make_unique<ReLU>(s.output_shape()));
  }
}

Sequential image_stream(const char* name, Shape image, const Architecture& arch) {
  Sequential s(image);
  for (std::size_t i = 0; i < arch.conv.size(); ++i) {
    try {
      s.add(std::make_unique<Conv2d>(s.output_shape(), arch.conv[i], ConvOutput::relu));
    } catch (const Error& e) {
      throw Error(std::string("conv layer ") + std::to_string(i + 1) + " of the " + name + " stream: " + e.what());
    }
  }
  s.add(std::make_unique<Flatten>(s.output_shape()));
  add_fc(s, arch.image_fc);
  return s;
}

}  // namespace

MultiStreamNet::MultiStreamNet(const NetworkInputs& inputs, const Architecture& arch, int outputs,
                               OutputActivation activation)
    : outputs_(outputs) {
  if (inputs.rgb.channels > 0) branches_.push_back({Stream::rgb, image_stream("rgb", inputs.rgb, arch), true});
  if (inputs.depth.channels > 0) branches_.push_back({Stream::depth, image_stream("depth", inputs.depth, arch), true});
  if (inputs.features > 0) {
    Sequential s(Shape{inputs.features, 1, 1});
    add_fc(s, arch.feature_fc);
    branches_.push_back({Stream::features, std::move(s), !arch.feature_fc.empty()});
  }
  if (branches_.empty()) throw Error("a network needs an input: the observation has no images and no features");

  std::vector<int> fused_sizes;
  for (const Branch& b : branches_) fused_sizes.push_back(b.layers.output_shape().size());
  fusion_.emplace(fused_sizes, arch.hidden.empty() ? outputs : arch.hidden.front());
  head_.emplace(Shape{fusion_->outputs(), 1, 1});
  if (!arch.hidden.empty()) {
    head_->add(std::make_unique<ReLU>(head_->output_shape()));
    add_fc(*head_, std::vector<int>(arch.hidden.begin() + 1, arch.hidden.end()));
    head_->add(std::make_unique<Linear>(head_->output_shape().size(), outputs));
  }
  if (activation == OutputActivation::tanh) head_->add(std::make_unique<Tanh>(head_->output_shape(), arch.tanh_penalty));

  for (Branch& b : branches_) {
    for (Parameter* p : b.layers.parameters()) parameters_.push_back(p);
  }
  for (Parameter* p : fusion_->parameters()) parameters_.push_back(p);
  for (Parameter* p : head_->parameters()) parameters_.push_back(p);
  fused_ = std::vector<View>(branches_.size(), View(nullptr, 0, 0));
  wanted_.assign(branches_.size(), false);
}

View MultiStreamNet::forward(const Input& input) {
  for (std::size_t i = 0; i < branches_.size(); ++i) {
    const Branch& b = branches_[i];
    const View& x = b.stream == Stream::rgb ? input.rgb : b.stream == Stream::depth ? input.depth : input.features;
    rebind(fused_[i], branches_[i].layers.forward(x));
  }
  return head_->forward(fusion_->forward(fused_));
}

void MultiStreamNet::backward(View doutputs, bool param_grads, bool feature_grad) {
  const View dfused = head_->backward(doutputs, param_grads, true);
  for (std::size_t i = 0; i < branches_.size(); ++i) {
    const bool features = branches_[i].stream == Stream::features;
    wanted_[i] = (param_grads && branches_[i].learns) || (features && feature_grad);
  }
  fusion_->backward(dfused, param_grads, wanted_);
  rebind(feature_grad_, View(nullptr, 0, 0));
  for (std::size_t i = 0; i < branches_.size(); ++i) {
    if (!wanted_[i]) continue;
    const bool features = branches_[i].stream == Stream::features;
    const View d = branches_[i].layers.backward(fusion_->input_grad(i), param_grads, features && feature_grad);
    if (features && feature_grad) rebind(feature_grad_, d);
  }
}

}  // namespace vn::nn
