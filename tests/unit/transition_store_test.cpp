// The SDK's compact transition store: what is gathered is what was added (images within
// their quantisation), episodes share frames and never mix across the ring's wrap-around,
// memory stays within 24 KB per transition at 64x64 RGB + depth, and checkpoints round-trip
// or fail with a clear message.
#include <gtest/gtest.h>

#include <numeric>
#include <sstream>
#include <vn/error.hpp>
#include <vn/transition_store.hpp>

#include "buffer_test_support.hpp"
#include "plugin_test_support.hpp"

namespace {

using vn::test::EpisodeWriter;

std::vector<std::int64_t> held(const vn::TransitionStore& store) {
  std::vector<std::int64_t> serials(store.size());
  std::iota(serials.begin(), serials.end(), store.first_serial());
  return serials;
}

void expect_holds_what_was_added(const vn::TransitionStore& store, const EpisodeWriter& writer,
                                 const vn::ObservationSpec& spec) {
  vn::Batch batch;
  store.gather(held(store), {}, batch);
  ASSERT_EQ(batch.size(), static_cast<int>(store.size()));
  for (int j = 0; j < batch.size(); ++j) {
    const std::int64_t serial = store.first_serial() + j;
    EXPECT_EQ(batch.indices[static_cast<std::size_t>(j)], serial);
    vn::test::expect_column_is(batch, j, writer.added[static_cast<std::size_t>(serial)], spec);
  }
}

TEST(TransitionStore, GathersWhatWasAddedFieldByFieldAlsoAfterWrapAround) {
  const auto spec = vn::test::spec_with_images();
  // Capacities that wrap inside episodes, at their ends, and every step (1).
  for (std::size_t capacity : {1u, 2u, 3u, 7u, 16u}) {
    SCOPED_TRACE("capacity " + std::to_string(capacity));
    vn::TransitionStore store(spec, 2, capacity, "test");
    EpisodeWriter writer(store, spec, 2);
    for (int e = 0; e < 12; ++e) {
      writer.episode(1 + e % 5, e % 3 == 0);
      expect_holds_what_was_added(store, writer, spec);
    }
    EXPECT_EQ(store.size(), std::min<std::size_t>(capacity, writer.added.size()));
    EXPECT_EQ(store.end_serial(), static_cast<std::int64_t>(writer.added.size()));
  }
}

TEST(TransitionStore, AnEpisodeOfTStepsTakesTPlusOneFrames) {
  const auto spec = vn::test::spec_with_images();
  vn::TransitionStore store(spec, 1, 1000, "test");
  EpisodeWriter writer(store, spec);
  writer.episode(10, false);  // truncated
  EXPECT_EQ(store.frames(), 11u);
  writer.episode(4, true);  // terminated
  writer.episode(1, true);
  EXPECT_EQ(store.frames(), 11u + 5 + 2);
  // Frames of overwritten transitions go with them.
  vn::TransitionStore small(spec, 1, 3, "test");
  EpisodeWriter w(small, spec);
  w.episode(10, false);
  EXPECT_EQ(small.frames(), 4u);
}

TEST(TransitionStore, AnObsThatIsNotThePreviousNextObsGetsItsOwnFrame) {
  // A caller that adds unrelated transitions without ending episodes still gets back what
  // it added: the store shares a frame only when the obs is the frame it already holds.
  const auto spec = vn::test::spec_with_images();
  vn::TransitionStore store(spec, 1, 5, "test");
  const Eigen::VectorXf action = Eigen::VectorXf::Constant(1, 0.5f);
  for (int k = 0; k < 8; ++k) {
    const vn::Observation obs = vn::test::observation(spec, 10 * k), next = vn::test::observation(spec, 10 * k + 1);
    store.add({obs, action, float(k), next, false, false});
  }
  EXPECT_EQ(store.frames(), 10u);
  vn::Batch batch;
  store.gather(held(store), {}, batch);
  for (int j = 0; j < batch.size(); ++j) {
    const int k = 3 + j;
    EXPECT_EQ(batch.features(0, j), 10 * k);
    EXPECT_EQ(batch.next_features(0, j), 10 * k + 1);
    EXPECT_EQ(batch.rewards[j], k);
  }

  // An obs equal to the previous next_obs in features and RGB but not in depth is new too.
  vn::Observation obs = vn::test::observation(spec, 71);
  obs.depth.data[0] += 1;
  store.add({obs, action, 8, vn::test::observation(spec, 72), false, false});
  store.gather(held(store), {}, batch);
  EXPECT_NEAR(batch.depth(0, 4), obs.depth.data[0], vn::test::depth_tolerance(spec));
}

TEST(TransitionStore, DepthIsWithinHalfAStepOfDepthMaxOver65535AndClamped) {
  vn::ObservationSpec spec;
  spec.depth = {64, 1, 1};
  spec.depth_max = 20;
  vn::TransitionStore store(spec, 1, 4, "test");
  vn::Observation obs, next;
  obs.resize(spec);
  next.resize(spec);
  vn::Rng rng(5);
  for (float& d : obs.depth.data) d = static_cast<float>(rng.uniform(0, 20));
  next.depth.data = obs.depth.data;
  next.depth.data[0] = -3;    // below the range
  next.depth.data[1] = 1e9f;  // beyond it (a sky pixel at the far plane)
  const Eigen::VectorXf action = Eigen::VectorXf::Zero(1);
  store.add({obs, action, 0, next, true, false});
  vn::Batch batch;
  store.gather(held(store), {}, batch);
  const float half_step = 20.0f / 65535 / 2;  // 0.15 mm
  float worst = 0;
  for (int i = 0; i < 64; ++i) worst = std::max(worst, std::abs(batch.depth(i, 0) - obs.depth.data[i]));
  EXPECT_LE(worst, half_step * 1.001f);
  EXPECT_GT(worst, half_step * 0.2f);  // it is quantised, not kept as float
  EXPECT_EQ(batch.next_depth(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(batch.next_depth(1, 0), 20.0f);
}

TEST(TransitionStore, At64x64RgbAndDepthATransitionTakesAtMost24KB) {
  // Episodes of 10 steps, the paper's step limit: 1.1 frames per transition, each
  // 64·64·3 bytes of RGB, 64·64·2 of depth and the features; plus the transition itself.
  vn::ObservationSpec spec = vn::test::spec_with_images(64, 64);
  spec.feature_names.resize(20, "f");
  const std::size_t capacity = 1000;
  vn::TransitionStore store(spec, 4, capacity, "test");
  vn::Observation obs = vn::test::observation(spec, 0), next = vn::test::observation(spec, 1);
  const Eigen::VectorXf action = Eigen::VectorXf::Zero(4);
  for (std::size_t k = 0; k < 2 * capacity; ++k) {
    next.features[0] = float(k + 1);  // each step a new frame
    const bool last = k % 10 == 9;
    store.add({obs, action, 0, next, false, last});
    std::swap(obs, next);
    if (last) obs.features[0] = -1;  // a new episode starts with a fresh obs
  }
  const double frame = 64 * 64 * 3 + 64 * 64 * 2 + 20 * 4;
  const double per_transition = static_cast<double>(store.memory_bytes()) / capacity;
  EXPECT_LE(per_transition, 24 * 1024);
  EXPECT_GE(per_transition, 1.1 * frame);
  EXPECT_EQ(store.frames(), capacity * 11 / 10);
}

void expect_same(const vn::TransitionStore& a, const vn::TransitionStore& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.first_serial(), b.first_serial());
  EXPECT_EQ(a.frames(), b.frames());
  vn::Batch x, y;
  a.gather(held(a), {}, x);
  b.gather(held(b), {}, y);
  EXPECT_EQ(x.features, y.features);
  EXPECT_EQ(x.next_features, y.next_features);
  EXPECT_EQ(x.rgb, y.rgb);
  EXPECT_EQ(x.next_rgb, y.next_rgb);
  EXPECT_EQ(x.depth, y.depth);
  EXPECT_EQ(x.next_depth, y.next_depth);
  EXPECT_EQ(x.actions, y.actions);
  EXPECT_EQ(x.rewards, y.rewards);
  EXPECT_EQ(x.terminated, y.terminated);
  EXPECT_EQ(x.indices, y.indices);
}

TEST(TransitionStore, ACheckpointRestoresEveryTransitionAndBadOnesAreClearErrors) {
  const auto spec = vn::test::spec_with_images();
  vn::TransitionStore a(spec, 2, 9, "test");
  EpisodeWriter writer(a, spec, 2);
  for (int e = 0; e < 6; ++e) writer.episode(1 + e % 4, e % 2 == 0);
  // The first step of an episode still running when the checkpoint is taken.
  const Eigen::VectorXf action = Eigen::VectorXf::Constant(2, 0.5f);
  const vn::Observation x = vn::test::observation(spec, 500), y = vn::test::observation(spec, 501),
                        z = vn::test::observation(spec, 502);
  a.add({x, action, 1, y, false, false});
  std::stringstream saved;
  {
    vn::CheckpointWriter out(saved, "test", 1);
    a.save(out);
    out.finish();
  }
  const std::string bytes = saved.str();
  vn::TransitionStore b(spec, 2, 9, "test");
  {
    vn::CheckpointReader in(saved, "test", 1);
    b.load(in);
    in.finish();
  }
  expect_same(a, b);
  // It goes on where it was saved: the next step shares the frame y in both.
  a.add({y, action, 2, z, false, false});
  b.add({y, action, 2, z, false, false});
  expect_same(a, b);

  auto load = [&](const std::string& data, const vn::ObservationSpec& s, std::size_t capacity) {
    return vn::test::error_of([&] {
      vn::TransitionStore c(s, 2, capacity, "test");
      std::stringstream in(data);
      vn::CheckpointReader reader(in, "test", 1);
      try {
        c.load(reader);
      } catch (...) {
        EXPECT_EQ(c.size(), 0u) << "a failed load leaves the store empty";
        throw;
      }
      reader.finish();
    });
  };
  EXPECT_EQ(load(bytes, spec, 9), "(no error)");
  for (std::size_t cut : {std::size_t{3}, bytes.size() / 3, bytes.size() - 1}) {
    EXPECT_NE(load(bytes.substr(0, cut), spec, 9).find("test: the checkpoint is truncated"), std::string::npos);
  }
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;  // inside the frames: only the checksum can tell
  EXPECT_EQ(load(flipped, spec, 9),
            "test: the checkpoint is corrupted (checksum mismatch): its 'test' section is not what was written");
  EXPECT_EQ(load(bytes, spec, 10),
            "test: the checkpoint holds a buffer of capacity 9, 2 features, RGB 4x3x3, depth 4x3x1 up to 100 m, 2 "
            "actions, but this run's is capacity 10, 2 features, RGB 4x3x3, depth 4x3x1 up to 100 m, 2 actions; "
            "resume with the env and buffer it was saved with");
}

TEST(TransitionStore, WrongSizesAndMissingDepthRangeAreClearErrors) {
  const auto spec = vn::test::spec_with_images();
  vn::TransitionStore store(spec, 1, 4, "er");
  vn::Observation obs = vn::test::observation(spec, 0), next = vn::test::observation(spec, 1);
  const Eigen::VectorXf action = Eigen::VectorXf::Zero(1), wide = Eigen::VectorXf::Zero(3);
  next.rgb.data.pop_back();
  EXPECT_EQ(vn::test::error_of([&] {
              store.add({obs, action, 0, next, false, false});
            }),
            "er: a transition's RGB image has 35 values, but the env's spec declares 36; add observations sized by "
            "Observation::resize(spec)");
  EXPECT_NE(vn::test::error_of([&] {
              store.add({obs, wide, 0, obs, false, false});
            }).find("action has 3 values"),
            std::string::npos);
  EXPECT_EQ(store.size(), 0u);

  vn::ObservationSpec no_range = spec;
  no_range.depth_max = 0;
  EXPECT_NE(vn::test::error_of([&] { vn::TransitionStore(no_range, 1, 4, "er"); }).find("no depth_max"),
            std::string::npos);
  EXPECT_EQ(vn::test::error_of([&] { vn::TransitionStore(spec, 1, 0, "er"); }),
            "er: capacity must be at least 1 transition");
}

}  // namespace
