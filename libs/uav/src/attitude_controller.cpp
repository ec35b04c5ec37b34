#include <vn/uav/attitude_controller.hpp>

namespace vn::uav {

Eigen::Quaterniond commanded_attitude(const Command& command, double start_heading) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return Eigen::Quaterniond(AngleAxisd(start_heading + command.yaw, Vector3d::UnitZ()) *
                            AngleAxisd(-command.pitch, Vector3d::UnitY()) *
                            AngleAxisd(command.roll, Vector3d::UnitX()));
}

AttitudeController::AttitudeController(const AttitudeGains& gains, const Eigen::Vector3d& inertia, double max_thrust)
    : max_thrust_(max_thrust) {
  const Eigen::Vector3d frequency(gains.frequency, gains.frequency, gains.yaw_frequency);
  const Eigen::Vector3d damping(gains.damping, gains.damping, gains.yaw_damping);
  kp_ = inertia.cwiseProduct(frequency.cwiseAbs2());
  kd_ = inertia.cwiseProduct(2 * damping.cwiseProduct(frequency));
}

Wrench AttitudeController::operator()(const Command& command, double start_heading,
                                      const Eigen::Quaterniond& orientation, const Eigen::Vector3d& body_rates) const {
  Eigen::Quaterniond error = commanded_attitude(command, start_heading).conjugate() * orientation;
  if (error.w() < 0) error.coeffs() = -error.coeffs();  // the shorter way round
  const Eigen::Vector3d e = 2 * error.vec();
  return {command.throttle * max_thrust_, -(kp_.cwiseProduct(e) + kd_.cwiseProduct(body_rates))};
}

}  // namespace vn::uav
