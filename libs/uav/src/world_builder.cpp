#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <vn/error.hpp>
#include <vn/uav/physics.hpp>
#include <vn/uav/world_builder.hpp>
#include <vn/uav/world_file.hpp>

namespace vn::uav {
namespace {

constexpr double kRouteMargin = 10;  // m between the route's ends and the world's edge
constexpr int kRouteTries = 2000;

}  // namespace

std::string metres(double x) { return vn::to_string(vn::ParamValue(x)) + " m"; }

Body& add_body(World& w, Shape shape, const char* kind, const Eigen::Vector3d& position, const Eigen::Vector3d& size,
               double yaw) {
  Body b;
  b.shape = shape;
  b.kind = kind;
  b.size = size;
  b.pose = {position, yaw};
  b.colour = class_colour(kind);
  w.bodies.push_back(std::move(b));
  return w.bodies.back();
}

std::vector<double> lay_roads(World& w, double size, double block, double road_width) {
  w.size = {size, size};
  add_body(w, Shape::box, "ground", {0, 0, 0.5}, {size + 200, size + 200, 1});
  std::vector<double> roads;
  for (double c = -size / 2; c <= size / 2 + 1e-9; c += block) roads.push_back(c);
  for (double c : roads) {
    add_body(w, Shape::box, "road", {0, c, -kRoadTop / 2}, {size, road_width, kRoadTop});
    add_body(w, Shape::box, "road", {c, 0, -kRoadTop / 2}, {road_width, size, kRoadTop});
  }
  return roads;
}

void draw_route(World& w, vn::Rng& rng, double route_length, double altitude, const std::string& env,
                double blocked_altitude) {
  const Physics probe(w);
  const double half_n = w.size.x() / 2 - kRouteMargin, half_e = w.size.y() / 2 - kRouteMargin;
  for (int attempt = 0; attempt < kRouteTries; ++attempt) {
    const Eigen::Vector3d start(rng.uniform(-half_n, half_n), rng.uniform(-half_e, half_e), -altitude);
    const double bearing = rng.uniform(0, 2 * std::numbers::pi);
    const Eigen::Vector3d destination = start + route_length * Eigen::Vector3d(std::cos(bearing), std::sin(bearing), 0);
    if (std::abs(destination.x()) > half_n || std::abs(destination.y()) > half_e) continue;
    if (!probe.clear(start, kRouteClearance) || !probe.clear(destination, kRouteClearance)) continue;
    if (!probe.first_hit(start, destination)) continue;  // a free straight line is no task
    const Eigen::Vector3d up(0, 0, altitude - blocked_altitude);
    if (blocked_altitude > 0 && !probe.first_hit(start + up, destination + up)) continue;
    w.start = start;
    w.destination = destination;
    w.start_yaw = bearing;
    return;
  }
  throw vn::Error(env + ": no start and destination " + metres(route_length) +
                  " apart fit this layout (both clear of bodies, the line between them blocked" +
                  (blocked_altitude > 0 ? " at " + metres(altitude) + " and at " + metres(blocked_altitude) : "") +
                  ", " + metres(kRouteMargin) + " inside the edges); raise size or lower route_length" +
                  (blocked_altitude > 0 ? ", or lower blocked_altitude" : ""));
}

void check_world_size(const std::string& env, double size, double block, double per_block, double moving) {
  const double blocks = std::ceil(size / block) * std::ceil(size / block);
  const double bodies = blocks * per_block + moving;
  if (bodies <= kMaxWorldBodies) return;
  char text[256];
  std::snprintf(
      text, sizeof text,
      "%s: a world of size %s with block %s has %.3g blocks, about %.3g bodies: more than the %.0f a world may "
      "hold (the default world has a few hundred); lower size, or raise block",
      env.c_str(), metres(size).c_str(), metres(block).c_str(), blocks, bodies, kMaxWorldBodies);
  throw vn::Error(text);
}

void add_world_source(vn::Schema& s, const std::string& seed_draws) {
  s.string("world_file", "", "read the world from this YAML file (relative to the working folder); empty: generate it")
      .string("save_world", "", "write the world in use to this YAML file, to edit and read back with world_file")
      .integer("world_seed", 1, "seed of the generated world: " + seed_draws, {.min = 0})
      .number("route_length", 100, "distance from start to destination (m); Section 6.1.3", {.min = 1})
      // Not in the paper, which flies 100 m from the first episode. Routes of 40 m are what
      // TD3 learns from the camera in both worlds (configs/vision/course/*_small.yaml), where
      // at 100 m the guide's flights rarely arrive and it learns nothing (docs/results.md).
      .number("easiest_route", 40,
              "with a curriculum (run.curriculum), the route length (m) at difficulty 0: difficulty d flies "
              "easiest_route + d·(route_length − easiest_route), 1 the task",
              {.min = 1});
}

WorldSource world_from(const vn::Params& p, vn::Logger& log, WorldGenerator generate) {
  WorldSource source;
  if (const std::string& file = p.string("world_file"); !file.empty()) {
    source.world = read_world(file);
    log.info("world read from " + file);
  } else {
    source.world = generate(static_cast<std::uint64_t>(p.integer("world_seed")), p.number("route_length"));
    source.generate = std::move(generate);
    log.info("world generated from world_seed " + std::to_string(p.integer("world_seed")));
  }
  if (const std::string& file = p.string("save_world"); !file.empty()) {
    write_world(source.world, file);
    log.info("world written to " + std::filesystem::absolute(file).string());
  }
  return source;
}

}  // namespace vn::uav
