#include <vn/uav/navigation.hpp>

#include <algorithm>
#include <cmath>

namespace vn::uav {

Eigen::Vector3d facing(const Eigen::Quaterniond& orientation) { return orientation * Eigen::Vector3d::UnitX(); }

double angle_to_destination(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                            const Eigen::Vector3d& destination) {
  const Eigen::Vector3d v1 = destination - position;
  const double norm = v1.norm();
  if (norm == 0) return 0;
  // Eq. (3), then Eq. (4); the clamp keeps rounding from leaving arccos' domain.
  return std::acos(std::clamp((v1 / norm).dot(facing(orientation).normalized()), -1.0, 1.0));
}

}  // namespace vn::uav
