#include "figures/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vn/error.hpp>

#include "figures/figure.hpp"

namespace vn::host {
namespace {

using namespace figure;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Matplotlib's default qualitative palette (Tableau 10), the colours readers of learning
// curves in papers are used to.
constexpr std::array<Rgb, curve_palette_size> palette{{{31, 119, 180},
                                                       {255, 127, 14},
                                                       {44, 160, 44},
                                                       {214, 39, 40},
                                                       {148, 103, 189},
                                                       {140, 86, 75},
                                                       {227, 119, 194},
                                                       {127, 127, 127},
                                                       {188, 189, 34},
                                                       {23, 190, 207}}};

const cv::Scalar grid(225, 225, 225);
constexpr double title_scale = 0.7;
constexpr int line_thickness = 2;   // mean lines
constexpr double band_alpha = 0.2;  // light enough to see the lines and other bands through
constexpr int legend_padding = 8, legend_sample = 28, legend_column_gap = 14;
// Sub-pixel vertex positions, so that antialiased lines through many episodes stay smooth.

bool finite(double v) { return std::isfinite(v); }

cv::Scalar bgr(std::size_t curve) {
  const Rgb c = curve_colour(curve);
  return {double(c.b), double(c.g), double(c.r)};
}

// Solid for the first palette's worth of curves, then dashed, then dotted, so that up to
// three times as many curves as colours remain distinguishable.
enum class Dash { solid, dashed, dotted };
Dash dash_of(std::size_t curve) { return static_cast<Dash>((curve / curve_palette_size) % 3); }

cv::Point fixed(cv::Point2d p) { return {cvRound(p.x * kSubpixel), cvRound(p.y * kSubpixel)}; }

void draw_line(cv::Mat& img, const std::vector<cv::Point2d>& points, const cv::Scalar& colour, Dash dash) {
  if (points.size() == 1) {
    cv::circle(img, fixed(points[0]), cvRound(1.5 * line_thickness * kSubpixel), colour, cv::FILLED, cv::LINE_AA, kShift);
    return;
  }
  if (dash == Dash::solid) {
    std::vector<cv::Point> pts;
    for (const auto& p : points) pts.push_back(fixed(p));
    cv::polylines(img, pts, false, colour, line_thickness, cv::LINE_AA, kShift);
    return;
  }
  const double on = dash == Dash::dashed ? 10 : 2, off = dash == Dash::dashed ? 6 : 5;
  // The pattern is measured along the whole line, not restarted at each episode: with
  // hundreds of episodes per hundred pixels a restart would make every segment solid.
  double done = 0;
  bool drawing = true;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const cv::Point2d a = points[i - 1], b = points[i];
    const double length = cv::norm(b - a);
    for (double t = 0; t < length;) {
      const double piece = std::min((drawing ? on : off) - done, length - t);
      if (drawing) {
        cv::line(img, fixed(a + (b - a) * (t / length)), fixed(a + (b - a) * ((t + piece) / length)), colour,
                 line_thickness, cv::LINE_AA, kShift);
      }
      t += piece;
      done += piece;
      if (done >= (drawing ? on : off)) {
        done = 0;
        drawing = !drawing;
      }
    }
  }
}

// Draws on a copy and blends it in, so that overlapping bands all stay visible.
template <class Draw>
void translucent(cv::Mat& img, const cv::Scalar& colour, Draw draw) {
  cv::Mat overlay = img.clone();
  draw(overlay, colour);
  cv::addWeighted(overlay, band_alpha, img, 1 - band_alpha, 0, img);
}

struct Range {
  double low, high;
};

// The data range, opened up when constant so that the data sits in the middle, then padded
// so that lines and bands keep clear of the frame.
Range padded(double low, double high) {
  if (high - low <= 1e-9 * std::max(std::abs(low), std::abs(high))) {
    const double middle = (low + high) / 2;
    const double half = middle != 0 ? std::abs(middle) * 0.05 : 0.5;
    low = middle - half;
    high = middle + half;
  }
  const double pad = 0.04 * (high - low);
  return {low - pad, high + pad};
}

struct Tick {
  double value;
  std::string label;
};

std::vector<Tick> labelled(const std::vector<double>& values, bool whole_numbers) {
  std::vector<Tick> ticks;
  if (values.empty()) return ticks;
  // A lone tick has no neighbour to tell apart from: three significant digits.
  const double lone = values.front() != 0 ? std::pow(10.0, std::floor(std::log10(std::abs(values.front()))) - 2) : 1;
  const double step = values.size() > 1 ? values[1] - values[0] : lone;
  for (const double v : values) {
    // Episodes are counted, so half an episode is not a place on the x axis.
    if (whole_numbers && std::abs(v - std::round(v)) > 1e-6) continue;
    ticks.push_back({v, whole_numbers ? tick_label(std::round(v), 1) : tick_label(v, step)});
  }
  return ticks;
}

}  // namespace

