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

// The drone env's action modes: the command's change (Eq. 7), the command itself (pitch,
// roll, yaw, throttle), or a course the env flies (turn, altitude, speed).
enum class DroneActions { delta, absolute, course };

// The mode of the env's actions; throws for an env whose actions are none of these.
inline DroneActions drone_actions(const vn::Context& context, const std::string& agent) {
  const std::vector<std::string>& actions = context.action.names;
  if (actions == std::vector<std::string>{"delta_pitch", "delta_roll", "delta_yaw", "delta_throttle"})
    return DroneActions::delta;
  if (actions == std::vector<std::string>{"pitch", "roll", "yaw", "throttle"}) return DroneActions::absolute;
  if (actions == std::vector<std::string>{"turn", "altitude", "speed"}) return DroneActions::course;
  throw vn::Error(agent +
                  ": it flies a drone env's actions (pitch, roll, yaw, throttle; their deltas; or turn, altitude, "
                  "speed); this env's actions are others");
}

// True when an action is the command (action_mode absolute), false when it is the
// command's change (Eq. 7); throws for a course or any other action.
inline bool absolute_actions(const vn::Context& context, const std::string& agent) {
  const DroneActions mode = drone_actions(context, agent);
  if (mode == DroneActions::course) {
    throw vn::Error(agent + ": it flies the drone's four commands (action_mode delta or absolute), not a course");
  }
  return mode == DroneActions::absolute;
}

}  // namespace vn::pilots
