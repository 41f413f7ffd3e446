#include "common/dynamics/air_data.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/environment/earth_frames.h"
#include "common/vehicle/air_angles.h"

namespace titan::dynamics {

AirData ComputeAirData(const AirDataInputs& in, const environment::AtmosphereFit& atmosphere,
                       const environment::WindProfile* wind) {
  namespace env = titan::environment;
  AirData out;
  if (in.skip_above_top && AboveAtmosphereTop(in.p_I, atmosphere)) {
    out.above_top = true;
    out.position.latitude = out.position.longitude = std::numeric_limits<double>::quiet_NaN();
    out.position.height = in.p_I.norm() - environment::wgs84::kSemiMajorAxis;
    out.v_air_I = env::EarthRelativeVelocity(in.p_I, in.v_I);
    out.v_air_B = in.R_IB.transpose() * out.v_air_I;
    out.airspeed = out.v_air_B.norm();
    return out;
  }
  const Eigen::Matrix3d R_IE = env::RotationInertialFromEarthFixed(in.earth_angle);
  const env::GeodeticFrame g =
      env::EarthFixedToGeodeticFrame(R_IE.transpose() * in.p_I, in.geodetic_angles);
  out.position = g.geodetic;
  out.atmosphere = atmosphere.Evaluate(out.position.height);
  out.v_air_I = env::EarthRelativeVelocity(in.p_I, in.v_I);
  // RotationEarthFixedFromLocal (earth_frames.h) from the sines and cosines the conversion has.
  const double sl = g.sin_latitude;
  const double cl = g.cos_latitude;
  const double so = g.sin_longitude;
  const double co = g.cos_longitude;
  Eigen::Matrix3d R_EL;
  R_EL << -sl * co, -so, -cl * co,  //
      -sl * so, co, -cl * so,       //
      cl, 0.0, -sl;
  out.R_IL = R_IE * R_EL;
  if (wind != nullptr) {
    const auto sample = wind->Evaluate(out.position.height);
    out.wind_L = sample.wind_L;
    out.dwind_dh_L = sample.dwind_dh_L;
    out.v_air_I -= out.R_IL * out.wind_L;
  }
  out.v_air_B = in.R_IB.transpose() * out.v_air_I;
  out.airspeed = out.v_air_B.norm();
  if (out.airspeed > 1e-6) {
    // The conventions of the aerodynamic tables, in one place (vehicle/air_angles.h).
    const vehicle::AirAngles angles = vehicle::ComputeAirAngles(out.v_air_B);
    out.alpha = angles.alpha;
    out.beta = angles.beta;
  }
  out.mach = out.airspeed / out.atmosphere.speed_of_sound;
  out.dynamic_pressure = 0.5 * out.atmosphere.density * out.airspeed * out.airspeed;
  out.q_alpha = out.dynamic_pressure * out.alpha;
  out.q_beta = out.dynamic_pressure * out.beta;
  return out;
}

}  // namespace titan::dynamics
