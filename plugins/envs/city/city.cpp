// city: the paper's dynamic city block (Section 6.1.1) — high-rise buildings, roads and
// sidewalks, with cars and pedestrians moving along them — and a drone that must fly from
// a start to a destination 100 m away (Section 6.1.3).
//
// The world is generated from world_seed and the layout parameters, or read from a world
// file (see vn/uav/world_file.hpp); save_world writes the world in use to start such a file
// from. Cars and pedestrians are kinematic bodies on closed loops: they are seen in RGB and
// depth and a drone that touches one has collided. Each episode restarts them from the
// moment its seed draws (vary_traffic), so the same seed gives the same episode. The
// drone, camera, features, signals and the end of an episode are vn::uav::DroneEnv's, with the
// same parameters as the neighborhood env, so one base config serves both.
#include <vn/plugin.hpp>
#include <vn/uav/drone_env.hpp>
#include <vn/uav/world_builder.hpp>

#include "city_world.hpp"

namespace {

// s: an hour, longer than any loop takes, so a moment drawn from it puts every moving body
// anywhere on its loop alike.
constexpr double kTrafficCycle = 3600;

city::Layout layout_of(const vn::Params& p) {
  city::Layout layout;
  layout.size = p.number("size");
  layout.block = p.number("block");
  layout.road_width = p.number("road_width");
  layout.sidewalk_width = p.number("sidewalk_width");
  layout.building_probability = p.number("building_probability");
  layout.min_height = p.number("min_height");
  layout.max_height = p.number("max_height");
  layout.cars = static_cast<int>(p.integer("cars"));
  layout.car_speed = p.number("car_speed");
  layout.pedestrians = static_cast<int>(p.integer("pedestrians"));
  layout.pedestrian_speed = p.number("pedestrian_speed");
  layout.route_length = p.number("route_length");
  layout.altitude = p.number("altitude");
  // A block holds four sidewalks and four lots, each with a building at building_probability;
  // the traffic comes on top.
  vn::uav::check_world_size("city", layout.size, layout.block, 4 + 4 * layout.building_probability,
                            layout.cars + layout.pedestrians);
  return layout;
}

class City final : public vn::uav::DroneEnv {
 public:
  static vn::Schema schema() {
    const city::Layout d;
    vn::Schema s = vn::uav::DroneEnv::schema();
    vn::uav::add_world_source(s, "its buildings, route and traffic");
    s.number("size", d.size, "side of the square world (m)", {.min = 50, .max = 5000})
        .number("block", d.block, "distance between the centre lines of neighbouring roads (m)", {.min = 10})
        .number("road_width", d.road_width, "road width (m): two lanes", {.min = 4})
        .number("sidewalk_width", d.sidewalk_width, "width of the sidewalk round each block (m)", {.min = 1})
        .number("building_probability", d.building_probability, "chance that a lot has a building",
                {.min = 0, .max = 1})
        .number("min_height", d.min_height, "lowest building (m)", {.min = 1})
        .number("max_height", d.max_height, "highest building (m)", {.min = 1})
        .integer("cars", d.cars, "cars driving round the blocks", {.min = 0, .max = 10000})
        .number("car_speed", d.car_speed, "mean speed of the cars (m/s); each block's loop within ±25% of it",
                {.min = 0.1, .max = 50})
        .integer("pedestrians", d.pedestrians, "pedestrians walking round the blocks on the sidewalks",
                 {.min = 0, .max = 10000})
        .number("pedestrian_speed", d.pedestrian_speed, "mean walking speed (m/s); each pedestrian within ±20% of it",
                {.min = 0.1, .max = 10})
        .boolean("vary_traffic", true,
                 "start each episode's cars and pedestrians at a moment of their loops drawn from the episode's "
                 "seed; false: every episode starts them where the world puts them")
        .number("altitude", d.altitude, "altitude of the start and the destination (m), above the traffic",
                {.min = 3.5});
    return s;
  }

  City(const vn::Params& p, const vn::Context& context)
      : DroneEnv(
            p, context,
            vn::uav::world_from(p, context.log,
                                [layout = layout_of(p)](std::uint64_t seed, double route_length) {
                                  city::Layout l = layout;
                                  l.route_length = route_length;
                                  return city::generate(l, seed);
                                }),
            "city"),
        vary_traffic_(p.boolean("vary_traffic")) {}

 protected:
  double traffic_start(std::uint64_t seed) const override {
    if (!vary_traffic_) return 0;
    // A stream of its own: start_jitter draws the start from the seed itself.
    vn::Rng rng(vn::derive_seed(seed, 1));
    return rng.uniform(0, kTrafficCycle);
  }

 private:
  bool vary_traffic_;
};

}  // namespace

VN_PLUGIN(City, "city", "1.0.0",
          "dynamic city block of high-rises with moving cars and pedestrians; fly 100 m to a destination with a front "
          "camera")
