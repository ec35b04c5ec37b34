// The city world, generated from a seed: a grid of two-lane roads, and between them city
// blocks, each a raised pavement with high-rise buildings on up to four lots and a
// sidewalk round its edge. Cars drive round the blocks in the lane nearest the kerb,
// keeping right (clockwise seen from above), and pedestrians walk round them on the
// sidewalks, either way: the paper's dynamic city (Section 6.1.1), its moving obstacles
// kinematic bodies on closed loops.
//
// The route is drawn as the neighbourhood's is — a start and a destination route_length
// apart at the same altitude, both clear of every body, the straight line between them
// blocked — and before the traffic, so the same seed gives the same buildings and route
// whatever the number of cars and pedestrians.
#pragma once

#include <cstdint>
#include <vn/uav/world.hpp>

namespace city {

struct Layout {
  double size = 200;                  // m, side of the square world
  double block = 50;                  // m, from one road's centre line to the next
  double road_width = 10;             // m, two lanes
  double sidewalk_width = 3;          // m, round the edge of each block
  double building_probability = 0.9;  // of a lot having a building
  double min_height = 15;             // m, of a building
  double max_height = 60;             // m
  int cars = 24;
  double car_speed = 8;  // m/s, the mean of the loops' speeds
  int pedestrians = 48;
  double pedestrian_speed = 1.4;  // m/s, the mean of the walkers' speeds
  double route_length = 100;      // m, start to destination
  double altitude = 5;            // m, of the start and the destination
};

// The boxes cars and pedestrians are (m): length along the way they go, width, height. A
// pedestrian is a box, not a cylinder, to be drawn in the same call as the buildings and
// cars: for llvmpipe another call per frame costs more than the triangles.
inline const Eigen::Vector3d car_size{4.5, 1.9, 1.5};
inline const Eigen::Vector3d pedestrian_size{0.5, 0.5, 1.75};

// The same layout and seed give the same world, bit for bit. Throws vn::Error when the
// layout leaves no room for its lots, cars or route.
vn::uav::World generate(const Layout& layout, std::uint64_t seed);

}  // namespace city
