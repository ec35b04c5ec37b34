// What an environment shows and accepts: specs declared once, and the observations,
// actions and signals that flow through every step.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vn {

// Row-major height × width × channels; absent when width or height is 0.
struct ImageSpec {
  int width = 0;
  int height = 0;
  int channels = 0;

  bool present() const { return width > 0 && height > 0 && channels > 0; }
  std::size_t size() const { return present() ? std::size_t(width) * height * channels : 0; }
  friend bool operator==(const ImageSpec&, const ImageSpec&) = default;
};

template <class Pixel>
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<Pixel> data;  // row-major, channels interleaved

  bool present() const { return !data.empty(); }
  void resize(const ImageSpec& spec) {
    width = spec.width;
    height = spec.height;
    channels = spec.channels;
    data.resize(spec.size());
  }
};

using RgbImage = Image<std::uint8_t>;  // 0..255 per channel

// An RGB byte as the networks see it, in [0, 1] (a Batch's rgb, a policy's input): one
// expression, so that a sampled batch and a policy's own observation agree to the bit.
inline float rgb_unit(std::uint8_t byte) { return static_cast<float>(byte) * (1.0f / 255.0f); }
using DepthImage = Image<float>;       // metres from the camera per pixel (the paper's DMI)

// Eq. (5)-(6): the state is the camera's images plus a vector of named features.
struct ObservationSpec {
  ImageSpec rgb;                           // 3 channels, or absent
  ImageSpec depth;                         // 1 channel, or absent
  float depth_max = 0;                     // metres: depth values lie in [0, depth_max]
  std::vector<std::string> feature_names;  // one per entry of Observation::features

  int features() const { return static_cast<int>(feature_names.size()); }
};

struct Observation {
  RgbImage rgb;
  DepthImage depth;
  Eigen::VectorXf features;

  // Sized for `spec`, so environments write into preallocated storage.
  void resize(const ObservationSpec& spec) {
    rgb.resize(spec.rgb);
    depth.resize(spec.depth);
    features.resize(spec.features());
  }
};

// Eq. (7): an action is a vector within [low, high], one named entry per control.
struct ActionSpec {
  Eigen::VectorXf low;
  Eigen::VectorXf high;
  std::vector<std::string> names;

  int size() const { return static_cast<int>(names.size()); }
};

// The seam between environments and reward terms: named values in the fixed order of
// Environment::signal_names(), e.g. collided, min_depth, remaining_distance.
using Signals = std::vector<double>;

}  // namespace vn
