// checkpoint.bin: the trainer's, the agent's and the buffer's sections, streamed to the
// file. What was saved comes back; a file cut at a section boundary, a flipped byte, a
// foreign file and one of the format before are one-line errors that name the file; a
// buffer's save goes to the stream with no copy of the buffer in memory.
#include "outputs/checkpoint.hpp"

#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <vn/checkpoint_io.hpp>

#include "buffer_test_support.hpp"
#include "plugin_test_support.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::error_of;

// A run's parts: the random agent and an er buffer holding a few small camera frames.
struct Parts {
  explicit Parts(std::uint64_t seed, std::int64_t capacity = 50,
                 vn::ObservationSpec observation = vn::test::spec_with_images())
      : spec(std::move(observation)),
        agent(vn::test::make_plugin<vn::Agent>("random", {}, spec, action, seed)),
        buffer(vn::test::make_plugin<vn::ReplayBuffer>(
            "er", [&](vn::Params& p) { p.set("capacity", capacity); }, spec, action)) {
    state.totals = {.episodes = 7, .steps = 70, .learn_calls = 40, .wall_time_s = 1.5};
    state.explore_rng = vn::Rng(seed).state();
    state.learn_rng = vn::Rng(seed + 1).state();
    state.curriculum = {.stage_starts = {1, 4, static_cast<std::int64_t>(seed)}, .window_episodes = 2,
                        .window_successes = 1};
  }
  void add(int transitions) {
    const Eigen::VectorXf a = Eigen::VectorXf::Constant(2, 0.25f);
    for (int k = 0; k < transitions; ++k) {
      buffer->add({vn::test::observation(spec, k), a, float(k), vn::test::observation(spec, k + 1), false, k % 5 == 4});
    }
  }
  vn::ObservationSpec spec;
  vn::ActionSpec action = vn::test::action_spec(2);
  std::shared_ptr<vn::Agent> agent;
  std::shared_ptr<vn::ReplayBuffer> buffer;
  vn::host::TrainerState state;
};

using vn::test::read_file;
void write_file(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// Where each top-level section of a checkpoint starts, and where its payload does.
struct Section {
  std::string name;
  std::size_t at, payload_at;
};
std::vector<Section> sections_of(const std::string& file) {
  std::vector<Section> out;
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, file.data() + at, 4);
    return v;
  };
  for (std::size_t at = 0; at < file.size();) {
    const std::uint32_t name_size = u32(at + 8);
    Section s{file.substr(at + 12, name_size), at, at + 12 + name_size + 4 + 4};
    std::size_t p = at + 12 + name_size + 4;
    for (std::uint32_t chunk = 0; (chunk = u32(p)), p += 4 + chunk, chunk == vn::kCheckpointChunk;) {
    }
    out.push_back(s);
    at = p + 8;
  }
  return out;
}

// A checkpoint of 12 transitions in a fresh folder, and its bytes.
struct Written {
  Written() {
    Parts saved(3);
    saved.add(12);
    vn::host::write_checkpoint(dir, saved.state, *saved.agent, *saved.buffer);
    bytes = read_file(file);
    sections = sections_of(bytes);
  }
  fs::path dir = vn::test::fresh_dir("checkpoint");
  fs::path file = dir / "checkpoint.bin";
  std::string bytes;
  std::vector<Section> sections;
};

std::string reading_error(const fs::path& folder, Parts& into) {
  return error_of([&] { vn::host::read_checkpoint(folder, into.state, *into.agent, into.buffer.get()); });
}

