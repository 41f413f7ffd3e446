#include "common/sim/flight6dof.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "common/dynamics/air_data.h"
#include "common/dynamics/rigid_body.h"
#include "common/dynamics/thrust_vector.h"
#include "common/environment/earth_frames.h"
#include "common/environment/gravity.h"
#include "common/math/llt_solve3.h"
#include "common/math/lu_solve3.h"
#include "common/math/lu_solve_fixed.h"
#include "common/math/quaternion.h"
#include "common/sim/ascent_modes.h"
#include "common/sim/engine_set.h"
#include "common/sim/flight_runner.h"
#include "common/sim/tangent_flight.h"
#include "common/sim/tangent_models.h"
#include "common/sim/tangent_tracker.h"
#include "common/sim/tangent_vehicle.h"
#include "common/util/messages.h"

namespace titan::sim {

namespace {

namespace env = titan::environment;
using mission::EventId;
using vehicle::Configuration;

constexpr int kAttitudeIndex = 11;          // q_IB (4)
constexpr int kRateIndex = 15;              // w_IB_B (3)
constexpr int kIntegralIndex = 18;          // pseudo integrals, pitch and yaw (2)
constexpr int kAttitudeIntegralIndex = 20;  // integral of the attitude error (3)
constexpr int kStateSize = 23;

// The attitude error the law acts on is limited to this angle (direction kept): a large command
// change (a guidance hand-over) is then flown at about K_a e_max / K_r (a few deg/s) instead of
// saturating the TVC into a limit cycle, and the attitude-error integral holds meanwhile.
constexpr double kMaxAttitudeError = 5.0 * std::numbers::pi / 180.0;  // [rad]

gnc::AutopilotPhase PhaseOf(const AscentModes& modes) {
  using gnc::AutopilotPhase;
  if (modes.srm_burning()) {
    return modes.stage_burning(0) ? AutopilotPhase::kSrmAndStage1 : AutopilotPhase::kSrm;
  }
  if (modes.stage_burning(0)) return AutopilotPhase::kStage1;
  if (modes.stage_burning(1)) return AutopilotPhase::kStage2;
  return AutopilotPhase::kCoast;
}

// Everything the equations of motion give at one (t, x).
struct Evaluation {
  Eigen::Matrix<double, kStateSize, 1> xdot;
  dynamics::AirData air;
  Eigen::Matrix3d R_IB;
  double thrust = 0.0;                                       // [N]
  double sensed_axial = 0.0;                                 // [m/s^2]
  double weight = 0.0;                                       // [N]
  Eigen::Vector3d control = Eigen::Vector3d::Zero();         // [rad] channels, before limits
  Eigen::Vector3d attitude_error = Eigen::Vector3d::Zero();  // [rad]
  double max_deflection = 0.0;
  bool limited = false;
};

template <int W>
class Flight6Dof final : public HybridSystem, public TangentSystem<W> {
 public:
  // The jets of the pass's width W.
  using TangentScalar = sim::TangentScalar<W>;
  using TangentVector = sim::TangentVector<W>;
  using TangentVector3 = sim::TangentVector3<W>;
  using TangentVector4 = sim::TangentVector4<W>;
  using TangentMatrix3 = sim::TangentMatrix3<W>;
  using TangentAirData = sim::TangentAirData<W>;
  using TangentEvaluation = sim::TangentEvaluation<W>;
  using TangentSample = sim::TangentSample<W>;
  using TangentEngineSet = sim::TangentEngineSet<W>;
  using TangentMassProperties = sim::TangentMassProperties<W>;
  using TangentAeroLoads = sim::TangentAeroLoads<W>;
  using TangentThrustLoads = sim::TangentThrustLoads<W>;

  Flight6Dof(const mission::Mission& mission, const env::WindProfile* wind,
             const FlightOptions& options, const gnc::AutopilotSchedule& autopilot)
      : modes_(
            mission, options.guidance, options.steering.value_or(mission.stage0_steering()),
            options.stage1_aim.value_or(mission.stage1_burnout_aim()),
            options.stage2_cutoff_true_anomaly.value_or(mission.park_orbit().cutoff_true_anomaly)),
        vehicle_(mission.vehicle()),
        wind_(wind),
        quaternion_gain_(EffectiveQuaternionGain(options)),
        epoch_angle_(mission.epoch_earth_rotation_angle()),
        autopilot_(autopilot),
        autopilot_breaks_(autopilot.BreakTimes()),
        load_relief_start_(mission.event(EventId::kLoadReliefStart).time),
        load_relief_end_(mission.event(EventId::kLoadReliefEnd).time) {}

  int size() const override { return kStateSize; }

  // The first stage of a step reuses the evaluation made at the previous step's end (by the
  // conditions and the observer, in the same mode; invalidated at every mode change).
  void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override {
    if (t == cache_t_ && x == cache_x_) {
      xdot = cache_.xdot;
      return;
    }
    xdot = Evaluate(t, x).xdot;
  }

  bool HasCondition(std::string_view name) const override {
    return modes_.IsStateCondition(name) || name == "liftoff" || name == "max_q" ||
           name == "axial_acceleration" || name == "heating" || name == "ground";
  }

