// run.frame_stack: what the agent, its guide and the buffer observe is the env's last k
// camera frames, stacked along the channels, oldest first, with the newest features.
//
// Not in the paper, whose state (Eq. 5) is one frame and so memoryless: an obstacle the
// camera has turned away from, a wall beside the drone as it rounds a house, is gone from
// it, where the scripted depth baseline keeps a map of what it saw. Stacked frames (Mnih et
// al. 2015; DrQ's 3) are the simplest memory a convolutional learner reads; the env and its
// contract (one RGB frame, one depth frame) stay as they are, so that every env gets it.
#pragma once

#include <cstddef>
#include <vector>
#include <vn/spaces.hpp>

namespace vn::host {

// The spec an agent sees of `env` with `frames` stacked: each image `frames` times its
// channels (RGB: frame 1's R, G, B, then frame 2's..., per pixel), the features as they are.
ObservationSpec stacked_spec(const ObservationSpec& env, int frames);

class FrameStack {
 public:
  // frames 1: every observation passes unchanged (the paper's state).
  FrameStack(const ObservationSpec& env, int frames);

  bool active() const { return frames_ > 1; }
  const ObservationSpec& spec() const { return spec_; }

  // A new episode: the next observation pushed fills every frame of the stack, as if the
  // drone had been where it starts for `frames` steps.
  void reset() { filled_ = false; }

  // The env's observation `frame` becomes the newest of the stack; `out` (sized for spec())
  // receives the stack.
  void push(const Observation& frame, Observation& out);

 private:
  template <class Pixel>
  void compose(std::vector<std::vector<Pixel>>& ring, const Image<Pixel>& frame, Image<Pixel>& out);

  int frames_;
  ObservationSpec spec_;
  std::vector<std::vector<std::uint8_t>> rgb_;  // the last `frames` RGB images, newest at newest_
  std::vector<std::vector<float>> depth_;
  std::size_t newest_ = 0;
  bool filled_ = false;
};

}  // namespace vn::host
