// The top-down map of a drone world (vn::Environment::top_down_map): every body's footprint
// in its colour, seen from above, moving bodies where they are at a given moment, and the
// start and destination of the flight.
//
// Bodies are painted from the lowest top to the highest, so a roof hides its walls, a crown
// its trunk, a car the road; bodies that stand up from the ground get a darker outline.
// The start is a white disc with a black rim and a black tick the way the drone faces; the
// destination a yellow disc with a black rim inside a yellow ring of the reach radius.
#pragma once

#include <Eigen/Core>
#include <vn/environment.hpp>

#include <vn/uav/world.hpp>

namespace vn::uav {

struct MapMarks {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // NED, m
  double start_yaw = 0;                             // rad, clockwise from north
  Eigen::Vector3d destination = Eigen::Vector3d::Zero();
  double reach_radius = 0;  // m
};

// `out` gets a width × height image of the world's bounds (widened along one axis to keep
// pixels square), its extent and a legend of the classes that show, the start and the
// destination last. Throws vn::Error for a size outside 16..8192 pixels.
void draw_top_down_map(const World& world, double t, const MapMarks& marks, int width, int height, vn::TopDownMap& out);

}  // namespace vn::uav
