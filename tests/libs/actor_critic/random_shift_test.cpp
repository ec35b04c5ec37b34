// image_shift: every shifted image is its original moved by one (dx, dy) within ±pad with
// the edges repeated, the RGB and depth of a sample by the same one, and every shift drawn.
#include <vn/actor_critic/random_shift.hpp>

#include <gtest/gtest.h>

#include <set>

namespace {

// The image moved by (dx, dy), edges repeated, computed on its own.
Eigen::VectorXf moved(const Eigen::VectorXf& image, int w, int h, int c, int dx, int dy) {
  Eigen::VectorXf out(image.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k)
        out[(y * w + x) * c + k] = image[(std::clamp(y + dy, 0, h - 1) * w + std::clamp(x + dx, 0, w - 1)) * c + k];
  return out;
}

TEST(RandomShift, MovesRgbAndDepthOfASampleTogetherByUpToPad) {
  const int w = 6, h = 5, pad = 2, n = 200;
  const vn::ImageSpec rgb{w, h, 3}, depth{w, h, 1};
  Eigen::MatrixXf images = Eigen::MatrixXf::Random(w * h * 3, n), ranges = Eigen::MatrixXf::Random(w * h, n);
  const Eigen::MatrixXf rgb0 = images, depth0 = ranges;
  vn::actor_critic::RandomShift shift(pad, rgb, depth);
  ASSERT_TRUE(shift.active());
  vn::Rng rng(3);
  shift.apply(images, ranges, rng);
  std::set<std::pair<int, int>> seen;
  for (int j = 0; j < n; ++j) {
    bool found = false;
    for (int dx = -pad; dx <= pad && !found; ++dx)
      for (int dy = -pad; dy <= pad && !found; ++dy)
        if (images.col(j) == moved(rgb0.col(j), w, h, 3, dx, dy)) {
          EXPECT_EQ(ranges.col(j), moved(depth0.col(j), w, h, 1, dx, dy)) << "sample " << j;
          seen.insert({dx, dy});
          found = true;
        }
    EXPECT_TRUE(found) << "sample " << j << " is no shift of its image within ±" << pad;
  }
  EXPECT_EQ(seen.size(), 25u);  // every (dx, dy) in [−2, 2]² drawn in 200 samples
}

TEST(RandomShift, PadZeroLeavesImagesAlone) {
  vn::actor_critic::RandomShift shift(0, {4, 4, 3}, {});
  EXPECT_FALSE(shift.active());
}

}  // namespace
