#include "outputs/trajectories.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <vn/error.hpp>

#include "files/file_writes.hpp"

namespace vn::host {
namespace {

constexpr std::string_view kHeader = "episode,step,north,east,outcome";

std::ptrdiff_t position(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : it - names.begin();
}

template <class Number>
bool parse(std::string_view text, Number& out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

TrajectoryRecorder::TrajectoryRecorder(const Environment& env, std::size_t keep, std::filesystem::path csv)
    : keep_(keep),
      csv_(std::move(csv)),
      north_(position(env.observation_spec().feature_names, "position_n")),
      east_(position(env.observation_spec().feature_names, "position_e")),
      reached_(position(env.signal_names(), "reached")),
      collided_(position(env.signal_names(), "collided")),
      out_of_bounds_(position(env.signal_names(), "out_of_bounds")) {}

void TrajectoryRecorder::on_step(std::int64_t episode, std::int64_t step, const EnvStep& out, bool last) {
  if (!records()) return;
  if (step == 0) current_ = {episode, Outcome::timed_out, {}};
  current_.points.emplace_back(out.obs.features[north_], out.obs.features[east_]);
  if (!last) return;
  const auto flag = [&](std::ptrdiff_t signal) {
    return signal >= 0 && out.signals[static_cast<std::size_t>(signal)] != 0;
  };
  if (out.terminated) {
    current_.outcome = flag(reached_)         ? Outcome::reached
                       : flag(collided_)      ? Outcome::collided
                       : flag(out_of_bounds_) ? Outcome::out_of_bounds
                                              : Outcome::ended;
  }
  kept_.push_back(std::move(current_));
  if (kept_.size() > keep_) kept_.pop_front();
}

void TrajectoryRecorder::sync() {
  if (records()) write_trajectories(csv_, trajectories());
}

void TrajectoryRecorder::restore(const std::vector<Trajectory>& earlier) {
  if (!records()) return;
  kept_.assign(earlier.begin(), earlier.end());
  while (kept_.size() > keep_) kept_.pop_front();
}

void write_trajectories(const std::filesystem::path& csv, const std::vector<Trajectory>& trajectories) {
  std::string text = std::string(kHeader) + "\n";
  for (const Trajectory& t : trajectories) {
    for (std::size_t step = 0; step < t.points.size(); ++step) {
      // {:.9g}: centimetres within a few kilometres, and short.
      text += fmt::format("{},{},{:.9g},{:.9g},{}\n", t.episode, step, t.points[step].first, t.points[step].second,
                          to_string(t.outcome));
    }
  }
  write_atomically(csv, text);
}

std::vector<Trajectory> read_trajectories(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw Error("cannot read " + csv.string() + "; check the path");
  std::string line;
  if (!std::getline(in, line) || line != kHeader) {
    throw Error(csv.string() + " is not a trajectories.csv: its first line must be '" + std::string(kHeader) + "'");
  }
  std::vector<Trajectory> out;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<std::string_view> fields;
    std::string_view rest = line;
    for (std::size_t comma; (comma = rest.find(',')) != std::string_view::npos; rest.remove_prefix(comma + 1))
      fields.push_back(rest.substr(0, comma));
    fields.push_back(rest);
    std::int64_t episode = 0, step = 0;
    double north = 0, east = 0;
    const std::optional<Outcome> outcome = fields.size() == 5 ? outcome_named(fields[4]) : std::nullopt;
    if (fields.size() != 5 || !parse(fields[0], episode) || !parse(fields[1], step) || !parse(fields[2], north) ||
        !parse(fields[3], east) || !outcome) {
      throw Error(csv.string() + ", line " + std::to_string(number) +
                  ": expected episode,step,north,east,outcome (outcome one of reached, collided, out_of_bounds, "
                  "ended, timed_out), not '" +
                  line + "'");
    }
    if (out.empty() || out.back().episode != episode) out.push_back({episode, *outcome, {}});
    if (step != static_cast<std::int64_t>(out.back().points.size())) {
      throw Error(csv.string() + ", line " + std::to_string(number) + ": step " + std::to_string(step) +
                  " of episode " + std::to_string(episode) + " is out of order (expected step " +
                  std::to_string(out.back().points.size()) + "); the file is damaged");
    }
    out.back().points.emplace_back(north, east);
  }
  return out;
}

FlightMap flight_map(const RunSettings& run, std::vector<Trajectory> flights) {
  if (run.train_worlds.empty() || flights.empty()) return {train_episode_seed(run.seed, 0), std::nullopt, std::move(flights)};
  const std::int64_t index = flights.back().episode - 1;
  return {train_episode_seed(run.seed, index), train_world(run, index), {flights.back()}};
}

}  // namespace vn::host
