// Versioned binary checkpoints with a checksum, for networks, optimiser state and counters.
//
// Layout (little-endian): the magic "VNNNCKPT", the format version (u32), the writer's
// name (u32 length, bytes: e.g. "td3"), the writer's own content version (u32), the
// payload size (u64), the payload, and the payload's FNV-1a 64-bit hash. The whole file is
// read and checked before any of it is used, so a truncated, corrupted or foreign file is
// an error that says which, and leaves the reader as it was.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "layer.hpp"

namespace vn::nn {

class CheckpointWriter {
 public:
  void put(std::uint64_t value);
  void put(double value);
  void put(const Matrix& m);                            // rows, cols, then the floats
  void put(const std::vector<Parameter*>& parameters);  // every value, in order

  void write(std::ostream& out, std::string_view name, std::uint32_t version) const;

 private:
  std::string payload_;
};

class CheckpointReader {
 public:
  // Reads and verifies a checkpoint that `name` wrote in content version `version`.
  CheckpointReader(std::istream& in, std::string_view name, std::uint32_t version);

  std::uint64_t u64();
  double f64();
  // Reads into `m`, whose shape must be the stored one: another shape means another
  // architecture, which is an error, not a silent resize.
  void get(Matrix& m);
  void get(const std::vector<Parameter*>& parameters);

  // Throws unless every byte was read.
  void finish() const;

 private:
  void take(void* to, std::size_t bytes);
  std::string name_;
  std::string payload_;
  std::size_t at_ = 0;
};

}  // namespace vn::nn
