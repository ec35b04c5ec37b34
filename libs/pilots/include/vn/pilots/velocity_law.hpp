// The blind pilot's flight law (plugins/agents/pilot): the command — pitch, roll, yaw,
// throttle — that flies a wanted course for one agent step. The pilot flies it toward its
// destination; the drone env's `course` actions (action_mode: course) let an agent choose
// the course and fly it through this same law, so that a course straight at the destination
// at the pilot's speed and height is the pilot's flight.
//
//   heading   the yaw command turns by the error between the nose's bearing and the course's
//   tilt      pitch and roll that ask for a = velocity_gain·(v* − v) + drag·v*, in the
//             heading's frame: angle = atan(a / g), within ±max_tilt
//   height    a_up = climb_gain·(v_up* − v_up), v_up* = altitude_gain·(altitude − h) within
//             ±max_climb, and the throttle that gives it at that tilt:
//             hover·(1 + a_up/g) / (cos pitch · cos roll); height comes first: the tilt is cut
//             to what full throttle can hold it at, and the speed falls linearly to 0 as the
//             drone sinks climb_band below the altitude (it climbs before it flies on)
//
// Each law holds for one agent step, so the gains are per step: a velocity gain of 1 would
// ask to remove the whole error within it.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vn/pilots/drone_readings.hpp>

namespace vn::pilots {

struct VelocityLaw {
  double velocity_gain = 0.8;  // horizontal acceleration asked per m/s of velocity error (1/s)
  double drag = 0.3;           // feed-forward of the drag at v* (1/s: linear drag over mass)
  double altitude_gain = 1.0;  // climb rate asked per m below the altitude (1/s)
  double max_climb = 4;        // fastest climb or descent asked (m/s)
  double climb_gain = 1.5;     // vertical acceleration asked per m/s of climb-rate error (1/s)
  double max_tilt = 0.785398;  // largest pitch or roll commanded (rad)
  double hover = 1 / 1.7;      // the throttle that holds a level drone's weight
  double climb_band = 5;       // m below the altitude at which the speed falls to 0; 0: never
};

// Where the drone is, NED (m, m/s), its nose's bearing and the yaw command it holds (rad).
struct Flight {
  Eigen::Vector3d position, velocity;
  double heading = 0, held_yaw = 0;
};

// The course: a horizontal direction (unit, or zero to stop), its bearing (rad), the speed
// along it (m/s) and the altitude to hold (m).
struct Course {
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();
  double bearing = 0, speed = 0, altitude = 0;
};

// (pitch, roll, yaw, throttle), before the env's limits.
inline Eigen::Vector4d fly(const VelocityLaw& law, const Flight& flight, const Course& course) {
  double speed = course.speed;
  if (law.climb_band > 0) speed *= std::clamp(1 - (course.altitude + flight.position.z()) / law.climb_band, 0.0, 1.0);
  const Eigen::Vector2d wanted = course.direction * speed;
  const Eigen::Vector2d a = law.velocity_gain * (wanted - flight.velocity.head<2>()) + law.drag * wanted;
  const double forward = a.x() * std::cos(flight.heading) + a.y() * std::sin(flight.heading);
  const double right = -a.x() * std::sin(flight.heading) + a.y() * std::cos(flight.heading);
  // Height first: NED's d points down. The thrust's vertical share, hover·(1 + a_up/g),
  // bounds the tilt: cos(tilt) must leave it within full throttle.
  const double climb_wanted =
      std::clamp(law.altitude_gain * (course.altitude + flight.position.z()), -law.max_climb, law.max_climb);
  const double climb = law.climb_gain * (climb_wanted + flight.velocity.z());
  const double lift = std::clamp(law.hover * (1 + climb / kGravity), 0.0, 1.0);
  const double tilt = std::min(law.max_tilt, std::acos(lift));
  const double pitch = std::clamp(std::atan2(forward, kGravity), -tilt, tilt);
  const double roll = std::clamp(std::atan2(right, kGravity), -tilt, tilt);
  const double throttle = std::clamp(lift / (std::cos(pitch) * std::cos(roll)), 0.0, 1.0);
  const double yaw = flight.held_yaw + wrap(course.bearing - flight.heading);
  return {pitch, roll, yaw, throttle};
}

}  // namespace vn::pilots