  double Condition(std::string_view name, double t, const Eigen::VectorXd& x) const override {
    if (modes_.IsStateCondition(name)) return modes_.StateCondition(name, t, x);
    const Evaluation& e = CachedEvaluate(t, x);
    if (name == "liftoff") return e.thrust - e.weight;
    if (name == "axial_acceleration") return e.sensed_axial - staging_threshold_;
    if (name == "heating") return HeatingRate(e.air) - heating_threshold_;
    if (name == "ground") return e.air.position.height + 10.0;
    return MaxQCondition(x, e.xdot.segment<3>(3), e.air);
  }

  void OnEvent(std::string_view name, double t, Eigen::VectorXd& x) override {
    InvalidateCache();
    if (name == "max_q") max_q_at_event_ = CachedEvaluate(t, x).air.dynamic_pressure;
    const gnc::AutopilotPhase phase = PhaseOf(modes_);
    const Steering steering = modes_.steering();
    modes_.OnEvent(name, t, x);
    // A new plant or a new kind of command: the attitude-error integral starts again.
    if (PhaseOf(modes_) != phase || modes_.steering() != steering) {
      x.segment<3>(kAttitudeIntegralIndex).setZero();
      integral_reset_ = true;
    }
    InvalidateCache();
  }

  std::vector<double> BreakTimes(double t, double t_max) const override {
    std::vector<double> times;
    AppendBreakTimes(t, t_max, times);
    return times;
  }

  void AppendBreakTimes(double t, double t_max, std::vector<double>& times) const override {
    modes_.AppendBreakTimes(t, t_max, times);
    // The gains are piecewise linear: steps land on their break points (and on the load-relief
    // ramp's corners), so that no step straddles a kink.
    for (double b : autopilot_breaks_) {
      if (b > t && b <= t_max) times.push_back(b);
    }
    for (double b : {load_relief_start_, load_relief_start_ + kLoadReliefRampDuration,
                     load_relief_end_ - kLoadReliefRampDuration, load_relief_end_}) {
      if (b > t && b <= t_max) times.push_back(b);
    }
  }

  void OnBreakTime(double t, Eigen::VectorXd& x) override {
    InvalidateCache();
    modes_.OnBreakTime(t, x);
  }

  FlightSample Sample(double t, const Eigen::VectorXd& x) const {
    const Evaluation& e = CachedEvaluate(t, x);
    const dynamics::AirData air =
        SampleAirData(e.air, {x.head<3>(), x.segment<3>(3), e.R_IB, modes_.EarthAngle(t)}, wind_);
    FlightSample s;
    s.t = t;
    s.p_I = x.head<3>();
    s.v_I = x.segment<3>(3);
    s.mass = x[kMassIndex];
    s.altitude = air.position.height;
    s.mach = air.mach;
    s.dynamic_pressure = air.dynamic_pressure;
    s.alpha = air.alpha;
    s.beta = air.beta;
    s.thrust = e.thrust;
    s.sensed_axial_acceleration = e.sensed_axial;
    s.heating_rate = HeatingRate(air);
    s.q_IB = x.segment<4>(kAttitudeIndex);
    s.w_B = x.segment<3>(kRateIndex);
    s.attitude_error_B = e.attitude_error;
    s.control = e.control;
    s.max_deflection = e.max_deflection;
    s.deflection_limited = e.limited;
    s.pseudo_integral = x.segment<2>(kIntegralIndex);
    s.attitude_integral = x.segment<3>(kAttitudeIntegralIndex);
    return s;
  }

  Eigen::VectorXd InitialState(double t0) const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(kStateSize);
    modes_.SetInitialState(t0, x);
    // The body starts at the commanded pad attitude, turning with the Earth.
    x.segment<4>(kAttitudeIndex) = x.segment<4>(kCommandQuaternionIndex);
    const Eigen::Matrix3d R_IB = math::RotationMatrix(x.segment<4>(kAttitudeIndex));
    x.segment<3>(kRateIndex) = R_IB.transpose() * env::EarthAngularVelocity();
    return x;
  }

  // --- The variational pass (sim/tangent.h).

  void SetTangentSeeds(const TangentSeeds& seeds) {
    seed_activity_ = SeedActivity::Of(seeds, modes_.schedule());
    rate_jets_.emplace(modes_.schedule(), seeds.open_loop);
    modes_.template EnableTangent<W>(seeds.stage1_aim_radius, seeds.stage1_aim_radius_rate,
                                     seeds.stage2_cutoff_true_anomaly);
  }

  void TangentDerivatives(const TangentScalar& t, const TangentVector& x,
                          TangentVector& xdot) const override {
    xdot = TangentEvaluate(t, x).xdot;
  }

  TangentScalar TangentCondition(std::string_view name, const TangentScalar& t,
                                 const TangentVector& x) const override {
    if (modes_.IsStateCondition(name)) return modes_.TangentStateCondition(name, t, x);
    return TangentFlightCondition<W>(name, x, TangentEvaluate(t, x), staging_threshold_,
                                     heating_threshold_);
  }

  void TangentBreakTime(const TangentScalar& t, const TangentVector& x) override {
    modes_.TangentOnBreakTime(t, x);
  }

  std::string_view BreakTimeOrigin(double b) const override { return modes_.BreakTimeOrigin(b); }

  bool TangentSeedsAct(double /*t0*/, double t1) const override {
    return seed_activity_.Acts(t1, modes_.steering() != Steering::kOpenLoop);
  }

