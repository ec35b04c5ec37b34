// The neighbourhood world, generated from a seed: a grid of roads on grass, and between
// them blocks of four lots, each with a house (walls and a roof) and a few trees, some
// broadleaf (trunk and round crown), some conifers (trunk and cone). Static, like the
// paper's neighbourhood (Section 6.1.1).
//
// The route is drawn with the world: a start and a destination route_length apart at the
// same altitude, both clear of every body, and the straight line between them blocked by
// at least one, so flying straight at the destination is never the answer.
#pragma once

#include <cstdint>
#include <vn/uav/world.hpp>

namespace neighborhood {

struct Layout {
  double size = 200;                // m, side of the square world
  double block = 50;                // m, from one road to the next
  double road_width = 8;            // m
  double house_probability = 0.85;  // of a lot having a house
  double trees = 3;                 // mean trees per lot
  double route_length = 100;        // m, start to destination
  double altitude = 5;              // m, of the start and the destination
  double min_height = 4;            // m, of a house's walls (its roof adds 0.5 m)
  double max_height = 9;            // m
  double blocked_altitude = 0;      // m: the straight line is blocked there too; 0: only at `altitude`
};

// The same layout and seed give the same world, bit for bit. Throws vn::Error when no
// route fits the layout.
vn::uav::World generate(const Layout& layout, std::uint64_t seed);

}  // namespace neighborhood
