// er: add and sample(256) at capacity 2^20 with small transitions, the same sample of
// 3-step returns (agent.params.n_step: the rewards summed by looking ahead in the store),
// and sample(256) of the paper's 64x64 RGB + depth frames into the batch matrices (time and
// GB/s written), of 1- and 3-step returns.
//
//   build/bin/bench_buffers --benchmark_filter=Er --benchmark_repetitions=5 \
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "buffer_bench_support.hpp"

namespace {

constexpr std::int64_t kCapacity = std::int64_t{1} << 20;
constexpr int kBatch = 256;

vn::ReplayBuffer& full_er() {
  static std::shared_ptr<vn::ReplayBuffer> buffer = [] {
    auto b = vn::bench::make_buffer("er", kCapacity, vn::bench::small_spec(), 1);
    vn::Rng rng(1);
    vn::bench::fill(*b, vn::bench::small_spec(), 1, kCapacity, 200, rng);
    return b;
  }();
  return *buffer;
}

void BM_ErAdd(benchmark::State& state) { vn::bench::add_small_transitions(state, full_er()); }
BENCHMARK(BM_ErAdd);

void BM_ErSample256(benchmark::State& state) { vn::bench::sample_batches(state, full_er(), kBatch); }
BENCHMARK(BM_ErSample256)->Unit(benchmark::kMicrosecond);

void BM_ErSample256NStep3(benchmark::State& state) {
  vn::bench::sample_batches(state, full_er(), kBatch, vn::Returns{3, 0.99f});
}
BENCHMARK(BM_ErSample256NStep3)->Unit(benchmark::kMicrosecond);

// 8192 transitions of 64x64 RGB + depth in 10-step episodes (190 MB of frames, far more
// than the caches hold), sampled into float matrices of 2 x 256 x (64·64·4) values, of
// state.range(0)-step returns.
void BM_ErSample256Camera64(benchmark::State& state) {
  static std::shared_ptr<vn::ReplayBuffer> buffer = [] {
    auto b = vn::bench::make_buffer("er", 8192, vn::bench::camera_spec(), 4);
    vn::Rng rng(3);
    vn::bench::fill(*b, vn::bench::camera_spec(), 4, 8192, 10, rng);
    return b;
  }();
  vn::Rng rng(4);
  vn::Batch batch;
  const vn::Returns returns{static_cast<int>(state.range(0)), 0.99f};
  for (auto _ : state) {
    buffer->sample(kBatch, rng, batch, returns);
    benchmark::DoNotOptimize(batch.next_rgb.data());
  }
  const double written = 4.0 * static_cast<double>(batch.features.size() + batch.next_features.size() +
                                                   batch.rgb.size() + batch.next_rgb.size() + batch.depth.size() +
                                                   batch.next_depth.size() + batch.actions.size());
  state.counters["batch_MB"] = written / 1e6;
  state.counters["GB_per_s"] =
      benchmark::Counter(written * static_cast<double>(state.iterations()) / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ErSample256Camera64)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