  void TangentJump(std::string_view name, const TangentScalar& t, TangentVector& x) override {
    modes_.TangentOnEvent(name, t, x);
    if (integral_reset_) {
      for (int i = 0; i < 3; ++i) x[kAttitudeIntegralIndex + i] = TangentScalar(0.0);
      integral_reset_ = false;
    }
  }

  //! The sample quantities the constraints read, in jets.
  TangentSample TangentSampleAt(const TangentScalar& t, const TangentVector& x) const {
    const TangentAirData air = TangentAir(t, x);
    return {t, air.dynamic_pressure, air.alpha, air.beta};
  }

  void set_thresholds(double staging, double heating) {
    staging_threshold_ = staging;
    heating_threshold_ = heating;
  }
  const AscentModes& modes() const { return modes_; }
  double max_q_at_event() const { return max_q_at_event_; }
  bool in_load_relief(double t) const { return t >= load_relief_start_ && t <= load_relief_end_; }

 private:
  void InvalidateCache() const {
    cache_t_ = std::numeric_limits<double>::quiet_NaN();
    recent_controls_count_ = 0;
    recent_controls_next_ = 0;
  }

  // The variational pass evaluates the stage states of the double step it follows (the jets'
  // values equal the double's there), so the autopilot's converged deflections of the last
  // evaluations are kept for it, within one mode (InvalidateCache clears them); a state not
  // among them is evaluated afresh.
  struct RecentControl {
    double t = 0.0;
    Eigen::VectorXd x;
    Eigen::Vector3d control;
  };
  static constexpr int kRecentControls = 8;
  void RememberControl(double t, const Eigen::VectorXd& x, const Eigen::Vector3d& c) const {
    RecentControl& r = recent_controls_[static_cast<std::size_t>(recent_controls_next_)];
    r.t = t;
    r.x = x;
    r.control = c;
    recent_controls_next_ = (recent_controls_next_ + 1) % kRecentControls;
    recent_controls_count_ = std::min(recent_controls_count_ + 1, kRecentControls);
  }
  Eigen::Vector3d ConvergedControl(double t, const Eigen::VectorXd& x) const {
    for (int k = 0; k < recent_controls_count_; ++k) {
      const RecentControl& r = recent_controls_[static_cast<std::size_t>(k)];
      if (r.t == t && r.x == x) return r.control;
    }
    return Evaluate(t, x).control;
  }

  const Evaluation& CachedEvaluate(double t, const Eigen::VectorXd& x) const {
    if (!(t == cache_t_ && x == cache_x_)) {
      cache_ = Evaluate(t, x);
      cache_t_ = t;
      cache_x_ = x;
    }
    return cache_;
  }

