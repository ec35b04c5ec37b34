#include "vn/nn/conv2d.hpp"

#include <algorithm>
#include <string>
#include <vn/error.hpp>

#include "tiled_product.hpp"
#include "vn/nn/parallel.hpp"

namespace vn::nn {
namespace {

// Samples per chunk are chosen so one chunk's patch matrix takes about this much: well
// inside a core's L2, where the product reads it back.
constexpr Eigen::Index kChunkBytes = 384 * 1024;

// Runs are kernel·channels floats, often 8 to 24: moved 8 at a time by fixed-size moves
// the compiler inlines, since a call to memmove, or a loop of unknown length, per run
// costs more than the run.
using Eight = Eigen::Matrix<float, 8, 1>;

void copy(const float* from, int count, float* to) {
  int i = 0;
  for (; i + 8 <= count; i += 8) Eigen::Map<Eight>(to + i) = Eigen::Map<const Eight>(from + i);
  for (; i < count; ++i) to[i] = from[i];
}

void add(const float* from, int count, float* to) {
  int i = 0;
  for (; i + 8 <= count; i += 8) Eigen::Map<Eight>(to + i) += Eigen::Map<const Eight>(from + i);
  for (; i < count; ++i) to[i] += from[i];
}

int out_extent(int in, const ConvSpec& s) { return (in + 2 * s.padding - s.kernel) / s.stride + 1; }

}  // namespace

Conv2d::Conv2d(Shape input, ConvSpec spec, ConvOutput output)
    : input_(input),
      spec_(spec),
      activation_(output),
      patch_(spec.kernel * spec.kernel * input.channels),
      positions_(0),
      weight_(spec.out_channels, patch_, patch_),
      bias_(spec.out_channels, 1, patch_) {
  if (spec.out_channels < 1 || spec.kernel < 1 || spec.stride < 1 || spec.padding < 0) {
    throw Error("a conv layer needs out_channels, kernel and stride of at least 1 and a padding of at least 0");
  }
  const int padded_h = input.height + 2 * spec.padding, padded_w = input.width + 2 * spec.padding;
  if (spec.kernel > padded_h || spec.kernel > padded_w) {
    throw Error("a kernel of " + std::to_string(spec.kernel) + " does not fit its " + std::to_string(input.height) +
                "×" + std::to_string(input.width) + " input (padding " + std::to_string(spec.padding) +
                "); use a smaller kernel or stride, or fewer conv layers");
  }
  output_ = {spec.out_channels, out_extent(input.height, spec), out_extent(input.width, spec)};
  positions_ = output_.height * output_.width;
  in_place_ = spec.padding == 0 && detail::tiled_product_runs(spec.out_channels);
  for (int ky = 0; ky < spec.kernel; ++ky) {
    for (int kx = 0; kx < spec.kernel; ++kx) {
      for (int c = 0; c < input.channels; ++c) offsets_.push_back((ky * input.width + kx) * input.channels + c);
    }
  }
}

// starts_ for `samples` samples (a prefix of the table for more): grown outside parallel_for.
const int* Conv2d::patch_starts(Eigen::Index samples) {
  const auto wanted = static_cast<std::size_t>(samples * positions_);
  for (std::size_t j = starts_.size(); j < wanted; ++j) {
    const int sample = static_cast<int>(j) / positions_, p = static_cast<int>(j) % positions_;
    const int oy = p / output_.width, ox = p % output_.width;
    starts_.push_back(sample * input_.size() + (oy * spec_.stride * input_.width + ox * spec_.stride) * input_.channels);
  }
  return starts_.data();
}

// Column p of a sample's patch matrix is the patch under output pixel p, in (ky, kx, c)
// order: a kernel row of a patch is kernel·channels floats that lie together in HWC.
void Conv2d::im2col(const float* image, float* columns) const {
  const int k = spec_.kernel, s = spec_.stride, pad = spec_.padding, c = input_.channels;
  const int run = k * c;
  for (int oy = 0; oy < output_.height; ++oy) {
    for (int ox = 0; ox < output_.width; ++ox) {
      const int x0 = ox * s - pad;
      for (int ky = 0; ky < k; ++ky, columns += run) {
        const int iy = oy * s - pad + ky;
        if (iy < 0 || iy >= input_.height) {
          std::fill_n(columns, run, 0.0f);
          continue;
        }
        const float* row = image + iy * input_.width * c;
        if (x0 >= 0 && x0 + k <= input_.width) {
          copy(row + x0 * c, run, columns);
          continue;
        }
        for (int kx = 0; kx < k; ++kx) {
          const int ix = x0 + kx;
          if (ix < 0 || ix >= input_.width)
            std::fill_n(columns + kx * c, c, 0.0f);
          else
            copy(row + ix * c, c, columns + kx * c);
        }
      }
    }
  }
}

// The adjoint of im2col: every patch entry's gradient added back onto its pixel.
void Conv2d::col2im(const float* columns, float* image) const {
  const int k = spec_.kernel, s = spec_.stride, pad = spec_.padding, c = input_.channels;
  const int run = k * c;
  for (int oy = 0; oy < output_.height; ++oy) {
    for (int ox = 0; ox < output_.width; ++ox) {
      const int x0 = ox * s - pad;
      for (int ky = 0; ky < k; ++ky, columns += run) {
        const int iy = oy * s - pad + ky;
        if (iy < 0 || iy >= input_.height) continue;
        float* row = image + iy * input_.width * c;
        if (x0 >= 0 && x0 + k <= input_.width) {
          add(columns, run, row + x0 * c);
          continue;
        }
        for (int kx = 0; kx < k; ++kx) {
          const int ix = x0 + kx;
          if (ix >= 0 && ix < input_.width) add(columns + kx * c, c, row + ix * c);
        }
      }
    }
  }
}

int Conv2d::chunk(Eigen::Index samples) const {
  const Eigen::Index per_sample = Eigen::Index(patch_) * positions_ * Eigen::Index(sizeof(float));
  const Eigen::Index fits = std::max<Eigen::Index>(1, kChunkBytes / per_sample);
  const Eigen::Index spread = (samples + threads() - 1) / threads();  // every thread gets work
  return static_cast<int>(std::clamp<Eigen::Index>(fits, 1, std::max<Eigen::Index>(spread, 1)));
}

void Conv2d::size_per_thread() {
  const auto team = static_cast<std::size_t>(threads());
  if (columns_.size() < team) {
    columns_.resize(team);
    dcolumns_.resize(team);
    masked_.resize(team);
  }
  while (weight_grads_.size() < team) {
    weight_grads_.emplace_back(weight_.value.rows(), weight_.value.cols());
    bias_grads_.emplace_back(bias_.value.rows(), 1);
  }
}

View Conv2d::forward(View x) {
  rebind(x_, x);
  size_per_thread();
  const Eigen::Index n = x.cols(), in_size = input_.size(), out_size = output_.size();
  MutableView y = y_.resize(out_size, n);
  const int per_chunk = chunk(n);
  const int chunks = static_cast<int>((n + per_chunk - 1) / per_chunk);
  const int* starts = in_place_ ? patch_starts(per_chunk) : nullptr;
  parallel_for(chunks, [&](int task, int thread) {
    const Eigen::Index first = Eigen::Index(task) * per_chunk, count = std::min<Eigen::Index>(per_chunk, n - first);
    // The chunk's outputs, out_channels × pixels: exactly its HWC columns of y.
    MutableView out(y.data() + first * out_size, spec_.out_channels, positions_ * count);
    const detail::Epilogue bias_relu{.bias = bias_.value.data(), .relu = activation_ == ConvOutput::relu};
    if (in_place_) {  // y = relu(b + W·patches), the patches read in the image
      detail::product({.rows = spec_.out_channels, .cols = static_cast<int>(out.cols()), .depth = patch_,
                       .a = weight_.value.data(), .lda = spec_.out_channels,
                       .b = x.data() + first * in_size, .column = starts, .row = offsets_.data(),
                       .c = out.data(), .ldc = spec_.out_channels},
                      bias_relu);
      return;
    }
    MutableView columns = columns_[thread].resize(patch_, positions_ * count);
    for (Eigen::Index j = 0; j < count; ++j) {
      im2col(x.data() + (first + j) * in_size, columns.data() + j * positions_ * patch_);
    }
    detail::product({.rows = spec_.out_channels, .cols = static_cast<int>(out.cols()), .depth = patch_,
                     .a = weight_.value.data(), .lda = spec_.out_channels,
                     .b = columns.data(), .b_col = patch_, .b_row = 1,
                     .c = out.data(), .ldc = spec_.out_channels},
                    bias_relu);  // y = relu(b + W·patches)
  });
  return y_.view();
}

View Conv2d::backward(View dy, bool param_grads, bool input_grad) {
  size_per_thread();
  const Eigen::Index n = dy.cols(), in_size = input_.size(), out_size = output_.size();
  MutableView dx = input_grad ? dx_.resize(in_size, n) : dx_.map();
  if (param_grads) {
    for (int t = 0; t < threads(); ++t) {
      weight_grads_[t].setZero();
      bias_grads_[t].setZero();
    }
  }
  // Wᵀ stored column-major: dL/dpatches' product reads its A one column at a time.
  if (input_grad) weight_t_.resize(patch_, spec_.out_channels) = weight_.value.transpose();
  const float* weight_t = weight_t_.view().data();
  const int per_chunk = chunk(n);
  const int chunks = static_cast<int>((n + per_chunk - 1) / per_chunk);
  const int* starts = in_place_ && param_grads ? patch_starts(per_chunk) : nullptr;
  parallel_for(chunks, [&](int task, int thread) {
    const Eigen::Index first = Eigen::Index(task) * per_chunk, count = std::min<Eigen::Index>(per_chunk, n - first);
    View dout(dy.data() + first * out_size, spec_.out_channels, positions_ * count);
    if (activation_ == ConvOutput::relu) {  // through ReLU: 0 where the output is 0, as PyTorch takes it at the kink
      const View out(y_.view().data() + first * out_size, spec_.out_channels, positions_ * count);
      MutableView masked = masked_[thread].resize(spec_.out_channels, positions_ * count);
      masked = (out.array() > 0.0f).select(dout, 0.0f);
      rebind(dout, View(masked.data(), masked.rows(), masked.cols()));
    }
    if (param_grads && in_place_) {  // dL/dW += dy·patchesᵀ, the patches read in the image
      detail::product({.rows = spec_.out_channels, .cols = patch_, .depth = static_cast<int>(dout.cols()),
                       .a = dout.data(), .lda = spec_.out_channels,
                       .b = x_.data() + first * in_size, .column = offsets_.data(), .row = starts,
                       .c = weight_grads_[thread].data(), .ldc = spec_.out_channels},
                      {.accumulate = true});
      bias_grads_[thread] += dout.rowwise().sum();
    } else if (param_grads) {
      // The patches are built again, in cache: keeping the forward's for the whole batch
      // (11 MB for the paper's first RGB layer at a batch of 64) was measured slower, as
      // they go out to memory and come back.
      MutableView columns = columns_[thread].resize(patch_, positions_ * count);
      for (Eigen::Index j = 0; j < count; ++j) {
        im2col(x_.data() + (first + j) * in_size, columns.data() + j * positions_ * patch_);
      }
      detail::product({.rows = spec_.out_channels, .cols = patch_, .depth = static_cast<int>(dout.cols()),
                       .a = dout.data(), .lda = spec_.out_channels,
                       .b = columns.data(), .b_col = 1, .b_row = patch_,
                       .c = weight_grads_[thread].data(), .ldc = spec_.out_channels},
                      {.accumulate = true});  // dL/dW += dy·patchesᵀ
      bias_grads_[thread] += dout.rowwise().sum();
    }
    if (input_grad) {
      MutableView dcolumns = dcolumns_[thread].resize(patch_, positions_ * count);
      detail::product({.rows = patch_, .cols = static_cast<int>(dout.cols()), .depth = spec_.out_channels,
                       .a = weight_t, .lda = patch_,
                       .b = dout.data(), .b_col = spec_.out_channels, .b_row = 1,
                       .c = dcolumns.data(), .ldc = patch_},
                      {});  // dL/dpatches = Wᵀ·dy
      dx.middleCols(first, count).setZero();
      for (Eigen::Index j = 0; j < count; ++j) {
        col2im(dcolumns.data() + j * positions_ * patch_, dx.data() + (first + j) * in_size);
      }
    }
  });
  if (param_grads) {
    weight_.grad = weight_grads_[0];
    bias_.grad = bias_grads_[0];
    for (int t = 1; t < threads(); ++t) {
      weight_.grad += weight_grads_[t];
      bias_.grad += bias_grads_[t];
    }
  }
  return input_grad ? dx_.view() : none();
}

}  // namespace vn::nn
