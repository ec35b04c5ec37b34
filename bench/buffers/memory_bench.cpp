// Bytes per transition of er and per at 64x64 RGB + depth, everything included: the heap
// a buffer holds once full (frames, transitions, priorities, spare memory) over its
// capacity. Episodes of 10 steps (the paper's limit) take 1.1 frames per transition;
// episodes of 1 step, the worst case, 2.
//
//   build/bin/bench_buffers --benchmark_filter=Memory
#include <benchmark/benchmark.h>
#include <malloc.h>

#include "buffer_bench_support.hpp"

namespace {

std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

void BM_MemoryPerTransitionCamera64(benchmark::State& state, const char* name) {
  const std::int64_t capacity = 8192;
  const int episode_steps = static_cast<int>(state.range(0));
  vn::bench::make_buffer(name, 1, vn::bench::camera_spec(), 4);  // the plugin's library is loaded
  double bytes = 0;
  for (auto _ : state) {
    const std::size_t before = heap_in_use();
    auto buffer = vn::bench::make_buffer(name, capacity, vn::bench::camera_spec(), 4);
    vn::Rng rng(1);
    vn::bench::fill(*buffer, vn::bench::camera_spec(), 4, 2 * capacity, episode_steps, rng);
    bytes = static_cast<double>(heap_in_use() - before);
  }
  state.counters["bytes_per_transition"] = bytes / capacity;
}
BENCHMARK_CAPTURE(BM_MemoryPerTransitionCamera64, er, "er")
    ->Arg(10)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MemoryPerTransitionCamera64, per, "per")
    ->Arg(10)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
