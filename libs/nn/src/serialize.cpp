#include "vn/nn/serialize.hpp"

#include <cstring>
#include <istream>
#include <ostream>
#include <vn/error.hpp>

namespace vn::nn {
namespace {

constexpr char kMagic[8] = {'V', 'N', 'N', 'N', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kFormat = 1;

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

template <class T>
void append(std::string& to, const T& value) {
  to.append(reinterpret_cast<const char*>(&value), sizeof(value));
}

template <class T>
bool read(std::istream& in, T& value) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&value), sizeof(value)));
}

std::string shape(Eigen::Index rows, Eigen::Index cols) { return std::to_string(rows) + "×" + std::to_string(cols); }

}  // namespace

void CheckpointWriter::put(std::uint64_t value) { append(payload_, value); }

void CheckpointWriter::put(double value) { append(payload_, value); }

void CheckpointWriter::put(const Matrix& m) {
  put(static_cast<std::uint64_t>(m.rows()));
  put(static_cast<std::uint64_t>(m.cols()));
  payload_.append(reinterpret_cast<const char*>(m.data()), static_cast<std::size_t>(m.size()) * sizeof(float));
}

void CheckpointWriter::put(const std::vector<Parameter*>& parameters) {
  for (const Parameter* p : parameters) put(p->value);
}

void CheckpointWriter::write(std::ostream& out, std::string_view name, std::uint32_t version) const {
  std::string header(kMagic, sizeof(kMagic));
  append(header, kFormat);
  append(header, static_cast<std::uint32_t>(name.size()));
  header.append(name);
  append(header, version);
  append(header, static_cast<std::uint64_t>(payload_.size()));
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(payload_.data(), static_cast<std::streamsize>(payload_.size()));
  const std::uint64_t hash = fnv1a(payload_);
  out.write(reinterpret_cast<const char*>(&hash), sizeof(hash));
  if (!out) throw Error(std::string(name) + ": could not write the checkpoint (disk full or stream closed?)");
}

CheckpointReader::CheckpointReader(std::istream& in, std::string_view name, std::uint32_t version) : name_(name) {
  const std::string who = name_ + ": ";
  char magic[sizeof(kMagic)];
  std::uint32_t format = 0, name_size = 0, stored_version = 0;
  if (!in.read(magic, sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(magic)) != 0 || !read(in, format)) {
    throw Error(who + "this is not a network checkpoint (it does not start with VNNNCKPT)");
  }
  if (format != kFormat) {
    throw Error(who + "the checkpoint has container format " + std::to_string(format) + "; this build reads format " +
                std::to_string(kFormat));
  }
  if (!read(in, name_size) || name_size > 256) throw Error(who + "the checkpoint is truncated or corrupted");
  std::string stored_name(name_size, '\0');
  if (!in.read(stored_name.data(), name_size)) throw Error(who + "the checkpoint is truncated");
  if (stored_name != name_) {
    throw Error(who + "the checkpoint was written by '" + stored_name + "', not '" + name_ +
                "'; load it into the plugin that wrote it");
  }
  std::uint64_t size = 0;
  if (!read(in, stored_version) || !read(in, size)) throw Error(who + "the checkpoint is truncated");
  if (stored_version != version) {
    throw Error(who + "the checkpoint is version " + std::to_string(stored_version) + "; this plugin reads version " +
                std::to_string(version) + ": load it with the plugin version that wrote it");
  }
  payload_.resize(size);
  in.read(payload_.data(), static_cast<std::streamsize>(size));
  const auto got = static_cast<std::uint64_t>(in.gcount());
  std::uint64_t hash = 0;
  if (got != size || !read(in, hash)) {
    throw Error(who + "the checkpoint is truncated: " + std::to_string(got) + " of its " + std::to_string(size + 8) +
                " payload and checksum bytes are there");
  }
  if (hash != fnv1a(payload_))
    throw Error(who + "the checkpoint is corrupted: its checksum does not match its contents");
}

void CheckpointReader::take(void* to, std::size_t bytes) {
  if (payload_.size() - at_ < bytes) {
    throw Error(name_ + ": the checkpoint holds less than this agent needs: it was saved with other params");
  }
  std::memcpy(to, payload_.data() + at_, bytes);
  at_ += bytes;
}

std::uint64_t CheckpointReader::u64() {
  std::uint64_t value;
  take(&value, sizeof(value));
  return value;
}

double CheckpointReader::f64() {
  double value;
  take(&value, sizeof(value));
  return value;
}

void CheckpointReader::get(Matrix& m) {
  const auto rows = static_cast<Eigen::Index>(u64()), cols = static_cast<Eigen::Index>(u64());
  if (rows != m.rows() || cols != m.cols()) {
    throw Error(name_ + ": the checkpoint holds a " + shape(rows, cols) + " matrix where this agent has " +
                shape(m.rows(), m.cols()) +
                ": it was saved with another architecture or env; load it with the params and env it was trained with");
  }
  take(m.data(), static_cast<std::size_t>(m.size()) * sizeof(float));
}

void CheckpointReader::get(const std::vector<Parameter*>& parameters) {
  for (Parameter* p : parameters) get(p->value);
}

void CheckpointReader::finish() const {
  if (at_ != payload_.size()) {
    throw Error(name_ + ": the checkpoint holds more than this agent reads: it was saved with other params");
  }
}

}  // namespace vn::nn
