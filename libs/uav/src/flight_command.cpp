#include <vn/uav/flight_command.hpp>

#include <algorithm>

namespace vn::uav {

Command advance(const Command& previous, const Eigen::Vector4d& action, const CommandLimits& limits) {
  // Eq. (7)
  return {std::clamp(previous.pitch + action[0], -limits.pitch, limits.pitch),
          std::clamp(previous.roll + action[1], -limits.roll, limits.roll),
          std::clamp(previous.yaw + action[2], -limits.yaw, limits.yaw),
          std::clamp(previous.throttle + action[3], 0.0, 1.0)};
}

}  // namespace vn::uav
