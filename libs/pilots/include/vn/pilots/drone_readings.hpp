// What the scripted drone agents (pilot, depth_pilot) share: finding the features they read
// by name, once, with the one message that says which env params publish them; whether the
// env's action is the command itself or its change (Eq. 7); and angles wrapped to (−π, π].
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>
#include <vn/plugin.hpp>

namespace vn::pilots {

inline constexpr double kGravity = 9.81;  // m/s², as vn::uav's

inline double wrap(double angle) { return std::remainder(angle, 2 * std::numbers::pi); }

// Where `name` lies in the env's features; `agent` names the plugin in the message.
inline Eigen::Index feature(const vn::Context& context, const std::string& agent, const std::string& name) {
  const std::vector<std::string>& names = context.observation.feature_names;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw vn::Error(agent + ": the env has no feature '" + name + "'; " + agent +
                    " flies drone worlds that observe their velocity and command (env params observe_velocity: "
                    "true, observe_command: true)");
  }
  return static_cast<Eigen::Index>(it - names.begin());
}

// True when an action is the command (pitch, roll, yaw, throttle: action_mode absolute),
// false when it is the command's change (Eq. 7); throws for any other action.
inline bool absolute_actions(const vn::Context& context, const std::string& agent) {
  const std::vector<std::string>& actions = context.action.names;
  if (actions == std::vector<std::string>{"pitch", "roll", "yaw", "throttle"}) return true;
  if (actions == std::vector<std::string>{"delta_pitch", "delta_roll", "delta_yaw", "delta_throttle"}) return false;
  throw vn::Error(agent +
                  ": it flies the drone's four commands (pitch, roll, yaw, throttle, or their deltas); this env's "
                  "actions are others");
}

}  // namespace vn::pilots
