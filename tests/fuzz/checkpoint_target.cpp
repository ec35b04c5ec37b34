// Fuzz target: checkpoint.bin as --resume and eval read it (read_checkpoint), into the
// td3 + er and the ddpg + per experiments of tests/fuzz/checkpoint_run.yaml.
//
// Good: one vn::Error with a one-line message, or a checkpoint that loads and, written
// again, is the same bytes. Anything else fails: another exception, a crash, a sanitizer
// report, a hang (--timeout), a load that changes what it loaded.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vn/error.hpp>

#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "outputs/checkpoint.hpp"

namespace {
namespace fs = std::filesystem;

class Quiet final : public vn::Logger {
 public:
  void log(Level, std::string_view) override {}
};

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_checkpoint: %s\n", what.c_str());
  std::abort();
}

// Run folders of this process: the input's, and the one it is written to again.
const fs::path& scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("vn_fuzz_checkpoint_" + std::to_string(getpid()));
    fs::create_directories(d / "in");
    fs::create_directories(d / "again");
    std::atexit([] { fs::remove_all(scratch()); });
    return d;
  }();
  return dir;
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh agent and buffer for every input, so that an input that fails fails alone.
void read_into(const vn::host::Config& config, const std::string& input) {
  Quiet quiet;
  vn::host::Experiment ex = vn::host::build_experiment(config, quiet);
  vn::host::TrainerState state{};
  try {
    if (!vn::host::read_checkpoint(scratch() / "in", state, *ex.agent, ex.buffer.get())) fail("no checkpoint.bin");
  } catch (const vn::Error& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) {
      fail(std::string("a message of several lines: ") + e.what());
    }
    return;
  }
  vn::host::write_checkpoint(scratch() / "again", state, *ex.agent, *ex.buffer);
  if (read_all(scratch() / "again" / "checkpoint.bin") != input) {
    fail("a checkpoint that loads is written again as other bytes");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  {
    std::ofstream out(scratch() / "in" / "checkpoint.bin", std::ios::binary | std::ios::trunc);
    out << input;
    if (!out.flush()) fail("cannot write " + (scratch() / "in" / "checkpoint.bin").string());
  }
  static const vn::host::Config td3_er = vn::host::load_config(VN_FUZZ_DIR "/checkpoint_run.yaml", {});
  static const vn::host::Config ddpg_per =
      vn::host::load_config(VN_FUZZ_DIR "/checkpoint_run.yaml", {"agent.plugin=ddpg", "buffer.plugin=per"});
  read_into(td3_er, input);
  read_into(ddpg_per, input);
  return 0;
}
