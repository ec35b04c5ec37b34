// normalize_features: the running statistics against a direct computation over all the
// columns seen, the scaling and its clip, and a checkpoint round trip.
#include <vn/actor_critic/feature_normalizer.hpp>

#include <gtest/gtest.h>

#include <sstream>

namespace {

using vn::actor_critic::FeatureNormalizer;

TEST(FeatureNormalizer, BatchesAddUpToTheMeanAndStdOfEveryColumnSeen) {
  vn::nn::Matrix a(2, 3), b(2, 2);
  a << 1, 2, 3, 100, 110, 120;
  b << 4, 5, 130, 140;
  FeatureNormalizer n(2);
  n.update(vn::nn::view(a));
  n.update(vn::nn::view(b));
  // Feature 0 saw 1..5: mean 3, population std √2. Feature 1 saw 100..140: mean 120, std 10√2.
  vn::nn::Matrix x(2, 2);
  x << 3, 3 + 1.4142135f, 120, 120 - 2 * 14.142135f;
  vn::nn::Buffer out;
  const vn::nn::View y = n.apply(vn::nn::view(x), out);
  EXPECT_NEAR(y(0, 0), 0, 1e-5);
  EXPECT_NEAR(y(0, 1), 1 / (1 + 1e-3 / 1.4142135), 1e-4);  // (x − mean) / (std + 1e-3)
  EXPECT_NEAR(y(1, 0), 0, 1e-5);
  EXPECT_NEAR(y(1, 1), -2, 1e-3);
}

TEST(FeatureNormalizer, PassesFeaturesThroughUntilItHasSeenAny) {
  FeatureNormalizer n(1);
  vn::nn::Matrix x(1, 1);
  x << 42;
  vn::nn::Buffer out;
  EXPECT_EQ(n.apply(vn::nn::view(x), out)(0, 0), 42);
}

TEST(FeatureNormalizer, ClipsAtTenAndAConstantFeatureGoesToZero) {
  vn::nn::Matrix a(2, 4);
  a << 0, 1, 0, 1, 7, 7, 7, 7;  // feature 0: mean 0.5, std 0.5; feature 1 never changes
  FeatureNormalizer n(2);
  n.update(vn::nn::view(a));
  vn::nn::Matrix x(2, 1);
  x << 1000, 7;
  vn::nn::Buffer out;
  const vn::nn::View y = n.apply(vn::nn::view(x), out);
  EXPECT_EQ(y(0, 0), 10);
  EXPECT_EQ(y(1, 0), 0);
}

TEST(FeatureNormalizer, ACheckpointRestoresTheSameScaling) {
  vn::nn::Matrix a(1, 3);
  a << 2, 4, 9;
  FeatureNormalizer n(1), restored(1);
  n.update(vn::nn::view(a));
  std::stringstream file;
  vn::nn::StateWriter w(file, "test", 1);
  n.save(w);
  w.finish();
  vn::nn::StateReader r(file, "test", 1);
  restored.load(r);
  r.finish();
  vn::nn::Matrix x(1, 1);
  x << 6;
  vn::nn::Buffer o1, o2;
  EXPECT_FLOAT_EQ(n.apply(vn::nn::view(x), o1)(0, 0), restored.apply(vn::nn::view(x), o2)(0, 0));
  EXPECT_NE(n.apply(vn::nn::view(x), o1)(0, 0), 6);
}

}  // namespace
