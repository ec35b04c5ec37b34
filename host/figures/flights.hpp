// A flight as the pictures draw it: how an episode ended, the drone's path, and what a map
// of flight paths shows. Recorded by outputs/trajectories.hpp, drawn by pictures.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace vn::host {

// How an episode ended: the env's reached, collided or out_of_bounds signal on its last
// step, terminated without any of them (ended), or cut off at the step limit (timed_out).
enum class Outcome { reached, collided, out_of_bounds, ended, timed_out };

std::string_view to_string(Outcome outcome);  // "reached", "timed_out", ...
std::optional<Outcome> outcome_named(std::string_view name);
std::string_view outcome_label(Outcome outcome);  // for a legend: "reached", "timed out", ...

struct Trajectory {
  std::int64_t episode = 0;  // 1-based training episode
  Outcome outcome = Outcome::timed_out;
  std::vector<std::pair<double, double>> points;  // north, east (m) after each step, the reset first
};

// What trajectories.png shows: `flights` over the world of the run's first training
// episode (reset with map_seed); with a world per episode (run.train_worlds), the last
// flight alone over its own world, since each flew another.
struct FlightMap {
  std::uint64_t map_seed;
  std::optional<std::uint64_t> world;
  std::vector<Trajectory> flights;
};

}  // namespace vn::host
