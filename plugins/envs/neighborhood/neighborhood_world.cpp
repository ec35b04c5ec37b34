#include "neighborhood_world.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <uav/physics.hpp>
#include <vn/error.hpp>
#include <vn/params.hpp>
#include <vn/rng.hpp>

namespace neighborhood {
namespace {

constexpr double kLotMargin = 1.5;     // m kept free along a lot's edges
constexpr double kRouteMargin = 10;    // m between the route's ends and the world's edge
constexpr double kRouteClearance = 3;  // m around the start and the destination
constexpr int kRouteTries = 2000;

std::string metres(double x) { return vn::to_string(vn::ParamValue(x)) + " m"; }

struct Rect {
  double n0, n1, e0, e1;
};

void add(uav::World& w, uav::Shape shape, const char* kind, const Eigen::Vector3d& position,
         const Eigen::Vector3d& size, double yaw = 0) {
  uav::Body b;
  b.shape = shape;
  b.kind = kind;
  b.size = size;
  b.pose = {position, yaw};
  b.colour = uav::class_colour(kind);
  w.bodies.push_back(std::move(b));
}

struct Footprint {
  double n, e, radius;
};

// A house near the lot's middle, then trees where they fit around it.
void fill_lot(uav::World& w, vn::Rng& rng, const Rect& lot, const Layout& layout) {
  std::vector<Footprint> taken;
  const double side_n = lot.n1 - lot.n0, side_e = lot.e1 - lot.e0;
  if (rng.uniform() < layout.house_probability) {
    const double length = side_n * rng.uniform(0.4, 0.65), width = side_e * rng.uniform(0.4, 0.65);
    const double height = rng.uniform(4, 9);
    const double n = lot.n0 + kLotMargin + length / 2 + rng.uniform() * (side_n - length - 2 * kLotMargin);
    const double e = lot.e0 + kLotMargin + width / 2 + rng.uniform() * (side_e - width - 2 * kLotMargin);
    const double yaw = rng.uniform(-0.15, 0.15);
    add(w, uav::Shape::box, "house", {n, e, -height / 2}, {length, width, height}, yaw);
    add(w, uav::Shape::box, "roof", {n, e, -height - 0.25}, {length + 0.6, width + 0.6, 0.5}, yaw);
    taken.push_back({n, e, std::hypot(length, width) / 2 + 0.5});
  }
  const auto count = static_cast<int>(rng.below(static_cast<std::uint64_t>(2 * layout.trees) + 1));
  for (int t = 0; t < count; ++t) {
    const bool conifer = rng.uniform() < 0.5;
    const double crown = conifer ? rng.uniform(2.5, 4) : rng.uniform(3, 5.5);  // diameter
    const double trunk = conifer ? rng.uniform(1, 2) : rng.uniform(2, 3.5);    // height
    const double crown_height = conifer ? rng.uniform(4, 7) : crown;
    const double r = crown / 2;
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double n = rng.uniform(lot.n0 + r, lot.n1 - r), e = rng.uniform(lot.e0 + r, lot.e1 - r);
      bool fits = true;
      for (const Footprint& f : taken) fits = fits && std::hypot(n - f.n, e - f.e) > f.radius + r;
      if (!fits) continue;
      add(w, uav::Shape::cylinder, "trunk", {n, e, -trunk / 2}, {0.4, 0.4, trunk});
      add(w, conifer ? uav::Shape::cone : uav::Shape::sphere, "foliage", {n, e, -trunk - crown_height / 2 + 0.2},
          {crown, crown, crown_height});
      taken.push_back({n, e, r});
      break;
    }
  }
}

void draw_route(uav::World& w, vn::Rng& rng, const Layout& layout) {
  const uav::Physics probe(w);
  const double half = layout.size / 2 - kRouteMargin;
  for (int attempt = 0; attempt < kRouteTries; ++attempt) {
    const Eigen::Vector3d start(rng.uniform(-half, half), rng.uniform(-half, half), -layout.altitude);
    const double bearing = rng.uniform(0, 2 * std::numbers::pi);
    const Eigen::Vector3d destination =
        start + layout.route_length * Eigen::Vector3d(std::cos(bearing), std::sin(bearing), 0);
    if (std::abs(destination.x()) > half || std::abs(destination.y()) > half) continue;
    if (!probe.clear(start, kRouteClearance) || !probe.clear(destination, kRouteClearance)) continue;
    if (!probe.first_hit(start, destination)) continue;  // a free straight line is no task
    w.start = start;
    w.destination = destination;
    w.start_yaw = bearing;
    return;
  }
  throw vn::Error("neighborhood: no start and destination " + metres(layout.route_length) +
                  " apart fit this layout (both clear of bodies, the line between them blocked, " +
                  metres(kRouteMargin) + " inside the edges); raise size or lower route_length");
}

}  // namespace

uav::World generate(const Layout& layout, std::uint64_t seed) {
  if (layout.block < layout.road_width + 4 * kLotMargin + 6) {
    throw vn::Error("neighborhood: block (" + metres(layout.block) + ") leaves no room for lots beside " +
                    metres(layout.road_width) + " roads; make block at least road_width + 12");
  }
  vn::Rng rng(seed);
  uav::World w;
  w.size = {layout.size, layout.size};
  // The ground reaches past the bounds, so the camera sees no edge of the world.
  add(w, uav::Shape::box, "ground", {0, 0, 0.5}, {layout.size + 200, layout.size + 200, 1});
  std::vector<double> roads;
  for (double c = -layout.size / 2; c <= layout.size / 2 + 1e-9; c += layout.block) roads.push_back(c);
  for (double c : roads) {
    add(w, uav::Shape::box, "road", {0, c, -0.02}, {layout.size, layout.road_width, 0.04});
    add(w, uav::Shape::box, "road", {c, 0, -0.02}, {layout.road_width, layout.size, 0.04});
  }
  const double half_road = layout.road_width / 2;
  for (std::size_t i = 0; i + 1 < roads.size(); ++i) {
    for (std::size_t j = 0; j + 1 < roads.size(); ++j) {
      const double n0 = roads[i] + half_road, n1 = roads[i + 1] - half_road;
      const double e0 = roads[j] + half_road, e1 = roads[j + 1] - half_road;
      const double nm = (n0 + n1) / 2, em = (e0 + e1) / 2;
      for (const Rect& lot : {Rect{n0, nm, e0, em}, Rect{n0, nm, em, e1}, Rect{nm, n1, e0, em}, Rect{nm, n1, em, e1}})
        fill_lot(w, rng, lot, layout);
    }
  }
  draw_route(w, rng, layout);
  return w;
}

}  // namespace neighborhood