Rgb curve_colour(std::size_t index) { return palette[index % curve_palette_size]; }

std::vector<double> smooth(const std::vector<double>& y, int window) {
  if (window < 1) {
    throw Error("the smoothing window must be at least 1 episode (1 = no smoothing), not " + std::to_string(window));
  }
  std::vector<double> out(y.size(), nan);
  for (std::size_t i = 0; i < y.size(); ++i) {
    const std::size_t first = i + 1 >= std::size_t(window) ? i + 1 - window : 0;
    double sum = 0;
    int count = 0;
    for (std::size_t j = first; j <= i; ++j) {
      if (finite(y[j])) {
        sum += y[j];
        ++count;
      }
    }
    if (count > 0) out[i] = sum / count;
  }
  return out;
}

std::vector<double> nice_ticks(double low, double high, int max_ticks) {
  if (!finite(low) || !finite(high) || low > high) {
    throw Error("ticks need a finite range with low <= high, not [" + std::to_string(low) + ", " +
                std::to_string(high) + "]");
  }
  if (max_ticks < 1) throw Error("ticks need max_ticks of at least 1, not " + std::to_string(max_ticks));
  if (low == high) return {low};
  // The tolerance counts an end that is a multiple of the step up to rounding (0.001 is
  // not exactly 2 · 0.0005 in binary) as a tick.
  const double tolerance = 1e-9;
  for (double decade = std::pow(10.0, std::floor(std::log10((high - low) / max_ticks)) - 1);; decade *= 10) {
    for (const double m : {1.0, 2.0, 5.0}) {
      const double step = m * decade;
      const double first = std::ceil(low / step - tolerance), last = std::floor(high / step + tolerance);
      if (last - first + 1 > max_ticks) continue;
      std::vector<double> ticks;
      for (double k = first; k <= last; ++k) ticks.push_back(k * step);  // k · step: no drift from adding
      return ticks;
    }
  }
}

double resample_to_steps(std::vector<Curve>& curves, int smooth_window, int points) {
  double shortest = std::numeric_limits<double>::infinity();
  for (const Curve& c : curves) {
    if (c.steps.size() != c.runs.size()) throw Error("a curve against steps needs the steps of each of its runs");
    for (const auto& steps : c.steps) shortest = std::min(shortest, steps.empty() ? 0.0 : steps.back());
  }
  if (!(shortest > 0) || points < 1) return 1;
  const double x_step = std::max(1.0, std::floor(shortest / points));
  const auto count = static_cast<std::size_t>(std::floor(shortest / x_step));
  for (Curve& c : curves) {
    for (std::size_t r = 0; r < c.runs.size(); ++r) {
      const std::vector<double> y = smooth(c.runs[r], smooth_window);
      const std::vector<double>& ends = c.steps[r];
      std::vector<double> at(count, NAN);
      std::size_t episode = 0;  // episodes [0, episode) ended by the point's step
      for (std::size_t i = 0; i < count; ++i) {
        const double step = (i + 1.0) * x_step;
        while (episode < ends.size() && ends[episode] <= step) ++episode;
        if (episode > 0 && episode <= y.size()) at[i] = y[episode - 1];
      }
      c.runs[r] = std::move(at);
    }
    c.steps.clear();
  }
  return x_step;
}

