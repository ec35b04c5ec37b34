#include "figures/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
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
    cv::circle(img, fixed(points[0]), cvRound(1.5 * line_thickness * kSubpixel), colour, cv::FILLED, cv::LINE_AA,
               kShift);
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

// The data range, opened up when constant so that the data sits in the middle (all zeros,
// a success rate that never rose, on the floor of [0, 1] instead), then padded so that
// lines and bands keep clear of the frame.
Range padded(double low, double high) {
  if (low == 0 && high == 0) high = 1;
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
      if (r == 0 && !c.spread.empty()) {
        std::vector<double> spread(count, NAN);
        for (std::size_t i = 0, e = 0; i < count; ++i) {
          while (e < ends.size() && ends[e] <= (i + 1.0) * x_step) ++e;
          if (e > 0 && e <= c.spread.size()) spread[i] = c.spread[e - 1];
        }
        c.spread = std::move(spread);
      }
      if (r == 0) {
        std::vector<std::size_t> marks;
        for (const std::size_t m : c.marks) {
          if (m >= ends.size()) continue;
          const auto i = static_cast<std::size_t>(std::ceil(ends[m] / x_step)) - 1;
          if (i < count) marks.push_back(i);
        }
        c.marks = std::move(marks);
      }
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
    if (!curve.spread.empty()) {
      if (e < curve.spread.size() && finite(curve.spread[e])) {
        s.low[e] = mean - curve.spread[e];
        s.high[e] = mean + curve.spread[e];
      }
    } else if (band == PlotOptions::Band::min_max) {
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

void check_figure_options(const PlotOptions& options, const std::string& where) {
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
}

// What is drawn of each curve, and the extent of all of them together.
struct Summaries {
  std::vector<CurveSummary> curves;
  std::vector<bool> has_data;  // a finite mean in some episode
  std::vector<bool> has_band;  // a band asked for, with several runs to spread across
  std::vector<std::size_t> style;  // each curve's colour and dash
  std::vector<std::vector<std::size_t>> marks;  // each curve's measured entries, drawn as dots
  double y_low, y_high;        // the lowest band edge and the highest
  std::size_t episodes;        // up to the last with a finite mean in any curve
};

Summaries summarize_curves(const std::vector<Curve>& curves, const PlotOptions& options, const std::string& where) {
  Summaries out{{}, {}, {}, {}, {}, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                0};
  for (const auto& curve : curves) {
    out.style.push_back(curve.style.value_or(out.curves.size()));
    out.marks.push_back(curve.marks);
    out.curves.push_back(summarize(curve, options.smooth, options.band));
    const CurveSummary& s = out.curves.back();
    bool any = false;
    for (std::size_t e = 0; e < s.mean.size(); ++e) {
      if (!finite(s.mean[e])) continue;
      any = true;
      out.y_low = std::min(out.y_low, s.low[e]);
      out.y_high = std::max(out.y_high, s.high[e]);
      out.episodes = std::max(out.episodes, e + 1);
    }
    out.has_data.push_back(any);
    out.has_band.push_back(
        any && (!curve.spread.empty() || (options.band != PlotOptions::Band::none && curve.runs.size() > 1)));
  }
  if (out.episodes == 0) {
    throw Error(where + ": nothing to plot: " +
                (curves.empty() ? std::string("no curves were given")
                                : "no curve has a finite value in the episodes that all its runs have"));
  }
  return out;
}

// The legend's entries in rows and columns, the first column filled first.
struct Legend {
  std::vector<std::string> entries;  // the curves' labels, shortened to fit
  int row_height, rows, column_width, width, height;
};

// The legend sits right of the plot, where it never hides a line, in as many columns as
// the plot's height needs.
Legend lay_out_legend(const std::vector<Curve>& curves, const Summaries& summaries, int text_height, int plot_height,
                      int figure_width) {
  Legend legend;
  int entry_width = 0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const std::string label = curves[i].label + (summaries.has_data[i] ? "" : " (no data)");
    legend.entries.push_back(shortened(label, kTickScale, figure_width / 4));
    entry_width = std::max(entry_width, measure(legend.entries.back(), kTickScale).size.width);
  }
  legend.row_height = text_height + 10;
  legend.rows =
      std::max(1, std::min<int>(legend.entries.size(), (plot_height - 2 * legend_padding) / legend.row_height));
  const int columns = (int(legend.entries.size()) + legend.rows - 1) / legend.rows;
  legend.column_width = legend_sample + kGap + entry_width;
  legend.width = 2 * legend_padding + columns * legend.column_width + (columns - 1) * legend_column_gap;
  legend.height = 2 * legend_padding + legend.rows * legend.row_height;
  return legend;
}

// Where everything goes, in pixels, and the axes' mapping from data to pixels.
struct Layout {
  double dx;        // x between neighbouring entries of a curve (PlotOptions::x_step)
  Range xr, yr;     // the axes' data ranges
  int text_height;  // of a tick label or legend entry
  int top, bottom, left, right, plot_width, plot_height;  // the plot's frame
  double title_fit;                                       // the title's scale, shrunk to fit the width
  std::vector<Tick> x_ticks, y_ticks;
  Legend legend;
  cv::Rect legend_frame;

  double px(double x) const { return left + (x - xr.low) / (xr.high - xr.low) * plot_width; }
  double py(double y) const { return bottom - (y - yr.low) / (yr.high - yr.low) * plot_height; }
  double episode_px(std::size_t e) const { return px((e + 1.0) * dx); }
};

Layout lay_out(const std::vector<Curve>& curves, const Summaries& summaries, const PlotOptions& options,
               const std::string& where) {
  Layout l;
  l.dx = options.x_step;
  l.xr = padded(l.dx, l.dx * double(summaries.episodes));
  l.yr = padded(summaries.y_low, summaries.y_high);

  // Layout, from the outside in: the text sizes fix the margins, the plot takes the rest.
  l.text_height = measure("0123456789", kTickScale).size.height;
  const int label_height = measure("Agy", kLabelScale).size.height + measure("Agy", kLabelScale).baseline;
  l.top = kMargin + l.text_height / 2;  // room for the top tick label, centred on its tick
  l.title_fit = title_scale;
  if (!options.title.empty()) {
    l.title_fit = fitted(options.title, title_scale, 2, options.width - 2 * kMargin);
    const TextBox title = measure(options.title, l.title_fit, 2);
    l.top = kMargin + title.size.height + title.baseline + 2 * kGap;
  }
  l.bottom = options.height - (kMargin + label_height + kGap + l.text_height + kGap + kTickLength);
  l.plot_height = l.bottom - l.top;

  l.y_ticks = labelled(nice_ticks(l.yr.low, l.yr.high, std::max(2, l.plot_height / 45)), false);
  int y_tick_width = 0;
  for (const auto& t : l.y_ticks) y_tick_width = std::max(y_tick_width, measure(t.label, kTickScale).size.width);
  l.left = kMargin + label_height + kGap + y_tick_width + kGap + kTickLength;

  l.legend = lay_out_legend(curves, summaries, l.text_height, l.plot_height, options.width);
  // The last x tick label may stand out half its width beyond the frame.
  const int x_label_width = measure(tick_label(l.dx * double(summaries.episodes), 1), kTickScale).size.width;
  const int legend_gap = std::max(2 * kGap, x_label_width / 2 + kGap);
  l.right = options.width - (kMargin + l.legend.width + legend_gap);
  l.plot_width = l.right - l.left;
  constexpr int min_plot = 80;
  if (l.plot_width < min_plot || l.plot_height < min_plot) {
    throw Error(where + ": a " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                " figure leaves no room to plot beside the labels and the legend of " + std::to_string(curves.size()) +
                " curves; make it larger or the labels shorter");
  }
  l.x_ticks = labelled(nice_ticks(l.xr.low, l.xr.high, std::max(2, l.plot_width / (x_label_width + 40))), true);
  l.legend_frame = cv::Rect(l.right + legend_gap, l.top, l.legend.width, l.legend.height);
  return l;
}

void draw_grid(cv::Mat& img, const Layout& l) {
  for (const auto& t : l.y_ticks) {
    cv::line(img, {l.left, cvRound(l.py(t.value))}, {l.right, cvRound(l.py(t.value))}, grid);
  }
  for (const auto& t : l.x_ticks) {
    cv::line(img, {cvRound(l.px(t.value)), l.top}, {cvRound(l.px(t.value)), l.bottom}, grid);
  }
}

// Runs of consecutive episodes with a value; a missing episode breaks the line and band.
std::vector<std::pair<std::size_t, std::size_t>> stretches(const CurveSummary& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t e = 0; e < s.mean.size(); ++e) {
    if (!finite(s.mean[e])) continue;
    if (out.empty() || out.back().second != e) out.push_back({e, e});
    out.back().second = e + 1;
  }
  return out;
}

