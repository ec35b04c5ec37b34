// neighborhood: the paper's static neighbourhood (Section 6.1.1) — houses, trees and roads
// — with a drone that must fly from a start to a destination 100 m away (Section 6.1.3).
//
// The world is generated from world_seed and the layout parameters, or read from a world
// file (see vn/uav/world_file.hpp) that a researcher can edit; save_world writes the world in
// use, generated or read, to start such a file from. The drone, camera, features, signals
// and the end of an episode are vn::uav::DroneEnv's.
#include <vn/uav/drone_env.hpp>
#include <vn/uav/world_builder.hpp>
#include <vn/plugin.hpp>

#include "neighborhood_world.hpp"

namespace {

neighborhood::Layout layout_of(const vn::Params& p) {
  return {p.number("size"),  p.number("block"),        p.number("road_width"), p.number("house_probability"),
          p.number("trees"), p.number("route_length"), p.number("altitude")};
}

class Neighborhood final : public vn::uav::DroneEnv {
 public:
  static vn::Schema schema() {
    vn::Schema s = vn::uav::DroneEnv::schema();
    vn::uav::add_world_source(s, "its houses, trees and route");
    s.number("size", 200, "side of the square world (m)", {.min = 50})
        .number("block", 50, "distance between roads (m)", {.min = 10})
        .number("road_width", 8, "road width (m)", {.min = 1})
        .number("house_probability", 0.85, "chance that a lot has a house", {.min = 0, .max = 1})
        .number("trees", 3, "mean number of trees per lot", {.min = 0, .max = 20})
        .number("route_length", 100, "distance from start to destination (m); Section 6.1.3", {.min = 1})
        .number("altitude", 5, "altitude of the start and the destination (m)", {.min = 0.5});
    return s;
  }

  Neighborhood(const vn::Params& p, const vn::Context& context)
      : DroneEnv(p, context,
                 vn::uav::world_from(p, context.log,
                                 [&](std::uint64_t seed) { return neighborhood::generate(layout_of(p), seed); }),
                 "neighborhood") {}
};

}  // namespace

VN_PLUGIN(Neighborhood, "neighborhood", "1.0.0",
          "static neighbourhood of houses, trees and roads; fly 100 m to a destination with a front camera")