CurveSummary summarize(const Curve& curve, int smooth_window, PlotOptions::Band band) {
  std::size_t episodes = curve.runs.empty() ? 0 : std::numeric_limits<std::size_t>::max();
  for (const auto& run : curve.runs) episodes = std::min(episodes, run.size());
  std::vector<std::vector<double>> runs;
  for (const auto& run : curve.runs) {
    runs.push_back(smooth(std::vector<double>(run.begin(), run.begin() + episodes), smooth_window));
  }
  CurveSummary s{std::vector<double>(episodes, nan), std::vector<double>(episodes, nan),
                 std::vector<double>(episodes, nan)};
  std::vector<double> values;
  for (std::size_t e = 0; e < episodes; ++e) {
    values.clear();
    for (const auto& run : runs) {
      if (finite(run[e])) values.push_back(run[e]);
    }
    if (values.empty()) continue;
    double sum = 0;
    for (const double v : values) sum += v;
    const double mean = sum / values.size();
    s.mean[e] = s.low[e] = s.high[e] = mean;
    if (band == PlotOptions::Band::min_max) {
      const auto [low, high] = std::minmax_element(values.begin(), values.end());
      s.low[e] = *low;
      s.high[e] = *high;
    } else if (band == PlotOptions::Band::std) {
      // Divides by n: the band shows the spread of these runs, not an estimate for more seeds.
      double squares = 0;
      for (const double v : values) squares += (v - mean) * (v - mean);
      const double sd = std::sqrt(squares / values.size());
      s.low[e] = mean - sd;
      s.high[e] = mean + sd;
    }
  }
  return s;
}

