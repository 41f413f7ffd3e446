#include "common/dynamics/rigid_body.h"

namespace titan::dynamics {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

Eigen::Vector3d BodyAngularAcceleration(const Eigen::Matrix3d& inertia_B,
                                        const Eigen::Matrix3d& inertia_rate_B,
                                        const Eigen::Vector3d& w_B,
                                        const Eigen::Vector3d& moment_B) {
  const Eigen::Vector3d h = inertia_B * w_B;
  const Eigen::Vector3d rhs = moment_B - inertia_rate_B * w_B - w_B.cross(h);
  return inertia_B.llt().solve(rhs);
}

Eigen::Matrix3d BodyAngularAccelerationPartialRate(const Eigen::Matrix3d& inertia_B,
                                                   const Eigen::Matrix3d& inertia_rate_B,
                                                   const Eigen::Vector3d& w_B) {
  const Eigen::Matrix3d d_rhs = -inertia_rate_B - Skew(w_B) * inertia_B + Skew(inertia_B * w_B);
  return inertia_B.llt().solve(d_rhs);
}

}  // namespace titan::dynamics
