#include "common/sim/tangent_models.h"

#include <cmath>

#include "common/environment/earth_frames.h"
#include "common/environment/gravity.h"
#include "common/environment/wgs84.h"

namespace titan::sim {

namespace {

namespace env = titan::environment;
using math::Lift;

Eigen::Vector3d ValueOf(const TangentVector3& v) { return {v.x().a, v.y().a, v.z().a}; }

TangentScalar Dot(const Eigen::Vector3d& a, const TangentVector3& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}

}  // namespace

OpenLoopRateJets::OpenLoopRateJets(const gnc::OpenLoopSchedule& schedule,
                                   const std::vector<OpenLoopSeed>& seeds)
    : schedule_(schedule) {
  const auto& segments = schedule.segments();
  rate_.resize(segments.size());
  accel_.resize(segments.size());
  for (std::size_t k = 0; k < segments.size(); ++k) {
    rate_[k] = TangentConstant(segments[k].rate_B);
    accel_[k] = TangentConstant(segments[k].accel_B);
  }
  for (const auto& seed : seeds) {
    auto& jets = seed.acceleration ? accel_ : rate_;
    jets.at(seed.segment)[seed.axis].v[seed.direction] = 1.0;
  }
}

TangentVector3 OpenLoopRateJets::Rate(const TangentScalar& t, double phase_time) const {
  TangentVector3 w = TangentConstant(Eigen::Vector3d::Zero());
  const auto& segments = schedule_.segments();
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (!(phase_time >= segments[k].t_start && phase_time < segments[k].t_end)) continue;
    const TangentScalar since = t - segments[k].t_start;
    for (int a = 0; a < 3; ++a) w[a] += rate_[k][a] + accel_[k][a] * since;
  }
  return w;
}

TangentVector InitialJets(const Eigen::VectorXd& x0, const Eigen::MatrixXd& dx0_ds) {
  TangentVector x(x0.size());
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    x[i] = TangentScalar(x0[i]);
    if (dx0_ds.size() != 0) x[i].v = dx0_ds.row(i).transpose();
  }
  return x;
}

TangentMatrix3 TangentRotationMatrix(const TangentVector4& q) {
  const TangentScalar& e0 = q[0];
  const TangentVector3 ev(q[1], q[2], q[3]);
  const TangentScalar d = e0 * e0 - ev.squaredNorm();
  TangentMatrix3 R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R(i, j) = 2.0 * ev[i] * ev[j];
    R(i, i) += d;
  }
  // 2 e0 [ev x]
  R(0, 1) -= 2.0 * e0 * ev[2];
  R(0, 2) += 2.0 * e0 * ev[1];
  R(1, 0) += 2.0 * e0 * ev[2];
  R(1, 2) -= 2.0 * e0 * ev[0];
  R(2, 0) -= 2.0 * e0 * ev[1];
  R(2, 1) += 2.0 * e0 * ev[0];
  return R;
}

TangentVector4 TangentQuaternionRate(const TangentVector4& q, const TangentVector3& w,
                                     double stabilisation_gain) {
  const TangentScalar &e0 = q[0], &e1 = q[1], &e2 = q[2], &e3 = q[3];
  TangentVector4 r;
  r[0] = 0.5 * (-e1 * w[0] - e2 * w[1] - e3 * w[2]);
  r[1] = 0.5 * (e0 * w[0] - e3 * w[1] + e2 * w[2]);
  r[2] = 0.5 * (e3 * w[0] + e0 * w[1] - e1 * w[2]);
  r[3] = 0.5 * (-e2 * w[0] + e1 * w[1] + e0 * w[2]);
  const TangentScalar k = stabilisation_gain * (1.0 - q.squaredNorm());
  for (int i = 0; i < 4; ++i) r[i] += k * q[i];
  return r;
}

TangentVector3 TangentGravity(const TangentVector3& r) {
  const Eigen::Vector3d r0 = ValueOf(r);
  const Eigen::Vector3d g = env::GravityAcceleration(r0);
  const Eigen::Matrix3d J = env::GravityJacobian(r0);
  TangentVector3 out;
  for (int i = 0; i < 3; ++i) {
    out[i] = TangentScalar(g[i]);
    for (int j = 0; j < 3; ++j) out[i].v += J(i, j) * r[j].v;
  }
  return out;
}

