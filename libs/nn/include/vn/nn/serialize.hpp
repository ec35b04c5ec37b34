// An agent's learning state (networks, optimiser state, counters) as typed values in a
// section of the SDK's one checkpoint container (vn/checkpoint_io.hpp: vn::CheckpointWriter
// and vn::CheckpointReader, which these wrap), named by the agent ("td3") and versioned by
// it. A writer streams what it is given; a reader reads and checks the whole section
// before any of it is used, so a truncated, corrupted or foreign one is an error that says
// which, and leaves the agent as it was. That is why it holds the section in memory (the
// networks, their targets and Adam's two moments: four copies of the weights): an agent
// that loaded half of a damaged one would go on from a state no run had.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>
#include <vn/checkpoint_io.hpp>

#include "layer.hpp"

namespace vn::nn {

class StateWriter {
 public:
  // Starts the section of `name` in content version `version` on `out`.
  StateWriter(std::ostream& out, std::string_view name, std::uint32_t version) : section_(out, name, version) {}

  void put(std::uint64_t value);
  void put(double value);
  void put(const Matrix& m);                            // rows, cols, then the floats
  void put(const std::vector<Parameter*>& parameters);  // every value, in order

  // Ends the section; throws vn::Error when the stream failed.
  void finish() { section_.finish(); }

 private:
  vn::CheckpointWriter section_;
};

class StateReader {
 public:
  // Reads and verifies a checkpoint that `name` wrote in content version `version`.
  StateReader(std::istream& in, std::string_view name, std::uint32_t version);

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
