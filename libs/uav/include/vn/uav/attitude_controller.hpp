// vn::uav::AttitudeController: what the rotors are asked for at every physics step so the drone
// holds a flight command — a collective thrust and body torques.
//
// Thrust is the throttle times the maximum thrust, as a raw throttle: tilting without
// more throttle loses height, as it does on a real quadrotor. Torques come from a PD law on
// the attitude error, the shortest rotation from the commanded attitude to the current one:
//
//   e = 2·vec(q_d⁻¹ q)        τ = −I ⊙ (ω_n² e + 2ζω_n ω)        (ω: body rates)
//
// With the gains as natural frequency ω_n and damping ratio ζ, scaled by the inertia I,
// each axis answers a step as a second-order system whatever the frame. Tuned defaults:
// roll and pitch ω_n = 15 rad/s, ζ = 0.9 (within 2% of a step in about 0.3 s, overshoot
// under 1%); yaw, on real quadrotors the weakest axis, ω_n = 6 rad/s, ζ = 1.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vn/uav/flight_command.hpp>

namespace vn::uav {

struct AttitudeGains {
  double frequency = 15;     // rad/s, roll and pitch
  double damping = 0.9;      // roll and pitch
  double yaw_frequency = 6;  // rad/s
  double yaw_damping = 1.0;
};

struct Wrench {
  double thrust = 0;                                 // N along the body's up axis
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N·m, body axes
};

// The attitude a command asks for (body FRD → NED), `start_heading` being the heading its
// yaw is relative to. The paper's positive pitch flies forward: the nose goes down, which
// is a negative pitch in the aerospace Z-Y-X convention.
Eigen::Quaterniond commanded_attitude(const Command& command, double start_heading);

class AttitudeController {
 public:
  AttitudeController(const AttitudeGains& gains, const Eigen::Vector3d& inertia, double max_thrust);

  Wrench operator()(const Command& command, double start_heading, const Eigen::Quaterniond& orientation,
                    const Eigen::Vector3d& body_rates) const;

 private:
  Eigen::Vector3d kp_, kd_;  // per body axis, already times the inertia
  double max_thrust_;
};

}  // namespace vn::uav