TangentMatrix3 TangentRotationInertialFromEarthFixed(const TangentScalar& theta) {
  using std::cos;
  using std::sin;
  const TangentScalar c = cos(theta);
  const TangentScalar s = sin(theta);
  TangentMatrix3 r;
  r << c, -s, TangentScalar(0.0), s, c, TangentScalar(0.0), TangentScalar(0.0), TangentScalar(0.0),
      TangentScalar(1.0);
  return r;
}

TangentAirData ComputeTangentAirData(const TangentVector3& p_I, const TangentVector3& v_I,
                                     const TangentMatrix3& R_IB, const TangentScalar& earth_angle,
                                     const env::AtmosphereFit& atmosphere,
                                     const env::WindProfile* wind) {
  TangentAirData out;
  const TangentVector3 w_E = TangentConstant(env::EarthAngularVelocity());
  if (ValueOf(p_I).norm() - env::wgs84::kSemiMajorAxis > atmosphere.top().top) {
    out.above_top = true;
    out.height = sqrt(p_I.squaredNorm()) - env::wgs84::kSemiMajorAxis;
    for (int i = 0; i < 3; ++i) out.R_IL(i, i) = TangentScalar(1.0);  // (zero jets elsewhere)
    out.dwind_dh_L = TangentVector3(TangentScalar(0.0), TangentScalar(0.0), TangentScalar(0.0));
    out.v_air_I = v_I - w_E.cross(p_I);
    out.v_air_B = R_IB.transpose() * out.v_air_I;
    out.airspeed = sqrt(out.v_air_B.squaredNorm());
    return out;
  }
  const TangentMatrix3 R_IE = TangentRotationInertialFromEarthFixed(earth_angle);
  const TangentVector3 p_E = R_IE.transpose() * p_I;
  const env::GeodeticFrame g = env::EarthFixedToGeodeticFrame(ValueOf(p_E), false);
  const double sl = g.sin_latitude, cl = g.cos_latitude;
  const double so = g.sin_longitude, co = g.cos_longitude;
  const double h = g.geodetic.height;
  // Exact gradients of the geodetic coordinates with respect to p_E.
  const Eigen::Vector3d normal(cl * co, cl * so, sl);
  const Eigen::Vector3d north(-sl * co, -sl * so, cl);
  const Eigen::Vector3d east(-so, co, 0.0);
  const double w2 = 1.0 - env::wgs84::kEccentricitySquared * sl * sl;
  const double N = env::wgs84::kSemiMajorAxis / std::sqrt(w2);
  const double M = N * (1.0 - env::wgs84::kEccentricitySquared) / w2;
  const TangentScalar dlat = Dot(north, p_E) * (1.0 / (M + h));
  const TangentScalar dlon = Dot(east, p_E) * (1.0 / ((N + h) * cl));
  // Only the derivative parts of dlat and dlon are used (their values are meaningless).
  const TangentScalar sin_lat(sl, cl * dlat.v);
  const TangentScalar cos_lat(cl, -sl * dlat.v);
  const TangentScalar sin_lon(so, co * dlon.v);
  const TangentScalar cos_lon(co, -so * dlon.v);
  out.height = TangentScalar(h, Dot(normal, p_E).v);

  const env::AtmosphereState a = atmosphere.Evaluate(h);
  out.pressure = Lift(a.pressure, a.dpressure_dh, out.height);
  out.density = Lift(a.density, a.ddensity_dh, out.height);
  out.speed_of_sound = Lift(a.speed_of_sound, a.dspeed_of_sound_dh, out.height);
  out.ddensity_dh = Lift(a.ddensity_dh, atmosphere.DensityCurvature(h), out.height);

  out.v_air_I = v_I - w_E.cross(p_I);
  TangentMatrix3 R_EL;
  R_EL << -sin_lat * cos_lon, -sin_lon, -cos_lat * cos_lon,  //
      -sin_lat * sin_lon, cos_lon, -cos_lat * sin_lon,       //
      cos_lat, TangentScalar(0.0), -sin_lat;
  out.R_IL = R_IE * R_EL;
  out.dwind_dh_L = TangentVector3(TangentScalar(0.0), TangentScalar(0.0), TangentScalar(0.0));
  if (wind != nullptr) {
    const auto sample = wind->Evaluate(h);
    TangentVector3 wind_L;
    for (int i = 0; i < 3; ++i) {
      wind_L[i] = Lift(sample.wind_L[i], sample.dwind_dh_L[i], out.height);
    }
    const Eigen::Vector3d curvature = wind->Curvature(h);
    for (int i = 0; i < 3; ++i) {
      out.dwind_dh_L[i] = Lift(sample.dwind_dh_L[i], curvature[i], out.height);
    }
    out.v_air_I -= out.R_IL * wind_L;
  }
  out.v_air_B = R_IB.transpose() * out.v_air_I;
  out.airspeed = sqrt(out.v_air_B.squaredNorm());
  if (out.airspeed.a > 1e-6) {
    out.alpha = atan2(out.v_air_B.z(), out.v_air_B.x());
    out.beta = asin(out.v_air_B.y() / out.airspeed);
  }
  out.mach = out.airspeed / out.speed_of_sound;
  out.dynamic_pressure = 0.5 * out.density * out.airspeed * out.airspeed;
  return out;
}

