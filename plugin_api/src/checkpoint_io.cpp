#include <xxhash.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <istream>
#include <new>
#include <ostream>
#include <vector>
#include <vn/checkpoint_io.hpp>
#include <vn/error.hpp>

namespace vn {
namespace {

static_assert(std::endian::native == std::endian::little, "checkpoints are little-endian");

constexpr char kMagic[8] = {'V', 'N', 'C', 'K', 'P', 'T', '0', '2'};
constexpr std::size_t kMaxName = 255;
// What a reader takes from the stream below at a time; larger reads go straight to the
// caller's memory.
constexpr std::size_t kReadBuffer = std::size_t{64} << 10;

// XXH3-64, streamed.
class Hash {
 public:
  Hash() : state_(XXH3_createState()) {
    if (!state_ || XXH3_64bits_reset(state_.get()) != XXH_OK) throw std::bad_alloc();
  }
  void add(const void* data, std::size_t n) { XXH3_64bits_update(state_.get(), data, n); }
  std::uint64_t value() const { return XXH3_64bits_digest(state_.get()); }

 private:
  struct Free {
    void operator()(XXH3_state_t* s) const { XXH3_freeState(s); }
  };
  std::unique_ptr<XXH3_state_t, Free> state_;
};

// The header after the magic, as written and hashed: the name's size, the name, the version.
std::string header(std::string_view name, std::uint32_t version) {
  const auto size = static_cast<std::uint32_t>(name.size());
  std::string out(reinterpret_cast<const char*>(&size), sizeof(size));
  out += name;
  out.append(reinterpret_cast<const char*>(&version), sizeof(version));
  return out;
}

}  // namespace

// The payload's stream: whole chunks go to the stream below as they fill, large writes
// straight from the caller's memory.
class CheckpointWriter::Chunks final : public std::streambuf {
 public:
  Chunks(std::ostream& out, std::string_view name, std::uint32_t version)
      : out_(*out.rdbuf()), name_(name), buffer_(kCheckpointChunk), stream_(this) {
    if (name.empty() || name.size() > kMaxName) {
      throw Error("a checkpoint section's name has 1 to 255 bytes, not " + std::to_string(name.size()));
    }
    const std::string h = header(name, version);
    put(kMagic, sizeof(kMagic));
    put(h.data(), h.size());
    hash_.add(h.data(), h.size());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    stream_.exceptions(std::ios::badbit);
  }

  std::ostream& stream() { return stream_; }

  void finish() {
    if (finished_) return;
    flush_full();  // a put of one character fills the buffer without sending it
    chunk(pbase(), static_cast<std::size_t>(pptr() - pbase()));  // the last: fewer than kCheckpointChunk
    const std::uint64_t sum = hash_.value();
    put(&sum, sizeof(sum));
    if (out_.pubsync() != 0) failed();
    finished_ = true;
  }

