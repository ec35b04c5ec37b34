// vn::TransitionStore: the compact memory behind the replay buffers. `er` and `per` keep
// their transitions here and differ only in which ones they sample; a buffer of your own
// can do the same.
//
// - Images are kept as bytes: RGB as uint8, depth quantised to uint16 in steps of
//   depth_max / 65535, so a depth read back is within half a step of what was added
//   (0.76 mm at a 100 m range); depths outside [0, depth_max] are clamped to it. Features,
//   actions and rewards are kept as float. At 64x64 RGB + depth a frame is 20 KB plus its
//   features, and with the paper's episodes of 10 steps a transition takes 22.8 KB in all.
// - Observations are kept as frames, in the order they arrive. A transition stores the
//   number of its obs frame; its next_obs is always the frame after it. The next_obs of one
//   transition is the obs of the next one of its episode, so they share that frame: an
//   episode of T steps takes T + 1 frames, not 2T. A new frame starts after a terminated or
//   truncated transition, or when an obs is not the next_obs before it (the store checks),
//   so no sample pairs an observation with a frame of another episode.
// - Transitions are numbered in the order they were added (their serial, which
//   Batch::indices carries). The store keeps the last `capacity` of them; frames live as
//   long as a kept transition uses them. A serial is never reused, so a buffer can tell that
//   a transition was overwritten after it was sampled.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <span>
#include <string>
#include <vector>
#include <vn/checkpoint_io.hpp>
#include <vn/replay_buffer.hpp>
#include <vn/spaces.hpp>

namespace vn {

class TransitionStore {
 public:
  // `owner` names the buffer in error messages ("er"). Throws vn::Error for a capacity of
  // 0, or a depth image without a depth_max.
  TransitionStore(const ObservationSpec& observation, int action_size, std::size_t capacity, std::string owner);

  // Copies `t` in, overwriting the oldest transition once `capacity` are kept. Throws
  // vn::Error when its sizes are not those of the specs.
  void add(const Transition& t);

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }

  // Kept transitions have the serials [first_serial(), end_serial()).
  std::int64_t first_serial() const { return end_ - static_cast<std::int64_t>(size_); }
  std::int64_t end_serial() const { return end_; }

  // Each kept transition has a slot in [0, capacity), the one it overwrote, so a buffer can
  // keep its own data about it (priorities) by slot. slot_of takes a kept serial or
  // end_serial() (the slot the next add fills); serial_at a slot in use.
  // Both without a division, and without a branch the CPU would mispredict half the time.
  std::size_t slot_of(std::int64_t serial) const {
    return wrap(next_slot_ + capacity_ - static_cast<std::size_t>(end_ - serial));
  }
  std::int64_t serial_at(std::size_t slot) const {
    return end_ - static_cast<std::int64_t>(capacity_ - wrap(slot + capacity_ - next_slot_));
  }

  // Writes the transitions numbered `serials` (all held) into `out`, one column each, with
  // the rewards, next observations and discounts of `returns` (an n-step return looks
  // ahead through the transitions of the sample's episode added after it), and the serials
  // into out.indices. out.weights is the buffer's to fill. The matrices are resized only
  // when n or the specs change.
  void gather(std::span<const std::int64_t> serials, const Returns& returns, Batch& out) const;

  // Bytes of memory the store holds (frames, transitions, spare frame memory).
  std::size_t memory_bytes() const;
  std::size_t frames() const { return static_cast<std::size_t>(frame_end_ - frame_first_); }

  // Every kept transition and frame, into the buffer's checkpoint section, straight from
  // the store's memory. A load that throws leaves the store empty.
  void save(CheckpointWriter& out) const;
  void load(CheckpointReader& in);
  void clear();

 private:
  // Uninitialised memory starting on a cache line; blocks of 2 MiB and more are asked to be
  // backed by huge pages.
  struct BlockDelete {
    static constexpr std::align_val_t kAlign{64};
    void operator()(std::byte* p) const { ::operator delete(p, kAlign); }
  };
  using Block = std::unique_ptr<std::byte[], BlockDelete>;
  static Block allocate(std::size_t bytes);

  // x in [0, 2·capacity) to [0, capacity).
  std::size_t wrap(std::size_t x) const { return x - (x >= capacity_ ? capacity_ : 0); }

  // Defined here so they inline into the hot loops of gather() also in a plugin's shared
  // library, where out-of-line functions of default visibility are called through the PLT.
  std::byte* frame(std::uint64_t number) const {
    return chunks_[(number >> chunk_shift_) & chunk_mask_].get() + (number & (frames_per_chunk_ - 1)) * frame_bytes_;
  }
  std::byte* record(std::size_t slot) const { return records_.get() + slot * record_bytes_; }
  std::uint64_t obs_frame(std::size_t slot) const {
    std::uint64_t f;
    std::memcpy(&f, record(slot), sizeof(f));  // at offset 0 of a record
    return f;
  }
  void quantise_depth(const DepthImage& depth, std::uint16_t* out) const;
  bool is_last_frame(const Observation& obs);
  std::uint64_t append_frame(const Observation& obs);
  void drop_unused_chunks();
  void check_sizes(const Transition& t) const;

  ObservationSpec spec_;
  int action_size_;
  std::size_t capacity_;
  std::string owner_;
  std::size_t features_, rgb_bytes_, depth_pixels_;
  float depth_step_;  // metres per depth unit

  // A frame: features (float), depth (uint16), RGB (uint8). Frame f is in chunk
  // f >> chunk_shift_, which is chunks_[(f >> chunk_shift_) & chunk_mask_]: a ring of
  // chunks, null where none is held.
  std::size_t frame_bytes_, frames_per_chunk_;
  int chunk_shift_;
  std::vector<Block> chunks_;
  std::size_t chunk_mask_;
  std::uint64_t chunk_first_ = 0;                  // the oldest chunk held
  Block spare_chunk_;                              // kept so a steady run allocates nothing
  std::uint64_t frame_first_ = 0, frame_end_ = 0;  // frames held: [frame_first_, frame_end_)

  // A transition, by slot: obs frame number (uint64), reward, terminated (0 or 1), action.
  std::size_t record_bytes_;
  Block records_;
  std::int64_t end_ = 0;
  std::size_t size_ = 0;
  std::size_t next_slot_ = 0;  // slot_of(end_), kept so finding a slot takes no division
  bool last_ended_ = true;     // the last transition added was terminated or truncated

  std::vector<std::uint16_t> depth_scratch_;
  mutable std::vector<std::uint64_t> next_frames_;  // gather's scratch: the frame of each sample's s'
};

}  // namespace vn