TangentThrust LiftThrust(const vehicle::EngineThrust& f, const TangentScalar& t_since,
                         const TangentScalar& pressure) {
  TangentThrust out;
  out.thrust =
      TangentScalar(f.thrust, f.d_thrust_dt * t_since.v + f.d_thrust_d_pressure * pressure.v);
  out.flow = TangentScalar(f.flow, f.d_flow_dt * t_since.v);
  return out;
}

TangentForceCoefficients TangentForceCoefficientsAt(const vehicle::AerodynamicsModel& model,
                                                    const TangentScalar& mach,
                                                    const TangentScalar& alpha,
                                                    const TangentScalar& beta) {
  const auto c = model.EvaluateForces(mach.a, alpha.a, beta.a);
  const auto lift = [&](const vehicle::AeroValue& v) {
    return TangentScalar(v.value, v.d_mach * mach.v + v.d_alpha * alpha.v + v.d_beta * beta.v);
  };
  return {lift(c.axial), lift(c.side), lift(c.normal)};
}

TangentScalar TangentMaxQCondition(const TangentVector3& p_I, const TangentVector3& v_I,
                                   const TangentVector3& a_I, const TangentAirData& air) {
  const TangentVector3 w_E = TangentConstant(env::EarthAngularVelocity());
  const TangentVector3 up = p_I / sqrt(p_I.squaredNorm());
  const TangentScalar hdot = up.dot(v_I - w_E.cross(p_I));
  TangentVector3 a_air = a_I - w_E.cross(v_I);
  a_air -= air.R_IL * air.dwind_dh_L * hdot;
  const TangentScalar& V = air.airspeed;
  return 0.5 * air.ddensity_dh * hdot * V * V + air.density * air.v_air_I.dot(a_air);
}

TangentScalar TangentFlightCondition(std::string_view name, const TangentVector& x,
                                     const TangentEvaluation& e, double staging_threshold,
                                     double heating_threshold) {
  if (name == "liftoff") return e.thrust - e.weight;
  if (name == "axial_acceleration") return e.sensed_axial - staging_threshold;
  if (name == "heating") {
    const TangentScalar& V = e.air.airspeed;
    return 0.5 * e.air.density * V * V * V - heating_threshold;
  }
  if (name == "ground") return e.air.height + 10.0;
  const TangentVector3 p(x[0], x[1], x[2]);
  const TangentVector3 v(x[3], x[4], x[5]);
  const TangentVector3 a(e.xdot[3], e.xdot[4], e.xdot[5]);
  return TangentMaxQCondition(p, v, a, e.air);
}

}  // namespace titan::sim