namespace {

cv::Mat draw_learning_curves(const std::vector<Curve>& curves, const PlotOptions& options, const std::string& where) {
  if (options.smooth < 1) {
    throw Error(where + ": the smoothing window must be at least 1 episode (1 = no smoothing), not " +
                std::to_string(options.smooth));
  }
  constexpr int min_width = 400, min_height = 300;
  if (options.width < min_width || options.height < min_height) {
    throw Error(where + ": a " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                " figure is too small; make it at least " + std::to_string(min_width) + "x" +
                std::to_string(min_height) + " pixels");
  }

  std::vector<CurveSummary> summaries;
  std::vector<bool> has_data;
  double y_low = std::numeric_limits<double>::infinity(), y_high = -y_low;
  std::size_t episodes = 0;
  for (const auto& curve : curves) {
    summaries.push_back(summarize(curve, options.smooth, options.band));
    const CurveSummary& s = summaries.back();
    bool any = false;
    for (std::size_t e = 0; e < s.mean.size(); ++e) {
      if (!finite(s.mean[e])) continue;
      any = true;
      y_low = std::min(y_low, s.low[e]);
      y_high = std::max(y_high, s.high[e]);
      episodes = std::max(episodes, e + 1);
    }
    has_data.push_back(any);
  }
  if (episodes == 0) {
    throw Error(where + ": nothing to plot: " +
                (curves.empty() ? std::string("no curves were given")
                                : "no curve has a finite value in the episodes that all its runs have"));
  }
  const double dx = options.x_step;
  const Range xr = padded(dx, dx * double(episodes)), yr = padded(y_low, y_high);

  // Layout, from the outside in: the text sizes fix the margins, the plot takes the rest.
  const int text_height = measure("0123456789", kTickScale).size.height;
  const int label_height = measure("Agy", kLabelScale).size.height + measure("Agy", kLabelScale).baseline;
  int top = kMargin + text_height / 2;  // room for the top tick label, centred on its tick
  double title_fit = title_scale;
  if (!options.title.empty()) {
    title_fit = fitted(options.title, title_scale, 2, options.width - 2 * kMargin);
    const TextBox title = measure(options.title, title_fit, 2);
    top = kMargin + title.size.height + title.baseline + 2 * kGap;
  }
  const int bottom = options.height - (kMargin + label_height + kGap + text_height + kGap + kTickLength);
  const int plot_height = bottom - top;

  const auto y_ticks = labelled(nice_ticks(yr.low, yr.high, std::max(2, plot_height / 45)), false);
  int y_tick_width = 0;
  for (const auto& t : y_ticks) y_tick_width = std::max(y_tick_width, measure(t.label, kTickScale).size.width);
  const int left = kMargin + label_height + kGap + y_tick_width + kGap + kTickLength;

  // The legend sits right of the plot, where it never hides a line, in as many columns as
  // the plot's height needs.
  std::vector<std::string> entries;
  int entry_width = 0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const std::string label = curves[i].label + (has_data[i] ? "" : " (no data)");
    entries.push_back(shortened(label, kTickScale, options.width / 4));
    entry_width = std::max(entry_width, measure(entries.back(), kTickScale).size.width);
  }
  const int row_height = text_height + 10;
  const int rows = std::max(1, std::min<int>(entries.size(), (plot_height - 2 * legend_padding) / row_height));
  const int columns = (int(entries.size()) + rows - 1) / rows;
  const int column_width = legend_sample + kGap + entry_width;
  const int legend_width = 2 * legend_padding + columns * column_width + (columns - 1) * legend_column_gap;
  const int legend_height = 2 * legend_padding + rows * row_height;
  // The last x tick label may stand out half its width beyond the frame.
  const int x_label_width = measure(tick_label(dx * double(episodes), 1), kTickScale).size.width;
  const int legend_gap = std::max(2 * kGap, x_label_width / 2 + kGap);
  const int right = options.width - (kMargin + legend_width + legend_gap);
  const int plot_width = right - left;
  constexpr int min_plot = 80;
  if (plot_width < min_plot || plot_height < min_plot) {
    throw Error(where + ": a " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                " figure leaves no room to plot beside the labels and the legend of " + std::to_string(curves.size()) +
                " curves; make it larger or the labels shorter");
  }
  const auto x_ticks = labelled(nice_ticks(xr.low, xr.high, std::max(2, plot_width / (x_label_width + 40))), true);

  const auto px = [&](double x) { return left + (x - xr.low) / (xr.high - xr.low) * plot_width; };
  const auto py = [&](double y) { return bottom - (y - yr.low) / (yr.high - yr.low) * plot_height; };

  cv::Mat img(options.height, options.width, CV_8UC3, kBackground);
  for (const auto& t : y_ticks) cv::line(img, {left, cvRound(py(t.value))}, {right, cvRound(py(t.value))}, grid);
  for (const auto& t : x_ticks) cv::line(img, {cvRound(px(t.value)), top}, {cvRound(px(t.value)), bottom}, grid);

