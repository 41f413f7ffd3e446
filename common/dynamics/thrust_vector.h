#pragma once
// Thrust of one engine or motor deflected by its thrust-vector control (TVC): the force on the
// vehicle and its moment about the centre of mass.
//
// Deflection convention (docs/models.md): the pitch deflection turns the thrust axis in the
// X_B-Z_B plane and the yaw deflection in the X_B-Y_B plane, each the angle of the axis's
// projection on that plane: direction d = (1, -tan(yaw), tan(pitch)) / |(...)|. A positive
// pitch deflection gives the thrust a +Z_B component, which for an engine aft of the cg pitches
// the nose up (+M_y); a positive yaw deflection gives a -Y_B component, which yaws the nose right
// (+M_z). For liquid-injection TVC (the SRMs) the deflection is the equivalent one.

#include <Eigen/Dense>

namespace titan::dynamics {

//! Deflection of one thrust axis [rad].
struct TvcDeflection {
  double pitch = 0.0;  //!< [rad] in the X_B-Z_B plane, |pitch| < pi/2
  double yaw = 0.0;    //!< [rad] in the X_B-Y_B plane, |yaw| < pi/2
};

//! Unit thrust direction in body axes, with its partials d/d(pitch) and d/d(yaw) [1/rad].
struct ThrustDirectionPartials {
  Eigen::Vector3d direction_B = Eigen::Vector3d::UnitX();
  Eigen::Vector3d d_pitch = Eigen::Vector3d::Zero();
  Eigen::Vector3d d_yaw = Eigen::Vector3d::Zero();
};

//! The direction of the convention above and its partials.
ThrustDirectionPartials ThrustDirection(const TvcDeflection& deflection);
//! The direction alone: ThrustDirection(deflection).direction_B bit for bit.
Eigen::Vector3d ThrustDirectionVector(const TvcDeflection& deflection);
//! ThrustDirection and ThrustDirectionVector from tan(pitch) and tan(yaw) [-], bit for bit the
//! same when they are std::tan of the deflection's angles: for callers that share the tangents
//! between engines deflected alike.
ThrustDirectionPartials ThrustDirectionFromTangents(double tan_pitch, double tan_yaw);
Eigen::Vector3d ThrustDirectionVectorFromTangents(double tan_pitch, double tan_yaw);

//! A force and its moment about the cg, body axes.
struct ForceMoment {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();   //!< [N]
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();  //!< [N m] about the cg
};

//! Thrust `thrust` [N] along direction_B acting at thrust_point_B (the gimbal point or the
//! motor's nozzle throat, [m] from O_R) on a vehicle whose cg is at cg_B [m from O_R]:
//! force thrust * d, moment (point - cg) x force.
ForceMoment EngineForceMoment(double thrust, const Eigen::Vector3d& direction_B,
                              const Eigen::Vector3d& thrust_point_B, const Eigen::Vector3d& cg_B);

}  // namespace titan::dynamics
