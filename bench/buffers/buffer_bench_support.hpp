// What the buffer benchmarks share: the shipped buffer plugins loaded as vnhost loads
// them, the specs they run with, and buffers filled as the trainer fills them.
#pragma once

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vn/loader.hpp>
#include <vn/rng.hpp>

namespace vn::bench {

class NullLogger final : public Logger {
 public:
  void log(Level, std::string_view) override {}
};

// Pendulum-sized transitions: 3 features, 1 action, no images.
inline ObservationSpec small_spec() {
  ObservationSpec s;
  s.feature_names = {"cos_theta", "sin_theta", "theta_dot"};
  return s;
}

// The paper's camera: 64x64 RGB and a depth map up to 100 m, plus 20 features.
inline ObservationSpec camera_spec() {
  ObservationSpec s;
  s.rgb = {64, 64, 3};
  s.depth = {64, 64, 1};
  s.depth_max = 100;
  s.feature_names.assign(20, "f");
  return s;
}

inline ActionSpec action_spec(int size) {
  ActionSpec a;
  a.names.assign(static_cast<std::size_t>(size), "u");
  a.low = Eigen::VectorXf::Constant(size, -1);
  a.high = Eigen::VectorXf::Constant(size, 1);
  return a;
}

// The shipped buffer `name` with `capacity`, for `spec`.
inline std::shared_ptr<ReplayBuffer> make_buffer(const std::string& name, std::int64_t capacity,
                                                 const ObservationSpec& spec, int action_size) {
  static NullLogger logger;
  const LoadedPlugin& plugin = PluginFinder::standard().find(Kind::buffer, name);
  Params params = plugin.schema.defaults();
  params.set("capacity", capacity);
  return create<ReplayBuffer>(plugin, params, Context{logger, 1, spec, action_spec(action_size)});
}

// Adds `count` transitions in episodes of `episode_steps` (truncated), as the trainer does:
// the obs of a step is the next_obs of the one before. Images are random.
inline void fill(ReplayBuffer& buffer, const ObservationSpec& spec, int action_size, std::int64_t count,
                 int episode_steps, Rng& rng) {
  Observation a, b;
  a.resize(spec);
  b.resize(spec);
  auto randomise = [&](Observation& o) {
    for (auto& x : o.features) x = static_cast<float>(rng.normal());
    for (auto& p : o.rgb.data) p = static_cast<std::uint8_t>(rng.next());
    for (auto& d : o.depth.data) d = static_cast<float>(rng.uniform(0, spec.depth_max));
  };
  const Eigen::VectorXf action = Eigen::VectorXf::Constant(action_size, 0.1f);
  Observation* obs = &a;
  Observation* next = &b;
  randomise(*obs);
  for (std::int64_t k = 0; k < count; ++k) {
    randomise(*next);
    const bool last = (k + 1) % episode_steps == 0;
    buffer.add({*obs, action, static_cast<float>(rng.normal()), *next, false, last});
    if (last) randomise(*next);
    std::swap(obs, next);
  }
}

// add() of small transitions into `buffer`, alternating two observations so that each add
// continues an episode and shares the frame before, as the trainer's adds do.
inline void add_small_transitions(benchmark::State& state, ReplayBuffer& buffer) {
  const ObservationSpec spec = small_spec();
  Observation obs, next;
  obs.resize(spec);
  next.resize(spec);
  obs.features.setConstant(0.5f);
  next.features.setConstant(0.25f);
  const Eigen::VectorXf action = Eigen::VectorXf::Constant(1, 0.1f);
  bool odd = false;
  for (auto _ : state) {
    buffer.add({odd ? next : obs, action, 1.0f, odd ? obs : next, false, false});
    odd = !odd;
  }
}

// sample(batch_size) from `buffer` into one reused batch, of `returns`' k-step returns.
inline void sample_batches(benchmark::State& state, ReplayBuffer& buffer, int batch_size, const Returns& returns = {}) {
  Rng rng(2);
  Batch batch;
  for (auto _ : state) {
    buffer.sample(batch_size, rng, batch, returns);
    benchmark::DoNotOptimize(batch.rewards.data());
    benchmark::DoNotOptimize(batch.weights.data());
  }
}

}  // namespace vn::bench
