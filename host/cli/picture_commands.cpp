// vnhost snapshot and vnhost trajectories: pictures of an env's world at the start of a
// run, and of the flights of a run's last training episodes.
#include <fmt/format.h>

#include <charconv>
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
namespace {

struct Size {
  int width, height;
};

// "900x700" -> {900, 700}, at least min_figure_width × min_figure_height.
Size figure_size(const std::string& text, const std::string& option) {
  const auto x = text.find('x');
  Size size{0, 0};
  const auto whole = [](std::string_view s, int& out) {
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), out);
    return error == std::errc() && end == s.data() + s.size();
  };
  if (x == std::string::npos || !whole(std::string_view(text).substr(0, x), size.width) ||
      !whole(std::string_view(text).substr(x + 1), size.height) || size.width < min_figure_width ||
      size.height < min_figure_height || size.width > 8192 || size.height > 8192) {
    throw Error(fmt::format("{} must be WIDTHxHEIGHT in pixels, from {}x{} to 8192x8192, e.g. 900x700; not '{}'",
                            option, min_figure_width, min_figure_height, text));
  }
  return size;
}

std::string env_name(const Config& config) { return fs::path(config.root()["env"]["plugin"].Scalar()).stem().string(); }

}  // namespace

void snapshot_command(const SnapshotOptions& options) {
  const Size size = figure_size(options.map_size, "--map-size");
  if (options.scale < 0) throw Error("--scale must be a whole number of picture pixels per camera pixel, at least 1");
  Config config = Config::load(fs::is_directory(options.config) ? options.config / "config.yaml" : options.config);
  for (const auto& assignment : options.sets) config.set(assignment);
  RunLog log;
  const std::shared_ptr<Environment> env = build_env(config, log);
  const std::string name = env_name(config);
  const std::uint64_t seed = read_run(config).seed;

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
    write_map_picture(map, fmt::format("{}: the world at the start of training (run.seed {})", name, seed), size.width,
                      size.height, options.out / "map.png");
    written += " map.png";
  } else {
    log.info("env '" + name + "' draws no top-down map: no map.png");
  }
  log.info("snapshot in " + options.out.string() + "/:" + written);
}

void trajectories_command(const TrajectoriesOptions& options) {
  const Size size = figure_size(options.size, "--size");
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
  const Config config = Config::load(options.run / "config.yaml");
  const RunSettings run = read_run(config);
  const std::int64_t last =
      options.last ? *options.last : read_params(config, "run", run_schema(), "the run", "").integer("trajectories");
  std::vector<Trajectory> paths = read_trajectories(csv);
  if (static_cast<std::int64_t>(paths.size()) > last) paths.erase(paths.begin(), paths.end() - last);
  RunLog log;
  const std::shared_ptr<Environment> env = build_env(config, log);
  const fs::path png = options.out ? *options.out : options.run / "trajectories.png";
  if (draw_trajectories(*env, run.seed, paths, trajectories_title(run.name, paths), size.width, size.height, png,
                        log)) {
    log.info(fmt::format("flight paths of {} episode(s) in {}", paths.size(), png.string()));
  }
}

}  // namespace vn::host
