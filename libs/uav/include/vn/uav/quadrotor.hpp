// vn::uav::Quadrotor: the drone as a Bullet rigid body — a box frame of a given mass, whose
// inertia is the box's, pushed by a collective thrust along its up axis and turned by body
// torques, with linear and angular drag. The rotors are not modelled one by one: thrust
// and torques act at once, as the attitude controller asks.
//
// Body frame FRD (x forward, y right, z down), so the identity orientation flies level
// facing north in NED.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include <vn/uav/physics.hpp>

class btBoxShape;

namespace vn::uav {

struct QuadrotorParams {
  double mass = 1.0;                        // kg
  Eigen::Vector3d frame{0.47, 0.47, 0.11};  // m: length, width, height of the frame box
  double thrust_to_weight = 1.7;            // maximum collective thrust over weight
  double linear_drag = 0.3;                 // N per m/s
  double angular_drag = 0.01;               // N·m per rad/s
};

class Quadrotor {
 public:
  Quadrotor(Physics& physics, const QuadrotorParams& params);
  ~Quadrotor();
  Quadrotor(const Quadrotor&) = delete;
  Quadrotor& operator=(const Quadrotor&) = delete;

  // At rest at `position` (NED), level, heading `yaw`; contacts of the last episode
  // forgotten. The drone is in the physics world from its first place() on.
  void place(const Eigen::Vector3d& position, double yaw);

  // For the next physics step: `thrust` (N) along the body's up axis, `torque` (N·m) in
  // body axes, and the drag of the current motion.
  void apply(double thrust, const Eigen::Vector3d& torque);

  Eigen::Vector3d position() const;          // NED
  Eigen::Quaterniond orientation() const;    // body FRD → NED
  Eigen::Vector3d velocity() const;          // NED
  Eigen::Vector3d angular_velocity() const;  // NED axes
  Eigen::Vector3d body_rates() const;        // body axes (what a gyro reads)

  const Eigen::Vector3d& inertia() const { return inertia_; }  // principal moments, body axes
  double max_thrust() const { return params_.thrust_to_weight * params_.mass * gravity; }
  double hover_throttle() const { return 1 / params_.thrust_to_weight; }
  // Whether the drone touches anything (the ground, a body) after the last physics step.
  bool touching() const;

 private:
  Physics& physics_;
  QuadrotorParams params_;
  Eigen::Vector3d inertia_;
  std::unique_ptr<btBoxShape> shape_;
  std::unique_ptr<btRigidBody> body_;
  bool placed_ = false;
};

}  // namespace vn::uav
