// Host overhead: pendulum + random agent + er, learning off (learn_start beyond the run),
// through the real plugin loader and trainer. Reports env steps per second.
//
// The figure a user feels: wall time per 1000 training steps of the paper's
// configs/paper/neighborhood/td3_per_drgb.yaml (camera, physics, PER, one TD3 update a
// step), learning from the first full batch, with Figure 5's separate conv streams and with
// encoder: shared, on 1 and 2 threads; and what the whole 5000-episode run takes at that
// rate if every episode lasts its 10 steps (the most it can).
//
//   build/bin/bench_host --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "outputs/console.hpp"
#include "train/trainer.hpp"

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
    const auto totals = trainer.train();
    steps += totals.steps;
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HostStepsPendulumRandomEr)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PaperRunNeighborhoodTd3PerDrgb(benchmark::State& state, const char* encoder) {
  const std::int64_t episodes = 100;  // about 250 steps under the first, random, actions
  vn::host::Config config = vn::host::Config::load(VN_SOURCE_DIR "/configs/paper/neighborhood/td3_per_drgb.yaml");
  config.set("run.episodes=" + std::to_string(episodes));
  config.set("run.learn_start=64");  // the batch: every step after the first 64 learns
  config.set("run.eval_episodes=0");
  config.set(std::string("agent.params.encoder=") + encoder);
  config.set("agent.params.threads=" + std::to_string(state.range(0)));
  vn::host::RunLog log;
  vn::host::Experiment ex = vn::host::build_experiment(config, log);
  // Timed from the first episode that ends with the buffer past learn_start, so that every
  // step counted learns, as all but the first 256 of a full run's steps do.
  std::int64_t steps = 0;
  double seconds = 0;
  for (auto _ : state) {
    vn::host::Trainer trainer(ex);
    vn::host::EpisodeLog episodes;
    const auto totals = trainer.train({&episodes});
    const auto first_learning = std::find_if(episodes.episodes().begin(), episodes.episodes().end(),
                                             [](const vn::host::EpisodeResult& e) { return e.total_steps >= 64; });
    steps += totals.steps - first_learning->total_steps;
    seconds += totals.wall_time_s - first_learning->wall_time_s;
  }
  const double per_step_s = seconds / static_cast<double>(steps);
  state.counters["s_per_1000_steps"] = 1000 * per_step_s;
  constexpr double kMostSteps = 5000 * 10;  // run.episodes × run.max_steps of the paper config
  state.counters["full_run_min"] = kMostSteps * per_step_s / 60;
}
BENCHMARK_CAPTURE(BM_PaperRunNeighborhoodTd3PerDrgb, separate, "separate")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PaperRunNeighborhoodTd3PerDrgb, shared, "shared")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
