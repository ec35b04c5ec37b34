// The one checkpoint container (vn/checkpoint_io.hpp): sections round-trip across chunk
// boundaries and nest; the payload reaches the stream as it is written; a truncated,
// flipped, foreign, older or newer stream is a one-line error that says which.
#include <gtest/gtest.h>

#include <numeric>
#include <sstream>
#include <vector>
#include <vn/checkpoint_io.hpp>

#include "plugin_test_support.hpp"

namespace {
using vn::test::error_of;
constexpr std::size_t kChunk = vn::kCheckpointChunk;

std::vector<char> pattern(std::size_t n) {
  std::vector<char> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<char>(i * 131 + i / 7);
  return v;
}

// A section "test" version 1: a u64, then `payload` through bytes(), then a double through
// the stream.
std::string section(const std::vector<char>& payload) {
  std::stringstream out;
  vn::CheckpointWriter w(out, "test", 1);
  w.value(std::uint64_t{77});
  w.bytes(payload.data(), payload.size());
  w.stream() << 'x';
  w.finish();
  return out.str();
}

// Reads what section() wrote as a part's load() would; "(no error)" when it is whole.
std::string read_error(const std::string& bytes, std::size_t payload, const char* name = "test",
                       std::uint32_t version = 1) {
  return error_of([&] {
    std::stringstream in(bytes);
    vn::CheckpointReader r(in, name, version);
    std::vector<char> back(payload);
    try {
      if (r.value<std::uint64_t>() != 77) r.corrupted("the counter is not 77");
      r.bytes(back.data(), back.size());
      if (r.stream().get() != 'x') r.corrupted("no x");
      r.finish();
    } catch (...) {
      r.throw_if_damaged();
      throw;
    }
  });
}

TEST(CheckpointIo, SectionsRoundTripAcrossChunkBoundaries) {
  // Empty, small, one byte short of a chunk, exactly a chunk (the last chunk is empty),
  // and several chunks with a partial one.
  for (const std::size_t n : {std::size_t{0}, std::size_t{100}, kChunk - 9, kChunk - 8, 3 * kChunk + 5}) {
    const std::vector<char> payload = pattern(n);
    const std::string bytes = section(payload);
    std::stringstream in(bytes);
    vn::CheckpointReader r(in, "test", 1);
    std::vector<char> back(n);
    EXPECT_EQ(r.value<std::uint64_t>(), 77u);
    r.bytes(back.data(), back.size());
    EXPECT_EQ(r.stream().get(), 'x');
    r.finish();
    EXPECT_EQ(back, payload) << n;
    // Header, payload and a size per chunk, and the hash: nothing else.
    const std::size_t data = 8 + n + 1;
    EXPECT_EQ(bytes.size(), 8 + 4 + 4 + 4 + data + 4 * (data / kChunk + 1) + 8) << n;
  }
}

TEST(CheckpointIo, SectionsNestAndFollowOneAnother) {
  std::stringstream file;
  {
    vn::CheckpointWriter outer(file, "agent", 1);
    vn::CheckpointWriter inner(outer.stream(), "td3", 4);
    inner.value(1.5);
    inner.finish();
    outer.finish();
    vn::CheckpointWriter next(file, "buffer", 1);
    next.value(std::int32_t{-3});
    next.finish();
  }
  vn::CheckpointReader outer(file, "agent", 1);
  vn::CheckpointReader inner(outer.stream(), "td3", 4);
  EXPECT_EQ(inner.value<double>(), 1.5);
  inner.finish();
  outer.finish();
  vn::CheckpointReader next(file, "buffer", 1);
  EXPECT_EQ(next.value<std::int32_t>(), -3);
  next.finish();
  EXPECT_EQ(file.rdbuf()->sgetc(), std::char_traits<char>::eof()) << "a reader takes no byte past its section";
}

// Counts what reaches it.
class CountingSink final : public std::streambuf {
 public:
  std::size_t bytes = 0;

