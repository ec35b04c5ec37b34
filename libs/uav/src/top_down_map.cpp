#include <vn/uav/top_down_map.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vn/error.hpp>

namespace vn::uav {
namespace {

// Sub-pixel vertex positions, so that footprints a few pixels wide keep their shape.
constexpr int kShift = 4;
constexpr double kSubpixel = 1 << kShift;
constexpr double kFlat = 0.5;  // m: bodies whose top is no higher (ground, roads) are flat: no outline, no shadow
constexpr double kLeastRadius = 1.5;  // px: half the least width drawn, so a pedestrian on a city map is a dot
constexpr int kRoundSides = 24;       // of the polygon a round footprint is drawn as
// Shadows give the heights away: they fall away from the camera's sun (camera.cpp's to_sun,
// from the south-west), a fifth of a metre per metre of height, at most 12 m.
constexpr double kShadowPerMetre = 0.2, kLongestShadow = 12, kShadowDarkness = 0.35;
// In the picture's pixels: 0.5 east, 0.3 north.
const cv::Point2d kShadowDirection = cv::Point2d(0.5, -0.3) / std::hypot(0.5, 0.3);
const vn::TopDownMap::Key kStart{"start", 255, 255, 255}, kDestination{"destination", 255, 210, 0};
const cv::Scalar kRim(0, 0, 0);

cv::Scalar rgb(const vn::TopDownMap::Key& key) { return {double(key.r), double(key.g), double(key.b)}; }

// The picture's pixels in metres: north up, east to the right.
struct Frame {
  double metres_per_pixel, north_max, east_min;

  cv::Point2d at(double north, double east) const {
    return {(east - east_min) / metres_per_pixel, (north_max - north) / metres_per_pixel};
  }
};

cv::Scalar rgb(const Eigen::Vector3f& colour) {
  return {std::round(colour.x() * 255.0), std::round(colour.y() * 255.0), std::round(colour.z() * 255.0)};
}

// A body's outline seen from above, in pixels.
std::vector<cv::Point2d> footprint(const Body& body, const Pose& pose, const Frame& frame) {
  std::vector<cv::Point2d> points;
  if (body.shape == Shape::box) {
    const Eigen::Vector2d forward(std::cos(pose.yaw), std::sin(pose.yaw)), right(-forward.y(), forward.x());
    const double least = kLeastRadius * frame.metres_per_pixel;
    const double half_length = std::max(body.size.x() / 2, least), half_width = std::max(body.size.y() / 2, least);
    for (const auto [f, r] : {std::pair{1, 1}, {1, -1}, {-1, -1}, {-1, 1}}) {
      const Eigen::Vector2d c = pose.position.head<2>() + f * half_length * forward + r * half_width * right;
      points.push_back(frame.at(c.x(), c.y()));
    }
    return points;
  }
  const double radius = std::max(body.size.x() / 2 / frame.metres_per_pixel, kLeastRadius);
  const cv::Point2d centre = frame.at(pose.position.x(), pose.position.y());
  for (int k = 0; k < kRoundSides; ++k) {
    const double a = 2 * std::numbers::pi * k / kRoundSides;
    points.push_back(centre + radius * cv::Point2d(std::cos(a), std::sin(a)));
  }
  return points;
}

cv::Point fixed(const cv::Point2d& p) { return {cvRound(p.x * kSubpixel), cvRound(p.y * kSubpixel)}; }

std::vector<cv::Point> fixed(const std::vector<cv::Point2d>& points) {
  std::vector<cv::Point> out;
  for (const cv::Point2d& p : points) out.push_back(fixed(p));
  return out;
}

// The ground a body shades: its footprint swept the way the camera's sun throws shadows.
std::vector<cv::Point> shadow(const std::vector<cv::Point2d>& outline, double top, const Frame& frame) {
  const double length = std::min(kShadowPerMetre * top, kLongestShadow) / frame.metres_per_pixel;
  const cv::Point2d away = length * kShadowDirection;
  std::vector<cv::Point> swept = fixed(outline);
  for (const cv::Point2d& p : outline) swept.push_back(fixed(p + away));
  std::vector<cv::Point> hull;
  cv::convexHull(swept, hull);
  return hull;
}

// The picture darkened where `shade` (0-255) says a shadow falls.
void darken(cv::Mat& picture, const cv::Mat& shade) {
  cv::Mat lit, dark;
  picture.convertTo(lit, CV_32FC3);
  cv::cvtColor(shade, dark, cv::COLOR_GRAY2RGB);
  dark.convertTo(dark, CV_32FC3, kShadowDarkness / 255);
  lit = lit.mul(cv::Scalar::all(1) - dark);
  lit.convertTo(picture, CV_8UC3);
}

// The start (a disc with a tick the way the drone faces) and the destination (a disc in
// the ring of its reach radius), sized to the picture.
void draw_marks(const MapMarks& marks, const Frame& frame, cv::Mat& picture) {
  const int marker = std::max(5, cvRound(std::min(picture.cols, picture.rows) / 70.0));
  const int rim = std::max(2, marker / 4);
  const auto radius = [](double px) { return cvRound(px * kSubpixel); };
  const cv::Point2d start = frame.at(marks.start.x(), marks.start.y());
  const cv::Point2d facing = start + 2.0 * marker * cv::Point2d(std::sin(marks.start_yaw), -std::cos(marks.start_yaw));
  cv::line(picture, fixed(start), fixed(facing), kRim, rim, cv::LINE_AA, kShift);
  cv::circle(picture, fixed(start), radius(marker), rgb(kStart), cv::FILLED, cv::LINE_AA, kShift);
  cv::circle(picture, fixed(start), radius(marker), kRim, rim, cv::LINE_AA, kShift);
  const cv::Point destination = fixed(frame.at(marks.destination.x(), marks.destination.y()));
  const double ring = marks.reach_radius / frame.metres_per_pixel;
  if (ring > marker) {
    cv::circle(picture, destination, radius(ring), kRim, rim + 2, cv::LINE_AA, kShift);
    cv::circle(picture, destination, radius(ring), rgb(kDestination), rim, cv::LINE_AA, kShift);
  }
  cv::circle(picture, destination, radius(marker), rgb(kDestination), cv::FILLED, cv::LINE_AA, kShift);
  cv::circle(picture, destination, radius(marker), kRim, rim, cv::LINE_AA, kShift);

}

}  // namespace

void draw_top_down_map(const World& world, double t, const MapMarks& marks, int width, int height,
                       vn::TopDownMap& out) {
  constexpr int least = 16, most = 8192;
  if (width < least || height < least || width > most || height > most) {
    throw vn::Error("a top-down map of " + std::to_string(width) + "x" + std::to_string(height) +
                    " pixels cannot be drawn; ask for " + std::to_string(least) + " to " + std::to_string(most) +
                    " pixels a side");
  }
  // The world's bounds, the longer way fitted to the picture, the other widened to match.
  const double metres_per_pixel = std::max(world.size.x() / height, world.size.y() / width);
  const Frame frame{metres_per_pixel, metres_per_pixel * height / 2, -metres_per_pixel * width / 2};
  out.north_max = frame.north_max;
  out.north_min = -frame.north_max;
  out.east_min = frame.east_min;
  out.east_max = -frame.east_min;

  // The classes in the order they first appear in the world.
  std::vector<std::string> kinds;
  std::vector<Eigen::Vector3f> kind_colours;
  std::vector<std::uint16_t> label_of;
  std::vector<Pose> poses;
  for (const Body& b : world.bodies) {
    auto kind = std::find(kinds.begin(), kinds.end(), b.kind);
    if (kind == kinds.end()) {
      kind_colours.push_back(b.colour);
      kind = kinds.insert(kinds.end(), b.kind);
    }
    label_of.push_back(static_cast<std::uint16_t>(kind - kinds.begin() + 1));
    poses.push_back(b.pose_at(t));
  }
  // Painted from the lowest top to the highest: first the flat bodies, then every shadow
  // over them, then the bodies that stand up.
  std::vector<std::size_t> order(world.bodies.size());
  std::iota(order.begin(), order.end(), 0);
  const auto top = [&](std::size_t i) { return -poses[i].position.z() + world.bodies[i].size.z() / 2; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return top(a) < top(b); });
  const auto standing = std::find_if(order.begin(), order.end(), [&](std::size_t i) { return top(i) > kFlat; });

