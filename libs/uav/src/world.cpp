#include <vn/uav/world.hpp>

#include <cmath>
#include <utility>

namespace vn::uav {

std::string_view to_string(Shape shape) {
  switch (shape) {
    case Shape::box:
      return "box";
    case Shape::cylinder:
      return "cylinder";
    case Shape::sphere:
      return "sphere";
    case Shape::cone:
      return "cone";
  }
  return "unknown";
}

Pose Body::pose_at(double t) const {
  if (!moving()) return pose;
  const auto& w = path.waypoints;
  const std::size_t n = w.size();
  double perimeter = 0;
  for (std::size_t i = 0; i < n; ++i) perimeter += (w[(i + 1) % n] - w[i]).norm();
  if (perimeter == 0) return {w[0], pose.yaw};
  double s = std::fmod(path.speed * t, perimeter);
  for (std::size_t i = 0;; i = (i + 1) % n) {
    const Eigen::Vector3d leg = w[(i + 1) % n] - w[i];
    const double length = leg.norm();
    if (s <= length && length > 0) return {w[i] + leg * (s / length), std::atan2(leg.y(), leg.x())};
    s -= length;
  }
}

bool World::contains(const Eigen::Vector3d& point) const {
  return std::abs(point.x()) <= size.x() / 2 && std::abs(point.y()) <= size.y() / 2;
}

Eigen::Vector3f class_colour(std::string_view kind) {
  static const std::pair<std::string_view, Eigen::Vector3f> palette[] = {
      {"ground", {0.36f, 0.55f, 0.25f}},   {"road", {0.26f, 0.26f, 0.28f}},  {"house", {0.86f, 0.78f, 0.62f}},
      {"roof", {0.62f, 0.22f, 0.16f}},     {"trunk", {0.40f, 0.27f, 0.14f}}, {"foliage", {0.13f, 0.40f, 0.15f}},
      {"building", {0.55f, 0.60f, 0.68f}}, {"car", {0.15f, 0.30f, 0.78f}},   {"pedestrian", {0.92f, 0.55f, 0.10f}},
      {"wall", {0.75f, 0.20f, 0.55f}},     {"sky", {0.58f, 0.76f, 0.94f}},
  };
  for (const auto& [name, colour] : palette)
    if (name == kind) return colour;
  return Eigen::Vector3f::Constant(0.6f);
}

double heading(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

}  // namespace vn::uav
