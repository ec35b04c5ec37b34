// What the generated drone worlds (neighborhood, city) share: adding bodies, drawing the
// route of a flight, and the parameters that say where a world comes from — a seed, or a
// world file a researcher can edit.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>
#include <vn/logger.hpp>
#include <vn/params.hpp>
#include <vn/rng.hpp>
#include <vn/uav/world.hpp>

namespace vn::uav {

// m kept clear of every body round the start and the destination.
inline constexpr double kRouteClearance = 3;

// m: a road's surface stands this high above the ground.
inline constexpr double kRoadTop = 0.04;

// "12.5 m", for error messages.
std::string metres(double x);

// Adds a body in its kind's class colour; returns it, so a moving body can be given a path.
Body& add_body(World& w, Shape shape, const char* kind, const Eigen::Vector3d& position, const Eigen::Vector3d& size,
               double yaw = 0);

// Makes w a square world `size` across: the ground, reaching past the bounds so that the
// camera sees no edge of the world, and a grid of roads `block` apart, from edge to edge.
// Returns the roads' centre lines (the same north and east), from -size/2 up.
std::vector<double> lay_roads(World& w, double size, double block, double road_width);

// Draws the start and the destination route_length apart at `altitude`, both
// kRouteClearance clear of every body and 10 m or more inside the world's edges, with the
// straight line between them blocked (a free line is no task), and blocked again when
// raised to `blocked_altitude` if that is above 0 (so that no straight flight below it
// passes); the drone starts facing the destination. Throws vn::Error naming `env` when no
// such route fits.
void draw_route(World& w, vn::Rng& rng, double route_length, double altitude, const std::string& env,
                double blocked_altitude = 0);

// The most bodies a generated world may hold: the worlds shipped hold a few hundred, and a
// world is rebuilt every episode; a million takes minutes and gigabytes to make.
inline constexpr double kMaxWorldBodies = 100000;

// Refuses, before anything is made, a layout whose world would hold more than
// kMaxWorldBodies: (size / block)² blocks of about `per_block` bodies each, and `moving` more. A size of
// 1e9 once made vnhost silent for minutes while it grew past a gigabyte.
void check_world_size(const std::string& env, double size, double block, double per_block, double moving = 0);

// Declares world_file, save_world, world_seed, route_length and easiest_route;
// `seed_draws` says what the seed decides.
void add_world_source(vn::Schema& s, const std::string& seed_draws);

// A generated world of a seed, its route `route_length` long (the layout's other
// parameters bound in).
using WorldGenerator = std::function<World(std::uint64_t world_seed, double route_length)>;

// Where a drone env's worlds come from: the world it starts with and, unless that one is
// read from a file, the generator that draws another from a seed (DroneEnv::select_world).
struct WorldSource {
  World world;
  WorldGenerator generate;
};

// The world p names: read from world_file, else generate(world_seed); also written to
// save_world when that is set.
WorldSource world_from(const vn::Params& p, vn::Logger& log, WorldGenerator generate);

}  // namespace vn::uav
