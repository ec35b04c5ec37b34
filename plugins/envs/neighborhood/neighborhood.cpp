// neighborhood: the paper's static neighbourhood (Section 6.1.1) — houses, trees and roads
// — with a drone that must fly from a start to a destination 100 m away (Section 6.1.3).
//
// The world is generated from world_seed and the layout parameters, or read from a world
// file (see vn/uav/world_file.hpp) that a researcher can edit; save_world writes the world in
// use, generated or read, to start such a file from. The drone, camera, features, signals
// and the end of an episode are vn::uav::DroneEnv's.
#include <vn/plugin.hpp>
#include <vn/uav/drone_env.hpp>
#include <vn/uav/world_builder.hpp>

#include "neighborhood_world.hpp"

namespace {

neighborhood::Layout layout_of(const vn::Params& p) {
  const neighborhood::Layout layout{
      p.number("size"),       p.number("block"),           p.number("road_width"), p.number("house_probability"),
      p.number("trees"),      p.number("route_length"),    p.number("altitude"),   p.number("min_height"),
      p.number("max_height"), p.number("blocked_altitude")};
  // A block holds four lots, each a house of two bodies (house_probability) and its trees.
  vn::uav::check_world_size("neighborhood", layout.size, layout.block,
                            4 * (2 * layout.house_probability + layout.trees));
  if (layout.min_height > layout.max_height) {
    throw vn::Error("neighborhood: min_height (" + vn::uav::metres(layout.min_height) + ") is above max_height (" +
                    vn::uav::metres(layout.max_height) + "): lower min_height or raise max_height");
  }
  return layout;
}

class Neighborhood final : public vn::uav::DroneEnv {
 public:
  static vn::Schema schema() {
    vn::Schema s = vn::uav::DroneEnv::schema();
    vn::uav::add_world_source(s, "its houses, trees and route");
    s.number("size", 200, "side of the square world (m)", {.min = 50, .max = 5000})
        .number("block", 50, "distance between roads (m)", {.min = 10})
        .number("road_width", 8, "road width (m)", {.min = 1})
        .number("house_probability", 0.85, "chance that a lot has a house", {.min = 0, .max = 1})
        .number("trees", 3, "mean number of trees per lot", {.min = 0, .max = 20})
        .number("altitude", 5, "altitude of the start and the destination (m)", {.min = 0.5})
        .number("min_height", 4, "lowest wall height of a house (m); its roof adds 0.5 m", {.min = 1, .max = 100})
        .number("max_height", 9, "highest wall height of a house (m): roofs reach 9.5 m, under the 12 m ceiling",
                {.min = 1, .max = 100})
        .number("blocked_altitude", 0,
                "the straight line from start to destination is blocked at this altitude (m) too, so that no "
                "straight flight below it passes (with max_height above the ceiling: none at all); 0: only at "
                "altitude, where the drone starts",
                {.min = 0, .max = 100});
    return s;
  }

  Neighborhood(const vn::Params& p, const vn::Context& context)
      : DroneEnv(p, context,
                 vn::uav::world_from(
                     p, context.log,
                     [layout = layout_of(p)](std::uint64_t seed, double route_length) {
                       neighborhood::Layout l = layout;
                       l.route_length = route_length;
                       return neighborhood::generate(l, seed);
                     }),
                 "neighborhood") {}
};

}  // namespace

VN_PLUGIN(Neighborhood, "neighborhood", "1.0.0",
          "static neighbourhood of houses, trees and roads; fly 100 m to a destination with a front camera")