  Evaluation Evaluate(double t, const Eigen::VectorXd& x) const {
    Evaluation e;
    e.xdot.setZero();
    const Eigen::Vector3d p = x.head<3>();
    const Eigen::Vector3d v = x.segment<3>(3);
    const double m = x[kMassIndex];
    const Eigen::Vector4d q = x.segment<4>(kAttitudeIndex);
    const Eigen::Vector3d w = x.segment<3>(kRateIndex);
    const Eigen::Vector2d xi = x.segment<2>(kIntegralIndex);
    const Eigen::Vector3d attitude_integral = x.segment<3>(kAttitudeIntegralIndex);
    const Eigen::Vector3d w_E = env::EarthAngularVelocity();
    e.R_IB = math::RotationMatrix(q.normalized());
    // The flight reads the geodetic height alone: no latitude and longitude.
    e.air =
        dynamics::ComputeAirData({p, v, e.R_IB, modes_.EarthAngle(t), false}, atmosphere_, wind_);
    const EngineSet engines =
        ActiveEngines(vehicle_, modes_.srm_burning(), t - modes_.srm_ignition(),
                      modes_.stage_burning(0), modes_.stage_burning(1), e.air.atmosphere.pressure);
    e.thrust = engines.thrust;
    const Eigen::Vector3d g = env::GravityAcceleration(p);
    e.weight = m * g.norm();
    e.xdot[kMassIndex] = -engines.flow;
    if (modes_.on_pad()) {
      // Held on the pad: moves and turns with the Earth (w_B stays R_BI w_E).
      e.sensed_axial = engines.thrust / m;
      e.xdot.segment<3>(0) = v;
      e.xdot.segment<3>(3) = w_E.cross(v);
      const Eigen::Vector3d w_E_B = e.R_IB.transpose() * w_E;
      e.xdot.segment<4>(kAttitudeIndex) = math::QuaternionRate(q, w_E_B, quaternion_gain_);
      e.xdot.segment<4>(kCommandQuaternionIndex) =
          math::QuaternionRate(x.segment<4>(kCommandQuaternionIndex), w_E_B, quaternion_gain_);
      return e;
    }

    const Configuration config = modes_.configuration();
    const auto& model = vehicle_.model(config);
    const auto mp = model.mass_properties.Evaluate(m);
    const Eigen::Matrix3d inertia_rate = mp.d_inertia_d_mass * (-engines.flow);
    // Without air (q = 0: above the atmosphere's top) the loads are zero: no table is read.
    const auto coefficients =
        e.air.dynamic_pressure == 0.0
            ? vehicle::AeroCoefficients{}
            : model.aerodynamics.LoadValues(e.air.mach, e.air.alpha, e.air.beta);
    const auto aero = model.aerodynamics.Loads(coefficients, e.air.dynamic_pressure, mp.cg_B);

    // Autopilot inputs.
    const Eigen::Matrix3d R_cmd = modes_.CommandAttitude(t, x);
    const Eigen::Matrix3d Re = e.R_IB.transpose() * R_cmd;
    e.attitude_error =
        0.5 * Eigen::Vector3d(Re(2, 1) - Re(1, 2), Re(0, 2) - Re(2, 0), Re(1, 0) - Re(0, 1));
    if (modes_.steering() != Steering::kOpenLoop && engines.thrust > 0.0) {
      // Guidance commands a thrust direction. In trim the thrust line passes through the cg
      // (no moment), so it is that line, from the thrust-weighted mean thrust point to the cg,
      // not X_B, that must point along the command: the pitch and yaw errors are measured from
      // it (a lateral cg offset would otherwise leave the thrust off the command by its trim
      // deflection).
      Eigen::Vector3d mean_point = Eigen::Vector3d::Zero();
      for (int k = 0; k < engines.count; ++k) {
        const auto& eng = engines.engine[static_cast<std::size_t>(k)];
        mean_point += eng.thrust * eng.point_B;
      }
      mean_point /= engines.thrust;
      const Eigen::Vector3d trim_line = (mp.cg_B - mean_point).normalized();
      const Eigen::Vector3d off = trim_line.cross(Re.col(0));
      e.attitude_error.y() = off.y();
      e.attitude_error.z() = off.z();
    }
    const double error_angle = e.attitude_error.norm();
    const bool error_limited = error_angle > kMaxAttitudeError;
    const Eigen::Vector3d error =
        error_limited ? Eigen::Vector3d(e.attitude_error * (kMaxAttitudeError / error_angle))
                      : e.attitude_error;
    const Eigen::Vector3d rate_error = w - Re * modes_.CommandRate(t, R_cmd);
    const gnc::AutopilotGains gains = autopilot_.At(PhaseOf(modes_), t);
    const double relief =
        gnc::LoadReliefRamp(t, load_relief_start_, load_relief_end_, kLoadReliefRampDuration);
    const auto blended = gains.Blend(relief);
    Eigen::Vector3d Ka, Ke, Kr, Kw, Kn, Ki;
    for (int c = 0; c < 3; ++c) {
      const auto& ch = blended[static_cast<std::size_t>(c)];
      Ka[c] = ch.attitude;
      Ke[c] = ch.attitude_integral;
      Kr[c] = ch.rate;
      Kw[c] = ch.acceleration;
      Kn[c] = c == gnc::kRoll ? 0.0 : ch.lateral;
      Ki[c] = ch.integral;
    }
    const Eigen::Vector3d xi3(0.0, xi[0], xi[1]);
    // Moments other than the thrust's and the gyroscopic terms.
    const Eigen::Vector3d base_moment =
        aero.moment_cg_B - inertia_rate * w - w.cross(mp.inertia_B * w);
    const auto inertia_llt = mp.inertia_B.llt();
    // Lateral specific force per channel (pitch -a_z, yaw +a_y) from a body force.
    auto lateral = [m](const Eigen::Vector3d& f) {
      return Eigen::Vector3d(0.0, -f.z() / m, f.y() / m);
    };
    Eigen::Matrix3d lateral_of = Eigen::Matrix3d::Zero();
    lateral_of(1, 2) = -1.0 / m;
    lateral_of(2, 1) = 1.0 / m;
    // The algebraic loop: c depends on w'(c) and n(c). The residual r(c) = c - law(c) of the
    // unclamped model, with the loads of the engines at c.
    const auto residual_of = [&](const Eigen::Vector3d& c, const ThrustLoads& loads) {
      const Eigen::Vector3d wdot = inertia_llt.solve(base_moment + loads.moment_B);
      const Eigen::Vector3d n = lateral(aero.force_B + loads.force_B);
      const Eigen::Vector3d law = Ka.cwiseProduct(error) + Ke.cwiseProduct(attitude_integral) -
                                  Kr.cwiseProduct(rate_error) - Kw.cwiseProduct(wdot) -
                                  Kn.cwiseProduct(n + Ki.cwiseProduct(xi3));
      return Eigen::Vector3d(c - law);
    };
    const auto jacobian_of = [&](const ThrustLoads& loads) {
      return Eigen::Matrix3d(Eigen::Matrix3d::Identity() +
                             Kw.asDiagonal() * math::LltSolve3(inertia_llt, loads.d_moment_dc) +
                             Kn.asDiagonal() * lateral_of * loads.d_force_dc);
    };
    // The model is nearly linear in c: one Newton step from c = 0 mostly lands on the root to
    // rounding (measured over the bundled flights: the next step was below 1e-16 in nine
    // evaluations of ten, below 1e-7 in all). So the first step is checked by a chord step with
    // the same Jacobian from the loads at its end, which the clamped final loads serve when no
    // deflection is limited: below 1e-14 the step's end is the root (the chord step is the
    // remaining error to first order). Otherwise Newton goes on from there until its step is
    // below 1e-14 (quadratic: a step below 1e-9 was followed by one below 1e-16). Then the
    // limits apply.
    const ThrustLoads th0 = ThrustAt(engines, mp.cg_B, Eigen::Vector3d::Zero(), false);
    const Eigen::Matrix3d J0 = jacobian_of(th0);
    Eigen::Vector3d c = -math::PartialPivLuSolve3(J0, residual_of(Eigen::Vector3d::Zero(), th0));
    ThrustLoads th = ThrustAt(engines, mp.cg_B, c, true, false);  // clamped, no Jacobians
    const Eigen::Vector3d r1 =
        residual_of(c, th.limited ? ThrustAt(engines, mp.cg_B, c, false, false) : th);
    if (!(math::PartialPivLuSolve3(J0, r1).lpNorm<Eigen::Infinity>() < 1e-14)) {
      for (int it = 1; it < 6; ++it) {
        const ThrustLoads loads = ThrustAt(engines, mp.cg_B, c, false);
        const Eigen::Vector3d step =
            math::PartialPivLuSolve3(jacobian_of(loads), residual_of(c, loads));
        c -= step;
        if (step.lpNorm<Eigen::Infinity>() < 1e-14) break;
      }
      th = ThrustAt(engines, mp.cg_B, c, true, false);  // no Jacobians needed
    }
    e.control = c;
    if (rate_jets_) RememberControl(t, x, c);
    e.max_deflection = th.max_deflection;
    e.limited = th.limited;

    const Eigen::Vector3d force_B = aero.force_B + th.force_B;
    e.sensed_axial = force_B.x() / m;
    e.xdot.segment<3>(0) = v;
    e.xdot.segment<3>(3) = e.R_IB * force_B / m + g;
    e.xdot.segment<4>(kAttitudeIndex) = math::QuaternionRate(q, w, quaternion_gain_);
    e.xdot.segment<3>(kRateIndex) = inertia_llt.solve(base_moment + th.moment_B);
    if (modes_.steering() == Steering::kOpenLoop) {
      e.xdot.segment<4>(kCommandQuaternionIndex) = math::QuaternionRate(
          x.segment<4>(kCommandQuaternionIndex), modes_.OpenLoopRate(t), quaternion_gain_);
    }
    const Eigen::Vector3d n = lateral(force_B);
    const double r = relief;
    e.xdot[kIntegralIndex] = r * n[gnc::kPitch] - gnc::kPseudoIntegralLeak * xi[0];
    e.xdot[kIntegralIndex + 1] = r * n[gnc::kYaw] - gnc::kPseudoIntegralLeak * xi[1];
    for (int c = 0; c < 3; ++c) {
      if (Ke[c] != 0.0 && !error_limited) e.xdot[kAttitudeIntegralIndex + c] = error[c];
    }
    return e;
  }

