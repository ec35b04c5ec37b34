#include "outputs/tensorboard.hpp"

#include <algorithm>
#include <bit>
#include <boost/crc.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

namespace vn::host {
namespace fs = std::filesystem;
namespace {

// Protocol buffers' wire format: a field is its key (number << 3 | wire type), then a varint
// (type 0), 8 little-endian bytes (type 1), a varint length and the bytes (type 2), or 4
// little-endian bytes (type 5).
enum Wire : unsigned { kVarint = 0, kFixed64 = 1, kBytes = 2, kFixed32 = 5 };

void put_varint(std::string& out, std::uint64_t v) {
  for (; v >= 0x80; v >>= 7) out += static_cast<char>((v & 0x7f) | 0x80);
  out += static_cast<char>(v);
}

void put_key(std::string& out, unsigned field, Wire wire) { put_varint(out, (field << 3) | wire); }

template <class T>
void put_little_endian(std::string& out, T value) {
  static_assert(std::endian::native == std::endian::little, "the event file is little-endian, as this machine");
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

void put_bytes(std::string& out, unsigned field, std::string_view bytes) {
  put_key(out, field, kBytes);
  put_varint(out, bytes.size());
  out += bytes;
}

// The event's header fields: wall_time = 1, step = 2.
std::string event_head(double wall_time, std::int64_t step) {
  std::string event;
  put_key(event, 1, kFixed64);
  put_little_endian(event, wall_time);
  put_key(event, 2, kVarint);
  put_varint(event, static_cast<std::uint64_t>(step));
  return event;
}

double unix_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::optional<std::uint64_t> get_varint(std::string_view bytes, std::size_t& at) {
  std::uint64_t v = 0;
  for (unsigned shift = 0; shift < 64 && at < bytes.size(); shift += 7) {
    const auto b = static_cast<unsigned char>(bytes[at++]);
    v |= std::uint64_t{b & 0x7fu} << shift;
    if (b < 0x80) return v;
  }
  return std::nullopt;
}

// The step of an encoded Event (0 when it has none, as file_version's); none when the
// bytes are not an Event.
std::optional<std::int64_t> event_step(std::string_view event) {
  std::int64_t step = 0;
  for (std::size_t at = 0; at < event.size();) {
    const auto key = get_varint(event, at);
    if (!key) return std::nullopt;
    std::uint64_t skip = 0;
    switch (*key & 7) {
      case kVarint: {
        const auto v = get_varint(event, at);
        if (!v) return std::nullopt;
        if ((*key >> 3) == 2) step = static_cast<std::int64_t>(*v);
        break;
      }
      case kFixed64: skip = 8; break;
      case kFixed32: skip = 4; break;
      case kBytes: {
        const auto length = get_varint(event, at);
        if (!length) return std::nullopt;
        skip = *length;
        break;
      }
      default: return std::nullopt;
    }
    if (skip > event.size() - at) return std::nullopt;
    at += skip;
  }
  return step;
}

std::uint32_t read_u32(std::string_view bytes) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data(), 4);
  return v;
}

}  // namespace

std::uint32_t masked_crc32c(std::string_view bytes) {
  // CRC-32C (Castagnoli: polynomial 0x1EDC6F41, reflected, initial and final XOR all ones).
  boost::crc_optimal<32, 0x1EDC6F41, 0xFFFFFFFF, 0xFFFFFFFF, true, true> crc;
  crc.process_bytes(bytes.data(), bytes.size());
  const std::uint32_t c = crc.checksum();
  return ((c >> 15) | (c << 17)) + 0xa282ead8u;
}

std::string event_record(std::string_view bytes) {
  std::string length;
  put_little_endian(length, static_cast<std::uint64_t>(bytes.size()));
  std::string record = length;
  put_little_endian(record, masked_crc32c(length));
  record += bytes;
  put_little_endian(record, masked_crc32c(bytes));
  return record;
}

std::string scalar_event(double wall_time, std::int64_t step,
                         const std::vector<std::pair<std::string, double>>& scalars) {
  std::string summary;
  for (const auto& [tag, value] : scalars) {
    std::string v;
    put_bytes(v, 1, tag);
    put_key(v, 2, kFixed32);
    put_little_endian(v, static_cast<float>(value));
    put_bytes(summary, 1, v);
  }
  std::string event = event_head(wall_time, step);
  put_bytes(event, 5, summary);
  return event;
}

