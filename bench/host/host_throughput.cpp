// Host overhead: pendulum + random agent + er, learning off (learn_start beyond the run),
// through the real plugin loader and trainer. Reports env steps per second.
//
//   build/bin/bench_host --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "config.hpp"
#include "console.hpp"
#include "experiment.hpp"
#include "trainer.hpp"

namespace {

void BM_HostStepsPendulumRandomEr(benchmark::State& state) {
  const std::int64_t episodes = 500;  // 100,000 steps
  vn::host::Config config = vn::host::Config::load(VN_SOURCE_DIR "/configs/pendulum.yaml");
  config.set("run.episodes=" + std::to_string(episodes));
  config.set("run.learn_start=100000000");
  config.set("buffer.params.capacity=1000000");
  vn::host::RunLog log;
  vn::host::Experiment ex = vn::host::build_experiment(config, log);
  std::int64_t steps = 0;
  for (auto _ : state) {
    vn::host::Trainer trainer(ex);
    const auto totals = trainer.train([](const vn::host::EpisodeResult& e) { benchmark::DoNotOptimize(e.total_return); });
    steps += totals.steps;
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HostStepsPendulumRandomEr)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