  TangentVector3 OpenLoopRate(const TangentScalar& t) const {
    if (!rate_jets_) throw std::logic_error("Flight6Dof: the tangent seeds were not set");
    if (modes_.on_pad()) return TangentConstant<W>(Eigen::Vector3d::Zero());
    return rate_jets_->Rate(t, modes_.phase_time());
  }

  TangentAirData TangentAir(const TangentScalar& t, const TangentVector& x) const {
    const TangentVector3 p(x[0], x[1], x[2]);
    const TangentVector3 v(x[3], x[4], x[5]);
    const TangentVector4 q(x[kAttitudeIndex], x[kAttitudeIndex + 1], x[kAttitudeIndex + 2],
                           x[kAttitudeIndex + 3]);
    const TangentMatrix3 R_IB = TangentRotationMatrix<W>(q / sqrt(q.squaredNorm()));
    const TangentScalar theta = epoch_angle_ + env::wgs84::kRotationRate * t;
    return ComputeTangentAirData<W>(p, v, R_IB, theta, atmosphere_, wind_);
  }

  // Evaluate in jets. The autopilot's algebraic loop is differentiated through the converged
  // solution c0 of the double Evaluate: the residual r(c, x) = c - law(c, x) vanishes there, so
  // dc = -J^-1 dr|c0 with J = dr/dc, the loop's own Newton matrix.
  TangentEvaluation TangentEvaluate(const TangentScalar& t, const TangentVector& x) const {
    TangentEvaluation e;
    e.xdot.resize(kStateSize);
    for (int i = 0; i < kStateSize; ++i) e.xdot[i] = TangentScalar(0.0);
    const TangentVector3 p(x[0], x[1], x[2]);
    const TangentVector3 v(x[3], x[4], x[5]);
    const TangentScalar& m = x[kMassIndex];
    const TangentVector4 q(x[kAttitudeIndex], x[kAttitudeIndex + 1], x[kAttitudeIndex + 2],
                           x[kAttitudeIndex + 3]);
    const TangentVector3 w(x[kRateIndex], x[kRateIndex + 1], x[kRateIndex + 2]);
    const TangentVector4 q_cmd(x[kCommandQuaternionIndex], x[kCommandQuaternionIndex + 1],
                               x[kCommandQuaternionIndex + 2], x[kCommandQuaternionIndex + 3]);
    const TangentScalar xi0 = x[kIntegralIndex], xi1 = x[kIntegralIndex + 1];
    const TangentVector3 attitude_integral(x[kAttitudeIntegralIndex], x[kAttitudeIntegralIndex + 1],
                                           x[kAttitudeIntegralIndex + 2]);
    const TangentVector3 w_E = TangentConstant<W>(env::EarthAngularVelocity());
    const TangentMatrix3 R_IB = TangentRotationMatrix<W>(q / sqrt(q.squaredNorm()));
    const TangentScalar theta = epoch_angle_ + env::wgs84::kRotationRate * t;
    e.air = ComputeTangentAirData<W>(p, v, R_IB, theta, atmosphere_, wind_);
    const TangentEngineSet engines =
        TangentActiveEngines<W>(vehicle_, modes_.srm_burning(), t - modes_.srm_ignition(),
                                modes_.stage_burning(0), modes_.stage_burning(1), e.air.pressure);
    e.thrust = engines.total_thrust;
    const TangentVector3 g = TangentGravity<W>(p);
    e.weight = m * sqrt(g.squaredNorm());
    e.xdot[kMassIndex] = -engines.flow;
    const auto set3 = [&](int index, const TangentVector3& value) {
      for (int i = 0; i < 3; ++i) e.xdot[index + i] = value[i];
    };
    const auto set4 = [&](int index, const TangentVector4& value) {
      for (int i = 0; i < 4; ++i) e.xdot[index + i] = value[i];
    };
    set3(0, v);
    if (modes_.on_pad()) {
      e.sensed_axial = engines.total_thrust / m;
      set3(3, w_E.cross(v));
      const TangentVector3 w_E_B = R_IB.transpose() * w_E;
      set4(kAttitudeIndex, TangentQuaternionRate<W>(q, w_E_B, quaternion_gain_));
      set4(kCommandQuaternionIndex, TangentQuaternionRate<W>(q_cmd, w_E_B, quaternion_gain_));
      return e;
    }

    const auto& model = vehicle_.model(modes_.configuration());
    const TangentMassProperties mp = TangentMassPropertiesAt<W>(model.mass_properties, m);
    const TangentMatrix3 inertia_rate = mp.d_inertia_d_mass * (-engines.flow);
    const TangentAeroLoads aero = TangentAeroLoadsAt<W>(model.aerodynamics, e.air, mp.cg_B);

    // Autopilot inputs.
    const TangentMatrix3 R_cmd = modes_.TangentCommandAttitude(t, x);
    const TangentMatrix3 Re = R_IB.transpose() * R_cmd;
    TangentVector3 attitude_error(0.5 * (Re(2, 1) - Re(1, 2)), 0.5 * (Re(0, 2) - Re(2, 0)),
                                  0.5 * (Re(1, 0) - Re(0, 1)));
    if (modes_.steering() != Steering::kOpenLoop && engines.total_thrust.a > 0.0) {
      // The trim line (Evaluate): from the thrust-weighted mean thrust point to the cg.
      TangentVector3 mean_point = TangentConstant<W>(Eigen::Vector3d::Zero());
      for (int k = 0; k < engines.values.count; ++k) {
        mean_point +=
            engines.thrust[static_cast<std::size_t>(k)] *
            TangentConstant<W>(engines.values.engine[static_cast<std::size_t>(k)].point_B);
      }
      mean_point /= engines.total_thrust;
      TangentVector3 trim_line = mp.cg_B - mean_point;
      trim_line /= sqrt(trim_line.squaredNorm());
      const TangentVector3 off = trim_line.cross(TangentVector3(Re.col(0)));
      attitude_error.y() = off.y();
      attitude_error.z() = off.z();
    }
    const TangentScalar error_angle = sqrt(attitude_error.squaredNorm());
    const bool error_limited = error_angle.a > kMaxAttitudeError;
    const TangentVector3 error =
        error_limited ? TangentVector3(attitude_error * (kMaxAttitudeError / error_angle))
                      : attitude_error;
    const TangentVector3 rate_error = w - Re * (modes_.steering() == Steering::kOpenLoop
                                                    ? OpenLoopRate(t)
                                                    : modes_.TangentGuidedCommandRate(t, R_cmd));
    const gnc::AutopilotPhase phase = PhaseOf(modes_);
    const gnc::AutopilotGains gains = autopilot_.At(phase, t.a);
    const gnc::AutopilotGains slopes = autopilot_.Slope(phase, t.a);
    const TangentScalar relief(
        gnc::LoadReliefRamp(t.a, load_relief_start_, load_relief_end_, kLoadReliefRampDuration),
        gnc::LoadReliefRampSlope(t.a, load_relief_start_, load_relief_end_,
                                 kLoadReliefRampDuration) *
            t.v);
    TangentVector3 Ka, Ke, Kr, Kw, Kn, Ki;
    for (std::size_t c = 0; c < 3; ++c) {
      const auto jet = [&](double value, double slope) {
        return TangentScalar(value, slope * t.v);
      };
      const auto blend = [&](double(gnc::ChannelGains::*field)) {
        const TangentScalar a = jet(gains.channel[c].*field, slopes.channel[c].*field);
        const TangentScalar b = jet(gains.relief[c].*field, slopes.relief[c].*field);
        return a + relief * (b - a);
      };
      const int ci = static_cast<int>(c);
      Ka[ci] = blend(&gnc::ChannelGains::attitude);
      Ke[ci] = blend(&gnc::ChannelGains::attitude_integral);
      Kr[ci] = blend(&gnc::ChannelGains::rate);
      Kw[ci] = blend(&gnc::ChannelGains::acceleration);
      Kn[ci] = ci == gnc::kRoll ? TangentScalar(0.0) : blend(&gnc::ChannelGains::lateral);
      Ki[ci] = blend(&gnc::ChannelGains::integral);
    }
    const TangentVector3 xi3(TangentScalar(0.0), xi0, xi1);
    const TangentVector3 base_moment =
        aero.moment_cg_B - inertia_rate * w - w.cross(mp.inertia_B * w);
    const auto lateral = [&m](const TangentVector3& f) {
      return TangentVector3(TangentScalar(0.0), -f.z() / m, f.y() / m);
    };
    // The residual at the converged c0, with c held: its derivative along the seeds.
    Eigen::VectorXd x0(kStateSize);
    for (int i = 0; i < kStateSize; ++i) x0[i] = x[i].a;
    const Eigen::Vector3d control = ConvergedControl(t.a, x0);
    const TangentVector3 c0 = TangentConstant<W>(control);
    const TangentThrustLoads th0 = TangentThrustAt<W>(engines, mp.cg_B, c0, false);
    const TangentVector3 wdot0 = TangentSolveSpd<W>(mp.inertia_B, base_moment + th0.moment_B);
    const TangentVector3 n0 = lateral(aero.force_B + th0.force_B);
    const TangentVector3 law = Ka.cwiseProduct(error) + Ke.cwiseProduct(attitude_integral) -
                               Kr.cwiseProduct(rate_error) - Kw.cwiseProduct(wdot0) -
                               Kn.cwiseProduct(n0 + Ki.cwiseProduct(xi3));
    const TangentVector3 residual = c0 - law;
    // J = dr/dc at c0 in double, as the loop forms it.
    Eigen::Vector3d cg0, Kw0, Kn0;
    Eigen::Matrix3d I0;
    for (int i = 0; i < 3; ++i) {
      cg0[i] = mp.cg_B[i].a;
      Kw0[i] = Kw[i].a;
      Kn0[i] = Kn[i].a;
      for (int j = 0; j < 3; ++j) I0(i, j) = mp.inertia_B(i, j).a;
    }
    const ThrustLoads thd = ThrustAt(engines.values, cg0, control, false);
    Eigen::Matrix3d lateral_of = Eigen::Matrix3d::Zero();
    lateral_of(1, 2) = -1.0 / m.a;
    lateral_of(2, 1) = 1.0 / m.a;
    const Eigen::Matrix3d J = Eigen::Matrix3d::Identity() +
                              Kw0.asDiagonal() * math::LltSolve3(I0.llt(), thd.d_moment_dc) +
                              Kn0.asDiagonal() * lateral_of * thd.d_force_dc;
    Eigen::Matrix<double, 3, W> dr;
    for (int i = 0; i < 3; ++i) dr.row(i) = residual[i].v.transpose();
    const Eigen::Matrix<double, 3, W> dc = -math::PartialPivLuSolveFixed<3, W>(J, dr);
    TangentVector3 c;
    for (int i = 0; i < 3; ++i) c[i] = TangentScalar(control[i], dc.row(i).transpose());

    const TangentThrustLoads th = TangentThrustAt<W>(engines, mp.cg_B, c, true);
    const TangentVector3 force_B = aero.force_B + th.force_B;
    e.sensed_axial = force_B.x() / m;
    set3(3, R_IB * force_B / m + g);
    set4(kAttitudeIndex, TangentQuaternionRate<W>(q, w, quaternion_gain_));
    set3(kRateIndex, TangentSolveSpd<W>(mp.inertia_B, base_moment + th.moment_B));
    if (modes_.steering() == Steering::kOpenLoop) {
      set4(kCommandQuaternionIndex,
           TangentQuaternionRate<W>(q_cmd, OpenLoopRate(t), quaternion_gain_));
    }
    const TangentVector3 n = lateral(force_B);
    e.xdot[kIntegralIndex] = relief * n[gnc::kPitch] - gnc::kPseudoIntegralLeak * xi0;
    e.xdot[kIntegralIndex + 1] = relief * n[gnc::kYaw] - gnc::kPseudoIntegralLeak * xi1;
    for (int ci = 0; ci < 3; ++ci) {
      if (Ke[ci].a != 0.0 && !error_limited) e.xdot[kAttitudeIntegralIndex + ci] = error[ci];
    }
    return e;
  }

