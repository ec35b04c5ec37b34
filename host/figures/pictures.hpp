// Pictures of what the drone saw and where it flew, in the style of the learning-curve
// plots (plot.hpp): the camera's RGB image and depth map, the env's top-down map with north
// and east axes in metres and a legend, and that map with the flight paths of episodes.
// All are written as PNG; a folder they go into must exist.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>
#include <vn/environment.hpp>
#include <vn/logger.hpp>

#include "figures/plot.hpp"
#include "figures/flights.hpp"

namespace vn::host {

// Each camera pixel drawn as a square this many pixels wide, so that the longer side of
// the picture is at least 512 pixels.
int default_scale(const ImageSpec& camera);

// rgb.png: the camera's image, each pixel a `scale` × `scale` square.
void write_rgb_picture(const RgbImage& rgb, int scale, const std::filesystem::path& png);

// The depth map in colour, BGR: near surfaces bright yellow, through orange, red and
// purple, to black at depth_max (and the sky).
cv::Mat depth_colours(const DepthImage& depth, float depth_max);

// depth.png: the depth map in colour, each pixel a `scale` × `scale` square, and beside it
// a scale bar from 0 to depth_max in metres: (scale·width + depth_bar_width) × scale·height.
inline constexpr int depth_bar_width = 100;
void write_depth_picture(const DepthImage& depth, float depth_max, int scale, const std::filesystem::path& png);

// The env's top-down map after reset(seed), for a figure of width × height pixels (its
// size is map_area's); false when the env has no map.
bool env_map(Environment& env, std::uint64_t seed, int width, int height, TopDownMap& out);

// Where the map lies in a figure of width × height pixels (a title above, axes left and
// below, a legend right): the size to ask Environment::top_down_map for. Every figure of one
// size puts it in the same place, so map.png and trajectories.png of a size line up.
struct MapArea {
  int x, y, width, height;
};
MapArea map_area(int width, int height);

// At least this many pixels, for the map to be more than a stamp; at most 8192 a side.
inline constexpr int min_figure_width = 400, min_figure_height = 300, max_figure_side = 8192;

// A figure's size from the command line: "900x700" -> {900, 700}, or vn::Error naming `option`.
struct FigureSize {
  int width, height;
};
FigureSize figure_size(const std::string& text, const std::string& option);

// map.png: `map` (as big as map_area(width, height)) under `title`, with its legend.
void write_map_picture(const TopDownMap& map, const std::string& title, int width, int height,
                       const std::filesystem::path& png);

// trajectories.png: `map` faded, and over it each episode's path from its start, oldest
// first, coloured by how it ended and closed by a dot (× for a collision); the legend
// counts the episodes of each outcome, then explains the map.
void write_trajectories_picture(const TopDownMap& map, const std::vector<Trajectory>& trajectories,
                                const std::string& title, int width, int height, const std::filesystem::path& png);

// "run NAME: flight paths of training episodes A to B", the title of trajectories.png.
std::string trajectories_title(const std::string& run_name, const FlightMap& m);

// trajectories.png: the flights of `m` over the map of `env` after select_world(m.world)
// and reset(m.map_seed) (see flight_map), a figure of width × height pixels. When there is
// no path to draw or the env has no map, says so in `log` instead and returns false.
bool draw_trajectories(Environment& env, const FlightMap& m, const std::string& title, int width, int height,
                       const std::filesystem::path& png, Logger& log);

// The colour of an outcome's paths: green reached, red collided, purple out of bounds,
// grey ended otherwise, blue timed out.
Rgb outcome_colour(Outcome outcome);

// Writes `bgr` as a PNG; throws vn::Error saying why it could not.
void write_png(const cv::Mat& bgr, const std::filesystem::path& png);

}  // namespace vn::host
