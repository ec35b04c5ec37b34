#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vn/error.hpp>
#include <vn/transition_store.hpp>

namespace vn {
namespace {

constexpr std::size_t kChunkBytes = std::size_t{4} << 20;          // frames are allocated up to 4 MiB at a time
constexpr std::size_t kLine = 64;                                  // bytes in a cache line
constexpr std::uint64_t kStoreTag = 0x31'45'52'4f'54'53'4e'56ULL;  // "VNSTORE1"

// Record layout (see TransitionStore::records_).
constexpr std::size_t kRecordFrame = 0, kRecordReward = 8, kRecordTerminated = 12, kRecordAction = 16;

// Copies n floats. A sample's features or action are a few floats: fixed-size copies the
// compiler turns into moves (two overlapping ones cover 4 to 16) cost far less than a call
// to memcpy, and masked vector stores are slow on some CPUs.
inline void copy_floats(float* to, const float* from, std::size_t n) {
  if (n < 4) {
    if (n > 0) to[0] = from[0];
    if (n > 1) to[1] = from[1];
    if (n > 2) to[2] = from[2];
  } else if (n <= 8) {
    std::memcpy(to, from, 16);
    std::memcpy(to + n - 4, from + n - 4, 16);
  } else if (n <= 16) {
    std::memcpy(to, from, 32);
    std::memcpy(to + n - 8, from + n - 8, 32);
  } else {
    std::memcpy(to, from, 4 * n);
  }
}

constexpr std::size_t align_up(std::size_t n, std::size_t a) { return (n + a - 1) / a * a; }

// What a full buffer holds, `capacity` transitions of `bytes` each (a record and up to 2
// frames: obs and next_obs, consecutive steps sharing theirs), in long double so that no
// capacity overflows the product. Refused before anything is allocated, with the figures,
// rather than a std::bad_alloc here or, worse, after hours of training when it fills.
template <class Describe>
void refuse_more_than_memory(std::size_t capacity, std::size_t bytes, const Describe& describe) {
  const long double full = static_cast<long double>(capacity) * static_cast<long double>(bytes);
  const long double memory = static_cast<long double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
  if (memory > 0 && full > memory) {
    constexpr long double gib = 1024.0L * 1024.0L * 1024.0L;
    char figures[160];
    std::snprintf(figures, sizeof figures, "%.1Lf GiB when full (%zu bytes a transition), more than this machine's %.1Lf GiB",
                  full / gib, bytes, memory / gib);
    throw Error(describe() + ": needs " + figures + "; lower its capacity");
  }
}

// "capacity 1000, 7 features, RGB 64x64x3, depth 64x64x1 up to 100 m, 4 actions", for messages.
std::string shape(std::uint64_t capacity, std::uint64_t features, const ImageSpec& rgb, const ImageSpec& depth,
                  float depth_max, int action_size) {
  auto image = [](const ImageSpec& i) {
    return i.present() ? std::to_string(i.width) + "x" + std::to_string(i.height) + "x" + std::to_string(i.channels)
                       : std::string("none");
  };
  std::ostringstream range;
  range << depth_max;
  return "capacity " + std::to_string(capacity) + ", " + std::to_string(features) + " features, RGB " + image(rgb) +
         ", depth " + image(depth) + (depth.present() ? " up to " + range.str() + " m, " : ", ") +
         std::to_string(action_size) + " actions";
}

}  // namespace

TransitionStore::TransitionStore(const ObservationSpec& observation, int action_size, std::size_t capacity,
                                 std::string owner)
    : spec_(observation),
      action_size_(action_size),
      capacity_(capacity),
      owner_(std::move(owner)),
      features_(static_cast<std::size_t>(observation.features())),
      rgb_bytes_(observation.rgb.size()),
      depth_pixels_(observation.depth.size()) {
  if (capacity_ == 0) throw Error(owner_ + ": capacity must be at least 1 transition");
  if (depth_pixels_ > 0 && !(spec_.depth_max > 0)) {
    throw Error(owner_ +
                ": the env declares a depth image but no depth_max; the buffer stores depth in steps of "
                "depth_max / 65535, so the env's observation spec must give its camera's range in metres");
  }
  depth_step_ = depth_pixels_ > 0 ? spec_.depth_max / 65535.0f : 0.0f;
  // Frames and transitions never straddle a cache line they need not: each line a sample
  // touches is a miss. Up to a line, a power of two; beyond, whole lines.
  auto line_friendly = [](std::size_t n) { return n <= kLine ? std::bit_ceil(n) : align_up(n, kLine); };
  frame_bytes_ = line_friendly(std::max<std::size_t>(4 * features_ + 2 * depth_pixels_ + rgb_bytes_, 4));
  // A power of two, so finding a frame's chunk is a shift; at most a 256th of the
  // capacity, so the spare and the partly used chunks add about 1% at most.
  frames_per_chunk_ = std::min(std::bit_floor(std::max<std::size_t>(kChunkBytes / frame_bytes_, 1)),
                               std::bit_floor(std::max<std::size_t>(capacity_ / 256, 1)));
  chunk_shift_ = std::countr_zero(frames_per_chunk_);
  // Up to 2·capacity frames, and 2 more while an add has not yet dropped the oldest.
  chunks_.resize(std::bit_ceil((2 * capacity_ + 2) / frames_per_chunk_ + 3));
  chunk_mask_ = chunks_.size() - 1;
  record_bytes_ = line_friendly(kRecordAction + 4 * static_cast<std::size_t>(action_size_));
  refuse_more_than_memory(capacity_, record_bytes_ + 2 * frame_bytes_, [&] {
    return owner_ + ": " + shape(capacity_, features_, spec_.rgb, spec_.depth, spec_.depth_max, action_size_);
  });
  records_ = allocate(capacity_ * record_bytes_);
  depth_scratch_.resize(depth_pixels_);
}

TransitionStore::Block TransitionStore::allocate(std::size_t bytes) {
  auto* p = static_cast<std::byte*>(::operator new(bytes, BlockDelete::kAlign));
  // Transitions and frames are read at random: over tens of megabytes in 4 KiB pages most
  // reads also miss the TLB, which 2 MiB pages avoid. A hint only: where the kernel has
  // none to give, the memory works the same.
  constexpr std::uintptr_t kPage = 4096, kHugePage = std::uintptr_t{2} << 20;
  if (bytes >= kHugePage) {
    const auto start = (reinterpret_cast<std::uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kPage - 1);
    madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
  }
  return Block(p);
}

void TransitionStore::check_sizes(const Transition& t) const {
  auto check = [&](const char* what, std::size_t got, std::size_t want) {
    if (got != want) {
      throw Error(owner_ + ": a transition's " + what + " has " + std::to_string(got) + " values, but the env's spec " +
                  "declares " + std::to_string(want) + "; add observations sized by Observation::resize(spec)");
    }
  };
  for (const Observation* o : {&t.obs, &t.next_obs}) {
    check("features", static_cast<std::size_t>(o->features.size()), features_);
    check("RGB image", o->rgb.data.size(), rgb_bytes_);
    check("depth image", o->depth.data.size(), depth_pixels_);
  }
  check("action", static_cast<std::size_t>(t.action.size()), static_cast<std::size_t>(action_size_));
}

void TransitionStore::quantise_depth(const DepthImage& depth, std::uint16_t* out) const {
  const float per_metre = 1.0f / depth_step_;
  const float* __restrict in = depth.data.data();
  for (std::size_t i = 0; i < depth_pixels_; ++i) {
    float x = in[i] * per_metre + 0.5f;  // round to the nearest step
    x = x > 0.0f ? x : 0.0f;             // NaN too
    x = x < 65535.0f ? x : 65535.0f;
    out[i] = static_cast<std::uint16_t>(x);
  }
}

bool TransitionStore::is_last_frame(const Observation& obs) {
  const std::byte* f = frame(frame_end_ - 1);
  // memcmp and memcpy take no null pointer, not even with 0 bytes, and an observation with
  // no features or no camera holds null buffers: those parts are skipped.
  if (features_ > 0 && std::memcmp(f, obs.features.data(), 4 * features_) != 0) return false;
  if (rgb_bytes_ > 0 && std::memcmp(f + 4 * features_ + 2 * depth_pixels_, obs.rgb.data.data(), rgb_bytes_) != 0) {
    return false;
  }
  if (depth_pixels_ == 0) return true;
  quantise_depth(obs.depth, depth_scratch_.data());
  return std::memcmp(f + 4 * features_, depth_scratch_.data(), 2 * depth_pixels_) == 0;
}

std::uint64_t TransitionStore::append_frame(const Observation& obs) {
  const std::uint64_t number = frame_end_;
  Block& chunk = chunks_[(number >> chunk_shift_) & chunk_mask_];
  if (!chunk) chunk = spare_chunk_ ? std::move(spare_chunk_) : allocate(frames_per_chunk_ * frame_bytes_);
  std::byte* f = frame(number);
  if (features_ > 0) std::memcpy(f, obs.features.data(), 4 * features_);
  if (depth_pixels_ > 0) quantise_depth(obs.depth, reinterpret_cast<std::uint16_t*>(f + 4 * features_));
  if (rgb_bytes_ > 0) std::memcpy(f + 4 * features_ + 2 * depth_pixels_, obs.rgb.data.data(), rgb_bytes_);
  ++frame_end_;
  return number;
}

void TransitionStore::drop_unused_chunks() {
  for (; chunk_first_ < (frame_first_ >> chunk_shift_); ++chunk_first_) {
    spare_chunk_ = std::move(chunks_[chunk_first_ & chunk_mask_]);
  }
}

void TransitionStore::add(const Transition& t) {
  check_sizes(t);
  const bool shares = !last_ended_ && is_last_frame(t.obs);
  if (size_ == capacity_) --size_;  // the oldest transition goes; its slot is the new one's
  const std::uint64_t obs = shares ? frame_end_ - 1 : append_frame(t.obs);
  append_frame(t.next_obs);

  std::byte* r = record(next_slot_);
  const float terminated = t.terminated ? 1.0f : 0.0f;
  std::memcpy(r + kRecordFrame, &obs, sizeof(obs));
  std::memcpy(r + kRecordReward, &t.reward, sizeof(float));
  std::memcpy(r + kRecordTerminated, &terminated, sizeof(float));
  std::memcpy(r + kRecordAction, t.action.data(), 4 * static_cast<std::size_t>(action_size_));
  ++end_;
  ++size_;
  next_slot_ = next_slot_ + 1 == capacity_ ? 0 : next_slot_ + 1;
  last_ended_ = t.terminated || t.truncated;

  frame_first_ = obs_frame(slot_of(first_serial()));
  drop_unused_chunks();
}

void TransitionStore::gather(std::span<const std::int64_t> serials, const Returns& returns, Batch& out) const {
  if (returns.steps < 1) {
    throw Error(owner_ + ": an n-step return of " + std::to_string(returns.steps) + " steps; ask for 1 or more");
  }
  const auto n = static_cast<Eigen::Index>(serials.size());
  const auto features = static_cast<Eigen::Index>(features_);
  out.features.resize(features, n);
  out.next_features.resize(features, n);
  out.rgb.resize(static_cast<Eigen::Index>(rgb_bytes_), n);
  out.next_rgb.resize(static_cast<Eigen::Index>(rgb_bytes_), n);
  out.depth.resize(static_cast<Eigen::Index>(depth_pixels_), n);
  out.next_depth.resize(static_cast<Eigen::Index>(depth_pixels_), n);
  out.actions.resize(action_size_, n);
  out.rewards.resize(n);
  out.terminated.resize(n);
  out.discounts.resize(n);
  out.indices.assign(serials.begin(), serials.end());
  next_frames_.resize(serials.size());

  // Three passes, so the memory system fetches many samples' records, then their frames,
  // at once instead of one miss after another.
  for (const std::int64_t serial : serials) __builtin_prefetch(record(slot_of(serial)));
  const std::size_t actions = static_cast<std::size_t>(action_size_);
  float* const to_actions = out.actions.data();
  for (std::size_t k = 0; k < serials.size(); ++k) {
    const std::byte* r = record(slot_of(serials[k]));
    copy_floats(to_actions + k * actions, reinterpret_cast<const float*>(r + kRecordAction), actions);
    std::uint64_t f;
    std::memcpy(&f, r + kRecordFrame, sizeof(f));
    // The return (Returns): the rewards of the transitions after this one while they
    // continue its episode, which they do when their obs is this one's next_obs, the frame
    // after its own (a new episode starts a new frame).
    float reward, terminated, sum = 0, discount = 1;
    std::uint64_t last = f;
    for (int step = 0;;) {
      std::memcpy(&reward, r + kRecordReward, sizeof(float));
      std::memcpy(&terminated, r + kRecordTerminated, sizeof(float));
      sum += discount * reward;
      discount *= returns.gamma;
      const std::int64_t next = serials[k] + ++step;
      if (step == returns.steps || terminated != 0 || next == end_) break;
      const std::byte* after = record(slot_of(next));
      std::uint64_t g;
      std::memcpy(&g, after + kRecordFrame, sizeof(g));
      if (g != last + 1) break;
      r = after;
      last = g;
    }
    out.rewards[static_cast<Eigen::Index>(k)] = sum;
    out.terminated[static_cast<Eigen::Index>(k)] = terminated;
    out.discounts[static_cast<Eigen::Index>(k)] = discount;
    next_frames_[k] = last + 1;
    __builtin_prefetch(frame(f));
    __builtin_prefetch(frame(last + 1));
  }

  // Raw pointers and plain loops: per sample, Eigen's column blocks cost more than the
  // copies of a few features.
  const float depth_step = depth_step_;
  float* const to_features[2] = {out.features.data(), out.next_features.data()};
  float* const to_depth[2] = {out.depth.data(), out.next_depth.data()};
  float* const to_rgb[2] = {out.rgb.data(), out.next_rgb.data()};
  for (std::size_t k = 0; k < serials.size(); ++k) {
    const std::uint64_t frames[2] = {obs_frame(slot_of(serials[k])), next_frames_[k]};
    for (std::size_t next = 0; next < 2; ++next) {
      const std::byte* f = frame(frames[next]);
      copy_floats(to_features[next] + k * features_, reinterpret_cast<const float*>(f), features_);
      if (depth_pixels_ > 0) {
        const auto* __restrict depth = reinterpret_cast<const std::uint16_t*>(f + 4 * features_);
        float* __restrict to = to_depth[next] + k * depth_pixels_;
        for (std::size_t i = 0; i < depth_pixels_; ++i) to[i] = static_cast<float>(depth[i]) * depth_step;
      }
      if (rgb_bytes_ > 0) {
        const auto* __restrict rgb = reinterpret_cast<const std::uint8_t*>(f + 4 * features_ + 2 * depth_pixels_);
        float* __restrict to = to_rgb[next] + k * rgb_bytes_;
        for (std::size_t i = 0; i < rgb_bytes_; ++i) to[i] = rgb_unit(rgb[i]);
      }
    }
  }
}

std::size_t TransitionStore::memory_bytes() const {
  const auto chunks = static_cast<std::size_t>(
                          std::count_if(chunks_.begin(), chunks_.end(), [](const Block& c) { return c != nullptr; })) +
                      (spare_chunk_ ? 1 : 0);
  return sizeof(*this) + capacity_ * record_bytes_ + chunks * frames_per_chunk_ * frame_bytes_ +
         depth_scratch_.capacity() * sizeof(std::uint16_t);
}

void TransitionStore::clear() {
  for (Block& chunk : chunks_) chunk.reset();
  chunk_first_ = 0;
  frame_first_ = frame_end_ = 0;
  end_ = 0;
  size_ = 0;
  next_slot_ = 0;
  last_ended_ = true;
}

void TransitionStore::save(CheckpointWriter& out) const {
  out.value(kStoreTag);
  out.value(static_cast<std::uint64_t>(features_));
  for (const ImageSpec* image : {&spec_.rgb, &spec_.depth}) {
    out.value(image->width);
    out.value(image->height);
    out.value(image->channels);
  }
  out.value(spec_.depth_max);
  out.value(action_size_);
  out.value(static_cast<std::uint64_t>(capacity_));

  out.value(end_);
  out.value(static_cast<std::uint64_t>(size_));
  out.value(static_cast<std::uint8_t>(last_ended_));
  out.value(frame_first_);
  out.value(frame_end_);
  // Kept transitions in serial order: from the oldest's slot to the end, then from 0.
  const std::size_t first_slot = slot_of(first_serial());
  const std::size_t run = std::min(size_, capacity_ - first_slot);
  out.bytes(record(first_slot), run * record_bytes_);
  out.bytes(record(0), (size_ - run) * record_bytes_);
  for (std::uint64_t f = frame_first_; f < frame_end_;) {
    const std::uint64_t chunk_end = (f | (frames_per_chunk_ - 1)) + 1;
    const std::uint64_t last = std::min(chunk_end, frame_end_);
    out.bytes(frame(f), static_cast<std::size_t>(last - f) * frame_bytes_);
    f = last;
  }
}

void TransitionStore::load(CheckpointReader& in) {
  clear();
  try {
    if (in.value<std::uint64_t>() != kStoreTag) in.corrupted("no transition store where one was written");
    const auto features = in.value<std::uint64_t>();
    ImageSpec rgb, depth;
    for (ImageSpec* image : {&rgb, &depth}) {
      image->width = in.value<int>();
      image->height = in.value<int>();
      image->channels = in.value<int>();
    }
    const auto depth_max = in.value<float>();
    const int action_size = in.value<int>();
    const auto capacity = in.value<std::uint64_t>();
    if (features != features_ || !(rgb == spec_.rgb) || !(depth == spec_.depth) ||
        (depth_pixels_ > 0 && depth_max != spec_.depth_max) || action_size != action_size_ || capacity != capacity_) {
      throw Error(owner_ + ": the checkpoint holds a buffer of " +
                  shape(capacity, features, rgb, depth, depth_max, action_size) + ", but this run's is " +
                  shape(capacity_, features_, spec_.rgb, spec_.depth, spec_.depth_max, action_size_) +
                  "; resume with the env and buffer it was saved with");
    }

    const auto end = in.value<std::int64_t>();
    const auto size = in.value<std::uint64_t>();
    const auto last_ended = in.value<std::uint8_t>();
    const auto frame_first = in.value<std::uint64_t>();
    const auto frame_end = in.value<std::uint64_t>();
    const std::uint64_t frames = frame_end - frame_first;
    const bool empty_fits = end == 0 && last_ended == 1 && frames == 0;
    const bool kept_fits = end > 0 && size <= capacity_ && size <= static_cast<std::uint64_t>(end) && last_ended <= 1 &&
                           frame_end >= frame_first && frames >= size + 1 && frames <= 2 * size;
    if (size == 0 ? !empty_fits : !kept_fits) {
      in.corrupted("its counts of transitions and frames do not fit together");
    }
    end_ = end;
    size_ = static_cast<std::size_t>(size);
    next_slot_ = static_cast<std::size_t>(end_) % capacity_;
    last_ended_ = last_ended != 0;
    frame_first_ = frame_end_ = frame_first;

    const std::size_t first_slot = slot_of(first_serial());
    const std::size_t run = std::min(size_, capacity_ - first_slot);
    in.bytes(record(first_slot), run * record_bytes_);
    in.bytes(record(0), (size_ - run) * record_bytes_);
    // Each obs frame is the frame after the one before (shared) or the one after that.
    std::uint64_t expected = frame_first;
    for (std::int64_t s = first_serial(); s < end_; ++s) {
      const std::uint64_t f = obs_frame(slot_of(s));
      if (f != expected && !(s > first_serial() && f == expected + 1)) {
        in.corrupted("transition " + std::to_string(s) + " points to a frame it cannot have");
      }
      expected = f + 1;
    }
    if (size_ > 0 && expected + 1 != frame_end) in.corrupted("the last transition's frames are not the last frames");

    chunk_first_ = frame_first >> chunk_shift_;
    for (std::uint64_t f = frame_first; f < frame_end;) {
      const std::uint64_t last = std::min((f | (frames_per_chunk_ - 1)) + 1, frame_end);
      chunks_[(f >> chunk_shift_) & chunk_mask_] = allocate(frames_per_chunk_ * frame_bytes_);
      frame_end_ = last;
      in.bytes(frame(f), static_cast<std::size_t>(last - f) * frame_bytes_);
      f = last;
    }
  } catch (...) {
    clear();
    throw;
  }
}

}  // namespace vn
