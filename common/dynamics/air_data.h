#pragma once
// Air data of a vehicle: where it is over the rotating Earth, the air it flies through and how
// that air meets the body.
//
// The atmosphere and the wind rotate with the Earth. The air-relative velocity in I is
//   v_air_I = v_I - w_IE x p_I - R_IL(vehicle) wind_L(altitude)
// with wind_L the wind velocity (air relative to the ground) in the north-east-down frame at the
// vehicle's own geodetic position (not the pad's), and altitude the geodetic height. In the body
// frame (x_B along the nose, y_B right, z_B down) v_air_B = R_IB^T v_air_I = (u, v, w) and
//   alpha = atan2(w, u)            angle of attack, positive nose up relative to the air flow
//   beta  = asin(v / |v_air|)      sideslip, positive with the air coming from the right
// (the usual aircraft definitions), q = 0.5 rho |v_air|^2, Mach = |v_air| / a.
// q_alpha = q alpha and q_beta = q beta [Pa rad], the paper's load-relief quantities.

#include <Eigen/Dense>

#include "common/environment/atmosphere_fit.h"
#include "common/environment/wgs84.h"
#include "common/environment/wind_profile.h"

namespace titan::dynamics {

//! Everything the air-data computation takes (explicit inputs, one orchestrator fills them).
struct AirDataInputs {
  Eigen::Vector3d p_I = Eigen::Vector3d::Zero();       //!< vehicle position in I [m]
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();       //!< inertial velocity in I [m/s]
  Eigen::Matrix3d R_IB = Eigen::Matrix3d::Identity();  //!< attitude, x_I = R_IB x_B
  double earth_angle = 0.0;                            //!< Earth rotation angle theta [rad]
  //! false: AirData::position.latitude and longitude are not evaluated (NaN), for callers that
  //! read only the height (everything else is the same bit for bit).
  bool geodetic_angles = true;
  //! true: above the atmosphere's top (AtmosphereFit::top().top) by the bound |p_I| - a, which
  //! the geodetic height never falls below (the ellipsoid lies within the sphere of radius a),
  //! the air data are not evaluated: AirData::above_top (see there). false: always evaluated.
  bool skip_above_top = true;
};

struct AirData {
  environment::Geodetic position;                        //!< geodetic latitude, longitude, height
  environment::AtmosphereState atmosphere;               //!< at the geodetic height
  Eigen::Vector3d wind_L = Eigen::Vector3d::Zero();      //!< wind at the vehicle, local NED [m/s]
  Eigen::Vector3d dwind_dh_L = Eigen::Vector3d::Zero();  //!< d(wind_L)/d(height) [1/s]
  Eigen::Matrix3d R_IL = Eigen::Matrix3d::Identity();    //!< local NED at the vehicle to I
  Eigen::Vector3d v_air_I = Eigen::Vector3d::Zero();     //!< air-relative velocity in I [m/s]
  Eigen::Vector3d v_air_B = Eigen::Vector3d::Zero();     //!< air-relative velocity in B [m/s]
  double airspeed = 0.0;                                 //!< |v_air| [m/s]
  double mach = 0.0;                                     //!< [-]
  double dynamic_pressure = 0.0;                         //!< q [Pa]
  double alpha = 0.0;                                    //!< angle of attack [rad]
  double beta = 0.0;                                     //!< sideslip [rad]
  double q_alpha = 0.0;                                  //!< q alpha [Pa rad]
  double q_beta = 0.0;                                   //!< q beta [Pa rad]
  //! Not evaluated, above the atmosphere's top (AirDataInputs::skip_above_top): density,
  //! pressure and q are 0 as they would be (AtmosphereTop), position.height is the bound
  //! |p_I| - a (below the geodetic height; latitude and longitude NaN), v_air_I = v_I - w x p_I
  //! (no wind), v_air_B and airspeed from it; everything else is 0 (mach, alpha, beta, the
  //! atmosphere's temperature and speed of sound, the wind) or identity (R_IL).
  bool above_top = false;
};

//! Whether a vehicle at p_I [m] (inertial, from the Earth's centre) is above the atmosphere's
//! top (AtmosphereFit::top().top) by the bound |p_I| - a, which the geodetic height never falls
//! below (the ellipsoid lies within the sphere of radius a): there is no air there.
inline bool AboveAtmosphereTop(const Eigen::Vector3d& p_I,
                               const environment::AtmosphereFit& atmosphere) {
  return p_I.norm() - environment::wgs84::kSemiMajorAxis > atmosphere.top().top;
}

//! Air data at one instant. The wind may be null (calm). alpha and beta are 0 when the airspeed
//! is below 1e-6 m/s (on the pad in calm air). Above the atmosphere's top only what
//! AirData::above_top says (unless in.skip_above_top is false).
AirData ComputeAirData(const AirDataInputs& in, const environment::AtmosphereFit& atmosphere,
                       const environment::WindProfile* wind);

}  // namespace titan::dynamics
