#include "outputs/checkpoint.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vn/checkpoint_io.hpp>
#include <vn/loader.hpp>

#include "files/file_writes.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

// The content version of each of the host's sections; the trainer's 2: with the curriculum.
constexpr std::uint32_t kSectionVersion = 1, kTrainerVersion = 2;

template <class Save>
void write_section(std::ostream& out, const char* name, Save save, std::uint32_t version = kSectionVersion) {
  CheckpointWriter section(out, name, version);
  save(section);
  section.finish();
}

// A damaged section is the error, whatever `load` made of its bytes: a flipped byte in a
// buffer's sizes would otherwise read as a buffer of another shape.
template <class Load>
void read_section(std::istream& in, const char* name, const std::string& file, Load load,
                  std::uint32_t version = kSectionVersion) {
  CheckpointReader section(in, name, version, file);
  try {
    load(section);
    section.finish();
  } catch (...) {
    section.throw_if_damaged();
    throw;
  }
}

}  // namespace

namespace {

// The sections in their order; no buffer: a policy alone (write_policy).
void write_sections(const fs::path& folder, const TrainerState& state, const Agent& agent,
                    const ReplayBuffer* buffer) {
  write_atomically(folder / "checkpoint.bin", [&](std::ostream& out) {
    write_section(out, "trainer", [&](CheckpointWriter& s) {
      const TrainingTotals& t = state.totals;
      s.value(t.episodes);
      s.value(t.steps);
      s.value(t.learn_calls);
      s.value(t.wall_time_s);
      s.value(state.explore_rng);
      s.value(state.learn_rng);
      const CurriculumProgress& c = state.curriculum;
      s.value(static_cast<std::uint64_t>(c.stage_starts.size()));
      for (const std::int64_t start : c.stage_starts) s.value(start);
      s.value(c.window_episodes);
      s.value(c.window_successes);
    }, kTrainerVersion);
    write_section(out, "agent",
                  [&](CheckpointWriter& s) { plugin_call("the agent", "save()", [&] { agent.save(s.stream()); }); });
    // A policy alone ends with an empty "policy" section where a run's buffer would be, so
    // that a resume from it is told so and a file cut before its buffer is still truncated.
    if (!buffer) return write_section(out, "policy", [](CheckpointWriter&) {});
    write_section(out, "buffer",
                  [&](CheckpointWriter& s) { plugin_call("the buffer", "save()", [&] { buffer->save(s.stream()); }); });
  });
}

// Whether the section at `at` is write_policy's "policy" mark.
bool holds_policy_mark(std::istream& in, std::streampos at) {
  in.clear();
  in.seekg(at);
  try {
    CheckpointReader mark(in, "policy", kSectionVersion);
    mark.finish();
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace

void write_checkpoint(const fs::path& run_folder, const TrainerState& state, const Agent& agent,
                      const ReplayBuffer& buffer) {
  write_sections(run_folder, state, agent, &buffer);
}

void write_policy(const fs::path& folder, const TrainerState& state, const Agent& agent) {
  fs::create_directories(folder);
  write_sections(folder, state, agent, nullptr);
}

bool read_checkpoint(const fs::path& run_folder, TrainerState& state, Agent& agent, ReplayBuffer* buffer) {
  const fs::path path = run_folder / "checkpoint.bin";
  if (!fs::exists(path)) return false;
  const std::string name = path.string();
  // A folder opens as a file would and fails on the first read, with a message that
  // names neither the file nor the problem.
  if (!fs::is_regular_file(path))
    throw Error(name + " is a folder, not a checkpoint file; move it out of the run folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + name + ": " + std::strerror(errno));
  TrainerState read;
  read_section(in, "trainer", name, [&](CheckpointReader& s) {
    TrainingTotals& t = read.totals;
    t.episodes = s.value<std::int64_t>();
    t.steps = s.value<std::int64_t>();
    t.learn_calls = s.value<std::int64_t>();
    t.wall_time_s = s.value<double>();
    read.explore_rng = s.value<Rng::State>();
    read.learn_rng = s.value<Rng::State>();
    CurriculumProgress& c = read.curriculum;
    const auto stages = s.value<std::uint64_t>();
    if (stages == 0 || stages > 1000000) s.corrupted("a curriculum of " + std::to_string(stages) + " stages");
    c.stage_starts.resize(stages);
    for (std::int64_t& start : c.stage_starts) start = s.value<std::int64_t>();
    c.window_episodes = s.value<std::int64_t>();
    c.window_successes = s.value<std::int64_t>();
  }, kTrainerVersion);
  read_section(in, "agent", name,
               [&](CheckpointReader& s) { plugin_call("the agent", "load()", [&] { agent.load(s.stream()); }); });
  if (buffer) {
    const auto buffer_at = in.tellg();
    try {
      read_section(in, "buffer", name, [&](CheckpointReader& s) {
        plugin_call("the buffer", "load()", [&] { buffer->load(s.stream()); });
      });
    } catch (const Error&) {
      if (!holds_policy_mark(in, buffer_at)) throw;
      throw Error(name + " holds a policy alone, no replay buffer (run.keep_best's best/): fly it with vnhost eval "
                  "RUN --checkpoint " + run_folder.string() + ", and resume a run from its own folder");
    }
    // The buffer's is the last section: bytes after it are no part of what was written.
    if (in.peek() != std::ifstream::traits_type::eof()) {
      throw Error(name + ": the checkpoint is corrupted (bytes after its last section, 'buffer'); start the run "
                  "again, or resume from a copy of the run folder");
    }
  }
  state = read;
  return true;
}

}  // namespace vn::host
