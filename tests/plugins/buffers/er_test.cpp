// The er buffer: what is sampled is what was added, the ring wraps, sampling is uniform,
// and a checkpoint round-trips.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "plugin_test_support.hpp"

namespace {

vn::ObservationSpec spec_with_images() {
  vn::ObservationSpec s;
  s.rgb = {4, 3, 3};
  s.depth = {4, 3, 1};
  s.depth_max = 100;
  s.feature_names = {"a", "b"};
  return s;
}

vn::ActionSpec action_spec() {
  vn::ActionSpec a;
  a.names = {"u"};
  a.low = Eigen::VectorXf::Constant(1, -1);
  a.high = Eigen::VectorXf::Constant(1, 1);
  return a;
}

// Observation number k: every value a function of k, so a sample says which it is.
vn::Observation observation(const vn::ObservationSpec& spec, int k) {
  vn::Observation o;
  o.resize(spec);
  o.features << float(k), float(-k);
  for (std::size_t i = 0; i < o.rgb.data.size(); ++i) o.rgb.data[i] = static_cast<std::uint8_t>((k * 7 + i) % 256);
  for (std::size_t i = 0; i < o.depth.data.size(); ++i) o.depth.data[i] = float(k) + 0.25f * float(i);
  return o;
}

void add(vn::ReplayBuffer& buffer, const vn::ObservationSpec& spec, int k) {
  const vn::Observation obs = observation(spec, k), next = observation(spec, k + 1);
  const Eigen::VectorXf action = Eigen::VectorXf::Constant(1, 0.001f * k);
  buffer.add({obs, action, 10.0f * k, next, k % 5 == 4, false});
}

std::shared_ptr<vn::ReplayBuffer> make_er(int capacity, const vn::ObservationSpec& spec) {
  return vn::test::make_plugin<vn::ReplayBuffer>(
      "er", [&](vn::Params& p) { p.set("capacity", std::int64_t{capacity}); }, spec, action_spec());
}

TEST(Er, SampledTransitionsEqualWhatWasAddedAlsoAfterWrapAround) {
  const auto spec = spec_with_images();
  auto buffer = make_er(8, spec);
  for (int k = 0; k < 13; ++k) add(*buffer, spec, k);  // 0-4 overwritten by 8-12
  EXPECT_EQ(buffer->size(), 8u);
  EXPECT_EQ(buffer->capacity(), 8u);
  vn::Rng rng(1);
  vn::Batch batch;
  std::set<int> seen;
  for (int draw = 0; draw < 8; ++draw) {
    buffer->sample(8, rng, batch);
    for (int j = 0; j < batch.size(); ++j) {
      const int k = static_cast<int>(batch.features(0, j));
      ASSERT_GE(k, 5) << "an overwritten transition was sampled";
      ASSERT_LE(k, 12);
      const vn::Observation obs = observation(spec, k), next = observation(spec, k + 1);
      EXPECT_EQ(batch.features(1, j), -k);
      EXPECT_EQ(batch.next_features(0, j), k + 1);
      for (int i = 0; i < batch.rgb.rows(); ++i) {
        ASSERT_FLOAT_EQ(batch.rgb(i, j), obs.rgb.data[i] / 255.0f);
        ASSERT_FLOAT_EQ(batch.next_rgb(i, j), next.rgb.data[i] / 255.0f);
      }
      for (int i = 0; i < batch.depth.rows(); ++i) {
        ASSERT_FLOAT_EQ(batch.depth(i, j), obs.depth.data[i]);
        ASSERT_FLOAT_EQ(batch.next_depth(i, j), next.depth.data[i]);
      }
      EXPECT_FLOAT_EQ(batch.actions(0, j), 0.001f * k);
      EXPECT_FLOAT_EQ(batch.rewards[j], 10.0f * k);
      EXPECT_EQ(batch.terminated[j], k % 5 == 4 ? 1.0f : 0.0f);
      EXPECT_EQ(batch.weights[j], 1.0f);
      seen.insert(k);
    }
  }
  EXPECT_EQ(seen.size(), 8u);  // 64 draws reach every one of the 8 stored transitions
}

TEST(Er, SamplingIsUniform) {
  vn::ObservationSpec spec;
  spec.feature_names = {"k"};
  auto buffer = make_er(20, spec);
  for (int k = 0; k < 20; ++k) add(*buffer, spec, k);
  vn::Rng rng(9);
  vn::Batch batch;
  std::map<int, int> counts;
  const int draws = 1000;
  for (int i = 0; i < draws; ++i) {
    buffer->sample(20, rng, batch);
    for (int j = 0; j < batch.size(); ++j) ++counts[static_cast<int>(batch.features(0, j))];
  }
  ASSERT_EQ(counts.size(), 20u);
  const double expected = draws * 20 / 20.0;
  double chi2 = 0;
  for (auto [k, c] : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 43.8);  // 99.9th percentile of chi-square with 19 degrees of freedom
}

TEST(Er, SaveLoadGivesIdenticalSamplesAndBadFilesAreErrors) {
  const auto spec = spec_with_images();
  auto a = make_er(16, spec);
  for (int k = 0; k < 21; ++k) add(*a, spec, k);
  std::stringstream saved;
  a->save(saved);
  auto b = make_er(16, spec);
  b->load(saved);
  EXPECT_EQ(b->size(), a->size());
  vn::Rng ra(3), rb(3);
  vn::Batch x, y;
  a->sample(16, ra, x);
  b->sample(16, rb, y);
  EXPECT_EQ(x.features, y.features);
  EXPECT_EQ(x.rgb, y.rgb);
  EXPECT_EQ(x.next_depth, y.next_depth);
  EXPECT_EQ(x.rewards, y.rewards);
  add(*a, spec, 21);
  add(*b, spec, 21);  // the write position was restored too
  a->sample(16, ra, x);
  b->sample(16, rb, y);
  EXPECT_EQ(x.features, y.features);

  const std::string bytes = saved.str();
  std::stringstream truncated(bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(vn::test::error_of([&] { make_er(16, spec)->load(truncated); }).find("truncated"), std::string::npos);
  std::stringstream garbage("definitely not a buffer");
  EXPECT_NE(vn::test::error_of([&] { make_er(16, spec)->load(garbage); }).find("not an er buffer"), std::string::npos);
}

TEST(Er, SamplingMoreThanItHoldsIsAnError) {
  vn::ObservationSpec spec;
  spec.feature_names = {"k"};
  auto buffer = make_er(10, spec);
  for (int k = 0; k < 3; ++k) add(*buffer, spec, k);
  vn::Rng rng(1);
  vn::Batch batch;
  EXPECT_EQ(vn::test::error_of([&] { buffer->sample(4, rng, batch); }),
            "er: cannot sample 4 transitions from a buffer of 3");
}

}  // namespace
