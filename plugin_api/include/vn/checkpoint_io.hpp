// vn::CheckpointWriter and vn::CheckpointReader: the one container every checkpoint is
// written in. A run's checkpoint.bin, an agent's networks (vn::nn's CheckpointWriter) and a
// buffer's transitions (vn::TransitionStore) are all sections of it. A section is streamed:
// what a part writes goes to the stream as it is written, with no copy of it in memory
// (a checkpoint of 100,000 camera transitions is 2.2 GB), and a reader checks it as it
// reads, so a damaged, truncated or foreign stream is a one-line vn::Error that says which.
//
// A section, little-endian:
//   "VNCKPT02"        magic and container format (2)
//   u32 n, n bytes    the name of what wrote it ("trainer", "td3", "er"), at most 255 bytes
//   u32               the writer's own version of what the payload holds
//   chunks            the payload, as chunks of a u32 size and that many bytes: every chunk
//                     holds kCheckpointChunk bytes but the last, which holds fewer (maybe 0)
//   u64               XXH3-64 of the name's size, the name, the version and the payload
// A payload may hold sections of its own: the host's "agent" section holds what the agent
// wrote, which for td3 is a "td3" section. Before format 2 each part had a format of its
// own; a reader says those were written by an older version.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

namespace vn {

inline constexpr std::uint32_t kCheckpointFormat = 2;
inline constexpr std::size_t kCheckpointChunk = std::size_t{256} << 10;

class CheckpointWriter {
 public:
  // Starts a section of `name` in content version `version` on `out`.
  CheckpointWriter(std::ostream& out, std::string_view name, std::uint32_t version);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  void bytes(const void* data, std::size_t n);
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof(T));
  }
  // The payload as a stream, for what writes to a std::ostream (Agent::save). Errors of
  // the stream below are thrown from its writes, not left in its state.
  std::ostream& stream();

  // Ends the section: its last chunk and its hash. Throws vn::Error when a write failed.
  void finish();

 private:
  class Chunks;
  std::unique_ptr<Chunks> chunks_;
};

// Reads what a CheckpointWriter wrote. `who` starts every message (the section's name when
// empty): "er: the checkpoint is truncated: it ends inside its 'er' section".
class CheckpointReader {
 public:
  // Reads a section's header. Throws vn::Error for a stream that is not a section, one of
  // an older or newer format, or one that another writer wrote or another version of it.
  CheckpointReader(std::istream& in, std::string_view name, std::uint32_t version, std::string who = {});
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  // Throws vn::Error unless the payload holds `n` more bytes.
  void bytes(void* data, std::size_t n);
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    bytes(&v, sizeof(T));
    return v;
  }
  // The payload as a stream that ends where the payload does, for what reads from a
  // std::istream (Agent::load). A damaged section throws vn::Error from its reads.
  std::istream& stream();

  // The rest of the payload, its hash checked: for a reader that wants to know that a
  // section is whole before it uses any of it.
  std::string rest();

  // Throws vn::Error unless the payload was read to its end and its hash matches.
  void finish();

  // For a catch block around what reads the payload: a damaged byte can make a reader fail
  // in a way that blames something else, so this reads the rest of the section and throws
  // the section's own error when it is truncated or its hash does not match; else returns.
  void throw_if_damaged();

  // A vn::Error saying the checkpoint is corrupted, and `what` is wrong with it.
  [[noreturn]] void corrupted(const std::string& what) const;

 private:
  class Chunks;
  std::unique_ptr<Chunks> chunks_;
};

}  // namespace vn
