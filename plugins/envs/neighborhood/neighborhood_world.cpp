#include "neighborhood_world.hpp"

#include <cmath>
#include <string>
#include <vn/uav/world_builder.hpp>
#include <vn/error.hpp>
#include <vn/params.hpp>
#include <vn/rng.hpp>

namespace neighborhood {
namespace {

using vn::uav::add_body;
using vn::uav::metres;

constexpr double kLotMargin = 1.5;  // m kept free along a lot's edges

struct Rect {
  double n0, n1, e0, e1;
};

struct Footprint {
  double n, e, radius;
};

// A house near the lot's middle, then trees where they fit around it.
void fill_lot(vn::uav::World& w, vn::Rng& rng, const Rect& lot, const Layout& layout) {
  std::vector<Footprint> taken;
  const double side_n = lot.n1 - lot.n0, side_e = lot.e1 - lot.e0;
  if (rng.uniform() < layout.house_probability) {
    const double length = side_n * rng.uniform(0.4, 0.65), width = side_e * rng.uniform(0.4, 0.65);
    const double height = rng.uniform(layout.min_height, layout.max_height);
    const double n = lot.n0 + kLotMargin + length / 2 + rng.uniform() * (side_n - length - 2 * kLotMargin);
    const double e = lot.e0 + kLotMargin + width / 2 + rng.uniform() * (side_e - width - 2 * kLotMargin);
    const double yaw = rng.uniform(-0.15, 0.15);
    add_body(w, vn::uav::Shape::box, "house", {n, e, -height / 2}, {length, width, height}, yaw);
    add_body(w, vn::uav::Shape::box, "roof", {n, e, -height - 0.25}, {length + 0.6, width + 0.6, 0.5}, yaw);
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
      add_body(w, vn::uav::Shape::cylinder, "trunk", {n, e, -trunk / 2}, {0.4, 0.4, trunk});
      add_body(w, conifer ? vn::uav::Shape::cone : vn::uav::Shape::sphere, "foliage", {n, e, -trunk - crown_height / 2 + 0.2},
          {crown, crown, crown_height});
      taken.push_back({n, e, r});
      break;
    }
  }
}


}  // namespace

vn::uav::World generate(const Layout& layout, std::uint64_t seed) {
  if (layout.block < layout.road_width + 4 * kLotMargin + 6) {
    throw vn::Error("neighborhood: block (" + metres(layout.block) + ") leaves no room for lots beside " +
                    metres(layout.road_width) + " roads; make block at least road_width + 12");
  }
  vn::Rng rng(seed);
  vn::uav::World w;
  const std::vector<double> roads = vn::uav::lay_roads(w, layout.size, layout.block, layout.road_width);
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
  draw_route(w, rng, layout.route_length, layout.altitude, "neighborhood", layout.blocked_altitude);
  return w;
}

}  // namespace neighborhood
