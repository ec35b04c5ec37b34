// World files: a vn::uav::World as YAML, so a researcher can change a world without code.
//
//   size: [200, 200]              # north × east extent around the origin (m)
//   start: [0, 0, -5]             # NED (m): 5 m above the ground
//   destination: [100, 0, -5]
//   start_yaw: 0                  # rad, clockwise from north; default: facing the destination
//   bodies:
//     - {shape: box, kind: house, position: [20, 5, -3], size: [10, 8, 6], yaw: 0.2}
//     - {shape: sphere, kind: foliage, position: [30, -4, -6], size: [4, 4, 4]}
//     - {shape: cylinder, kind: trunk, position: [30, -4, -2], size: [0.5, 0.5, 4], colour: [0.4, 0.3, 0.1]}
//     - {shape: box, kind: car, size: [4, 2, 1.5], path: {speed: 5, waypoints: [[0, 0, -0.75], [40, 0, -0.75]]}}
//
// Shapes: box (length, width, height), cylinder and cone (diameter, diameter, height; the
// cone's apex up), sphere (diameter ×3). `position` is the centre; `colour` defaults to the
// kind's class colour. A body with a `path` moves along its closed loop of waypoints.
#pragma once

#include <filesystem>

#include <vn/uav/world.hpp>

namespace vn::uav {

// Throws vn::Error naming the file, the line and what to write instead.
World read_world(const std::filesystem::path& file);

// Writes every number so that read_world() gives back exactly the same world.
void write_world(const World& world, const std::filesystem::path& file);

}  // namespace vn::uav
