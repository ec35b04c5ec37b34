// Flight paths of training episodes: where the drone was after each step, recorded from the
// observation features position_n and position_e (Eq. 5) for the last N episodes, with how
// each episode ended, and trajectories.csv, the file they are kept in:
//   episode,step,north,east,outcome
// one row per step from the reset (step 0) on, outcome repeated on every row of an episode.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>
#include <vn/environment.hpp>

#include "figures/flights.hpp"
#include "train/run_observer.hpp"
#include "train/trainer.hpp"

namespace vn::host {

// Keeps the flight paths of the last `keep` training episodes, and writes them to `csv`
// whenever the run syncs its files (checkpoints, the end).
class TrajectoryRecorder final : public RunObserver {
 public:
  // `env` must outlive the recorder.
  TrajectoryRecorder(const Environment& env, std::size_t keep, std::filesystem::path csv);

  // Whether the env publishes position_n and position_e (and keep > 0): otherwise nothing
  // is recorded.
  bool records() const { return north_ >= 0 && east_ >= 0 && keep_ > 0; }

  void on_step(std::int64_t episode, std::int64_t step, const EnvStep& out, bool last) override;
  void sync() override;

  // Episodes recorded before (a resumed run's), oldest first; only the last `keep` stay.
  void restore(const std::vector<Trajectory>& earlier);

  // The finished episodes, oldest first.
  std::vector<Trajectory> trajectories() const { return {kept_.begin(), kept_.end()}; }

 private:
  std::size_t keep_;
  std::filesystem::path csv_;
  std::ptrdiff_t north_ = -1, east_ = -1;
  std::ptrdiff_t reached_ = -1, collided_ = -1, out_of_bounds_ = -1;
  std::deque<Trajectory> kept_;
  Trajectory current_;
};

void write_trajectories(const std::filesystem::path& csv, const std::vector<Trajectory>& trajectories);

// What trajectories.png shows of `flights` (figures/flights.hpp says what it holds).
FlightMap flight_map(const RunSettings& run, std::vector<Trajectory> flights);

// Throws vn::Error naming the file and line when it is not a trajectories.csv.
std::vector<Trajectory> read_trajectories(const std::filesystem::path& csv);

}  // namespace vn::host