TEST(Checkpoint, TheTrainerTheAgentAndTheBufferComeBack) {
  const fs::path dir = vn::test::fresh_dir("checkpoint");
  Parts saved(3);
  saved.add(12);
  vn::Observation obs = vn::test::observation(saved.spec, 0);
  Eigen::VectorXf ignored;
  saved.agent->policy(obs, ignored);  // the random agent's stream moves on
  vn::host::write_checkpoint(dir, saved.state, *saved.agent, *saved.buffer);
  EXPECT_FALSE(fs::exists(dir / "checkpoint.bin.tmp"));
  const auto sections = sections_of(read_file(dir / "checkpoint.bin"));
  ASSERT_EQ(sections.size(), 3u);
  EXPECT_EQ(sections[0].name, "trainer");
  EXPECT_EQ(sections[1].name, "agent");
  EXPECT_EQ(sections[2].name, "buffer");

  Parts restored(9);
  EXPECT_FALSE(vn::host::read_checkpoint(dir / "nothing_here", restored.state, *restored.agent, nullptr));
  ASSERT_TRUE(vn::host::read_checkpoint(dir, restored.state, *restored.agent, restored.buffer.get()));
  EXPECT_EQ(restored.state.totals.episodes, 7);
  EXPECT_EQ(restored.state.totals.steps, 70);
  EXPECT_EQ(restored.state.totals.learn_calls, 40);
  EXPECT_EQ(restored.state.totals.wall_time_s, 1.5);
  EXPECT_EQ(restored.state.explore_rng, saved.state.explore_rng);
  EXPECT_EQ(restored.state.learn_rng, saved.state.learn_rng);
  EXPECT_EQ(restored.state.curriculum.stage_starts, (std::vector<std::int64_t>{1, 4, 3}));
  EXPECT_EQ(restored.state.curriculum.window_episodes, 2);
  EXPECT_EQ(restored.state.curriculum.window_successes, 1);
  Eigen::VectorXf a, b;
  saved.agent->policy(obs, a);
  restored.agent->policy(obs, b);
  EXPECT_EQ(a, b);
  ASSERT_EQ(restored.buffer->size(), 12u);
  vn::Rng ra(4), rb(4);
  vn::Batch x, y;
  saved.buffer->sample(8, ra, x);
  restored.buffer->sample(8, rb, y);
  EXPECT_EQ(x.indices, y.indices);
  EXPECT_EQ(x.rgb, y.rgb);
  EXPECT_EQ(x.next_depth, y.next_depth);
}

// write_policy (run.keep_best's best/): the trainer and the agent come back for vnhost eval,
// and a resume, which needs the buffer, is refused in one line that says what the file is.
TEST(Checkpoint, APolicyAloneEvaluatesAndRefusesAResume) {
  const fs::path dir = vn::test::fresh_dir("checkpoint") / "best";
  Parts saved(3);
  saved.add(12);
  vn::host::write_policy(dir, saved.state, *saved.agent);
  const auto sections = sections_of(read_file(dir / "checkpoint.bin"));
  ASSERT_EQ(sections.size(), 3u);
  EXPECT_EQ(sections[2].name, "policy");
  Parts restored(9);
  ASSERT_TRUE(vn::host::read_checkpoint(dir, restored.state, *restored.agent, nullptr));
  EXPECT_EQ(restored.state.totals.episodes, 7);
  const vn::Observation obs = vn::test::observation(saved.spec, 0);
  Eigen::VectorXf a, b;
  saved.agent->policy(obs, a);
  restored.agent->policy(obs, b);
  EXPECT_EQ(a, b);
  Parts resumed(5);
  EXPECT_EQ(reading_error(dir, resumed),
            (dir / "checkpoint.bin").string() +
                " holds a policy alone, no replay buffer (run.keep_best's best/): fly it with vnhost eval RUN "
                "--checkpoint " + dir.string() + ", and resume a run from its own folder");
  EXPECT_EQ(resumed.buffer->size(), 0u);
}

TEST(Checkpoint, AFileCutAtOrInsideASectionSaysWhere) {
  const Written w;
  const auto& [dir, file, bytes, sections] = w;
  const std::string name = file.string();
  const auto cut_at = [&](std::size_t size) {
    write_file(file, bytes.substr(0, size));
    Parts into(5);
    return reading_error(dir, into);
  };
  EXPECT_EQ(cut_at(0), name + ": the checkpoint is truncated: it ends before its 'trainer' section");
  for (const std::size_t i : {1, 2}) {
    const Section& s = sections[i];
    EXPECT_EQ(cut_at(s.at), name + ": the checkpoint is truncated: it ends before its '" + s.name + "' section");
    EXPECT_EQ(cut_at(s.at + 3), name + ": the checkpoint is truncated: it ends inside its '" + s.name + "' section");
    EXPECT_EQ(cut_at(s.at - 1),
              name + ": the checkpoint is truncated: it ends inside its '" + sections[i - 1].name + "' section");
  }
  EXPECT_EQ(cut_at(sections[2].payload_at + 40),
            name + ": the checkpoint is truncated: it ends inside its 'buffer' section");
  EXPECT_EQ(cut_at(bytes.size() - 1), name + ": the checkpoint is truncated: it ends inside its 'buffer' section");
  EXPECT_EQ(cut_at(bytes.size()), "(no error)");
}

