// The random shift of DrQ (Kostrikov, Yarats & Fergus 2021): each sampled image moves by
// up to ±pad pixels in x and y, its edge pixels repeated into the gap, as if padded by
// replication and cropped back. A critic on a few thousand images otherwise fits its
// targets through the pixels of each one and learns little of how Q changes with the
// action. The RGB and depth of one observation move together (one camera); s and s′ of a
// transition move independently, as DrQ's.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vn/rng.hpp>
#include <vn/spaces.hpp>

namespace vn::actor_critic {

class RandomShift {
 public:
  RandomShift(int pad, const ImageSpec& rgb, const ImageSpec& depth) : pad_(pad), rgb_(rgb), depth_(depth) {}

  bool active() const { return pad_ > 0 && (rgb_.present() || depth_.present()); }

  // Shifts column j of `rgb` and of `depth` (either may be empty) by one draw per column.
  void apply(Eigen::MatrixXf& rgb, Eigen::MatrixXf& depth, Rng& rng) {
    const Eigen::Index n = std::max(rgb.cols(), depth.cols());
    for (Eigen::Index j = 0; j < n; ++j) {
      const int dx = static_cast<int>(rng.below(2 * pad_ + 1)) - pad_;
      const int dy = static_cast<int>(rng.below(2 * pad_ + 1)) - pad_;
      if (rgb.size()) shift(rgb.col(j), rgb_, dx, dy, rgb_scratch_);
      if (depth.size()) shift(depth.col(j), depth_, dx, dy, depth_scratch_);
    }
  }

 private:
  // Row-major height × width × channels, as the buffers store it.
  // `scratch` keeps one image of this spec: it allocates only the first time.
  static void shift(Eigen::Ref<Eigen::VectorXf> image, const ImageSpec& spec, int dx, int dy,
                    Eigen::VectorXf& scratch) {
    if (dx == 0 && dy == 0) return;
    scratch = image;
    const int w = spec.width, h = spec.height, c = spec.channels;
    for (int y = 0; y < h; ++y) {
      const int from_y = std::clamp(y + dy, 0, h - 1);
      for (int x = 0; x < w; ++x) {
        const int from_x = std::clamp(x + dx, 0, w - 1);
        for (int k = 0; k < c; ++k) image[(y * w + x) * c + k] = scratch[(from_y * w + from_x) * c + k];
      }
    }
  }

  int pad_;
  ImageSpec rgb_, depth_;
  Eigen::VectorXf rgb_scratch_, depth_scratch_;
};

}  // namespace vn::actor_critic
