// vn::Environment: a world the agent acts in (Algorithm 1, lines 10-11 and 17-18).
#pragma once

#include <cstdint>
#include <string>
#include <vector>
#include <vn/plugin_base.hpp>
#include <vn/spaces.hpp>

namespace vn {

// What reset and step write: the new observation, the signals reward terms read, and
// whether the episode reached a terminal state (goal, collision). Truncation at the step
// limit is the host's business (run.max_steps), kept apart so agents can bootstrap
// through time limits.
struct EnvStep {
  Observation obs;
  Signals signals;
  bool terminated = false;
};

// A picture of a world from above, for snapshots and flight-path maps: north up, east to
// the right, square pixels; the top row's upper edge lies at north_max and the left
// column's left edge at east_min (m, the env's frame). `legend` says what the colours mean
// (building, road, car, start, destination, ...): the classes the picture shows.
struct TopDownMap {
  struct Key {
    std::string label;
    std::uint8_t r, g, b;
  };
  RgbImage image;
  double north_min = 0, north_max = 0, east_min = 0, east_max = 0;
  std::vector<Key> legend;
};

class Environment : public Plugin {
 public:
  virtual const ObservationSpec& observation_spec() const = 0;
  virtual const ActionSpec& action_spec() const = 0;
  virtual const std::vector<std::string>& signal_names() const = 0;

  // Both calls write into `out`, which arrives sized for observation_spec() and
  // signal_names() (prepare_step), so a step allocates nothing. It is not cleared between
  // calls: the host hands in the EnvStep of an earlier step (it reuses two, alternately),
  // still holding that step's features, signals, images and `terminated`. So reset and
  // step write every field of `out`, `terminated` included (false as well as true), and
  // read none of it: a flag set once and never cleared ends every later episode after one
  // step. vn-conform hands in poisoned EnvSteps to check (Env.ResetAndStepOverwriteEveryField).

  // Starts an episode. The same seed gives the same episode, so the host hands each
  // episode its own seed and an env keeps no random state across episodes.
  virtual void reset(std::uint64_t seed, EnvStep& out) = 0;

  // Applies `action` (within action_spec's bounds). Stepping a terminated episode without
  // a reset throws vn::Error.
  virtual void step(const Eigen::VectorXf& action, EnvStep& out) = 0;

  // Optional: fly the world generated from `world_seed` from the next reset() on, for runs
  // that draw a world per episode (run.train_worlds, run.eval_worlds). A world is its
  // seed's alone: the same seed gives the same world whatever worlds came before, so an
  // episode is its (world seed, seed) pair's. False: this env has one world, and ignores it.
  virtual bool select_world(std::uint64_t /*world_seed*/) { return false; }

  // Optional: how hard the task is, for a curriculum (run.curriculum): 1 is the task as
  // configured, 0 the easiest the env offers, and what changes in between is the env's to
  // say in its schema (the drone envs shorten the route). It holds from the next
  // select_world() on, until set again; evaluation is always at 1. False: this env has one
  // difficulty, and ignores it.
  virtual bool set_difficulty(double /*level*/) { return false; }

  // Optional: the world seen from above at this moment (moving bodies where they are now)
  // with the episode's start and destination, `width` × `height` pixels covering the whole
  // world, for snapshots and flight-path maps. False: this env has no map.
  virtual bool top_down_map(int /*width*/, int /*height*/, TopDownMap& /*out*/) const { return false; }

  // Sizes `out` for this env's specs and signals.
  void prepare_step(EnvStep& out) const {
    out.obs.resize(observation_spec());
    out.signals.assign(signal_names().size(), 0.0);
    out.terminated = false;
  }
};

}  // namespace vn
