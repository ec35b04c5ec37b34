// vn::nn::MultiStreamNet: the network of the paper's Figure 5. An RGB conv stream, a depth
// (DMI) conv stream and a feature stream, each optional, meet in FC4 (a ConcatLinear) and
// continue through fully connected layers to the outputs. Without images it is a plain
// MLP on the features; without depth, the same network without the DMI stream.
#pragma once

#include <optional>
#include <vector>

#include "concat_linear.hpp"
#include "conv2d.hpp"
#include "sequential.hpp"

namespace vn::nn {

// The architecture as data (an agent's YAML params).
struct Architecture {
  std::vector<ConvSpec> conv;   // each image stream's conv layers, each followed by ReLU
  std::vector<int> image_fc;    // sizes of each image stream's FC layers after the flatten
  std::vector<int> feature_fc;  // sizes of the feature stream's FC layers; none: features go to FC4 as they are
  std::vector<int> hidden;      // FC4 and the layers after it; then the output layer
  float tanh_penalty = 0;       // a tanh output's input_penalty (see Tanh)
};

// Per-sample inputs: images absent when their channels are 0; features may be 0 too.
struct NetworkInputs {
  Shape rgb{0, 0, 0};
  Shape depth{0, 0, 0};
  int features = 0;
};

enum class OutputActivation { none, tanh };

class MultiStreamNet {
 public:
  // Throws vn::Error (naming the stream and layer) when the conv layers do not fit the images.
  MultiStreamNet(const NetworkInputs& inputs, const Architecture& arch, int outputs, OutputActivation activation);
  // parameters() points into the layers: a network stays where it was built.
  MultiStreamNet(const MultiStreamNet&) = delete;
  MultiStreamNet& operator=(const MultiStreamNet&) = delete;

  // One view per present input, one column per sample; absent inputs are ignored.
  struct Input {
    View rgb{nullptr, 0, 0};
    View depth{nullptr, 0, 0};
    View features{nullptr, 0, 0};
  };

  View forward(const Input& input);

  // From dL/d(outputs) of the last forward: every parameter's grad when `param_grads`, and
  // dL/d(features), read with feature_grad(), when `feature_grad` (the critic's dQ/da).
  // Streams nothing is wanted from are not visited.
  void backward(View doutputs, bool param_grads, bool feature_grad);
  View feature_grad() const { return feature_grad_; }

  const std::vector<Parameter*>& parameters() const { return parameters_; }
  int outputs() const { return outputs_; }

 private:
  enum class Stream { rgb, depth, features };
  struct Branch {
    Stream stream;
    Sequential layers;
    bool learns;
  };

  int outputs_;
  std::vector<Branch> branches_;  // present streams in the order rgb, depth, features
  std::optional<ConcatLinear> fusion_;
  std::optional<Sequential> head_;
  std::vector<Parameter*> parameters_;
  std::vector<View> fused_;
  std::vector<bool> wanted_;
  View feature_grad_{nullptr, 0, 0};
};

}  // namespace vn::nn
