// vn::nn::Conv2d: a 2-D convolution (kernel, stride, zero padding) over HWC images, as
// GEMMs: each sample's patches are laid out as columns (im2col) and multiplied by the
// weights, a few samples at a time so the patch matrix stays in cache, with the batch's
// chunks spread over the threads. A ReLU after it is best fused in (ConvOutput::relu): it
// runs on each chunk's outputs while they are still in cache, and its mask on each chunk of
// the gradient, where a ReLU layer would read and write the whole batch once more.
#pragma once

#include <vector>

#include "layer.hpp"

namespace vn::nn {

struct ConvSpec {
  int out_channels;
  int kernel;  // square
  int stride;
  int padding = 0;  // zeros on every side
};

enum class ConvOutput { linear, relu };

class Conv2d final : public Layer {
 public:
  // Throws vn::Error when the kernel does not fit the (padded) input.
  Conv2d(Shape input, ConvSpec spec, ConvOutput output = ConvOutput::linear);

  Shape output_shape() const override { return output_; }
  View forward(View x) override;
  View backward(View dy, bool param_grads, bool input_grad) override;
  std::vector<Parameter*> parameters() override { return {&weight_, &bias_}; }

  Parameter& weight() { return weight_; }  // out_channels × (kernel·kernel·in_channels), (ky, kx, c) order
  Parameter& bias() { return bias_; }

 private:
  void im2col(const float* image, float* columns) const;
  void col2im(const float* columns, float* image) const;
  int chunk(Eigen::Index samples) const;
  const int* patch_starts(Eigen::Index samples);
  void size_per_thread();

  Shape input_, output_;
  ConvSpec spec_;
  ConvOutput activation_;
  int patch_;      // rows of the patch matrix: kernel·kernel·in_channels
  int positions_;  // output pixels per sample
  Parameter weight_, bias_;
  View x_{nullptr, 0, 0};
  Buffer y_, dx_, weight_t_;
  // Without padding every patch lies inside its image, and where the tiled product runs
  // (tiled_product.hpp) it reads the patches straight from the image instead of a patch
  // matrix: entry r of patch p of sample s is at s·input size + starts_[p] + offsets_[r].
  bool in_place_;
  std::vector<int> offsets_;  // patch_ entries, in the patch matrix's (ky, kx, c) order
  std::vector<int> starts_;   // per sample and output pixel, grown to the largest chunk
  std::vector<Buffer> columns_, dcolumns_, masked_;  // per thread
  std::vector<Matrix> weight_grads_, bias_grads_;  // per-thread partial sums
};

}  // namespace vn::nn
