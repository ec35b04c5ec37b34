// Where the destination lies from the drone: the remaining distance and the angle of
// Eqs. (3)-(4), both part of the state of Eq. (5).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vn::uav {

// The unit vector the drone faces: its body x axis in NED.
Eigen::Vector3d facing(const Eigen::Quaterniond& orientation);

// Eqs. (3)-(4): arccos(v̂1 · v̂2), v̂1 from the drone to the destination, v̂2 where it faces;
// in [0, π] rad, 0 at the destination itself.
double angle_to_destination(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                            const Eigen::Vector3d& destination);

}  // namespace vn::uav
