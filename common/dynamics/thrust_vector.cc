#include "common/dynamics/thrust_vector.h"

#include <cmath>

namespace titan::dynamics {

ThrustDirectionPartials ThrustDirection(const TvcDeflection& deflection) {
  return ThrustDirectionFromTangents(std::tan(deflection.pitch), std::tan(deflection.yaw));
}

ThrustDirectionPartials ThrustDirectionFromTangents(double tp, double ty) {
  const Eigen::Vector3d u(1.0, -ty, tp);
  const double n = u.norm();
  ThrustDirectionPartials out;
  out.direction_B = u / n;
  // d(u / |u|) = (du - d (d . du)) / |u|, with du/dpitch = (0, 0, sec^2) and du/dyaw = (0, -sec^2,
  // 0).
  const Eigen::Vector3d du_pitch(0.0, 0.0, 1.0 + tp * tp);
  const Eigen::Vector3d du_yaw(0.0, -(1.0 + ty * ty), 0.0);
  out.d_pitch = (du_pitch - out.direction_B * out.direction_B.dot(du_pitch)) / n;
  out.d_yaw = (du_yaw - out.direction_B * out.direction_B.dot(du_yaw)) / n;
  return out;
}

Eigen::Vector3d ThrustDirectionVector(const TvcDeflection& deflection) {
  return ThrustDirectionVectorFromTangents(std::tan(deflection.pitch), std::tan(deflection.yaw));
}

Eigen::Vector3d ThrustDirectionVectorFromTangents(double tan_pitch, double tan_yaw) {
  const Eigen::Vector3d u(1.0, -tan_yaw, tan_pitch);
  return u / u.norm();
}

ForceMoment EngineForceMoment(double thrust, const Eigen::Vector3d& direction_B,
                              const Eigen::Vector3d& thrust_point_B, const Eigen::Vector3d& cg_B) {
  ForceMoment out;
  out.force_B = thrust * direction_B;
  out.moment_B = (thrust_point_B - cg_B).cross(out.force_B);
  return out;
}

}  // namespace titan::dynamics
