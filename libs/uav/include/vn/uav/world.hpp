// vn::uav::World: what a drone flies through, as plain data — the bounds, the bodies (static,
// or moving along a path) with their shapes and colours, and the route of a flight.
//
// Physics (vn::uav::Physics) and the camera (vn::uav::Camera) are both built from a World, so a
// drone world (neighborhood, city) is a function that fills one in, or a world file.
//
// Frame: NED as in the paper — x north, y east, z down, metres — with the origin on the
// ground at the world's centre; altitude is −z. Yaw is clockwise seen from above.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace vn::uav {

enum class Shape { box, cylinder, sphere, cone };

std::string_view to_string(Shape shape);

// Where a body is at a moment: its centre and its heading.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0;
};

// A closed loop of waypoints that a moving body follows at a constant speed, facing the way
// it goes. Moving bodies are kinematic: they push the drone, nothing pushes them.
struct Path {
  std::vector<Eigen::Vector3d> waypoints;  // positions of the body's centre, NED
  double speed = 0;                        // m/s

  bool empty() const { return waypoints.size() < 2 || speed <= 0; }
};

struct Body {
  Shape shape = Shape::box;
  // box: length (along its heading), width, height; cylinder and cone: diameter, diameter,
  // height, on a vertical axis, the cone's apex up; sphere: its diameter three times.
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  Pose pose;         // of a static body; a moving one starts at its first waypoint
  std::string kind;  // the class of object: house, roof, trunk, foliage, road, car...
  Eigen::Vector3f colour = Eigen::Vector3f::Constant(0.6f);  // RGB in [0, 1]
  Path path;                                                 // empty: the body does not move

  bool moving() const { return !path.empty(); }
  // The pose `t` seconds after the episode started.
  Pose pose_at(double t) const;
};

struct World {
  Eigen::Vector2d size{200, 200};  // north × east extent around the origin; beyond is out of bounds
  std::vector<Body> bodies;
  Eigen::Vector3d start{0, 0, -5};
  Eigen::Vector3d destination{100, 0, -5};
  double start_yaw = 0;  // the drone's heading at the start (0: north, π/2: east)

  bool contains(const Eigen::Vector3d& point) const;  // within the bounds (any altitude)
};

// The colour of a class of object (ground, road, house, roof, trunk, foliage, building,
// car, pedestrian, wall; sky for where nothing is), the same in every world so that RGB
// carries the class. Unknown classes are grey.
Eigen::Vector3f class_colour(std::string_view kind);

// The heading from `from` to `to` in the horizontal plane.
double heading(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace vn::uav
