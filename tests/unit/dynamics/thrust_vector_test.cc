#include "common/dynamics/thrust_vector.h"

#include <gtest/gtest.h>

#include <cmath>

namespace titan::dynamics {
namespace {

// The sign convention of docs/models.md: an engine aft of the cg with a positive pitch
// deflection pitches the nose up (+M_y); a positive yaw deflection yaws it right (+M_z).
TEST(ThrustVector, DeflectionSignsGiveTheDocumentedMoments) {
  const Eigen::Vector3d cg(20.0, 0.0, 0.0);
  const Eigen::Vector3d gimbal(3.0, 0.0, 0.0);  // aft of the cg
  const auto p = ThrustDirection({0.02, 0.0});
  const auto fp = EngineForceMoment(1.0e6, p.direction_B, gimbal, cg);
  EXPECT_GT(fp.force_B.z(), 0.0);
  EXPECT_GT(fp.moment_B.y(), 0.0);
  EXPECT_NEAR(fp.moment_B.y(), 1.0e6 * std::sin(0.02) * 17.0, 1e-6 * 1.0e6);
  EXPECT_NEAR(fp.moment_B.x(), 0.0, 1e-9);
  EXPECT_NEAR(fp.moment_B.z(), 0.0, 1e-9);
  const auto y = ThrustDirection({0.0, 0.02});
  const auto fy = EngineForceMoment(1.0e6, y.direction_B, gimbal, cg);
  EXPECT_LT(fy.force_B.y(), 0.0);
  EXPECT_GT(fy.moment_B.z(), 0.0);
  EXPECT_NEAR(fy.moment_B.y(), 0.0, 1e-9);
}

// Undeflected thrust through a point offset from the cg laterally: a moment from the offset
// alone (the cg offsets that make 6-DOF differ from 3-DOF).
TEST(ThrustVector, LateralCgOffsetGivesAMomentWithoutDeflection) {
  const auto d = ThrustDirection({0.0, 0.0});
  EXPECT_TRUE(d.direction_B.isApprox(Eigen::Vector3d::UnitX(), 1e-15));
  const auto f = EngineForceMoment(2.0e6, d.direction_B, {3.0, 0.0, 0.0}, {20.0, 0.0, 0.05});
  // r = (-17, 0, -0.05), F = (2e6, 0, 0): r x F = (0, -0.05 * 2e6, 0).
  EXPECT_NEAR(f.moment_B.y(), -0.05 * 2.0e6, 1e-6);
  EXPECT_NEAR(f.moment_B.z(), 0.0, 1e-9);
}

TEST(ThrustVector, DirectionIsUnitAndItsPartialsMatchCentralDifferences) {
  const TvcDeflection d{0.07, -0.05};
  const auto p = ThrustDirection(d);
  EXPECT_NEAR(p.direction_B.norm(), 1.0, 1e-15);
  // Each axis's projection has the deflection's angle.
  EXPECT_NEAR(std::atan2(p.direction_B.z(), p.direction_B.x()), 0.07, 1e-15);
  EXPECT_NEAR(std::atan2(-p.direction_B.y(), p.direction_B.x()), -0.05, 1e-15);
  const double eps = 1e-6;
  const Eigen::Vector3d fd_pitch = (ThrustDirection({d.pitch + eps, d.yaw}).direction_B -
                                    ThrustDirection({d.pitch - eps, d.yaw}).direction_B) /
                                   (2.0 * eps);
  const Eigen::Vector3d fd_yaw = (ThrustDirection({d.pitch, d.yaw + eps}).direction_B -
                                  ThrustDirection({d.pitch, d.yaw - eps}).direction_B) /
                                 (2.0 * eps);
  EXPECT_LT((p.d_pitch - fd_pitch).norm(), 1e-9);
  EXPECT_LT((p.d_yaw - fd_yaw).norm(), 1e-9);
}

TEST(ThrustVector, DirectionAloneEqualsTheDirectionWithPartials) {
  for (double pitch = -0.2; pitch <= 0.2; pitch += 0.0137) {
    for (double yaw = -0.2; yaw <= 0.2; yaw += 0.0191) {
      EXPECT_EQ(ThrustDirectionVector({pitch, yaw}), ThrustDirection({pitch, yaw}).direction_B)
          << pitch << " " << yaw;
    }
  }
}

}  // namespace
}  // namespace titan::dynamics
