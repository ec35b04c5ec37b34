#include "experiment/frame_stack.hpp"

#include <algorithm>

namespace vn::host {
namespace {

ImageSpec stacked(ImageSpec image, int frames) {
  if (image.present()) image.channels *= frames;
  return image;
}

}  // namespace

ObservationSpec stacked_spec(const ObservationSpec& env, int frames) {
  ObservationSpec spec = env;
  spec.rgb = stacked(env.rgb, frames);
  spec.depth = stacked(env.depth, frames);
  return spec;
}

FrameStack::FrameStack(const ObservationSpec& env, int frames)
    : frames_(frames),
      spec_(stacked_spec(env, frames)),
      rgb_(env.rgb.present() ? frames : 0, std::vector<std::uint8_t>(env.rgb.size())),
      depth_(env.depth.present() ? frames : 0, std::vector<float>(env.depth.size())) {}

template <class Pixel>
void FrameStack::compose(std::vector<std::vector<Pixel>>& ring, const Image<Pixel>& frame, Image<Pixel>& out) {
  if (ring.empty()) return;
  if (filled_) {
    std::copy(frame.data.begin(), frame.data.end(), ring[newest_].begin());
  } else {
    for (auto& slot : ring) std::copy(frame.data.begin(), frame.data.end(), slot.begin());
  }
  const std::size_t k = ring.size(), c = static_cast<std::size_t>(frame.channels);
  const std::size_t pixels = frame.data.size() / c;
  for (std::size_t f = 0; f < k; ++f) {
    const std::vector<Pixel>& slot = ring[(newest_ + 1 + f) % k];  // oldest first
    for (std::size_t p = 0; p < pixels; ++p) {
      std::copy_n(slot.begin() + static_cast<std::ptrdiff_t>(p * c), c,
                  out.data.begin() + static_cast<std::ptrdiff_t>((p * k + f) * c));
    }
  }
}

void FrameStack::push(const Observation& frame, Observation& out) {
  newest_ = filled_ ? (newest_ + 1) % static_cast<std::size_t>(frames_) : static_cast<std::size_t>(frames_ - 1);
  compose(rgb_, frame.rgb, out.rgb);
  compose(depth_, frame.depth, out.depth);
  out.features = frame.features;
  filled_ = true;
}

}  // namespace vn::host