  // Runs of consecutive episodes with a value; a missing episode breaks the line and band.
  const auto stretches = [](const CurveSummary& s) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t e = 0; e < s.mean.size(); ++e) {
      if (!finite(s.mean[e])) continue;
      if (out.empty() || out.back().second != e) out.push_back({e, e});
      out.back().second = e + 1;
    }
    return out;
  };
  const auto has_band = [&](std::size_t i) {
    return options.band != PlotOptions::Band::none && curves[i].runs.size() > 1 && has_data[i];
  };
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (!has_band(i)) continue;
    const CurveSummary& s = summaries[i];
    std::vector<std::vector<cv::Point>> polygons;
    for (const auto [begin, end] : stretches(s)) {
      std::vector<cv::Point> polygon;
      for (std::size_t e = begin; e < end; ++e) polygon.push_back(fixed({px((e + 1.0) * dx), py(s.high[e])}));
      for (std::size_t e = end; e-- > begin;) polygon.push_back(fixed({px((e + 1.0) * dx), py(s.low[e])}));
      polygons.push_back(std::move(polygon));
    }
    translucent(img, bgr(i), [&](cv::Mat& overlay, const cv::Scalar& colour) {
      cv::fillPoly(overlay, polygons, colour, cv::LINE_AA, kShift);
    });
  }
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const CurveSummary& s = summaries[i];
    for (const auto [begin, end] : stretches(s)) {
      std::vector<cv::Point2d> line;
      for (std::size_t e = begin; e < end; ++e) line.push_back({px((e + 1.0) * dx), py(s.mean[e])});
      draw_line(img, line, bgr(i), dash_of(i));
    }
  }

  cv::rectangle(img, {left, top}, {right, bottom}, kInk);
  for (const auto& t : y_ticks) {
    const int y = cvRound(py(t.value));
    cv::line(img, {left - kTickLength, y}, {left, y}, kInk);
    const int w = measure(t.label, kTickScale).size.width;
    put_text(img, t.label, {left - kTickLength - kGap / 2 - w, y + text_height / 2}, kTickScale);
  }
  for (const auto& t : x_ticks) {
    const int x = cvRound(px(t.value));
    cv::line(img, {x, bottom}, {x, bottom + kTickLength}, kInk);
    const int w = measure(t.label, kTickScale).size.width;
    put_text(img, t.label, {x - w / 2, bottom + kTickLength + kGap + text_height}, kTickScale);
  }

  const double x_label_fit = fitted(options.x_label, kLabelScale, 1, plot_width);
  const TextBox x_label = measure(options.x_label, x_label_fit);
  put_text(img, options.x_label,
           {left + (plot_width - x_label.size.width) / 2, options.height - kMargin - x_label.baseline}, x_label_fit);
  if (!options.y_label.empty()) {
    put_upwards(img, options.y_label, kMargin, top + plot_height / 2, fitted(options.y_label, kLabelScale, 1, plot_height));
  }
  if (!options.title.empty()) {
    const TextBox title = measure(options.title, title_fit, 2);
    const int x =
        std::clamp(left + (plot_width - title.size.width) / 2, kMargin, options.width - kMargin - title.size.width);
    put_text(img, options.title, {x, kMargin + title.size.height}, title_fit, 2);
  }

  const cv::Rect legend(right + legend_gap, top, legend_width, legend_height);
  cv::rectangle(img, legend, kLegendBorder);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int x = legend.x + legend_padding + int(i) / rows * (column_width + legend_column_gap);
    const int y = legend.y + legend_padding + int(i) % rows * row_height + row_height / 2;
    if (has_band(i)) {
      translucent(img, bgr(i), [&](cv::Mat& overlay, const cv::Scalar& colour) {
        cv::rectangle(overlay, {x, y - row_height / 3}, {x + legend_sample, y + row_height / 3}, colour, cv::FILLED);
      });
    }
    draw_line(img, {{double(x), double(y)}, {double(x + legend_sample), double(y)}}, bgr(i), dash_of(i));
    put_text(img, entries[i], {x + legend_sample + kGap, y + text_height / 2}, kTickScale);
  }
  return img;
}

}  // namespace

void write_learning_curves(const std::vector<Curve>& curves, const PlotOptions& options,
                           const std::filesystem::path& png) {
  const std::string where = "plot " + png.string();
  write_png(draw_learning_curves(curves, options, where), png, where);
}

void write_learning_curve_panels(const std::vector<Panel>& panels, const PlotOptions& options, int columns,
                                 const std::filesystem::path& png) {
  const std::string where = "plot " + png.string();
  if (panels.empty() || columns < 1) throw Error(where + ": nothing to draw");
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  cv::Mat img(rows * options.height, columns * options.width, CV_8UC3, kBackground);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    PlotOptions panel = options;
    panel.title = panels[i].title;
    const cv::Mat drawn = draw_learning_curves(panels[i].curves, panel, where + " (" + panels[i].title + ")");
    const int column = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    drawn.copyTo(img(cv::Rect(column * options.width, row * options.height, options.width, options.height)));
  }
  write_png(img, png, where);
}

}  // namespace vn::host
