// What writing checkpoint.bin costs in memory and time at the paper's scale:
// configs/paper/neighborhood/td3_per_drgb.yaml, whose per buffer keeps 100,000 camera
// transitions (64x64 RGB + depth, 2.2 GB). The buffer is filled with random transitions of
// the env's spec in episodes of 10 steps (flying them would take hours), then the process's
// peak resident memory during write_checkpoint (VmHWM, first reset to the resident size
// through /proc/self/clear_refs) is compared with its resident memory before: extra_MB is
// what the checkpoint held beyond the run itself. The file goes to the temporary folder.
//
//   build/bin/bench_host --benchmark_filter=CheckpointMemory
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>

#include "../buffers/buffer_bench_support.hpp"
#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "outputs/console.hpp"
#include "outputs/checkpoint.hpp"
#include "train/trainer.hpp"

namespace {
namespace fs = std::filesystem;

// A field of /proc/self/status in bytes ("VmRSS", "VmHWM").
double status_bytes(const std::string& field) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1)) * 1024;
  }
  return 0;
}

void BM_CheckpointMemoryPaperBuffer(benchmark::State& state) {
  vn::host::Config config = vn::host::Config::load(VN_SOURCE_DIR "/configs/paper/neighborhood/td3_per_drgb.yaml");
  vn::host::RunLog log;
  vn::host::Experiment ex = vn::host::build_experiment(config, log);
  const vn::ObservationSpec& spec = ex.env->observation_spec();
  const auto capacity = static_cast<std::int64_t>(ex.buffer->capacity());
  vn::Rng rng(1);
  vn::bench::fill(*ex.buffer, spec, ex.env->action_spec().size(), capacity, 10, rng);
  const vn::host::Trainer trainer(ex);
  const fs::path folder = fs::temp_directory_path() / ("vn_bench_checkpoint_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  double rss = 0, peak = 0, seconds = 0;
  for (auto _ : state) {
    rss = status_bytes("VmRSS");
    std::ofstream("/proc/self/clear_refs") << "5";
    const auto start = std::chrono::steady_clock::now();
    vn::host::write_checkpoint(folder, trainer.state(), *ex.agent, *ex.buffer);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    peak = status_bytes("VmHWM");
  }
  state.counters["transitions"] = static_cast<double>(ex.buffer->size());
  state.counters["resident_MB"] = rss / 1e6;
  state.counters["extra_MB"] = (peak - rss) / 1e6;
  state.counters["file_MB"] = static_cast<double>(fs::file_size(folder / "checkpoint.bin")) / 1e6;
  state.counters["write_s"] = seconds;
  fs::remove_all(folder);
}
BENCHMARK(BM_CheckpointMemoryPaperBuffer)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