TEST(Checkpoint, AFlippedByteIsCorruptionWhateverThePartMakesOfIt) {
  const Written w;
  const auto& [dir, file, bytes, sections] = w;
  // The er section inside the buffer's: its header (18 bytes), its first chunk's size, the
  // store's tag (8), then its count of features, which a flip would make a buffer of
  // another shape.
  const std::size_t features_at = sections[2].payload_at + 18 + 4 + 8;
  for (const auto& [at, section] :
       std::vector<std::pair<std::size_t, std::string>>{{sections[0].payload_at + 9, "trainer"},
                                                        {sections[1].payload_at + 30, "agent"},
                                                        {features_at, "buffer"},
                                                        {bytes.size() - 100, "buffer"},
                                                        {bytes.size() - 1, "buffer"}}) {
    std::string flipped = bytes;
    flipped[at] ^= 0x02;
    write_file(file, flipped);
    Parts into(5);
    EXPECT_EQ(reading_error(dir, into), file.string() + ": the checkpoint is corrupted (checksum mismatch): its '" +
                                            section + "' section is not what was written")
        << "byte " << at;
  }
}

TEST(Checkpoint, AForeignFileAndOneOfTheFormatBeforeSayWhatTheyAre) {
  const fs::path dir = vn::test::fresh_dir("checkpoint");
  const fs::path file = dir / "checkpoint.bin";
  Parts into(5);
  write_file(file, "episode,steps,return\n1,10,0.5\n");
  EXPECT_EQ(reading_error(dir, into), file.string() + ": not a VizNav checkpoint (it does not start with VNCKPT02)");

  // As the host wrote it before: "VNCKPT01", the body's size, the counters, the agent's
  // and the buffer's bytes, and the body's FNV-1a hash.
  std::string old = "VNCKPT01";
  const std::uint64_t body = 112;
  old.append(reinterpret_cast<const char*>(&body), 8);
  old += std::string(body + 8, '\0');
  write_file(file, old);
  EXPECT_EQ(reading_error(dir, into),
            file.string() +
                ": the checkpoint was written by an older version of VizNav (in format VNCKPT01; this "
                "build reads VNCKPT02): resume it with the version that wrote it, or start afresh");
}

TEST(Checkpoint, APartThatDoesNotFitSaysWhyInItsOwnWords) {
  const Written w;
  Parts other(5, 60);
  EXPECT_NE(reading_error(w.dir, other).find("er: the checkpoint holds a buffer of capacity 50"), std::string::npos);
}

// What reaches it, and the most the heap grew beyond `base` while it did.
class HeapWatchingSink final : public std::streambuf {
 public:
  static std::size_t heap() {
    const struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
  }
  std::size_t base = heap(), most = 0, bytes = 0;

 protected:
  int_type overflow(int_type c) override {
    xsputn(nullptr, 1);
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    const std::size_t now = heap();
    most = std::max(most, now > base ? now - base : 0);
    return n;
  }
};

TEST(Checkpoint, ABufferIsStreamedWithNoCopyOfItInMemory) {
  Parts parts(3, 1000, vn::test::spec_with_images(64, 64));
  parts.add(1000);  // in episodes of 5 steps: 1200 frames of 20 KB, 24.7 MB
  HeapWatchingSink sink;
  std::ostream file(&sink);
  vn::CheckpointWriter section(file, "buffer", 1);  // as write_checkpoint does
  parts.buffer->save(section.stream());
  section.finish();
  EXPECT_GT(sink.bytes, std::size_t{24'000'000});
  EXPECT_LT(sink.most, std::size_t{2} << 20) << "the heap grew by " << sink.most << " bytes";
}

}  // namespace