  // Drawn twice: in colour, antialiased, and by the number of each body's class, sharp, so
  // that what shows of each class can be counted.
  cv::Mat picture(height, width, CV_8UC3, cv::Scalar(235, 235, 235));  // RGB, where nothing is
  cv::Mat labels(height, width, CV_16U, cv::Scalar(0));
  const auto paint = [&](std::size_t i, bool stands) {
    const cv::Scalar fill = rgb(world.bodies[i].colour);
    const std::vector<cv::Point> polygon = fixed(footprint(world.bodies[i], poses[i], frame));
    cv::fillConvexPoly(picture, polygon, fill, cv::LINE_AA, kShift);
    if (stands) cv::polylines(picture, polygon, true, fill * 0.55, 1, cv::LINE_AA, kShift);
    cv::fillConvexPoly(labels, polygon, label_of[i], cv::LINE_8, kShift);
  };
  for (auto i = order.begin(); i != standing; ++i) paint(*i, false);
  cv::Mat shade(height, width, CV_8U, cv::Scalar(0));
  for (auto i = standing; i != order.end(); ++i)
    cv::fillConvexPoly(shade, shadow(footprint(world.bodies[*i], poses[*i], frame), top(*i), frame), 255, cv::LINE_AA,
                       kShift);
  darken(picture, shade);
  for (auto i = standing; i != order.end(); ++i) paint(*i, true);

  std::vector<bool> shows(kinds.size(), false);
  for (int row = 0; row < height; ++row) {
    const std::uint16_t* l = labels.ptr<std::uint16_t>(row);
    for (int col = 0; col < width; ++col)
      if (l[col] > 0) shows[l[col] - 1] = true;
  }

  draw_marks(marks, frame, picture);

  out.image.resize({width, height, 3});
  for (int row = 0; row < height; ++row)
    std::copy_n(picture.ptr<std::uint8_t>(row), width * 3, &out.image.data[row * width * 3]);
  out.legend.clear();
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    if (!shows[k]) continue;
    const cv::Scalar c = rgb(kind_colours[k]);
    out.legend.push_back(
        {kinds[k], static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]), static_cast<std::uint8_t>(c[2])});
  }
  out.legend.push_back(kStart);
  out.legend.push_back(kDestination);
}

}  // namespace vn::uav