// Every band before any line, so that no band covers a line.
void draw_bands(cv::Mat& img, const Summaries& summaries, const Layout& l) {
  for (std::size_t i = 0; i < summaries.curves.size(); ++i) {
    if (!summaries.has_band[i]) continue;
    const CurveSummary& s = summaries.curves[i];
    std::vector<std::vector<cv::Point>> polygons;
    for (const auto [begin, end] : stretches(s)) {
      std::vector<cv::Point> polygon;
      for (std::size_t e = begin; e < end; ++e) polygon.push_back(fixed({l.episode_px(e), l.py(s.high[e])}));
      for (std::size_t e = end; e-- > begin;) polygon.push_back(fixed({l.episode_px(e), l.py(s.low[e])}));
      polygons.push_back(std::move(polygon));
    }
    translucent(img, bgr(summaries.style[i]), [&](cv::Mat& overlay, const cv::Scalar& colour) {
      cv::fillPoly(overlay, polygons, colour, cv::LINE_AA, kShift);
    });
  }
}

void draw_means(cv::Mat& img, const Summaries& summaries, const Layout& l) {
  for (std::size_t i = 0; i < summaries.curves.size(); ++i) {
    const CurveSummary& s = summaries.curves[i];
    for (const auto [begin, end] : stretches(s)) {
      std::vector<cv::Point2d> line;
      for (std::size_t e = begin; e < end; ++e) line.push_back({l.episode_px(e), l.py(s.mean[e])});
      draw_line(img, line, bgr(summaries.style[i]), dash_of(summaries.style[i]));
    }
    for (const std::size_t m : summaries.marks[i]) {
      if (m >= s.mean.size() || !finite(s.mean[m])) continue;
      cv::circle(img, fixed({l.episode_px(m), l.py(s.mean[m])}), cvRound(2.5 * line_thickness * kSubpixel),
                 bgr(summaries.style[i]), cv::FILLED, cv::LINE_AA, kShift);
    }
  }
}

