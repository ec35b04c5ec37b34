// vnhost snapshot: pictures of an env's world at the start of a run.
#include <fmt/format.h>

#include <algorithm>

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
void snapshot_command(const SnapshotOptions& options) {
  const FigureSize size = figure_size(options.map_size, "--map-size");
  const ExperimentSpec experiment = read_spec(load_config(options.config, options.sets), Sections::env);
  RunLog log;
  const std::shared_ptr<Environment> env = build_env(experiment, log);
  const std::string name = fs::path(experiment.env.written).stem().string();
  const RunSettings& run = experiment.run;
  const std::uint64_t seed = run.seed;
  const std::optional<std::uint64_t> world = options.world_seed ? options.world_seed : train_world(run, 0);
  if (world && !env->select_world(*world)) {
    throw Error("env '" + name + "' has one world: --world-seed (or run.train_worlds) needs an env that generates " +
                "its world from a seed (neighborhood, city) with no world_file");
  }

  EnvStep step;
  env->prepare_step(step);
  env->reset(train_episode_seed(seed, 0), step);
  TopDownMap map;
  const MapArea area = map_area(size.width, size.height);
  const bool has_map = env->top_down_map(area.width, area.height, map);
  const ObservationSpec& spec = env->observation_spec();
  if (!spec.rgb.present() && !spec.depth.present() && !has_map) {
    throw Error("env '" + name + "' has no camera images and draws no top-down map: there is nothing to picture");
  }

  // A picture's longer side is scale × the camera's (the depth picture has its scale bar
  // beside it): refused here, before the folder exists, rather than failing inside OpenCV.
  const int camera_side = std::max({spec.rgb.width, spec.rgb.height, spec.depth.width, spec.depth.height});
  if (options.scale > 0 && camera_side > 0 &&
      static_cast<std::int64_t>(options.scale) * camera_side + depth_bar_width > max_figure_side) {
    throw Error(fmt::format("--scale {} makes pictures of {} px a side from this {} px camera; pictures are at most {} "
                            "px a side: --scale at most {}",
                            options.scale, static_cast<std::int64_t>(options.scale) * camera_side, camera_side,
                            max_figure_side, (max_figure_side - depth_bar_width) / camera_side));
  }
  std::error_code ec;
  fs::create_directories(options.out, ec);
  if (ec) throw Error("cannot create the folder " + options.out.string() + ": " + ec.message());
  std::string written;
  if (spec.rgb.present()) {
    write_rgb_picture(step.obs.rgb, options.scale > 0 ? options.scale : default_scale(spec.rgb),
                      options.out / "rgb.png");
    written += " rgb.png";
  } else {
    log.info("env '" + name + "' observes no RGB image: no rgb.png");
  }
  if (spec.depth.present()) {
    write_depth_picture(step.obs.depth, spec.depth_max, options.scale > 0 ? options.scale : default_scale(spec.depth),
                        options.out / "depth.png");
    written += " depth.png";
  } else {
    log.info("env '" + name + "' observes no depth map (with the drone envs: env.params.depth is false): no depth.png");
  }
  if (has_map) {
    const std::string title = world ? fmt::format("{}: world {} (run.seed {})", name, *world, seed)
                                    : fmt::format("{}: the world at the start of training (run.seed {})", name, seed);
    write_map_picture(map, title, size.width, size.height, options.out / "map.png");
    written += " map.png";
  } else {
    log.info("env '" + name + "' draws no top-down map: no map.png");
  }
  log.info("snapshot in " + options.out.string() + "/:" + written);
}

}  // namespace vn::host