 protected:
  int_type overflow(int_type c) override {
    ++bytes;
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    return n;
  }
};

TEST(CheckpointIo, ThePayloadReachesTheStreamAsItIsWritten) {
  CountingSink sink;
  std::ostream out(&sink);
  vn::CheckpointWriter w(out, "buffer", 1);
  const std::vector<char> megabyte = pattern(std::size_t{1} << 20);
  for (int k = 1; k <= 20; ++k) {
    w.bytes(megabyte.data(), megabyte.size());
    // All but what is short of a whole chunk has gone on.
    EXPECT_GE(sink.bytes, k * megabyte.size() - kChunk) << "after " << k << " MiB";
  }
  w.finish();
  EXPECT_GT(sink.bytes, 20 * megabyte.size());
}

TEST(CheckpointIo, ATruncatedSectionSaysSoWhereverItIsCut) {
  const std::string bytes = section(pattern(kChunk + 10));
  EXPECT_EQ(read_error("", kChunk + 10), "test: the checkpoint is truncated: it ends before its 'test' section");
  for (std::size_t cut = 1; cut < bytes.size(); cut += cut < 40 ? 1 : 997) {
    EXPECT_EQ(read_error(bytes.substr(0, cut), kChunk + 10),
              "test: the checkpoint is truncated: it ends inside its 'test' section")
        << "cut at " << cut;
  }
  EXPECT_EQ(read_error(bytes.substr(0, bytes.size() - 1), kChunk + 10),
            "test: the checkpoint is truncated: it ends inside its 'test' section");
}

TEST(CheckpointIo, AFlippedByteIsCorruptionNotAnotherWriterOrVersion) {
  const std::string bytes = section(pattern(300));
  // After the magic (8 bytes): the name's size (4), the name (4), the version (4), the
  // chunk's size (4), the payload, the hash.
  for (std::size_t at = 8; at < bytes.size(); ++at) {
    std::string flipped = bytes;
    flipped[at] ^= 0x04;
    const std::string error = read_error(flipped, 300);
    if ((at >= 8 && at < 12) || (at >= 20 && at < 24)) {
      // A size: a shorter chunk ends the payload early, a longer one runs past the end.
      EXPECT_TRUE(error.rfind("test: the checkpoint is corrupted", 0) == 0 ||
                  error == "test: the checkpoint is truncated: it ends inside its 'test' section")
          << "byte " << at << ": " << error;
    } else {
      EXPECT_EQ(error,
                "test: the checkpoint is corrupted (checksum mismatch): its 'test' section is not what was "
                "written")
          << "byte " << at;
    }
  }
}

TEST(CheckpointIo, ForeignOlderAndNewerStreamsSayWhichTheyAre) {
  EXPECT_EQ(read_error("a text file, not a checkpoint", 0),
            "test: not a VizNav checkpoint (it does not start with VNCKPT02)");
  EXPECT_EQ(read_error(std::string("\x89PNG\r\n\x1a\n", 8), 0),
            "test: not a VizNav checkpoint (it does not start with VNCKPT02)");
  // What VizNav wrote before the one container: the host's file, the NN toolkit's
  // networks, the er and per buffers.
  for (const char* old : {"VNCKPT01", "VNNNCKPT", "VNERv002", "VNPRv001"}) {
    EXPECT_EQ(read_error(std::string(old) + std::string(40, '\0'), 0),
              std::string("test: the checkpoint was written by an older version of VizNav (in format ") + old +
                  "; this build reads VNCKPT02): resume it with the version that wrote it, or start afresh");
  }
  EXPECT_NE(read_error("VNCKPT03" + std::string(40, '\0'), 0).find("written by a newer version of VizNav"),
            std::string::npos);
}

TEST(CheckpointIo, AnotherWriterOrVersionAndAnotherLengthAreErrorsThatSayWhich) {
  const std::string bytes = section(pattern(10));
  EXPECT_EQ(read_error(bytes, 10, "other"),
            "other: the checkpoint was written by 'test', not 'other'; load it into what wrote it");
  EXPECT_EQ(read_error(bytes, 10, "test", 2),
            "test: the checkpoint holds test version 1, written by an older version of it; this test reads version 2: "
            "resume it with the version that wrote it");
  EXPECT_NE(read_error(bytes, 10, "test", 0).find("written by a newer version of it"), std::string::npos);
  // Its payload is 19 bytes: the counter, 10 bytes and the x.
  const auto read_bytes = [&](std::size_t n) {
    return error_of([&] {
      std::stringstream in(bytes);
      vn::CheckpointReader r(in, "test", 1);
      std::vector<char> back(n);
      r.bytes(back.data(), n);
      r.finish();
    });
  };
  EXPECT_EQ(read_bytes(19), "(no error)");
  EXPECT_EQ(
      read_bytes(20),
      "test: the checkpoint's 'test' section holds less than is read from it: it was written with other settings");
  EXPECT_EQ(
      read_bytes(18),
      "test: the checkpoint's 'test' section holds more than was read from it: it was written with other settings");
}

// A stream whose writes fail, as a full disk's do.
class FullSink final : public std::streambuf {
 protected:
  int_type overflow(int_type) override { return traits_type::eof(); }
  std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
};

TEST(CheckpointIo, AFailedWriteIsAnError) {
  FullSink sink;
  std::ostream out(&sink);
  EXPECT_EQ(error_of([&] {
              vn::CheckpointWriter w(out, "er", 1);
              w.finish();
            }),
            "er: could not write the checkpoint (the disk is full or the stream is closed)");
}

}  // namespace