// The frame, its ticks and their labels.
void draw_axes(cv::Mat& img, const Layout& l) {
  cv::rectangle(img, {l.left, l.top}, {l.right, l.bottom}, kInk);
  for (const auto& t : l.y_ticks) {
    const int y = cvRound(l.py(t.value));
    cv::line(img, {l.left - kTickLength, y}, {l.left, y}, kInk);
    const int w = measure(t.label, kTickScale).size.width;
    put_text(img, t.label, {l.left - kTickLength - kGap / 2 - w, y + l.text_height / 2}, kTickScale);
  }
  for (const auto& t : l.x_ticks) {
    const int x = cvRound(l.px(t.value));
    cv::line(img, {x, l.bottom}, {x, l.bottom + kTickLength}, kInk);
    const int w = measure(t.label, kTickScale).size.width;
    put_text(img, t.label, {x - w / 2, l.bottom + kTickLength + kGap + l.text_height}, kTickScale);
  }
}

// The axis labels and the title.
void draw_labels(cv::Mat& img, const Layout& l, const PlotOptions& options) {
  const double x_label_fit = fitted(options.x_label, kLabelScale, 1, l.plot_width);
  const TextBox x_label = measure(options.x_label, x_label_fit);
  put_text(img, options.x_label,
           {l.left + (l.plot_width - x_label.size.width) / 2, options.height - kMargin - x_label.baseline},
           x_label_fit);
  if (!options.y_label.empty()) {
    put_upwards(img, options.y_label, kMargin, l.top + l.plot_height / 2,
                fitted(options.y_label, kLabelScale, 1, l.plot_height));
  }
  if (!options.title.empty()) {
    const TextBox title = measure(options.title, l.title_fit, 2);
    const int x =
        std::clamp(l.left + (l.plot_width - title.size.width) / 2, kMargin, options.width - kMargin - title.size.width);
    put_text(img, options.title, {x, kMargin + title.size.height}, l.title_fit, 2);
  }
}

