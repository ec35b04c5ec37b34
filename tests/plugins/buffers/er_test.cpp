// The er buffer: what is sampled is what was added, the ring wraps, sampling is uniform,
// and a checkpoint round-trips.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "buffer_test_support.hpp"
#include "plugin_test_support.hpp"

namespace {

using vn::test::action_spec;
using vn::test::observation;
using vn::test::spec_with_images;

// Transition k: observation k to k + 1, terminal every fifth.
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
        ASSERT_NEAR(batch.depth(i, j), obs.depth.data[i], vn::test::depth_tolerance(spec));
        ASSERT_NEAR(batch.next_depth(i, j), next.depth.data[i], vn::test::depth_tolerance(spec));
      }
      EXPECT_FLOAT_EQ(batch.actions(0, j), 0.001f * k);
      EXPECT_FLOAT_EQ(batch.rewards[j], 10.0f * k);
      EXPECT_EQ(batch.terminated[j], k % 5 == 4 ? 1.0f : 0.0f);
      EXPECT_EQ(batch.weights[j], 1.0f);
      EXPECT_EQ(batch.indices[static_cast<std::size_t>(j)], k);  // transitions are numbered as added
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
  EXPECT_EQ(vn::test::error_of([&] { make_er(16, spec)->load(garbage); }),
            "er: not a VizNav checkpoint (it does not start with VNCKPT02)");
  // What er wrote before the one checkpoint container.
  std::stringstream old("VNERv002" + bytes.substr(8));
  const std::string old_error = vn::test::error_of([&] { make_er(16, spec)->load(old); });
  EXPECT_EQ(old_error.rfind("er: the checkpoint was written by an older version of VizNav (in format VNERv002", 0), 0u)
      << old_error;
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

TEST(Er, EpisodesOfEveryLengthRoundTripAfterTheRingWraps) {
  const auto spec = spec_with_images();
  auto buffer = make_er(10, spec);
  vn::test::EpisodeWriter writer(*buffer, spec);
  for (int e = 0; e < 9; ++e) writer.episode(1 + e % 4, e % 2 == 1);
  vn::Rng rng(4);
  vn::Batch batch;
  buffer->sample(10, rng, batch);
  for (int j = 0; j < batch.size(); ++j) {
    const std::int64_t serial = batch.indices[static_cast<std::size_t>(j)];
    ASSERT_GE(serial, static_cast<std::int64_t>(writer.added.size()) - 10);
    vn::test::expect_column_is(batch, j, writer.added[static_cast<std::size_t>(serial)], spec);
  }
}

TEST(Er, ACorruptedCheckpointIsAnError) {
  const auto spec = spec_with_images();
  auto a = make_er(16, spec);
  for (int k = 0; k < 5; ++k) add(*a, spec, k);
  std::stringstream saved;
  a->save(saved);
  std::string bytes = saved.str();
  bytes[bytes.size() / 2] ^= 1;
  std::stringstream corrupted(bytes);
  auto b = make_er(16, spec);
  EXPECT_NE(vn::test::error_of([&] { b->load(corrupted); }).find("er: the checkpoint is corrupted"), std::string::npos);
  EXPECT_EQ(b->size(), 0u);
}

}  // namespace
