// The flight command of Eq. (7) — pitch, roll, yaw and throttle — and how an action, the
// change of each, moves it.
//
// Signs follow the paper's Figure 1 in NED: positive pitch tilts the nose down and flies
// forward, positive roll flies right, positive yaw turns clockwise seen from above. Yaw is
// the heading relative to the one the episode started with, so its limits bound how far
// the drone turns away from its start heading. Throttle is the fraction of the maximum
// collective thrust.
#pragma once

#include <Eigen/Core>

namespace vn::uav {

struct Command {
  double pitch = 0;     // rad
  double roll = 0;      // rad
  double yaw = 0;       // rad
  double throttle = 0;  // in [0, 1]
};

// |pitch|, |roll|, |yaw| within these (rad); throttle always within [0, 1].
struct CommandLimits {
  double pitch = 0.785398;
  double roll = 0.785398;
  double yaw = 0.785398;
};

// Eq. (7): the previous command plus the action (Δpitch, Δroll, Δyaw, Δthrottle), each
// clamped to its limits.
Command advance(const Command& previous, const Eigen::Vector4d& action, const CommandLimits& limits);

}  // namespace vn::uav
