#include "common/sim/tangent_models.h"

#include <cmath>

#include "common/dynamics/air_data.h"
#include "common/environment/earth_frames.h"
#include "common/environment/gravity.h"
#include "common/environment/wgs84.h"

namespace titan::sim {

namespace {

namespace env = titan::environment;
using math::Lift;

template <int W>
Eigen::Vector3d ValueOf(const TangentVector3<W>& v) {
  return {v.x().a, v.y().a, v.z().a};
}

template <int W>
TangentScalar<W> Dot(const Eigen::Vector3d& a, const TangentVector3<W>& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}

}  // namespace

template <int W>
OpenLoopRateJets<W>::OpenLoopRateJets(const gnc::OpenLoopSchedule& schedule,
                                      const std::vector<OpenLoopSeed>& seeds)
    : schedule_(schedule) {
  const auto& segments = schedule.segments();
  rate_.resize(segments.size());
  accel_.resize(segments.size());
  for (std::size_t k = 0; k < segments.size(); ++k) {
    rate_[k] = TangentConstant<W>(segments[k].rate_B);
    accel_[k] = TangentConstant<W>(segments[k].accel_B);
  }
  for (const auto& seed : seeds) {
    auto& jets = seed.acceleration ? accel_ : rate_;
    jets.at(seed.segment)[seed.axis].v[seed.direction] = 1.0;
  }
}

template <int W>
TangentVector3<W> OpenLoopRateJets<W>::Rate(const TangentScalar<W>& t, double phase_time) const {
  TangentVector3<W> w = TangentConstant<W>(Eigen::Vector3d::Zero());
  const auto& segments = schedule_.segments();
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (!(phase_time >= segments[k].t_start && phase_time < segments[k].t_end)) continue;
    const TangentScalar<W> since = t - segments[k].t_start;
    for (int a = 0; a < 3; ++a) w[a] += rate_[k][a] + accel_[k][a] * since;
  }
  return w;
}

template <int W>
TangentVector<W> InitialJets(const Eigen::VectorXd& x0, const Eigen::MatrixXd& dx0_ds) {
  TangentVector<W> x(x0.size());
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    x[i] = TangentScalar<W>(x0[i]);
    if (dx0_ds.size() != 0) x[i].v = dx0_ds.row(i).transpose();
  }
  return x;
}