void draw_legend(cv::Mat& img, const Layout& l, const Summaries& summaries) {
  const Legend& legend = l.legend;
  const cv::Rect& frame = l.legend_frame;
  cv::rectangle(img, frame, kLegendBorder);
  for (std::size_t i = 0; i < legend.entries.size(); ++i) {
    const int x = frame.x + legend_padding + int(i) / legend.rows * (legend.column_width + legend_column_gap);
    const int y = frame.y + legend_padding + int(i) % legend.rows * legend.row_height + legend.row_height / 2;
    if (summaries.has_band[i]) {
      translucent(img, bgr(summaries.style[i]), [&](cv::Mat& overlay, const cv::Scalar& colour) {
        cv::rectangle(overlay, {x, y - legend.row_height / 3}, {x + legend_sample, y + legend.row_height / 3}, colour,
                      cv::FILLED);
      });
    }
    draw_line(img, {{double(x), double(y)}, {double(x + legend_sample), double(y)}}, bgr(summaries.style[i]), dash_of(summaries.style[i]));
    put_text(img, legend.entries[i], {x + legend_sample + kGap, y + l.text_height / 2}, kTickScale);
  }
}

cv::Mat draw_learning_curves(const std::vector<Curve>& curves, const PlotOptions& options, const std::string& where) {
  check_figure_options(options, where);
  const Summaries summaries = summarize_curves(curves, options, where);
  const Layout layout = lay_out(curves, summaries, options, where);
  cv::Mat img(options.height, options.width, CV_8UC3, kBackground);
  draw_grid(img, layout);
  draw_bands(img, summaries, layout);
  draw_means(img, summaries, layout);
  draw_axes(img, layout);
  draw_labels(img, layout, options);
  draw_legend(img, layout, summaries);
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

std::vector<std::string> distinct_labels(const std::vector<std::filesystem::path>& runs) {
  std::vector<std::vector<std::string>> parts;
  for (const auto& run : runs) {
    std::vector<std::string> p;
    for (const auto& part : run.lexically_normal()) {
      if (!part.empty() && part != ".") p.push_back(part.string());
    }
    parts.push_back(std::move(p));
  }
  std::vector<std::string> labels(runs.size());
  for (std::size_t depth = 1;; ++depth) {
    bool whole = true;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const auto& p = parts[i];
      std::string label;
      for (std::size_t k = p.size() > depth ? p.size() - depth : 0; k < p.size(); ++k) {
        label += (label.empty() ? "" : "/") + p[k];
      }
      labels[i] = label;
      whole = whole && depth >= p.size();
    }
    if (std::set<std::string>(labels.begin(), labels.end()).size() == labels.size() || whole) return labels;
  }
}

}  // namespace vn::host
