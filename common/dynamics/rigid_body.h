#pragma once
// Rotational dynamics of a rigid body of varying mass about its centre of mass (the body-rate
// half of the six-DOF TOP paper's Eq. 5):
//
//   I w' = M - I' w - w x (I w),
//
// with I the inertia tensor about the cg in body axes [kg m^2], I' its time rate (the rate of
// change as propellant burns, from the mass-properties fits: I' = dI/dm * m'), w = w_IB_B the
// body rate relative to inertial space in body axes [rad/s] and M the moment of every external
// force about the cg in body axes [N m]. The jet-damping and internal-flow terms are neglected
// (as in the paper). The quaternion half of Eq. 5 is math::QuaternionRate.

#include <Eigen/Dense>

namespace titan::dynamics {

//! w' [rad/s^2] = I^-1 (M - I' w - w x (I w)). inertia_B must be symmetric positive definite;
//! the caller's mass-properties model guarantees it (no check in this hot path).
Eigen::Vector3d BodyAngularAcceleration(const Eigen::Matrix3d& inertia_B,
                                        const Eigen::Matrix3d& inertia_rate_B,
                                        const Eigen::Vector3d& w_B,
                                        const Eigen::Vector3d& moment_B);

//! d(w')/dw (3x3) [1/s] of BodyAngularAcceleration at fixed I, I' and M:
//!   I^-1 (-I' - [w x] I + [(I w) x]).
Eigen::Matrix3d BodyAngularAccelerationPartialRate(const Eigen::Matrix3d& inertia_B,
                                                   const Eigen::Matrix3d& inertia_rate_B,
                                                   const Eigen::Vector3d& w_B);

//! Cross-product matrix [v x], with [v x] u = v x u.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

}  // namespace titan::dynamics
