#include "figures/pictures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vn/error.hpp>

#include "figures/figure.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

using namespace figure;

const cv::Scalar kHalo(20, 20, 20);
constexpr double kTitleScale = 0.65;
constexpr int kSwatch = 14;            // side of a legend's colour square
constexpr int kLineSample = 26;        // length of a legend's path sample
constexpr double kFade = 0.5;          // how much white a trajectories map is mixed with
constexpr int kPath = 2, kMarker = 4;  // px: a path's width, the radius of its end dot

cv::Scalar bgr(const Rgb& c) { return {double(c.b), double(c.g), double(c.r)}; }

int text_height() { return measure("0123456789", kTickScale).size.height; }
int label_height() {
  const TextBox box = measure("Agy", kLabelScale);
  return box.size.height + box.baseline;
}
int title_height() {
  const TextBox box = measure("Agy", kTitleScale, 2);
  return box.size.height + box.baseline;
}
int legend_width(int figure_width) { return std::clamp(figure_width / 4, 150, 260); }

cv::Mat upscaled(const cv::Mat& image, int scale) {
  cv::Mat out;
  cv::resize(image, out, {image.cols * scale, image.rows * scale}, 0, 0, cv::INTER_NEAREST);
  return out;
}

cv::Mat map_bgr(const TopDownMap& map, const MapArea& area) {
  if (map.image.width != area.width || map.image.height != area.height || map.image.channels != 3) {
    throw Error("the env drew a top-down map of " + std::to_string(map.image.width) + "x" +
                std::to_string(map.image.height) + " pixels where " + std::to_string(area.width) + "x" +
                std::to_string(area.height) + " were asked for; the env plugin is at fault");
  }
  const cv::Mat rgb(map.image.height, map.image.width, CV_8UC3, const_cast<std::uint8_t*>(map.image.data.data()));
  cv::Mat out;
  cv::cvtColor(rgb, out, cv::COLOR_RGB2BGR);
  return out;
}

// A legend entry: a colour square (a class of the map) or a path sample (an outcome).
struct Entry {
  std::string label;
  cv::Scalar colour;
  bool path;
};

// The figure around a map: the map at its area, a frame with north and east ticks in
// metres, the axis names, the title and the legend.
cv::Mat framed(const cv::Mat& map, const TopDownMap& extent, const std::string& title, const std::vector<Entry>& legend,
               int width, int height) {
  const MapArea area = map_area(width, height);
  cv::Mat img(height, width, CV_8UC3, kBackground);
  map.copyTo(img(cv::Rect(area.x, area.y, area.width, area.height)));
  const int left = area.x, top = area.y, right = area.x + area.width, bottom = area.y + area.height;
  cv::rectangle(img, {left - 1, top - 1}, {right, bottom}, kInk);

  const int th = text_height();
  const auto ticks = [](double low, double high, int pixels) {
    const std::vector<double> values = nice_ticks(low, high, std::max(2, pixels / 70));
    return std::pair{values, values.size() > 1 ? values[1] - values[0] : 1.0};
  };
  const auto [east_ticks, east_step] = ticks(extent.east_min, extent.east_max, area.width);
  for (const double e : east_ticks) {
    const int x = left + cvRound((e - extent.east_min) / (extent.east_max - extent.east_min) * area.width);
    cv::line(img, {x, bottom}, {x, bottom + kTickLength}, kInk);
    const std::string label = tick_label(e, east_step);
    put_text(img, label, {x - measure(label, kTickScale).size.width / 2, bottom + kTickLength + kGap + th}, kTickScale);
  }
  const auto [north_ticks, north_step] = ticks(extent.north_min, extent.north_max, area.height);
  for (const double n : north_ticks) {
    const int y = top + cvRound((extent.north_max - n) / (extent.north_max - extent.north_min) * area.height);
    cv::line(img, {left - kTickLength, y}, {left, y}, kInk);
    const std::string label = tick_label(n, north_step);
    put_text(img, label, {left - kTickLength - kGap / 2 - measure(label, kTickScale).size.width, y + th / 2},
             kTickScale);
  }
  const std::string east_name = "east (m)";
  put_text(img, east_name, {left + (area.width - measure(east_name, kLabelScale).size.width) / 2, height - kMargin},
           kLabelScale);
  put_upwards(img, "north (m)", kMargin, top + area.height / 2, kLabelScale);

  const double title_fit = fitted(title, kTitleScale, 2, width - 2 * kMargin);
  const TextBox title_box = measure(title, title_fit, 2);
  put_text(img, title, {std::max(kMargin, (width - title_box.size.width) / 2), kMargin + title_box.size.height},
           title_fit, 2);

  const int row = th + 12;
  const int box_x = right + 2 * kGap, box_width = legend_width(width);
  const int rows = std::min<int>(legend.size(), (area.height - 2 * kGap) / row);
  cv::rectangle(img, {box_x, top}, {box_x + box_width, top + 2 * kGap + rows * row}, kLegendBorder);
  for (int i = 0; i < rows; ++i) {
    const Entry& e = legend[static_cast<std::size_t>(i)];
    const int x = box_x + kGap, y = top + kGap + i * row + row / 2;
    int sample = kSwatch;
    if (e.path) {
      sample = kLineSample;
      cv::line(img, {x, y}, {x + sample, y}, kHalo, kPath + 2, cv::LINE_AA);
      cv::line(img, {x, y}, {x + sample, y}, e.colour, kPath, cv::LINE_AA);
    } else {
      cv::rectangle(img, {x, y - kSwatch / 2}, {x + kSwatch, y + kSwatch / 2}, e.colour, cv::FILLED);
      cv::rectangle(img, {x, y - kSwatch / 2}, {x + kSwatch, y + kSwatch / 2}, kInk);
    }
    const int room = box_width - 3 * kGap - sample;
    put_text(img, shortened(e.label, kTickScale, room), {x + sample + kGap, y + th / 2}, kTickScale);
  }
  return img;
}

