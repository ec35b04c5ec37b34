#include "train/checkpoint.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <sstream>

#include "outputs/file_writes.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'V', 'N', 'C', 'K', 'P', 'T', '0', '1'};

// FNV-1a: enough to tell a damaged file from a whole one.
std::uint64_t checksum(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(value));
}

void put_section(std::string& out, const std::string& bytes) {
  put(out, static_cast<std::uint64_t>(bytes.size()));
  out += bytes;
}

class Reader {
 public:
  Reader(std::string_view bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}
  template <class T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof(T)).data(), sizeof(T));
    return value;
  }
  std::string_view section() { return take(get<std::uint64_t>()); }

 private:
  std::string_view take(std::size_t n) {
    if (n > bytes_.size() - at_) throw Error("checkpoint " + file_ + " is truncated");
    const std::string_view part = bytes_.substr(at_, n);
    at_ += n;
    return part;
  }
  std::string_view bytes_;
  std::string file_;
  std::size_t at_ = 0;
};

}  // namespace

void write_checkpoint(const fs::path& run_folder, const TrainerState& state, const Agent& agent,
                      const ReplayBuffer& buffer) {
  std::string body;
  const TrainingTotals& t = state.totals;
  put(body, t.episodes);
  put(body, t.steps);
  put(body, t.learn_calls);
  put(body, t.wall_time_s);
  put(body, state.explore_rng);
  put(body, state.learn_rng);
  std::ostringstream agent_bytes, buffer_bytes;
  agent.save(agent_bytes);
  buffer.save(buffer_bytes);
  put_section(body, agent_bytes.str());
  put_section(body, buffer_bytes.str());

  std::string file(kMagic, sizeof(kMagic));
  put_section(file, body);
  put(file, checksum(body));

  write_atomically(run_folder / "checkpoint.bin", file);
}

bool read_checkpoint(const fs::path& run_folder, TrainerState& state, Agent& agent, ReplayBuffer* buffer) {
  const fs::path path = run_folder / "checkpoint.bin";
  if (!fs::exists(path)) return false;
  const std::string name = path.string();
  // A folder opens as a file would and fails on the first read, with a message that
  // names neither the file nor the problem.
  if (!fs::is_regular_file(path)) throw Error(name + " is a folder, not a checkpoint file; move it out of the run folder");
  std::ifstream in(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (file.size() < sizeof(kMagic) || std::memcmp(file.data(), kMagic, sizeof(kMagic)) != 0) {
    throw Error(name + " is not a VizNav checkpoint; delete it to start the run afresh");
  }
  Reader outer(std::string_view(file).substr(sizeof(kMagic)), name);
  const std::string_view body = outer.section();
  if (outer.get<std::uint64_t>() != checksum(body)) {
    throw Error("checkpoint " + name + " is corrupted (checksum mismatch); delete it to start the run afresh");
  }
  Reader r(body, name);
  state.totals.episodes = r.get<std::int64_t>();
  state.totals.steps = r.get<std::int64_t>();
  state.totals.learn_calls = r.get<std::int64_t>();
  state.totals.wall_time_s = r.get<double>();
  state.explore_rng = r.get<Rng::State>();
  state.learn_rng = r.get<Rng::State>();
  std::istringstream agent_bytes{std::string(r.section())};
  agent.load(agent_bytes);
  if (buffer) {
    std::istringstream buffer_bytes{std::string(r.section())};
    buffer->load(buffer_bytes);
  }
  return true;
}

}  // namespace vn::host