template <int W>
TangentMatrix3<W> TangentRotationMatrix(const TangentVector4<W>& q) {
  const TangentScalar<W>& e0 = q[0];
  const TangentVector3<W> ev(q[1], q[2], q[3]);
  const TangentScalar<W> d = e0 * e0 - ev.squaredNorm();
  TangentMatrix3<W> R;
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

template <int W>
TangentVector4<W> TangentQuaternionRate(const TangentVector4<W>& q, const TangentVector3<W>& w,
                                        double stabilisation_gain) {
  const TangentScalar<W>&e0 = q[0], &e1 = q[1], &e2 = q[2], &e3 = q[3];
  TangentVector4<W> r;
  r[0] = 0.5 * (-e1 * w[0] - e2 * w[1] - e3 * w[2]);
  r[1] = 0.5 * (e0 * w[0] - e3 * w[1] + e2 * w[2]);
  r[2] = 0.5 * (e3 * w[0] + e0 * w[1] - e1 * w[2]);
  r[3] = 0.5 * (-e2 * w[0] + e1 * w[1] + e0 * w[2]);
  const TangentScalar<W> k = stabilisation_gain * (1.0 - q.squaredNorm());
  for (int i = 0; i < 4; ++i) r[i] += k * q[i];
  return r;
}

template <int W>
TangentVector3<W> TangentGravity(const TangentVector3<W>& r) {
  const Eigen::Vector3d r0 = ValueOf(r);
  const Eigen::Vector3d g = env::GravityAcceleration(r0);
  const Eigen::Matrix3d J = env::GravityJacobian(r0);
  TangentVector3<W> out;
  for (int i = 0; i < 3; ++i) {
    out[i] = TangentScalar<W>(g[i]);
    for (int j = 0; j < 3; ++j) out[i].v += J(i, j) * r[j].v;
  }
  return out;
}

template <int W>
TangentMatrix3<W> TangentRotationInertialFromEarthFixed(const TangentScalar<W>& theta) {
  using std::cos;
  using std::sin;
  const TangentScalar<W> c = cos(theta);
  const TangentScalar<W> s = sin(theta);
  TangentMatrix3<W> r;
  r << c, -s, TangentScalar<W>(0.0), s, c, TangentScalar<W>(0.0), TangentScalar<W>(0.0),
      TangentScalar<W>(0.0), TangentScalar<W>(1.0);
  return r;
}

template <int W>
TangentAirData<W> ComputeTangentAirData(const TangentVector3<W>& p_I, const TangentVector3<W>& v_I,
                                        const TangentMatrix3<W>& R_IB,
                                        const TangentScalar<W>& earth_angle,
                                        const env::AtmosphereFit& atmosphere,
                                        const env::WindProfile* wind) {
  TangentAirData<W> out;
  const TangentVector3<W> w_E = TangentConstant<W>(env::EarthAngularVelocity());
  if (dynamics::AboveAtmosphereTop(ValueOf(p_I), atmosphere)) {
    out.above_top = true;
    out.height = sqrt(p_I.squaredNorm()) - env::wgs84::kSemiMajorAxis;
    for (int i = 0; i < 3; ++i) out.R_IL(i, i) = TangentScalar<W>(1.0);  // (zero jets elsewhere)
    out.dwind_dh_L =
        TangentVector3<W>(TangentScalar<W>(0.0), TangentScalar<W>(0.0), TangentScalar<W>(0.0));
    out.v_air_I = v_I - w_E.cross(p_I);
    out.v_air_B = R_IB.transpose() * out.v_air_I;
    out.airspeed = sqrt(out.v_air_B.squaredNorm());
    return out;
  }
  const TangentMatrix3<W> R_IE = TangentRotationInertialFromEarthFixed<W>(earth_angle);
  const TangentVector3<W> p_E = R_IE.transpose() * p_I;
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
  const TangentScalar<W> dlat = Dot(north, p_E) * (1.0 / (M + h));
  const TangentScalar<W> dlon = Dot(east, p_E) * (1.0 / ((N + h) * cl));
  // Only the derivative parts of dlat and dlon are used (their values are meaningless).
  const TangentScalar<W> sin_lat(sl, cl * dlat.v);
  const TangentScalar<W> cos_lat(cl, -sl * dlat.v);
  const TangentScalar<W> sin_lon(so, co * dlon.v);
  const TangentScalar<W> cos_lon(co, -so * dlon.v);
  out.height = TangentScalar<W>(h, Dot(normal, p_E).v);

  const env::AtmosphereState a = atmosphere.Evaluate(h);
  out.pressure = Lift(a.pressure, a.dpressure_dh, out.height);
  out.density = Lift(a.density, a.ddensity_dh, out.height);
  out.speed_of_sound = Lift(a.speed_of_sound, a.dspeed_of_sound_dh, out.height);
  out.ddensity_dh = Lift(a.ddensity_dh, atmosphere.DensityCurvature(h), out.height);

  out.v_air_I = v_I - w_E.cross(p_I);
  TangentMatrix3<W> R_EL;
  R_EL << -sin_lat * cos_lon, -sin_lon, -cos_lat * cos_lon,  //
      -sin_lat * sin_lon, cos_lon, -cos_lat * sin_lon,       //
      cos_lat, TangentScalar<W>(0.0), -sin_lat;
  out.R_IL = R_IE * R_EL;
  out.dwind_dh_L =
      TangentVector3<W>(TangentScalar<W>(0.0), TangentScalar<W>(0.0), TangentScalar<W>(0.0));
  if (wind != nullptr) {
    const auto sample = wind->Evaluate(h);
    TangentVector3<W> wind_L;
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

template <int W>
TangentThrust<W> LiftThrust(const vehicle::EngineThrust& f, const TangentScalar<W>& t_since,
                            const TangentScalar<W>& pressure) {
  TangentThrust<W> out;
  out.thrust =
      TangentScalar<W>(f.thrust, f.d_thrust_dt * t_since.v + f.d_thrust_d_pressure * pressure.v);
  out.flow = TangentScalar<W>(f.flow, f.d_flow_dt * t_since.v);
  return out;
}

template <int W>
TangentForceCoefficients<W> TangentForceCoefficientsAt(const vehicle::AerodynamicsModel& model,
                                                       const TangentScalar<W>& mach,
                                                       const TangentScalar<W>& alpha,
                                                       const TangentScalar<W>& beta) {
  const auto c = model.EvaluateForces(mach.a, alpha.a, beta.a);
  const auto lift = [&](const vehicle::AeroValue& v) {
    return TangentScalar<W>(v.value, v.d_mach * mach.v + v.d_alpha * alpha.v + v.d_beta * beta.v);
  };
  return {lift(c.axial), lift(c.side), lift(c.normal)};
}

template <int W>
TangentScalar<W> TangentMaxQCondition(const TangentVector3<W>& p_I, const TangentVector3<W>& v_I,
                                      const TangentVector3<W>& a_I, const TangentAirData<W>& air) {
  const TangentVector3<W> w_E = TangentConstant<W>(env::EarthAngularVelocity());
  const TangentVector3<W> up = p_I / sqrt(p_I.squaredNorm());
  const TangentScalar<W> hdot = up.dot(v_I - w_E.cross(p_I));
  TangentVector3<W> a_air = a_I - w_E.cross(v_I);
  a_air -= air.R_IL * air.dwind_dh_L * hdot;
  const TangentScalar<W>& V = air.airspeed;
  return 0.5 * air.ddensity_dh * hdot * V * V + air.density * air.v_air_I.dot(a_air);
}

template <int W>
TangentScalar<W> TangentFlightCondition(std::string_view name, const TangentVector<W>& x,
                                        const TangentEvaluation<W>& e, double staging_threshold,
                                        double heating_threshold) {
  if (name == "liftoff") return e.thrust - e.weight;
  if (name == "axial_acceleration") return e.sensed_axial - staging_threshold;
  if (name == "heating") {
    const TangentScalar<W>& V = e.air.airspeed;
    return 0.5 * e.air.density * V * V * V - heating_threshold;
  }
  if (name == "ground") return e.air.height + 10.0;
  const TangentVector3<W> p(x[0], x[1], x[2]);
  const TangentVector3<W> v(x[3], x[4], x[5]);
  const TangentVector3<W> a(e.xdot[3], e.xdot[4], e.xdot[5]);
  return TangentMaxQCondition<W>(p, v, a, e.air);
}

// The code above for each width the pass is built for (sim/tangent.h).
#define TITAN_INSTANTIATE_TANGENT_MODELS(W)                                                        \
  template TangentVector<W> InitialJets(const Eigen::VectorXd& x0, const Eigen::MatrixXd& dx0_ds); \
  template TangentMatrix3<W> TangentRotationMatrix(const TangentVector4<W>& q);                    \
  template TangentVector4<W> TangentQuaternionRate(                                                \
      const TangentVector4<W>& q, const TangentVector3<W>& w, double stabilisation_gain);          \
  template TangentVector3<W> TangentGravity(const TangentVector3<W>& r);                           \
  template TangentMatrix3<W> TangentRotationInertialFromEarthFixed(const TangentScalar<W>& theta); \
  template TangentAirData<W> ComputeTangentAirData(                                                \
      const TangentVector3<W>& p_I, const TangentVector3<W>& v_I, const TangentMatrix3<W>& R_IB,   \
      const TangentScalar<W>& earth_angle, const environment::AtmosphereFit& atmosphere,           \
      const environment::WindProfile* wind);                                                       \
  template TangentThrust<W> LiftThrust(const vehicle::EngineThrust& f,                             \
                                       const TangentScalar<W>& t_since,                            \
                                       const TangentScalar<W>& pressure);                          \
  template TangentForceCoefficients<W> TangentForceCoefficientsAt(                                 \
      const vehicle::AerodynamicsModel& model, const TangentScalar<W>& mach,                       \
      const TangentScalar<W>& alpha, const TangentScalar<W>& beta);                                \
  template TangentScalar<W> TangentFlightCondition(                                                \
      std::string_view name, const TangentVector<W>& x, const TangentEvaluation<W>& e,             \
      double staging_threshold, double heating_threshold);                                         \
  template TangentScalar<W> TangentMaxQCondition(                                                  \
      const TangentVector3<W>& p_I, const TangentVector3<W>& v_I, const TangentVector3<W>& a_I,    \
      const TangentAirData<W>& air);                                                               \
  template class OpenLoopRateJets<W>;
TITAN_FOR_EACH_TANGENT_WIDTH(TITAN_INSTANTIATE_TANGENT_MODELS)
#undef TITAN_INSTANTIATE_TANGENT_MODELS

}  // namespace titan::sim