 protected:
  int_type overflow(int_type c) override {
    flush_full();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  std::streamsize xsputn(const char* s, std::streamsize count) override {
    auto n = static_cast<std::size_t>(count);
    while (n > 0) {
      if (pptr() == pbase() && n >= kCheckpointChunk) {
        chunk(s, kCheckpointChunk);
        s += kCheckpointChunk;
        n -= kCheckpointChunk;
        continue;
      }
      const std::size_t k = std::min(n, static_cast<std::size_t>(epptr() - pptr()));
      std::memcpy(pptr(), s, k);
      pbump(static_cast<int>(k));
      s += k;
      n -= k;
      flush_full();
    }
    return count;
  }

  // A flush writes nothing: every chunk but the last is full.
  int sync() override { return 0; }

 private:
  void flush_full() {
    if (pptr() != epptr()) return;
    chunk(pbase(), kCheckpointChunk);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  void chunk(const char* data, std::size_t n) {
    const auto size = static_cast<std::uint32_t>(n);
    put(&size, sizeof(size));
    put(data, n);
    hash_.add(data, n);
  }
  void put(const void* data, std::size_t n) {
    if (n > 0 && out_.sputn(static_cast<const char*>(data), static_cast<std::streamsize>(n)) !=
                     static_cast<std::streamsize>(n)) {
      failed();
    }
  }
  [[noreturn]] void failed() const {
    throw Error(name_ + ": could not write the checkpoint (the disk is full or the stream is closed)");
  }

  std::streambuf& out_;
  std::string name_;
  Hash hash_;
  std::vector<char> buffer_;
  std::ostream stream_;
  bool finished_ = false;
};

CheckpointWriter::CheckpointWriter(std::ostream& out, std::string_view name, std::uint32_t version)
    : chunks_(std::make_unique<Chunks>(out, name, version)) {}
CheckpointWriter::~CheckpointWriter() = default;

void CheckpointWriter::bytes(const void* data, std::size_t n) {
  chunks_->sputn(static_cast<const char*>(data), static_cast<std::streamsize>(n));
}

std::ostream& CheckpointWriter::stream() { return chunks_->stream(); }

void CheckpointWriter::finish() { chunks_->finish(); }

// The payload's stream: chunk by chunk from the stream below, never reading past the
// section, so the next section starts where this one ends.
class CheckpointReader::Chunks final : public std::streambuf {
 public:
  Chunks(std::istream& in, std::string_view name, std::uint32_t version, std::string who)
      : in_(*in.rdbuf()), name_(name), who_(who.empty() ? std::string(name) : std::move(who)), stream_(this) {
    stream_.exceptions(std::ios::badbit);
    read_header(version);
  }

  std::istream& stream() { return stream_; }

  // Whether the payload has more bytes; reads the next chunk's size when needed, and at
  // the end the hash.
  bool more() {
    while (left_ == 0) {
      if (ended_) return false;
      if (last_chunk_) {
        std::uint64_t stored;
        take(&stored, sizeof(stored));
        ended_ = true;
        intact_ = stored == hash_.value();
        return false;
      }
      std::uint32_t size;
      take(&size, sizeof(size));
      if (size > kCheckpointChunk) fail(corrupted_text("a chunk of its '" + name_ + "' section has a damaged size"));
      left_ = size;
      last_chunk_ = size < kCheckpointChunk;
    }
    return true;
  }

  void throw_if_damaged() {
    if (!damage_.empty()) throw Error(damage_);
    setg(nullptr, nullptr, nullptr);
    while (more()) fill();
    if (!intact_) fail(corrupted_text("checksum mismatch") + ": its '" + name_ + "' section is not what was written");
  }

  void finish() {
    if (gptr() != egptr() || more()) {
      throw_if_damaged();
      throw Error(who_ + ": the checkpoint's '" + name_ + "' section holds more than was read from it: it was " +
                  "written with other settings");
    }
    if (!intact_) throw_if_damaged();
  }

  void ended_early() {
    throw_if_damaged();
    throw Error(who_ + ": the checkpoint's '" + name_ + "' section holds less than is read from it: it was " +
                "written with other settings");
  }

  std::string corrupted_text(const std::string& what) const {
    return who_ + ": the checkpoint is corrupted (" + what + ")";
  }

 protected:
  int_type underflow() override {
    if (gptr() == egptr()) {
      if (!more()) return traits_type::eof();
      fill();
    }
    return traits_type::to_int_type(*gptr());
  }

  std::streamsize xsgetn(char* s, std::streamsize count) override {
    const auto n = static_cast<std::size_t>(count);
    std::size_t got = 0;
    while (got < n) {
      if (gptr() == egptr()) {
        if (!more()) break;
        if (n - got >= kReadBuffer) {
          const std::size_t k = std::min<std::size_t>(left_, n - got);
          take_payload(s + got, k);
          got += k;
          continue;
        }
        fill();
      }
      const std::size_t k = std::min(n - got, static_cast<std::size_t>(egptr() - gptr()));
      std::memcpy(s + got, gptr(), k);
      gbump(static_cast<int>(k));
      got += k;
    }
    return static_cast<std::streamsize>(got);
  }

 private:
  void read_header(std::uint32_t version) {
    char magic[sizeof(kMagic)];
    const std::streamsize got = in_.sgetn(magic, sizeof(magic));
    if (got == 0) fail(who_ + ": the checkpoint is truncated: it ends before its '" + name_ + "' section");
    const auto prefix = static_cast<std::size_t>(got);
    if (prefix < sizeof(magic) && std::memcmp(magic, kMagic, prefix) == 0) truncated();
    if (prefix < sizeof(magic) || std::memcmp(magic, kMagic, sizeof(magic)) != 0)
      foreign(std::string_view(magic, prefix));

    std::uint32_t name_size;
    take(&name_size, sizeof(name_size));
    if (name_size == 0 || name_size > kMaxName) fail(corrupted_text("its section header is damaged"));
    std::string stored(name_size, '\0');
    take(stored.data(), name_size);
    std::uint32_t stored_version;
    take(&stored_version, sizeof(stored_version));
    const std::string h = header(stored, stored_version);
    hash_.add(h.data(), h.size());
    if (stored != name_) {
      throw_if_damaged();
      throw Error(who_ + ": the checkpoint was written by '" + stored + "', not '" + name_ +
                  "'; load it into what wrote it");
    }
    if (stored_version != version) {
      throw_if_damaged();
      const std::string v = std::to_string(stored_version), w = std::to_string(version);
      throw Error(who_ + ": the checkpoint holds " + name_ + " version " + v + ", written by " +
                  (stored_version < version ? "an older" : "a newer") + " version of it; this " + name_ +
                  " reads version " + w + ": resume it with the version that wrote it");
    }
  }

  // Every format VizNav wrote starts with "VN": VNCKPT01 the host's before this one, VNNNCKPT
  // the NN toolkit's, VNERv002 and VNPRv001 the buffers'.
  [[noreturn]] void foreign(std::string_view start) {
    if (start.size() < 2 || start.substr(0, 2) != "VN") {
      fail(who_ + ": not a VizNav checkpoint (it does not start with VNCKPT02)");
    }
    const bool printable = std::all_of(start.begin(), start.end(), [](char c) { return c >= ' ' && c <= '~'; });
    const bool newer = start.substr(0, 6) == "VNCKPT" && start.substr(6) > "02";
    fail(who_ + ": the checkpoint was written by " + (newer ? "a newer" : "an older") + " version of VizNav (in " +
         (printable ? "format " + std::string(start) : std::string("another format")) +
         "; this build reads VNCKPT02): resume it with the version that wrote it, or start afresh");
  }

  [[noreturn]] void truncated() {
    fail(who_ + ": the checkpoint is truncated: it ends inside its '" + name_ + "' section");
  }

  [[noreturn]] void fail(std::string message) {
    damage_ = message;
    throw Error(std::move(message));
  }

  // Exactly n bytes from the stream below, or the error of a truncated section.
  void take(void* to, std::size_t n) {
    if (in_.sgetn(static_cast<char*>(to), static_cast<std::streamsize>(n)) != static_cast<std::streamsize>(n)) {
      truncated();
    }
  }
  void take_payload(char* to, std::size_t n) {
    take(to, n);
    hash_.add(to, n);
    left_ -= static_cast<std::uint32_t>(n);
  }
  // The get area from the current chunk.
  void fill() {
    if (buffer_.empty()) buffer_.resize(kReadBuffer);
    const std::size_t n = std::min<std::size_t>(left_, buffer_.size());
    take_payload(buffer_.data(), n);
    setg(buffer_.data(), buffer_.data(), buffer_.data() + n);
  }

  std::streambuf& in_;
  std::string name_, who_;
  Hash hash_;
  std::vector<char> buffer_;
  std::istream stream_;
  std::uint32_t left_ = 0;   // bytes of the current chunk not yet taken from the stream below
  bool last_chunk_ = false;  // the current chunk is the last
  bool ended_ = false;       // the hash was read
  bool intact_ = false;      // and matched
  std::string damage_;       // the error the section's damage was, once found
};

CheckpointReader::CheckpointReader(std::istream& in, std::string_view name, std::uint32_t version, std::string who)
    : chunks_(std::make_unique<Chunks>(in, name, version, std::move(who))) {}
CheckpointReader::~CheckpointReader() = default;

void CheckpointReader::bytes(void* data, std::size_t n) {
  if (chunks_->sgetn(static_cast<char*>(data), static_cast<std::streamsize>(n)) != static_cast<std::streamsize>(n)) {
    chunks_->ended_early();
  }
}

std::istream& CheckpointReader::stream() { return chunks_->stream(); }

std::string CheckpointReader::rest() {
  std::string out;
  for (std::size_t got = kReadBuffer; got > 0;) {
    const std::size_t at = out.size();
    out.resize(at + kReadBuffer);
    got = static_cast<std::size_t>(chunks_->sgetn(out.data() + at, static_cast<std::streamsize>(kReadBuffer)));
    out.resize(at + got);
  }
  finish();
  return out;
}

void CheckpointReader::finish() { chunks_->finish(); }

void CheckpointReader::throw_if_damaged() { chunks_->throw_if_damaged(); }

void CheckpointReader::corrupted(const std::string& what) const { throw Error(chunks_->corrupted_text(what)); }

}  // namespace vn
