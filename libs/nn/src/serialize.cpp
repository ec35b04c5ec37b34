#include "vn/nn/serialize.hpp"

#include <cstring>
#include <vn/error.hpp>

namespace vn::nn {
namespace {

std::string shape(Eigen::Index rows, Eigen::Index cols) { return std::to_string(rows) + "×" + std::to_string(cols); }

}  // namespace

void StateWriter::put(std::uint64_t value) { section_.value(value); }

void StateWriter::put(double value) { section_.value(value); }

void StateWriter::put(const Matrix& m) {
  put(static_cast<std::uint64_t>(m.rows()));
  put(static_cast<std::uint64_t>(m.cols()));
  section_.bytes(m.data(), static_cast<std::size_t>(m.size()) * sizeof(float));
}

void StateWriter::put(const std::vector<Parameter*>& parameters) {
  for (const Parameter* p : parameters) put(p->value);
}

StateReader::StateReader(std::istream& in, std::string_view name, std::uint32_t version)
    : name_(name), payload_(vn::CheckpointReader(in, name, version).rest()) {}

void StateReader::take(void* to, std::size_t bytes) {
  if (payload_.size() - at_ < bytes) {
    throw Error(name_ + ": the checkpoint holds less than this agent needs: it was saved with other params");
  }
  std::memcpy(to, payload_.data() + at_, bytes);
  at_ += bytes;
}

std::uint64_t StateReader::u64() {
  std::uint64_t value;
  take(&value, sizeof(value));
  return value;
}

double StateReader::f64() {
  double value;
  take(&value, sizeof(value));
  return value;
}

void StateReader::get(Matrix& m) {
  const auto rows = static_cast<Eigen::Index>(u64()), cols = static_cast<Eigen::Index>(u64());
  if (rows != m.rows() || cols != m.cols()) {
    throw Error(name_ + ": the checkpoint holds a " + shape(rows, cols) + " matrix where this agent has " +
                shape(m.rows(), m.cols()) +
                ": it was saved with another architecture or observation; load it with the params, env and "
                "run.frame_stack it was trained with");
  }
  take(m.data(), static_cast<std::size_t>(m.size()) * sizeof(float));
}

void StateReader::get(const std::vector<Parameter*>& parameters) {
  for (Parameter* p : parameters) get(p->value);
}

void StateReader::finish() const {
  if (at_ != payload_.size()) {
    throw Error(name_ + ": the checkpoint holds more than this agent reads: it was saved with other params");
  }
}

}  // namespace vn::nn
