#include "city_world.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vn/uav/world_builder.hpp>
#include <vn/error.hpp>
#include <vn/params.hpp>
#include <vn/rng.hpp>

namespace city {
namespace {

using vn::uav::add_body;
using vn::uav::kRoadTop;
using vn::uav::kRouteClearance;
using vn::uav::metres;

constexpr double kKerb = 0.15;         // m: the pavement stands this high above the road
constexpr double kAlley = 2;           // m between the lots of a block
constexpr double kLotMargin = 0.5;     // m kept free along a lot's edges
constexpr double kMinLot = 4;          // m: the smallest lot side a building fits on
constexpr double kCarGap = 4;          // m at least between cars on one loop
// m: the clearance round the start then stays above the pavements, and a drone there above
// the pedestrians' heads (1.9 m).
constexpr double kMinAltitude = kRouteClearance + 0.5;

// A closed rectangular loop at height z, its corners in the order it is driven.
struct Loop {
  std::array<Eigen::Vector3d, 4> corners;

  double side(std::size_t i) const { return (corners[(i + 1) % 4] - corners[i]).norm(); }
  double perimeter() const { return side(0) + side(1) + side(2) + side(3); }

  // The waypoints of a body that starts `s` metres along the loop: where it starts, then
  // the corners still ahead of it, so that its path is the same loop entered at s.
  std::vector<Eigen::Vector3d> entered_at(double s) const {
    s = std::fmod(s, perimeter());
    std::size_t i = 0;
    while (i < 3 && s >= side(i)) s -= side(i++);  // i < 3: rounding never leaves the loop
    std::vector<Eigen::Vector3d> points{corners[i] + (corners[(i + 1) % 4] - corners[i]) * (s / side(i))};
    for (std::size_t k = 1; k <= 4; ++k) points.push_back(corners[(i + k) % 4]);
    if ((points.back() - points.front()).norm() < 1e-9) points.pop_back();  // entered at a corner
    return points;
  }
};

// North-south from n0 to n1, east-west from e0 to e1.
struct Rect {
  double n0, n1, e0, e1;

  Rect grown(double by) const { return {n0 - by, n1 + by, e0 - by, e1 + by}; }
  // Clockwise seen from above (north, east, south, west): the right-hand side of the loop
  // faces the rectangle, as a car keeping right round a block has the kerb on its right.
  Loop clockwise(double z) const { return {{{{n0, e0, z}, {n1, e0, z}, {n1, e1, z}, {n0, e1, z}}}}; }
  Loop anticlockwise(double z) const { return {{{{n0, e0, z}, {n0, e1, z}, {n1, e1, z}, {n1, e0, z}}}}; }
};

void fill_block(vn::uav::World& w, vn::Rng& rng, const Rect& block, const Layout& layout) {
  const double n_mid = (block.n0 + block.n1) / 2, e_mid = (block.e0 + block.e1) / 2;
  add_body(w, vn::uav::Shape::box, "sidewalk", {n_mid, e_mid, -kKerb / 2}, {block.n1 - block.n0, block.e1 - block.e0, kKerb});
  const Rect inner = block.grown(-layout.sidewalk_width);
  const double lot_n = (inner.n1 - inner.n0 - kAlley) / 2, lot_e = (inner.e1 - inner.e0 - kAlley) / 2;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      if (rng.uniform() >= layout.building_probability) continue;
      const double n0 = inner.n0 + i * (lot_n + kAlley), e0 = inner.e0 + j * (lot_e + kAlley);
      const double room_n = lot_n - 2 * kLotMargin, room_e = lot_e - 2 * kLotMargin;
      const double length = room_n * rng.uniform(0.6, 1.0), width = room_e * rng.uniform(0.6, 1.0);
      const double height = rng.uniform(layout.min_height, layout.max_height);
      const double n = n0 + kLotMargin + length / 2 + rng.uniform() * (room_n - length);
      const double e = e0 + kLotMargin + width / 2 + rng.uniform() * (room_e - width);
      add_body(w, vn::uav::Shape::box, "building", {n, e, -height / 2}, {length, width, height});
    }
  }
}


