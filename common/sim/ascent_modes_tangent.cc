// The jets of AscentModes' discrete state, for the variational pass (see ascent_modes.h).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/environment/wgs84.h"
#include "common/sim/ascent_modes.h"
#include "common/sim/tangent_models.h"

namespace titan::sim {

namespace {

template <int W>
TangentVector3<W> Position(const TangentVector<W>& x) {
  return TangentVector3<W>(x[kPositionIndex], x[kPositionIndex + 1], x[kPositionIndex + 2]);
}
template <int W>
TangentVector3<W> Velocity(const TangentVector<W>& x) {
  return TangentVector3<W>(x[kVelocityIndex], x[kVelocityIndex + 1], x[kVelocityIndex + 2]);
}
template <int W>
gnc::TangentStageAim<W> ConstantAim(const gnc::StageAim& aim) {
  gnc::TangentStageAim<W> out;
  out.radius = TangentScalar<W>(aim.radius);
  out.radius_rate = TangentScalar<W>(aim.radius_rate);
  out.speed = TangentScalar<W>(aim.speed);
  out.orbit_normal_I = aim.orbit_normal_I;
  return out;
}

}  // namespace

template <int W>
void AscentModes::EnableTangent(int radius_direction, int radius_rate_direction,
                                int true_anomaly_direction) {
  TangentState<W> t;
  t.hold_direction = TangentConstant<W>(hold_direction_);
  t.stage1_aim = ConstantAim<W>(stage1_aim_);
  t.stage2_aim = ConstantAim<W>(stage2_aim_);
  if (radius_direction >= 0) t.stage1_aim.radius.v[radius_direction] = 1.0;
  if (radius_rate_direction >= 0) t.stage1_aim.radius_rate.v[radius_rate_direction] = 1.0;
  if (true_anomaly_direction >= 0) {
    // gnc::OrbitInjectionAim in jets of the true anomaly; the values stay the double aim's.
    const auto& park = mission_.park_orbit();
    const double r_p = environment::wgs84::kSemiMajorAxis + park.perigee_altitude;
    const double r_a = environment::wgs84::kSemiMajorAxis + park.apogee_altitude;
    const double mu = environment::wgs84::kGravitationalParameter;
    const double a = 0.5 * (r_p + r_a);
    const double e = (r_a - r_p) / (r_a + r_p);
    const double p = a * (1.0 - e * e);
    TangentScalar<W> nu(stage2_cutoff_true_anomaly_);
    nu.v[true_anomaly_direction] = 1.0;
    const TangentScalar<W> radius = p / (1.0 + e * cos(nu));
    const TangentScalar<W> speed = sqrt(mu * (2.0 / radius - 1.0 / a));
    t.stage2_aim.radius.v = radius.v;
    t.stage2_aim.radius_rate.v = (std::sqrt(mu / p) * e * sin(nu)).v;
    t.stage2_aim.speed.v = speed.v;
  }
  tangent_.template get<W>() = t;
}

template <int W>
void AscentModes::TangentRunGuidance(const TangentScalar<W>& t, const TangentVector<W>& x) {
  // The double cycle ran first: it solved this cycle exactly when the held parameters are now
  // from this time; otherwise (frozen, no solution) they are held, and so are their jets.
  if (!(held_.valid && held_.t_solve == t.a)) return;
  const bool stage1 = steering_ == Steering::kStage1;
  const auto& stage = vehicle_.stage(stage1 ? 0 : 1);
  const TangentScalar<W>& m = x[kMassIndex];
  const TangentScalar<W> burnout = stage1 ? jets<W>().stage1_ignition + stage.depletion_burn_time()
                                          : t + (m - Stage2DepletionMass()) / stage.total_flow();
  const gnc::TangentSteeringSolution<W> r = gnc::SolveSteeringTangent<W>(
      stage1 ? jets<W>().stage1_aim : jets<W>().stage2_aim, t, Position(x), Velocity(x),
      stage.total_thrust_vac(), m, stage.total_flow(), environment::wgs84::kGravitationalParameter,
      jets<W>().held, stage1, burnout, guidance_.options().solver, &last_solve_);
  if (r.status != gnc::SolveStatus::kConverged) {
    throw std::logic_error("the variational pass's guidance solve did not converge at t = " +
                           std::to_string(t.a) + " s where the flight's did");
  }
  jets<W>().held = r.parameters;
}

template <int W>
void AscentModes::TangentOnEvent(std::string_view name, const TangentScalar<W>& t,
                                 const TangentVector<W>& x) {
  if (!tangent_.template get<W>()) return;
  TangentState<W>& j = jets<W>();
  if (name == "stage1_ignition") j.stage1_ignition = t;
  if (name == "stage1_guidance_start") {
    const TangentVector4<W> q(x[kCommandQuaternionIndex], x[kCommandQuaternionIndex + 1],
                              x[kCommandQuaternionIndex + 2], x[kCommandQuaternionIndex + 3]);
    const TangentMatrix3<W> R = TangentRotationMatrix<W>(q / sqrt(q.squaredNorm()));
    const TangentVector3<W> col = R.col(0);
    j.hold_direction = col / sqrt(col.squaredNorm());
    TangentRunGuidance<W>(t, x);
  }
  if (name == "stage1_shutdown" || name == "stage2_shutdown") {
    // The direction held is the command just before the event (the held parameters are those
    // of the steering that ended).
    if (j.held.valid) j.hold_direction = gnc::TangentThrustDirection<W>(j.held, t);
  }
  if (name == "stage2_guidance_start") {
    j.held = gnc::TangentSteeringParameters<W>{};
    TangentRunGuidance<W>(t, x);
  }
}

template <int W>
void AscentModes::TangentOnBreakTime(const TangentScalar<W>& t, const TangentVector<W>& x) {
  if (!tangent_.template get<W>()) return;
  if (steering_ == Steering::kStage1 || steering_ == Steering::kStage2) TangentRunGuidance<W>(t, x);
}

template <int W>
TangentMatrix3<W> AscentModes::TangentCommandAttitude(const TangentScalar<W>& t,
                                                      const TangentVector<W>& x) const {
  if (steering_ == Steering::kOpenLoop) {
    const TangentVector4<W> q(x[kCommandQuaternionIndex], x[kCommandQuaternionIndex + 1],
                              x[kCommandQuaternionIndex + 2], x[kCommandQuaternionIndex + 3]);
    return TangentRotationMatrix<W>(q / sqrt(q.squaredNorm()));
  }
  TangentVector3<W> x_B = jets<W>().hold_direction;
  if (steering_ != Steering::kHold && held_.valid) {
    x_B = gnc::TangentThrustDirection<W>(jets<W>().held, t);
  }
  const TangentVector3<W> p = Position(x);
  const TangentVector3<W> down = -p / sqrt(p.squaredNorm());
  TangentVector3<W> z_B = down - down.dot(x_B) * x_B;
  z_B /= sqrt(z_B.squaredNorm());
  TangentMatrix3<W> R;
  R.col(0) = x_B;
  R.col(1) = z_B.cross(x_B);
  R.col(2) = z_B;
  return R;
}

template <int W>
TangentVector3<W> AscentModes::TangentGuidedCommandRate(const TangentScalar<W>& t,
                                                        const TangentMatrix3<W>& R_cmd) const {
  if (steering_ == Steering::kHold || !held_.valid)
    return TangentConstant<W>(Eigen::Vector3d::Zero());
  constexpr double kDt = 1e-3;  // [s], as CommandRate
  const TangentVector3<W> u = gnc::TangentThrustDirection<W>(jets<W>().held, t);
  const TangentVector3<W> u_dot = (gnc::TangentThrustDirection<W>(jets<W>().held, t + kDt) -
                                   gnc::TangentThrustDirection<W>(jets<W>().held, t - kDt)) /
                                  (2.0 * kDt);
  return R_cmd.transpose() * u.cross(u_dot);
}

std::string_view AscentModes::BreakTimeOrigin(double b) const {
  if (steering_ != Steering::kStage1 && steering_ != Steering::kStage2) return {};
  const double k = (b - first_cycle_) / guidance_.options().cycle_period;
  if (!(k > 0.0) || std::abs(k - std::round(k)) > 1e-9 * std::max(1.0, k)) return {};
  return steering_ == Steering::kStage1 ? "stage1_guidance_start" : "stage2_guidance_start";
}

template <int W>
TangentScalar<W> AscentModes::TangentStateCondition(std::string_view name,
                                                    const TangentScalar<W>& t,
                                                    const TangentVector<W>& x) const {
  if (name == "stage1_propellant") {
    return vehicle_.stage(0).depletable_propellant() -
           vehicle_.stage(0).total_flow() * (t - jets<W>().stage1_ignition);
  }
  if (name == "stage2_propellant") return x[kMassIndex] - Stage2DepletionMass();
  const TangentVector3<W> v = Velocity(x);
  return sqrt(v.squaredNorm()) - jets<W>().stage2_aim.speed;
}

// The code above for each width the pass is built for (sim/tangent.h).
#define TITAN_INSTANTIATE_ASCENT_MODES_TANGENT(W)                                         \
  template void AscentModes::EnableTangent<W>(int, int, int);                             \
  template void AscentModes::TangentOnEvent<W>(std::string_view, const TangentScalar<W>&, \
                                               const TangentVector<W>&);                  \
  template void AscentModes::TangentOnBreakTime<W>(const TangentScalar<W>&,               \
                                                   const TangentVector<W>&);              \
  template TangentMatrix3<W> AscentModes::TangentCommandAttitude<W>(                      \
      const TangentScalar<W>&, const TangentVector<W>&) const;                            \
  template TangentVector3<W> AscentModes::TangentGuidedCommandRate<W>(                    \
      const TangentScalar<W>&, const TangentMatrix3<W>&) const;                           \
  template TangentScalar<W> AscentModes::TangentStateCondition<W>(                        \
      std::string_view, const TangentScalar<W>&, const TangentVector<W>&) const;
TITAN_FOR_EACH_TANGENT_WIDTH(TITAN_INSTANTIATE_ASCENT_MODES_TANGENT)
#undef TITAN_INSTANTIATE_ASCENT_MODES_TANGENT

}  // namespace titan::sim
