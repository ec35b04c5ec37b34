// per at capacity 2^20 with small transitions: add, sample(256) with its importance
// weights, update_priorities(256), the two together (target: at most 30 µs), and the
// parts on their own: the priority tree's descents and leaf updates, and the weights.
//
//   build/bin/bench_buffers --benchmark_filter='Per|Tree|Weights' --benchmark_repetitions=5 \
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "buffer_bench_support.hpp"
#include "importance_weights.hpp"
#include "priority_tree.hpp"

namespace {

constexpr std::int64_t kCapacity = std::int64_t{1} << 20;
constexpr int kBatch = 256;

// A full per buffer whose priorities are spread out by a pass of TD errors over every
// transition, as after some learning. Built once for all the benchmarks here.
vn::ReplayBuffer& full_per() {
  static std::shared_ptr<vn::ReplayBuffer> buffer = [] {
    auto b = vn::bench::make_buffer("per", kCapacity, vn::bench::small_spec(), 1);
    vn::Rng rng(1);
    vn::bench::fill(*b, vn::bench::small_spec(), 1, kCapacity, 200, rng);
    std::vector<std::int64_t> indices(kBatch);
    std::vector<float> td(kBatch);
    for (std::int64_t first = 0; first < kCapacity; first += kBatch) {
      for (int k = 0; k < kBatch; ++k) {
        indices[static_cast<std::size_t>(k)] = first + k;
        td[static_cast<std::size_t>(k)] = static_cast<float>(std::abs(rng.normal()));
      }
      b->update_priorities(indices, td);
    }
    return b;
  }();
  return *buffer;
}

void BM_PerAdd(benchmark::State& state) { vn::bench::add_small_transitions(state, full_per()); }
BENCHMARK(BM_PerAdd);

void BM_PerSample256(benchmark::State& state) { vn::bench::sample_batches(state, full_per(), kBatch); }
BENCHMARK(BM_PerSample256)->Unit(benchmark::kMicrosecond);

// Updates of batches sampled beforehand, cycling through them.
void BM_PerUpdate256(benchmark::State& state) {
  vn::ReplayBuffer& buffer = full_per();
  vn::Rng rng(3);
  std::vector<std::vector<std::int64_t>> batches(64);
  vn::Batch batch;
  for (auto& indices : batches) {
    buffer.sample(kBatch, rng, batch);
    indices = batch.indices;
  }
  std::vector<float> td(kBatch);
  for (float& d : td) d = static_cast<float>(std::abs(rng.normal()));
  std::size_t i = 0;
  for (auto _ : state) {
    buffer.update_priorities(batches[i], td);
    i = (i + 1) % batches.size();
  }
}
BENCHMARK(BM_PerUpdate256)->Unit(benchmark::kMicrosecond);

// What one learn() asks of the buffer: a batch with its weights, then its new priorities.
void BM_PerSampleAndUpdate256(benchmark::State& state) {
  vn::ReplayBuffer& buffer = full_per();
  vn::Rng rng(4);
  vn::Batch batch;
  std::vector<float> td(kBatch);
  for (float& d : td) d = static_cast<float>(std::abs(rng.normal()));
  for (auto _ : state) {
    buffer.sample(kBatch, rng, batch);
    buffer.update_priorities(batch.indices, td);
  }
}
BENCHMARK(BM_PerSampleAndUpdate256)->Unit(benchmark::kMicrosecond);

// The parts, on a tree of 2^20 leaves with spread-out priorities.
vn::per::PriorityTree& tree() {
  static vn::per::PriorityTree t = [] {
    vn::per::PriorityTree built(kCapacity);
    vn::Rng rng(5);
    std::vector<float> v(kCapacity);
    for (float& x : v) x = static_cast<float>(std::pow(std::abs(rng.normal()) + 1e-6, 0.6));
    built.set_all(v);
    return built;
  }();
  return t;
}

void BM_TreeFind256(benchmark::State& state) {
  const vn::per::PriorityTree& t = tree();
  vn::Rng rng(6);
  std::vector<float> masses(kBatch);
  std::vector<std::size_t> leaves(kBatch);
  for (auto _ : state) {
    const double segment = t.total() / kBatch;
    for (int k = 0; k < kBatch; ++k)
      masses[static_cast<std::size_t>(k)] = static_cast<float>((k + rng.uniform()) * segment);
    t.find(masses, leaves);
    benchmark::DoNotOptimize(leaves.data());
  }
}
BENCHMARK(BM_TreeFind256)->Unit(benchmark::kMicrosecond);

// Sums and minima of 256 leaves at random.
void BM_TreeSet256(benchmark::State& state) {
  vn::per::PriorityTree& t = tree();
  vn::Rng rng(7);
  std::vector<std::vector<std::size_t>> batches(64, std::vector<std::size_t>(kBatch));
  for (auto& leaves : batches) {
    for (std::size_t& leaf : leaves) leaf = rng.below(kCapacity);
  }
  std::vector<float> values(kBatch);
  for (float& v : values) v = static_cast<float>(rng.uniform(0.1, 2));
  std::size_t i = 0;
  for (auto _ : state) {
    t.set(batches[i], values);
    i = (i + 1) % batches.size();
  }
}
BENCHMARK(BM_TreeSet256)->Unit(benchmark::kMicrosecond);

void BM_Weights256(benchmark::State& state) {
  vn::Rng rng(8);
  std::vector<float> values(kBatch);
  for (float& v : values) v = static_cast<float>(rng.uniform(0.1, 2));
  Eigen::RowVectorXf weights(kBatch);
  for (auto _ : state) {
    vn::per::importance_weights(values, 0.05f, 0.7f, weights);
    benchmark::DoNotOptimize(weights.data());
  }
}
BENCHMARK(BM_Weights256)->Unit(benchmark::kMicrosecond);

}  // namespace