// Cars spread over the blocks' loops, a few to a loop, evenly spaced so none drives into
// another; each loop at its own speed.
void add_cars(vn::uav::World& w, vn::Rng& rng, const std::vector<Rect>& blocks, const Layout& layout) {
  if (layout.cars == 0) return;
  const double lane = layout.road_width / 4;  // from the kerb to the middle of its lane
  std::vector<Loop> loops;
  for (const Rect& b : blocks) loops.push_back(b.grown(lane).clockwise(-kRoadTop - car_size.z() / 2));
  const int per_loop = static_cast<int>(loops.front().perimeter() / (car_size.x() + kCarGap));
  const int capacity = per_loop * static_cast<int>(loops.size());
  if (layout.cars > capacity) {
    throw vn::Error("city: " + std::to_string(layout.cars) + " cars do not fit round " + std::to_string(loops.size()) +
                    " blocks (at most " + std::to_string(capacity) + "); lower cars or raise size");
  }
  // Which loop each car drives: the loops in a seeded order, dealt round like cards.
  std::vector<std::size_t> order(loops.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  std::vector<int> on_loop(loops.size(), 0);
  for (int k = 0; k < layout.cars; ++k) ++on_loop[order[static_cast<std::size_t>(k) % order.size()]];
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (on_loop[i] == 0) continue;
    const double speed = layout.car_speed * rng.uniform(0.75, 1.25);
    const double first = rng.uniform(0, loops[i].perimeter()), spacing = loops[i].perimeter() / on_loop[i];
    for (int k = 0; k < on_loop[i]; ++k) {
      vn::uav::Body& car = add_body(w, vn::uav::Shape::box, "car", Eigen::Vector3d::Zero(), car_size);
      car.path = {loops[i].entered_at(first + k * spacing), speed};
      car.pose.position = car.path.waypoints.front();
    }
  }
}

// Pedestrians on the sidewalks, each round its block either way: those walking clockwise
// nearer the road, the others nearer the buildings, so that they pass each other.
void add_pedestrians(vn::uav::World& w, vn::Rng& rng, const std::vector<Rect>& blocks, const Layout& layout) {
  const double z = -kKerb - pedestrian_size.z() / 2;
  for (int k = 0; k < layout.pedestrians; ++k) {
    const Rect& b = blocks[rng.below(blocks.size())];
    const bool clockwise = rng.uniform() < 0.5;
    const Loop loop = clockwise ? b.grown(-layout.sidewalk_width / 3).clockwise(z)
                                : b.grown(-2 * layout.sidewalk_width / 3).anticlockwise(z);
    const double speed = layout.pedestrian_speed * rng.uniform(0.8, 1.2);
    vn::uav::Body& walker = add_body(w, vn::uav::Shape::box, "pedestrian", Eigen::Vector3d::Zero(), pedestrian_size);
    walker.path = {loop.entered_at(rng.uniform(0, loop.perimeter())), speed};
    walker.pose.position = walker.path.waypoints.front();
  }
}

}  // namespace

vn::uav::World generate(const Layout& layout, std::uint64_t seed) {
  const double least_block = layout.road_width + 2 * layout.sidewalk_width + kAlley + 2 * (kMinLot + 2 * kLotMargin);
  if (layout.block < least_block) {
    throw vn::Error("city: block (" + metres(layout.block) + ") leaves no room for buildings beside " +
                    metres(layout.road_width) + " roads and " + metres(layout.sidewalk_width) +
                    " sidewalks; make block at least " + metres(least_block));
  }
  if (layout.block > layout.size) {
    throw vn::Error("city: block (" + metres(layout.block) + ") is larger than the world (size " + metres(layout.size) +
                    "); lower block or raise size");
  }
  if (layout.min_height > layout.max_height) {
    throw vn::Error("city: min_height (" + metres(layout.min_height) + ") is above max_height (" +
                    metres(layout.max_height) + "); swap them");
  }
  if (layout.altitude < kMinAltitude) {
    throw vn::Error("city: an altitude of " + metres(layout.altitude) + " puts the start among the traffic; fly at " +
                    metres(kMinAltitude) + " or higher");
  }
  vn::Rng rng(seed);
  vn::uav::World w;
  const std::vector<double> roads = vn::uav::lay_roads(w, layout.size, layout.block, layout.road_width);
  const double half_road = layout.road_width / 2;
  std::vector<Rect> blocks;
  for (std::size_t i = 0; i + 1 < roads.size(); ++i)
    for (std::size_t j = 0; j + 1 < roads.size(); ++j)
      blocks.push_back(
          {roads[i] + half_road, roads[i + 1] - half_road, roads[j] + half_road, roads[j + 1] - half_road});
  for (const Rect& b : blocks) fill_block(w, rng, b, layout);
  draw_route(w, rng, layout.route_length, layout.altitude, "city");
  add_cars(w, rng, blocks, layout);
  add_pedestrians(w, rng, blocks, layout);
  return w;
}

}  // namespace city