std::vector<Entry> map_entries(const TopDownMap& map) {
  std::vector<Entry> entries;
  for (const TopDownMap::Key& k : map.legend) entries.push_back({k.label, cv::Scalar(k.b, k.g, k.r), false});
  return entries;
}

}  // namespace

int default_scale(const ImageSpec& camera) {
  const int side = std::max({camera.width, camera.height, 1});
  return std::max(1, (512 + side - 1) / side);
}

void write_rgb_picture(const RgbImage& rgb, int scale, const fs::path& png) {
  const cv::Mat image(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data.data()));
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  write_png(upscaled(bgr, scale), png, png.string());
}

cv::Mat depth_colours(const DepthImage& depth, float depth_max) {
  cv::Mat nearness(depth.height, depth.width, CV_8U);
  for (int r = 0; r < depth.height; ++r)
    for (int c = 0; c < depth.width; ++c) {
      const float d = depth.data[static_cast<std::size_t>(r * depth.width + c)];
      nearness.at<std::uint8_t>(r, c) =
          static_cast<std::uint8_t>(std::lround(255 * (1 - std::clamp(d / depth_max, 0.0f, 1.0f))));
    }
  cv::Mat out;
  cv::applyColorMap(nearness, out, cv::COLORMAP_INFERNO);
  return out;
}

void write_depth_picture(const DepthImage& depth, float depth_max, int scale, const fs::path& png) {
  const cv::Mat image = upscaled(depth_colours(depth, depth_max), scale);
  cv::Mat img(image.rows, image.cols + depth_bar_width, CV_8UC3, kBackground);
  image.copyTo(img(cv::Rect(0, 0, image.cols, image.rows)));

  // The bar: 0 m at the top, depth_max at the bottom, in the colours of the image.
  const int th = text_height();
  const int bar_x = image.cols + 12, bar_width = 16, bar_top = th, bar_bottom = image.rows - th;
  cv::Mat bar_depths(bar_bottom - bar_top, 1, CV_8U);
  for (int y = 0; y < bar_depths.rows; ++y)
    bar_depths.at<std::uint8_t>(y) =
        static_cast<std::uint8_t>(std::lround(255 * (1 - double(y) / (bar_depths.rows - 1))));
  cv::Mat bar;
  cv::applyColorMap(bar_depths, bar, cv::COLORMAP_INFERNO);
  cv::resize(bar, bar, {bar_width, bar.rows}, 0, 0, cv::INTER_NEAREST);
  bar.copyTo(img(cv::Rect(bar_x, bar_top, bar_width, bar.rows)));
  cv::rectangle(img, {bar_x - 1, bar_top - 1}, {bar_x + bar_width, bar_bottom}, kInk);
  const std::vector<double> ticks = nice_ticks(0, depth_max, std::max(2, (bar_bottom - bar_top) / 40));
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  for (const double d : ticks) {
    const int y = bar_top + cvRound(d / depth_max * (bar_bottom - bar_top - 1));
    cv::line(img, {bar_x + bar_width, y}, {bar_x + bar_width + kTickLength, y}, kInk);
    put_text(img, tick_label(d, step), {bar_x + bar_width + kTickLength + 3, y + th / 2}, kTickScale);
  }
  put_upwards(img, "depth (m)", img.cols - label_height() - 4, image.rows / 2, kLabelScale);
  write_png(img, png, png.string());
}

MapArea map_area(int width, int height) {
  const int top = kMargin + title_height() + 2 * kGap;
  const int left = kMargin + label_height() + kGap + measure("-8888", kTickScale).size.width + kGap + kTickLength;
  const int below = kTickLength + kGap + text_height() + kGap + label_height() + kMargin;
  const int beside = 2 * kGap + legend_width(width) + kMargin;
  return {left, top, width - left - beside, height - top - below};
}

bool env_map(Environment& env, std::uint64_t seed, int width, int height, TopDownMap& out) {
  EnvStep step;
  env.prepare_step(step);
  env.reset(seed, step);
  const MapArea area = map_area(width, height);
  return env.top_down_map(area.width, area.height, out);
}

