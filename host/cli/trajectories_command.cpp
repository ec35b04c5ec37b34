// vnhost trajectories: the flights of a run's last training episodes over its world's map.
#include <fmt/format.h>

#include <vn/error.hpp>

#include "cli/commands.hpp"
#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "experiment/settings.hpp"
#include "figures/pictures.hpp"
#include "outputs/console.hpp"
#include "outputs/trajectories.hpp"
#include "train/trainer.hpp"

namespace vn::host {
namespace fs = std::filesystem;

void trajectories_command(const TrajectoriesOptions& options) {
  const FigureSize size = figure_size(options.size, "--size");
  if (options.last && *options.last < 1) throw Error("--last must be at least 1 episode");
  const fs::path csv = options.run / "trajectories.csv";
  if (!fs::exists(options.run / "config.yaml")) {
    throw Error(options.run.string() + " holds no config.yaml: name the folder of a run");
  }
  if (!fs::exists(csv)) {
    throw Error(options.run.string() +
                " holds no trajectories.csv: its env publishes no position_n and position_e features, or it ran "
                "with run.trajectories=0");
  }
  const ExperimentSpec spec = read_spec(Config::load(options.run / "config.yaml"), Sections::env);
  const RunSettings& run = spec.run;
  const std::int64_t last = options.last ? *options.last : run.trajectories;
  std::vector<Trajectory> paths = read_trajectories(csv);
  if (static_cast<std::int64_t>(paths.size()) > last) paths.erase(paths.begin(), paths.end() - last);
  RunLog log;
  const std::shared_ptr<Environment> env = build_env(spec, log);
  const fs::path png = options.out ? *options.out : options.run / "trajectories.png";
  const FlightMap m = flight_map(run, std::move(paths));
  if (draw_trajectories(*env, m, trajectories_title(run.name, m), size.width, size.height, png, log)) {
    log.info(fmt::format("flight paths of {} episode(s) in {}", m.flights.size(), png.string()));
  }
}

}  // namespace vn::host