  AscentModes modes_;
  const vehicle::Vehicle& vehicle_;
  const env::WindProfile* wind_;
  double quaternion_gain_;
  double epoch_angle_;
  std::optional<OpenLoopRateJets<W>> rate_jets_;  // the tangent pass's rate schedule
  SeedActivity seed_activity_;                    // when the pass's seeds can enter the derivatives
  bool integral_reset_ = false;                   // the last OnEvent zeroed the attitude integral
  const gnc::AutopilotSchedule& autopilot_;
  std::vector<double> autopilot_breaks_;
  const env::AtmosphereFit& atmosphere_ = SharedAtmosphere();
  double load_relief_start_;
  double load_relief_end_;
  double staging_threshold_ = 0.0;
  double heating_threshold_ = 0.0;
  double max_q_at_event_ = 0.0;

  mutable Evaluation cache_;
  mutable double cache_t_ = std::numeric_limits<double>::quiet_NaN();
  mutable Eigen::VectorXd cache_x_;
  mutable std::array<RecentControl, kRecentControls> recent_controls_;
  mutable int recent_controls_next_ = 0;
  mutable int recent_controls_count_ = 0;
};

}  // namespace

namespace {

// Fly6Dof, and with seeds (not null) its variational pass in jets of width W: samples gets one
// jet sample per history sample while the pass follows the flight.
template <int W>
FlightResult Fly(const mission::Mission& mission, const environment::WindProfile* wind,
                 const FlightOptions& options, bool keep_history,
                 const gnc::AutopilotSchedule* autopilot, const TangentSeeds* seeds,
                 TangentFlightResult<W>* tangent) {
  std::string why;
  if (!options.integrator.Validate(&why)) throw std::invalid_argument(why);
  if (options.use_cvodes && !options.cvodes.Validate(&why)) throw std::invalid_argument(why);
  if (options.ideal_load_relief) {
    throw std::invalid_argument(
        "FlightOptions::ideal_load_relief: the 6-DOF flight's load relief is its autopilot's "
        "(ideal load relief is the classical 3-DOF form)");
  }
  gnc::AutopilotSchedule designed;
  if (autopilot == nullptr) {
    designed = DesignAutopilot(mission, options);
    autopilot = &designed;
  }
  if (autopilot->empty()) throw std::invalid_argument("Fly6Dof: the autopilot schedule is empty");
  Flight6Dof<W> flight(mission, wind, options, *autopilot);
  double staging = 0.0;
  double heating = 0.0;
  const auto specs = MissionEventSpecs(mission, &staging, &heating);
  flight.set_thresholds(staging, heating);
  std::optional<TangentTracker<W>> tracker;
  if (seeds != nullptr) {
    if (options.use_cvodes) {
      throw std::invalid_argument(
          "FlightOptions.use_cvodes: the variational pass follows the fixed-step integrators "
          "only");
    }
    seeds->Validate(flight.modes().schedule().segments().size(), kStateSize, W);
    flight.SetTangentSeeds(*seeds);
    const double t0 = mission.event(EventId::kGoInertial).time;
    tracker.emplace(options.integrator.tableau, flight, TangentScalar<W>(t0),
                    InitialJets<W>(flight.InitialState(t0), seeds->initial_state));
    tracker->StopAfter(seeds->stop_after);
  }

  FlightResult result;
  auto observe = [&](double t, const Eigen::VectorXd& x) {
    const FlightSample s = flight.Sample(t, x);
    if (flight.modes().in_stage0()) {
      result.max_dynamic_pressure = std::max(result.max_dynamic_pressure, s.dynamic_pressure);
    }
    if (flight.in_load_relief(t)) {
      result.max_q_alpha = std::max(result.max_q_alpha, std::abs(s.dynamic_pressure * s.alpha));
      result.max_q_beta = std::max(result.max_q_beta, std::abs(s.dynamic_pressure * s.beta));
    }
    if (t > 10.0 && s.dynamic_pressure > 0.0) {
      result.max_alpha = std::max(result.max_alpha, std::abs(s.alpha));
      result.max_beta = std::max(result.max_beta, std::abs(s.beta));
    }
    result.max_deflection = std::max(result.max_deflection, s.max_deflection);
    result.max_attitude_error = std::max(result.max_attitude_error, s.attitude_error_B.norm());
    result.max_quaternion_norm_error =
        std::max(result.max_quaternion_norm_error, std::abs(s.q_IB.norm() - 1.0));
    if (keep_history) result.history.push_back(s);
    if (tracker && tracker->active()) {
      tangent->samples.push_back(flight.TangentSampleAt(tracker->t(), tracker->x()));
    }
  };
  RunFlight(mission, options, flight, specs, observe, &result, tracker ? &*tracker : nullptr);
  if (tracker) {
    tangent->t_end = tracker->t();
    tangent->x_end = tracker->x();
    for (const auto& e : result.events) {
      if (const TangentScalar<W>* jet = tracker->EventTime(e.name)) {
        tangent->event_times.emplace_back(e.name, *jet);
      }
    }
  }
  return result;
}

}  // namespace