Rgb outcome_colour(Outcome outcome) {
  switch (outcome) {
    case Outcome::reached:
      return {44, 160, 44};
    case Outcome::collided:
      return {214, 39, 40};
    case Outcome::out_of_bounds:
      return {148, 103, 189};
    case Outcome::ended:
      return {127, 127, 127};
    case Outcome::timed_out:
      return {31, 119, 180};
  }
  return {0, 0, 0};
}

void write_map_picture(const TopDownMap& map, const std::string& title, int width, int height, const fs::path& png) {
  write_png(framed(map_bgr(map, map_area(width, height)), map, title, map_entries(map), width, height), png, png.string());
}

void write_trajectories_picture(const TopDownMap& map, const std::vector<Trajectory>& trajectories,
                                const std::string& title, int width, int height, const fs::path& png) {
  const MapArea area = map_area(width, height);
  cv::Mat img = map_bgr(map, area);
  cv::addWeighted(img, 1 - kFade, cv::Mat(img.size(), img.type(), kBackground), kFade, 0, img);
  const auto at = [&](const std::pair<double, double>& p) {
    const double x = (p.second - map.east_min) / (map.east_max - map.east_min) * area.width;
    const double y = (map.north_max - p.first) / (map.north_max - map.north_min) * area.height;
    return cv::Point(cvRound(x * kSubpixel), cvRound(y * kSubpixel));
  };
  std::vector<int> counts(5, 0);
  for (const Trajectory& t : trajectories) {
    std::vector<cv::Point> line;
    for (const auto& p : t.points)
      if (std::isfinite(p.first) && std::isfinite(p.second)) line.push_back(at(p));
    if (line.empty()) continue;
    ++counts[static_cast<std::size_t>(t.outcome)];
    const cv::Scalar colour = bgr(outcome_colour(t.outcome));
    cv::polylines(img, line, false, kHalo, kPath + 2, cv::LINE_AA, kShift);
    cv::polylines(img, line, false, colour, kPath, cv::LINE_AA, kShift);
    const cv::Point end = line.back();
    if (t.outcome == Outcome::collided) {
      const int d = cvRound(kMarker * kSubpixel);
      for (const cv::Point& arm : {cv::Point(d, d), cv::Point(d, -d)}) {
        cv::line(img, end - arm, end + arm, kHalo, kPath + 2, cv::LINE_AA, kShift);
        cv::line(img, end - arm, end + arm, colour, kPath, cv::LINE_AA, kShift);
      }
    } else {
      cv::circle(img, end, cvRound(kMarker * kSubpixel), colour, cv::FILLED, cv::LINE_AA, kShift);
      cv::circle(img, end, cvRound(kMarker * kSubpixel), kHalo, 1, cv::LINE_AA, kShift);
    }
  }
  std::vector<Entry> legend;
  for (const Outcome o :
       {Outcome::reached, Outcome::collided, Outcome::out_of_bounds, Outcome::ended, Outcome::timed_out}) {
    const int n = counts[static_cast<std::size_t>(o)];
    if (n > 0)
      legend.push_back({std::string(outcome_label(o)) + " (" + std::to_string(n) + ")", bgr(outcome_colour(o)), true});
  }
  for (Entry& e : map_entries(map)) legend.push_back(std::move(e));
  write_png(framed(img, map, title, legend, width, height), png, png.string());
}

std::string trajectories_title(const std::string& run_name, const FlightMap& m) {
  if (m.flights.empty()) return "run " + run_name + ": no flight paths";
  const std::int64_t first = m.flights.front().episode, last = m.flights.back().episode;
  const std::string world = m.world ? fmt::format(" (world {})", *m.world) : "";
  return first == last ? fmt::format("run {}: flight path of training episode {}{}", run_name, first, world)
                       : fmt::format("run {}: flight paths of training episodes {} to {}{}", run_name, first, last, world);
}

bool draw_trajectories(Environment& env, const FlightMap& m, const std::string& title, int width, int height,
                       const std::filesystem::path& png, Logger& log) {
  if (m.flights.empty()) {
    log.info("no flight paths were recorded: no " + png.filename().string());
    return false;
  }
  if (m.world) env.select_world(*m.world);
  TopDownMap map;
  if (!env_map(env, m.map_seed, width, height, map)) {
    log.info("the env draws no top-down map: no " + png.filename().string() + " (the paths are in trajectories.csv)");
    return false;
  }
  write_trajectories_picture(map, m.flights, title, width, height, png);
  return true;
}

FigureSize figure_size(const std::string& text, const std::string& option) {
  const auto x = text.find('x');
  FigureSize size{0, 0};
  const auto whole = [](std::string_view s, int& out) {
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), out);
    return error == std::errc() && end == s.data() + s.size();
  };
  if (x == std::string::npos || !whole(std::string_view(text).substr(0, x), size.width) ||
      !whole(std::string_view(text).substr(x + 1), size.height) || size.width < min_figure_width ||
      size.height < min_figure_height || size.width > max_figure_side || size.height > max_figure_side) {
    throw Error(fmt::format("{} must be WIDTHxHEIGHT in pixels, from {}x{} to {}x{}, e.g. 900x700; not '{}'", option,
                            min_figure_width, min_figure_height, max_figure_side, max_figure_side, text));
  }
  return size;
}

}  // namespace vn::host
