#include "common/sim/tangent_vehicle.h"

#include <algorithm>
#include <cmath>

#include "common/gnc/autopilot.h"
#include "common/math/llt_solve3.h"

namespace titan::sim {

namespace {

// p(x), p'(x) and p''(x) of a math::Polynomial (Horner's rule with two derivatives).
struct PolynomialCurve {
  double value = 0.0, slope = 0.0, curvature = 0.0;
};
PolynomialCurve Curve(const math::Polynomial& poly, double x) {
  const double du_dx = 2.0 / (poly.x_max() - poly.x_min());
  const double u = (2.0 * x - poly.x_min() - poly.x_max()) / (poly.x_max() - poly.x_min());
  double p = 0.0, dp = 0.0, d2p = 0.0;
  const auto& c = poly.coefficients();
  for (std::size_t k = c.size(); k-- > 0;) {
    d2p = d2p * u + 2.0 * dp;
    dp = dp * u + p;
    p = p * u + c[k];
  }
  return {p, dp * du_dx, d2p * du_dx * du_dx};
}

// The mass properties as functions of the mass alone: in a jet of one direction, d/dm (the
// variational pass scales it by the mass's own jet, the chain rule of a function of one
// variable, instead of carrying every direction through the combination).
using MassJet = math::Jet<1>;
using MassJet3 = Eigen::Matrix<MassJet, 3, 1>;
using MassJetMatrix3 = Eigen::Matrix<MassJet, 3, 3>;

MassJetMatrix3 ParallelAxis(const MassJet3& d) {
  MassJetMatrix3 m = -(d * d.transpose());
  const MassJet n = d.squaredNorm();
  for (int i = 0; i < 3; ++i) m(i, i) += n;
  return m;
}

MassJetMatrix3 ParallelAxisDerivative(const MassJet3& d, const MassJet3& dd) {
  MassJetMatrix3 m = -(dd * d.transpose()) - d * dd.transpose();
  const MassJet n = 2.0 * d.dot(dd);
  for (int i = 0; i < 3; ++i) m(i, i) += n;
  return m;
}

template <int W>
TangentScalar<W> Scaled(const MassJet& f, const TangentScalar<W>& mass) {
  return TangentScalar<W>(f.a, f.v[0] * mass.v);
}

}  // namespace

template <int W>
TangentMassProperties<W> TangentMassPropertiesAt(const vehicle::MassPropertiesModel& model,
                                                 const TangentScalar<W>& mass) {
  using vehicle::MassPropertyColumn;
  const vehicle::PayloadCorrection& payload = model.payload_correction();
  // Checks and the clamp as the double model.
  model.CheckMass(mass.a);
  const MassJet m(mass.a, MassJet::Vector::Ones());
  const MassJet table_mass = m - payload.delta_mass;
  const bool clamped = table_mass.a < model.mass_min() || table_mass.a > model.mass_max();
  const double m_eval = std::clamp(table_mass.a, model.mass_min(), model.mass_max());
  std::array<MassJet, vehicle::kMassPropertyColumnCount> v, d;
  for (int k = 0; k < vehicle::kMassPropertyColumnCount; ++k) {
    const PolynomialCurve e = Curve(model.fit(k), m_eval);
    const auto uk = static_cast<std::size_t>(k);
    if (clamped) {
      v[uk] = MassJet(e.value);
      d[uk] = MassJet(0.0);
    } else {
      v[uk] = MassJet(e.value, e.slope * table_mass.v);
      d[uk] = MassJet(e.slope, e.curvature * table_mass.v);
    }
  }
  using vehicle::kIxx;
  using vehicle::kIxy;
  using vehicle::kIxz;
  using vehicle::kIyy;
  using vehicle::kIyz;
  using vehicle::kIzz;
  using vehicle::kXcg;
  using vehicle::kYcg;
  using vehicle::kZcg;
  const MassJet3 c_t(v[kXcg], v[kYcg], v[kZcg]);
  const MassJet3 dc_t(d[kXcg], d[kYcg], d[kZcg]);
  MassJetMatrix3 i_t, di_t;
  i_t << v[kIxx], v[kIxy], v[kIxz], v[kIxy], v[kIyy], v[kIyz], v[kIxz], v[kIyz], v[kIzz];
  di_t << d[kIxx], d[kIxy], d[kIxz], d[kIxy], d[kIyy], d[kIyz], d[kIxz], d[kIyz], d[kIzz];
  MassJet3 cg = c_t;
  MassJetMatrix3 inertia = i_t;
  MassJetMatrix3 d_inertia = di_t;
  const double dm = payload.delta_mass;
  if (dm != 0.0) {
    const MassJet3 r_p = payload.cg_B.cast<MassJet>();
    const MassJet3 c = (table_mass * c_t + dm * r_p) / m;
    const MassJet3 dc = (c_t + table_mass * dc_t - c) / m;
    const MassJet3 d1 = c_t - c;
    const MassJet3 d2 = r_p - c;
    const Eigen::Vector3d k2 = payload.radii_of_gyration.cwiseProduct(payload.radii_of_gyration);
    MassJetMatrix3 own = MassJetMatrix3::Constant(MassJet(0.0));
    for (int i = 0; i < 3; ++i) own(i, i) = MassJet(dm * k2[i]);
    cg = c;
    inertia = i_t + table_mass * ParallelAxis(d1) + own + dm * ParallelAxis(d2);
    d_inertia = di_t + ParallelAxis(d1) + table_mass * ParallelAxisDerivative(d1, dc_t - dc) +
                dm * ParallelAxisDerivative(d2, -dc);
  }
  TangentMassProperties<W> out;
  for (int i = 0; i < 3; ++i) {
    out.cg_B[i] = Scaled(cg[i], mass);
    for (int j = 0; j < 3; ++j) {
      out.inertia_B(i, j) = Scaled(inertia(i, j), mass);
      out.d_inertia_d_mass(i, j) = Scaled(d_inertia(i, j), mass);
    }
  }
  return out;
}

template <int W>
TangentAeroLoads<W> TangentAeroLoadsAt(const vehicle::AerodynamicsModel& model,
                                       const TangentAirData<W>& air,
                                       const TangentVector3<W>& cg_B) {
  // Above the atmosphere's top q is 0 with all its derivatives: zero loads, no table read.
  if (air.above_top) return {};
  const auto c = model.EvaluateLoads(air.mach.a, air.alpha.a, air.beta.a);
  const auto lift = [&](const vehicle::AeroValue& v) {
    return TangentScalar<W>(
        v.value, v.d_mach * air.mach.v + v.d_alpha * air.alpha.v + v.d_beta * air.beta.v);
  };
  const auto& ref = model.reference();
  const TangentScalar<W> qs = air.dynamic_pressure * ref.area;
  TangentAeroLoads<W> out;
  out.force_B = TangentVector3<W>(-qs * lift(c.axial), qs * lift(c.side), -qs * lift(c.normal));
  const TangentScalar<W> qsl = qs * ref.length;
  const TangentVector3<W> moment_mrp(qsl * lift(c.roll), qsl * lift(c.pitch), qsl * lift(c.yaw));
  out.moment_cg_B =
      moment_mrp + (TangentConstant<W>(ref.moment_reference_point_B) - cg_B).cross(out.force_B);
  return out;
}

template <int W>
TangentEngineSet<W> TangentActiveEngines(const vehicle::Vehicle& vehicle, bool srm,
                                         const TangentScalar<W>& srm_time, bool stage1, bool stage2,
                                         const TangentScalar<W>& p_ambient) {
  TangentEngineSet<W> out;
  out.values = ActiveEngines(vehicle, srm, srm_time.a, stage1, stage2, p_ambient.a);
  out.total_thrust = TangentScalar<W>(0.0);
  out.flow = TangentScalar<W>(0.0);
  int k = 0;
  if (srm) {
    const auto& motors = vehicle.srm();
    for (int m = 0; m < motors.count(); ++m, ++k) {
      const auto f =
          LiftThrust<W>(motors.MotorThrust(m, srm_time.a, p_ambient.a), srm_time, p_ambient);
      out.thrust[static_cast<std::size_t>(k)] = f.thrust;
      out.total_thrust += f.thrust;
      out.flow += f.flow;
    }
  }
  for (int s = 0; s < 2; ++s) {
    if (!(s == 0 ? stage1 : stage2)) continue;
    for (const auto& engine : vehicle.stage(s).engines) {
      if (k == static_cast<int>(out.thrust.size())) break;
      const auto f = LiftThrust<W>(engine.Thrust(p_ambient.a), TangentScalar<W>(0.0), p_ambient);
      out.thrust[static_cast<std::size_t>(k++)] = f.thrust;
      out.total_thrust += f.thrust;
      out.flow += f.flow;
    }
  }
  return out;
}

template <int W>
TangentThrustLoads<W> TangentThrustAt(const TangentEngineSet<W>& set, const TangentVector3<W>& cg_B,
                                      const TangentVector3<W>& c, bool clamp) {
  TangentThrustLoads<W> out;
  out.force_B = TangentConstant<W>(Eigen::Vector3d::Zero());
  out.moment_B = TangentConstant<W>(Eigen::Vector3d::Zero());
  for (int k = 0; k < set.values.count; ++k) {
    const ActiveEngine& e = set.values.engine[static_cast<std::size_t>(k)];
    TangentScalar<W> pitch = c[gnc::kPitch] + e.roll_mix[0] * c[gnc::kRoll];
    TangentScalar<W> yaw = c[gnc::kYaw] + e.roll_mix[1] * c[gnc::kRoll];
    if (clamp) {
      const double lim = e.max_deflection;
      if (pitch.a > lim) pitch = TangentScalar<W>(lim);
      if (pitch.a < -lim) pitch = TangentScalar<W>(-lim);
      if (yaw.a > lim) yaw = TangentScalar<W>(lim);
      if (yaw.a < -lim) yaw = TangentScalar<W>(-lim);
    }
    using std::tan;
    TangentVector3<W> u(TangentScalar<W>(1.0), -tan(yaw), tan(pitch));
    u /= sqrt(u.squaredNorm());
    const TangentVector3<W> force = set.thrust[static_cast<std::size_t>(k)] * u;
    out.force_B += force;
    out.moment_B += (TangentConstant<W>(e.point_B) - cg_B).cross(force);
  }
  if (set.values.roll_jet_torque > 0.0) {
    TangentScalar<W> u = c[gnc::kRoll] / kRollJetFullCommand;
    if (clamp && u.a > 1.0) u = TangentScalar<W>(1.0);
    if (clamp && u.a < -1.0) u = TangentScalar<W>(-1.0);
    out.moment_B.x() += set.values.roll_jet_torque * u;
  }
  return out;
}

template <int W>
TangentVector3<W> TangentSolveSpd(const TangentMatrix3<W>& A, const TangentVector3<W>& b) {
  Eigen::Matrix3d A0;
  Eigen::Vector3d b0;
  for (int i = 0; i < 3; ++i) {
    b0[i] = b[i].a;
    for (int j = 0; j < 3; ++j) A0(i, j) = A(i, j).a;
  }
  const auto llt = A0.llt();
  const Eigen::Vector3d x0 = llt.solve(b0);
  // Right-hand sides of the derivative: db - dA x0, one column per direction.
  Eigen::Matrix<double, 3, W> rhs;
  for (int i = 0; i < 3; ++i) {
    typename TangentScalar<W>::Vector r = b[i].v;
    for (int j = 0; j < 3; ++j) r -= A(i, j).v * x0[j];
    rhs.row(i) = r.transpose();
  }
  const Eigen::Matrix<double, 3, W> dx = math::LltSolve3<W>(llt, rhs);
  TangentVector3<W> x;
  for (int i = 0; i < 3; ++i) x[i] = TangentScalar<W>(x0[i], dx.row(i).transpose());
  return x;
}

// The code above for each width the pass is built for (sim/tangent.h).
#define TITAN_INSTANTIATE_TANGENT_VEHICLE(W)                                                    \
  template TangentMassProperties<W> TangentMassPropertiesAt(                                    \
      const vehicle::MassPropertiesModel& model, const TangentScalar<W>& mass);                 \
  template TangentAeroLoads<W> TangentAeroLoadsAt(const vehicle::AerodynamicsModel& model,      \
                                                  const TangentAirData<W>& air,                 \
                                                  const TangentVector3<W>& cg_B);               \
  template TangentEngineSet<W> TangentActiveEngines(                                            \
      const vehicle::Vehicle& vehicle, bool srm, const TangentScalar<W>& srm_time, bool stage1, \
      bool stage2, const TangentScalar<W>& p_ambient);                                          \
  template TangentThrustLoads<W> TangentThrustAt(const TangentEngineSet<W>& set,                \
                                                 const TangentVector3<W>& cg_B,                 \
                                                 const TangentVector3<W>& c, bool clamp);       \
  template TangentVector3<W> TangentSolveSpd(const TangentMatrix3<W>& A,                        \
                                             const TangentVector3<W>& b);
TITAN_FOR_EACH_TANGENT_WIDTH(TITAN_INSTANTIATE_TANGENT_VEHICLE)
#undef TITAN_INSTANTIATE_TANGENT_VEHICLE

}  // namespace titan::sim