FlightResult Fly6Dof(const mission::Mission& mission, const environment::WindProfile* wind,
                     const FlightOptions& options, bool keep_history,
                     const gnc::AutopilotSchedule* autopilot) {
  return Fly<kTangentWidth>(mission, wind, options, keep_history, autopilot, nullptr, nullptr);
}

template <int W>
TangentFlightResult<W> Fly6DofTangent(const mission::Mission& mission,
                                      const environment::WindProfile* wind,
                                      const FlightOptions& options, const TangentSeeds& seeds,
                                      const gnc::AutopilotSchedule* autopilot) {
  TangentFlightResult<W> out;
  out.flight = Fly<W>(mission, wind, options, true, autopilot, &seeds, &out);
  return out;
}

// The code above for each width the pass is built for (sim/tangent.h).
#define TITAN_INSTANTIATE_FLY6DOF_TANGENT(W)                                          \
  template TangentFlightResult<W> Fly6DofTangent<W>(                                  \
      const mission::Mission&, const environment::WindProfile*, const FlightOptions&, \
      const TangentSeeds&, const gnc::AutopilotSchedule*);
TITAN_FOR_EACH_TANGENT_WIDTH(TITAN_INSTANTIATE_FLY6DOF_TANGENT)
#undef TITAN_INSTANTIATE_FLY6DOF_TANGENT

}  // namespace titan::sim
