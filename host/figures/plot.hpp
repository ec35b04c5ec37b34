// Learning-curve plots as in the VizNav paper's Figures 8-12: for each curve, every run
// (seed) is smoothed over episodes, the mean across runs is drawn as a line and the spread
// across runs as a translucent band of the same colour; the figure is written as a PNG.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vn::host {

// One line of the plot: one variant, or one run.
struct Curve {
  std::string label;  // legend text
  // y for episode 1, 2, 3, ... one vector per run; runs may differ in length and only the
  // episodes every run has are plotted. Non-finite values (NaN for a missing episode) are skipped.
  std::vector<std::vector<double>> runs;
  // Optional, for plots against environment steps: per run, the steps taken by the end of
  // each of its episodes.
  std::vector<std::vector<double>> steps;
  // Its colour and dash (curve_colour's index); none: its position in the plot. A report
  // gives each variant one, so that a variant looks the same in every figure of it.
  std::optional<std::size_t> style;
  // Optional, for a curve of one run of sparse measurements (evaluations during training,
  // held from one to the next): the entries where it was measured, drawn as dots, and its
  // spread at each entry (the std over an evaluation's episodes), drawn as mean ± spread
  // whatever PlotOptions::band says.
  std::vector<std::size_t> marks;
  std::vector<double> spread;
};

struct PlotOptions {
  enum class Band { none, min_max, std };  // std: mean ± 1 standard deviation across runs

  std::string title;
  std::string x_label = "episode";
  std::string y_label = "discounted return";
  int smooth = 10;    // trailing moving-average window in episodes; 1 = no smoothing
  double x_step = 1;  // entry i of a curve is at x = (i + 1)·x_step: episodes, or steps (resample_to_steps)
  Band band = Band::min_max;
  int width = 1000, height = 600;  // of the PNG, in pixels; at least 400x300
};

// The plotted numbers of one curve, one entry per episode of the runs' common prefix; NaN
// where no run has a finite value. low == high == mean where only one run does.
struct CurveSummary {
  std::vector<double> mean, low, high;
};

// Trailing moving average: entry i is the mean of the finite values among y[i-window+1 .. i],
// so the first entries average over the episodes that exist so far; NaN if there are none.
std::vector<double> smooth(const std::vector<double>& y, int window);

// Tick positions inside [low, high]: the multiples of the smallest step of the form
// {1, 2, 5}·10^k that gives at most max_ticks of them.
std::vector<double> nice_ticks(double low, double high, int max_ticks);

// The curves against environment steps rather than episodes, as papers and rl-zoo compare
// runs: each run smoothed over `smooth` episodes, then read at `points` steps spread evenly
// up to the shortest run's total, each point taking the last episode that ended by then
// (NaN before the first). Every run needs its `steps`. Returns the steps between points,
// the plot's x_step (plot with smooth 1: the runs are smoothed already). A curve's spread
// is read as its run is; each mark goes to the first point at or after its episode's end.
double resample_to_steps(std::vector<Curve>& curves, int smooth, int points);

// Each run smoothed, then per episode the mean across runs and the band edges (a curve's
// spread, where it has one, gives them instead).
CurveSummary summarize(const Curve& curve, int smooth_window, PlotOptions::Band band);

// The colour of the curve at this position in the list; colours repeat after
// curve_palette_size curves, which are then told apart by dashed and dotted lines.
struct Rgb {
  std::uint8_t r, g, b;
};
Rgb curve_colour(std::size_t index);
inline constexpr std::size_t curve_palette_size = 10;

// Draws the curves and writes the figure to png (its folder must exist). Throws vn::Error
// when no curve has a finite value to plot, the options are unusable or png cannot be written.
void write_learning_curves(const std::vector<Curve>& curves, const PlotOptions& options,
                           const std::filesystem::path& png);

// One plot of a figure of several, titled.
struct Panel {
  std::string title;
  std::vector<Curve> curves;
};

// The panels as a grid, `columns` wide, each options.width × options.height with its own
// title and axes (the paper's Figure 8 layout: one panel per setting).
void write_learning_curve_panels(const std::vector<Panel>& panels, const PlotOptions& options, int columns,
                                 const std::filesystem::path& png);

// The legend of each run: the fewest trailing parts of its path that tell it from the
// others (runs/a/seed_1 and runs/b/seed_1 are a/seed_1 and b/seed_1, not seed_1 twice).
std::vector<std::string> distinct_labels(const std::vector<std::filesystem::path>& runs);

}  // namespace vn::host