void keep_events_through_step(const fs::path& file, std::int64_t step) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string kept;
  for (std::size_t at = 0; bytes.size() - at >= 16;) {  // a record is 16 bytes and its data
    const std::string_view length_bytes = std::string_view(bytes).substr(at, 8);
    if (read_u32(bytes.substr(at + 8, 4)) != masked_crc32c(length_bytes)) break;
    std::uint64_t length;
    std::memcpy(&length, length_bytes.data(), 8);
    if (length > bytes.size() - at - 16) break;  // cut short
    const std::string_view event = std::string_view(bytes).substr(at + 12, length);
    if (read_u32(bytes.substr(at + 12 + length, 4)) != masked_crc32c(event)) break;
    const auto event_at = event_step(event);
    if (!event_at) break;
    if (*event_at <= step) kept += bytes.substr(at, 16 + length);
    at += 16 + length;
  }
  write_atomically(file, kept);
}

TensorBoardEvents::TensorBoardEvents(const fs::path& file, const std::vector<std::string>& term_names,
                                     const std::vector<std::string>& stat_names,
                                     const std::vector<std::string>& env_signals, const std::vector<EvalPoint>* evals,
                                     bool append)
    : file_(file, append),
      terms_(term_names),
      stats_(stat_names),
      has_reached_(std::ranges::count(env_signals, "reached") > 0),
      has_collided_(std::ranges::count(env_signals, "collided") > 0),
      has_out_of_bounds_(std::ranges::count(env_signals, "out_of_bounds") > 0),
      evals_(evals),
      evals_written_(evals ? evals->size() : 0) {
  if (!append) {
    std::string event = event_head(unix_seconds(), 0);
    put_bytes(event, 3, "brain.Event:2");
    file_.write(event_record(event));
  }
}

void TensorBoardEvents::write(std::int64_t step, const std::vector<std::pair<std::string, double>>& scalars) {
  file_.write(event_record(scalar_event(unix_seconds(), step, scalars)));
}

void TensorBoardEvents::on_episode(const EpisodeResult& e) {
  std::vector<std::pair<std::string, double>> scalars{{"episode/return", e.total_return},
                                                      {"episode/discounted_return", e.discounted_return},
                                                      {"episode/steps", static_cast<double>(e.steps)},
                                                      {"episode/epsilon", e.epsilon}};
  if (has_reached_) scalars.emplace_back("episode/success", e.success ? 1.0 : 0.0);
  if (has_collided_) scalars.emplace_back("episode/collided", e.collided ? 1.0 : 0.0);
  for (std::size_t i = 0; i < terms_.size() && i < e.terms.size(); ++i) {
    scalars.emplace_back("reward/" + terms_[i], e.terms[i]);
  }
  // learn.csv's empty cells: no learn() call in this episode, so no point.
  for (std::size_t i = 0; i < stats_.size() && i < e.learn_stats.size(); ++i) {
    if (e.learn_calls > 0) scalars.emplace_back("learn/" + stats_[i], e.learn_stats[i]);
  }
  write(e.total_steps, scalars);

  // The evaluation observer comes before this one, so an evaluation after this episode is there.
  for (; evals_ && evals_written_ < evals_->size(); ++evals_written_) {
    const EvalPoint& p = (*evals_)[evals_written_];
    write(p.step, outcome_scalars("eval/", {.return_mean = p.return_mean,
                                            .return_std = p.return_std,
                                            .success_rate = p.success_rate,
                                            .collision_rate = p.collision_rate,
                                            .out_of_bounds_rate = p.out_of_bounds_rate}));
  }
}

void TensorBoardEvents::final_evaluation(std::int64_t step, const EpisodeStats& stats) {
  write(step, outcome_scalars("final_eval/", stats));
  file_.sync();
}

std::vector<std::pair<std::string, double>> TensorBoardEvents::outcome_scalars(const std::string& prefix,
                                                                               const EpisodeStats& s) const {
  std::vector<std::pair<std::string, double>> scalars{{prefix + "return_mean", s.return_mean},
                                                      {prefix + "return_std", s.return_std}};
  if (has_reached_) scalars.emplace_back(prefix + "success_rate", s.success_rate);
  if (has_collided_) scalars.emplace_back(prefix + "collision_rate", s.collision_rate);
  if (has_out_of_bounds_) scalars.emplace_back(prefix + "out_of_bounds_rate", s.out_of_bounds_rate);
  return scalars;
}

}  // namespace vn::host
