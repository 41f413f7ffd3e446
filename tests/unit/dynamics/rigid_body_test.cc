#include "common/dynamics/rigid_body.h"

#include <gtest/gtest.h>

#include "common/math/quaternion.h"

namespace titan::dynamics {
namespace {

// An asymmetric body with products of inertia, like a launch vehicle with lateral cg offsets.
Eigen::Matrix3d Inertia() {
  Eigen::Matrix3d I;
  I << 4.0e5, -1.2e3, 2.5e3, -1.2e3, 2.6e7, 4.0e3, 2.5e3, 4.0e3, 2.61e7;
  return I;
}

// Torque-free motion with constant inertia: the angular momentum in inertial axes,
// h_I = R_IB I w, and the kinetic energy 0.5 w . I w are invariants of the exact flow. RK4 at a
// step small against the rates keeps them to ~1e-12 relative; a sign error in w x (I w) breaks
// both at O(1).
TEST(RigidBody, TorqueFreeMotionConservesAngularMomentumAndEnergy) {
  const Eigen::Matrix3d I = Inertia();
  const Eigen::Matrix3d Idot = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 7, 1> x;
  x << 1.0, 0.0, 0.0, 0.0, 0.3, 0.02, -0.015;  // q_IB, w_B [rad/s]
  auto f = [&](const Eigen::Matrix<double, 7, 1>& s) {
    Eigen::Matrix<double, 7, 1> d;
    d.head<4>() = math::QuaternionRate(s.head<4>(), s.tail<3>(), 0.0);
    d.tail<3>() = BodyAngularAcceleration(I, Idot, s.tail<3>(), Eigen::Vector3d::Zero());
    return d;
  };
  auto momentum = [&](const Eigen::Matrix<double, 7, 1>& s) {
    return Eigen::Vector3d(math::RotationMatrix(s.head<4>()) * I * s.tail<3>());
  };
  auto energy = [&](const Eigen::Matrix<double, 7, 1>& s) {
    return 0.5 * s.tail<3>().dot(I * s.tail<3>());
  };
  const Eigen::Vector3d h0 = momentum(x);
  const double e0 = energy(x);
  const double h = 0.01;
  for (int k = 0; k < 20000; ++k) {  // 200 s, many roll turns
    const auto k1 = f(x);
    const auto k2 = f(x + 0.5 * h * k1);
    const auto k3 = f(x + 0.5 * h * k2);
    const auto k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_LT((momentum(x) - h0).norm() / h0.norm(), 1e-9);
  EXPECT_NEAR(energy(x), e0, 1e-9 * e0);
  EXPECT_NEAR(x.head<4>().norm(), 1.0, 1e-9);
  // The motion is not trivial: the pitch and yaw rates have moved.
  EXPECT_GT(std::abs(x[5] - 0.02) + std::abs(x[6] + 0.015), 1e-4);
}

// A moment about a principal axis from rest: w' = M / I_axis exactly.
TEST(RigidBody, MomentAboutAPrincipalAxisFromRest) {
  const Eigen::Matrix3d I = Eigen::Vector3d(3.0, 5.0, 7.0).asDiagonal();
  const Eigen::Vector3d a = BodyAngularAcceleration(I, Eigen::Matrix3d::Zero(),
                                                    Eigen::Vector3d::Zero(), {0.0, 10.0, 0.0});
  EXPECT_DOUBLE_EQ(a.y(), 2.0);
  EXPECT_DOUBLE_EQ(a.x(), 0.0);
  EXPECT_DOUBLE_EQ(a.z(), 0.0);
}

// The inertia-rate term: spinning about a principal axis with no moment while the inertia
// changes, (I w)' = I' w + I w' = 0, so w' = -I' w / I.
TEST(RigidBody, InertiaRateTermAboutAPrincipalAxis) {
  const Eigen::Matrix3d I = Eigen::Vector3d(3.0, 5.0, 7.0).asDiagonal();
  const Eigen::Matrix3d Idot = Eigen::Vector3d(-0.3, -0.5, -0.2).asDiagonal();
  const Eigen::Vector3d a =
      BodyAngularAcceleration(I, Idot, {0.0, 0.0, 2.0}, Eigen::Vector3d::Zero());
  EXPECT_NEAR(a.z(), 0.2 * 2.0 / 7.0, 1e-15);
  EXPECT_NEAR(a.x(), 0.0, 1e-15);
  EXPECT_NEAR(a.y(), 0.0, 1e-15);
}

// The rate partial against central differences (the dynamics are quadratic in w, so the central
// difference is exact up to rounding).
TEST(RigidBody, RatePartialMatchesCentralDifferences) {
  const Eigen::Matrix3d I = Inertia();
  Eigen::Matrix3d Idot;
  Idot << -40.0, 1.0, 0.5, 1.0, -900.0, 2.0, 0.5, 2.0, -910.0;
  const Eigen::Vector3d w(0.05, -0.02, 0.03);
  const Eigen::Vector3d M(100.0, -2.0e4, 3.0e4);
  const Eigen::Matrix3d J = BodyAngularAccelerationPartialRate(I, Idot, w);
  const double eps = 1e-4;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d dw = Eigen::Vector3d::Zero();
    dw[j] = eps;
    const Eigen::Vector3d fd = (BodyAngularAcceleration(I, Idot, w + dw, M) -
                                BodyAngularAcceleration(I, Idot, w - dw, M)) /
                               (2.0 * eps);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(J(i, j), fd[i], 1e-9 * (1.0 + std::abs(J(i, j)))) << i << "," << j;
    }
  }
}

TEST(RigidBody, SkewIsTheCrossProduct) {
  const Eigen::Vector3d a(1.0, -2.0, 3.0);
  const Eigen::Vector3d b(-0.5, 4.0, 2.0);
  EXPECT_TRUE((Skew(a) * b).isApprox(a.cross(b), 1e-15));
}

}  // namespace
}  // namespace titan::dynamics
