#include "common/sim/flight6dof.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/dynamics/air_data.h"
#include "common/dynamics/rigid_body.h"
#include "common/dynamics/thrust_vector.h"
#include "common/environment/earth_frames.h"
#include "common/environment/gravity.h"
#include "common/math/quaternion.h"
#include "common/sim/ascent_modes.h"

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

// Pseudo-integral leak [1/s]: xi' = r n - leak xi, so xi follows the low-frequency part of the
// lateral specific force (time constant 5 s) and decays after load relief.
constexpr double kIntegralLeak = 0.2;
// Load relief ramps in over this long after its start and out before its end [s].
constexpr double kLoadReliefRamp = 5.0;
// The attitude error the law acts on is limited to this angle (direction kept): a large command
// change (a guidance hand-over) is then flown at about K_a e_max / K_r (a few deg/s) instead of
// saturating the TVC into a limit cycle, and the attitude-error integral holds meanwhile.
constexpr double kMaxAttitudeError = 5.0 * std::numbers::pi / 180.0;  // [rad]
// A roll command of 1 rad asks the roll-control jets for their full torque.
constexpr double kRollJetFullCommand = 1.0;  // [rad]

// Free-molecular heating rate 0.5 rho V^3 [W/m^2] (the fairing-separation criterion).
double HeatingRate(const dynamics::AirData& air) {
  return 0.5 * air.atmosphere.density * air.airspeed * air.airspeed * air.airspeed;
}

// One engine or motor burning now.
struct ActiveEngine {
  double thrust = 0.0;                                // [N]
  Eigen::Vector3d point_B = Eigen::Vector3d::Zero();  // [m] thrust point from O_R
  double max_deflection = 0.0;                        // [rad]
  // Roll mixing: a roll command c_x adds roll_mix * c_x to (pitch, yaw) deflections, so that the
  // engine's deflection gives a positive roll moment (zero for an engine on the centre line).
  Eigen::Vector2d roll_mix = Eigen::Vector2d::Zero();
};

struct EngineSet {
  std::array<ActiveEngine, 6> engine;
  int count = 0;
  double thrust = 0.0;           // [N] total
  double flow = 0.0;             // [kg/s] total
  double roll_jet_torque = 0.0;  // [N m] full torque of separate roll control (0: none)
};

// Roll mixing of an engine at lateral offset (y, z) from the centre line: the deflection moment
// about X_B is T (y tan(pitch) + z tan(yaw)), so the unit roll direction is (y, z) / |(y, z)|.
Eigen::Vector2d RollMix(const Eigen::Vector3d& point_B) {
  const Eigen::Vector2d yz(point_B.y(), point_B.z());
  const double r = yz.norm();
  return r > 0.1 ? Eigen::Vector2d(yz / r) : Eigen::Vector2d::Zero();
}

EngineSet Engines(const AscentModes& modes, double t, double p_ambient) {
  const auto& vehicle = modes.vehicle();
  EngineSet set;
  if (modes.srm_burning()) {
    const auto& srm = vehicle.srm();
    for (int k = 0; k < srm.count(); ++k) {
      const auto f = srm.MotorThrust(k, t - modes.srm_ignition(), p_ambient);
      ActiveEngine& e = set.engine[static_cast<std::size_t>(set.count++)];
      e.thrust = f.thrust;
      e.point_B = srm.motors()[static_cast<std::size_t>(k)].thrust_point_B;
      e.max_deflection = srm.tvc().max_deflection;
      e.roll_mix = RollMix(e.point_B);
      set.thrust += f.thrust;
      set.flow += f.flow;
    }
  }
  for (int s = 0; s < 2; ++s) {
    if (!modes.stage_burning(s)) continue;
    const auto& stage = vehicle.stage(s);
    for (const auto& engine : stage.engines) {
      if (set.count == static_cast<int>(set.engine.size())) break;
      const auto f = engine.Thrust(p_ambient);
      ActiveEngine& e = set.engine[static_cast<std::size_t>(set.count++)];
      e.thrust = f.thrust;
      e.point_B = engine.gimbal_point_B();
      e.max_deflection = engine.tvc().max_deflection;
      e.roll_mix = RollMix(e.point_B);
      set.thrust += f.thrust;
      set.flow += f.flow;
    }
    set.roll_jet_torque = std::max(set.roll_jet_torque, stage.roll_control_max_torque);
  }
  return set;
}

gnc::AutopilotPhase PhaseOf(const AscentModes& modes) {
  using gnc::AutopilotPhase;
  if (modes.srm_burning()) {
    return modes.stage_burning(0) ? AutopilotPhase::kSrmAndStage1 : AutopilotPhase::kSrm;
  }
  if (modes.stage_burning(0)) return AutopilotPhase::kStage1;
  if (modes.stage_burning(1)) return AutopilotPhase::kStage2;
  return AutopilotPhase::kCoast;
}

// Thrust force and moment about the cg for channel commands c (roll, pitch, yaw) [rad], with
// their Jacobians d/dc; `clamp` applies every engine's deflection limit (and the roll jet's).
struct ThrustLoads {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();
  Eigen::Matrix3d d_force_dc = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d d_moment_dc = Eigen::Matrix3d::Zero();
  double max_deflection = 0.0;  // [rad]
  bool limited = false;
};

ThrustLoads ThrustAt(const EngineSet& set, const Eigen::Vector3d& cg_B, const Eigen::Vector3d& c,
                     bool clamp) {
  ThrustLoads out;
  for (int k = 0; k < set.count; ++k) {
    const ActiveEngine& e = set.engine[static_cast<std::size_t>(k)];
    double pitch = c[gnc::kPitch] + e.roll_mix[0] * c[gnc::kRoll];
    double yaw = c[gnc::kYaw] + e.roll_mix[1] * c[gnc::kRoll];
    if (clamp) {
      const double lim = e.max_deflection;
      if (std::abs(pitch) > lim || std::abs(yaw) > lim) out.limited = true;
      pitch = std::clamp(pitch, -lim, lim);
      yaw = std::clamp(yaw, -lim, lim);
    }
    out.max_deflection = std::max({out.max_deflection, std::abs(pitch), std::abs(yaw)});
    const auto d = dynamics::ThrustDirection({pitch, yaw});
    const auto fm = dynamics::EngineForceMoment(e.thrust, d.direction_B, e.point_B, cg_B);
    out.force_B += fm.force_B;
    out.moment_B += fm.moment_B;
    Eigen::Matrix3d dF;
    dF.col(gnc::kRoll) = e.thrust * (e.roll_mix[0] * d.d_pitch + e.roll_mix[1] * d.d_yaw);
    dF.col(gnc::kPitch) = e.thrust * d.d_pitch;
    dF.col(gnc::kYaw) = e.thrust * d.d_yaw;
    out.d_force_dc += dF;
    out.d_moment_dc += dynamics::Skew(e.point_B - cg_B) * dF;
  }
  if (set.roll_jet_torque > 0.0) {
    double u = c[gnc::kRoll] / kRollJetFullCommand;
    if (clamp) {
      if (std::abs(u) > 1.0) out.limited = true;
      u = std::clamp(u, -1.0, 1.0);
    }
    out.moment_B.x() += set.roll_jet_torque * u;
    out.d_moment_dc(0, gnc::kRoll) += set.roll_jet_torque / kRollJetFullCommand;
  }
  return out;
}

// Everything the equations of motion give at one (t, x).
struct Evaluation {
  Eigen::Matrix<double, kStateSize, 1> xdot;
  dynamics::AirData air;
  Eigen::Matrix3d R_IB;
  double thrust = 0.0;                                       // [N]
  double sensed_axial = 0.0;                                 // [m/s^2]
  double weight = 0.0;                                       // [N]
  Eigen::Vector3d control = Eigen::Vector3d::Zero();         // [rad] after the limits
  Eigen::Vector3d attitude_error = Eigen::Vector3d::Zero();  // [rad]
  double max_deflection = 0.0;
  bool limited = false;
};

class Flight6Dof final : public HybridSystem {
 public:
  Flight6Dof(const mission::Mission& mission, const env::WindProfile* wind,
             const FlightOptions& options, const gnc::AutopilotSchedule& autopilot)
      : modes_(mission, options.guidance),
        vehicle_(mission.vehicle()),
        wind_(wind),
        quaternion_gain_(EffectiveQuaternionGain(options)),
        autopilot_(autopilot),
        autopilot_breaks_(autopilot.BreakTimes()),
        load_relief_start_(mission.event(EventId::kLoadReliefStart).time),
        load_relief_end_(mission.event(EventId::kLoadReliefEnd).time) {}

  int size() const override { return kStateSize; }

  void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override {
    xdot = Evaluate(t, x).xdot;
  }

  bool HasCondition(std::string_view name) const override {
    return modes_.IsStateCondition(name) || name == "liftoff" || name == "max_q" ||
           name == "axial_acceleration" || name == "heating";
  }

  double Condition(std::string_view name, double t, const Eigen::VectorXd& x) const override {
    if (modes_.IsStateCondition(name)) return modes_.StateCondition(name, t, x);
    const Evaluation& e = CachedEvaluate(t, x);
    if (name == "liftoff") return e.thrust - e.weight;
    if (name == "axial_acceleration") return e.sensed_axial - staging_threshold_;
    if (name == "heating") return HeatingRate(e.air) - heating_threshold_;
    // max_q: dq/dt = 0.5 rho' hdot V^2 + rho v_air . a_air (see flight3dof.cc).
    const Eigen::Vector3d w_E = env::EarthAngularVelocity();
    const Eigen::Vector3d up = x.head<3>().normalized();
    const double hdot = up.dot(x.segment<3>(3) - w_E.cross(x.head<3>()));
    Eigen::Vector3d a_air = e.xdot.segment<3>(3) - w_E.cross(x.segment<3>(3));
    a_air -= e.air.R_IL * e.air.dwind_dh_L * hdot;
    const double V = e.air.airspeed;
    return 0.5 * e.air.atmosphere.ddensity_dh * hdot * V * V +
           e.air.atmosphere.density * e.air.v_air_I.dot(a_air);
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
    }
    InvalidateCache();
  }

  std::vector<double> BreakTimes(double t, double t_max) const override {
    std::vector<double> times = modes_.BreakTimes(t, t_max);
    // The gains are piecewise linear: steps land on their break points (and on the load-relief
    // ramp's corners), so that no step straddles a kink.
    for (double b : autopilot_breaks_) {
      if (b > t && b <= t_max) times.push_back(b);
    }
    for (double b : {load_relief_start_, load_relief_start_ + kLoadReliefRamp,
                     load_relief_end_ - kLoadReliefRamp, load_relief_end_}) {
      if (b > t && b <= t_max) times.push_back(b);
    }
    return times;
  }

  void OnBreakTime(double t, Eigen::VectorXd& x) override {
    InvalidateCache();
    modes_.OnBreakTime(t, x);
  }

  FlightSample Sample(double t, const Eigen::VectorXd& x) const {
    const Evaluation& e = CachedEvaluate(t, x);
    FlightSample s;
    s.t = t;
    s.p_I = x.head<3>();
    s.v_I = x.segment<3>(3);
    s.mass = x[kMassIndex];
    s.altitude = e.air.position.height;
    s.mach = e.air.mach;
    s.dynamic_pressure = e.air.dynamic_pressure;
    s.alpha = e.air.alpha;
    s.beta = e.air.beta;
    s.thrust = e.thrust;
    s.sensed_axial_acceleration = e.sensed_axial;
    s.heating_rate = HeatingRate(e.air);
    s.q_IB = x.segment<4>(kAttitudeIndex);
    s.w_B = x.segment<3>(kRateIndex);
    s.attitude_error_B = e.attitude_error;
    s.control = e.control;
    s.max_deflection = e.max_deflection;
    s.deflection_limited = e.limited;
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

  void set_thresholds(double staging, double heating) {
    staging_threshold_ = staging;
    heating_threshold_ = heating;
  }
  const AscentModes& modes() const { return modes_; }
  double max_q_at_event() const { return max_q_at_event_; }
  bool in_load_relief(double t) const { return t >= load_relief_start_ && t <= load_relief_end_; }

 private:
  void InvalidateCache() const { cache_t_ = std::numeric_limits<double>::quiet_NaN(); }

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
    e.air = dynamics::ComputeAirData({p, v, e.R_IB, modes_.EarthAngle(t)}, atmosphere_, wind_);
    const EngineSet engines = Engines(modes_, t, e.air.atmosphere.pressure);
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
    const auto coefficients = model.aerodynamics.Evaluate(e.air.mach, e.air.alpha, e.air.beta);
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
    const Eigen::Vector3d rate_error = w - Re * modes_.CommandRate(t, x);
    const gnc::AutopilotGains gains = autopilot_.At(PhaseOf(modes_), t);
    const double relief =
        gnc::LoadReliefRamp(t, load_relief_start_, load_relief_end_, kLoadReliefRamp);
    Eigen::Vector3d Ka, Ke, Kr, Kw, Kn, Ki;
    for (int c = 0; c < 3; ++c) {
      const auto& ch = gains.channel[static_cast<std::size_t>(c)];
      Ka[c] = ch.attitude;
      Ke[c] = ch.attitude_integral;
      Kr[c] = ch.rate;
      Kw[c] = ch.acceleration;
      Kn[c] = c == gnc::kRoll ? 0.0 : relief * ch.lateral;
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
    // The algebraic loop: c depends on w'(c) and n(c). Newton on the unclamped model converges
    // in two or three iterations (the model is nearly linear in c); then the limits apply.
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int it = 0; it < 6; ++it) {
      const ThrustLoads th = ThrustAt(engines, mp.cg_B, c, false);
      const Eigen::Vector3d wdot = inertia_llt.solve(base_moment + th.moment_B);
      const Eigen::Vector3d n = lateral(aero.force_B + th.force_B);
      const Eigen::Vector3d law = Ka.cwiseProduct(error) + Ke.cwiseProduct(attitude_integral) -
                                  Kr.cwiseProduct(rate_error) - Kw.cwiseProduct(wdot) -
                                  Kn.cwiseProduct(n + Ki.cwiseProduct(xi3));
      const Eigen::Vector3d residual = c - law;
      const Eigen::Matrix3d J = Eigen::Matrix3d::Identity() +
                                Kw.asDiagonal() * inertia_llt.solve(th.d_moment_dc) +
                                Kn.asDiagonal() * lateral_of * th.d_force_dc;
      const Eigen::Vector3d step = J.partialPivLu().solve(residual);
      c -= step;
      if (step.lpNorm<Eigen::Infinity>() < 1e-14) break;
    }
    const ThrustLoads th = ThrustAt(engines, mp.cg_B, c, true);
    e.control = c;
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
    e.xdot[kIntegralIndex] = r * n[gnc::kPitch] - kIntegralLeak * xi[0];
    e.xdot[kIntegralIndex + 1] = r * n[gnc::kYaw] - kIntegralLeak * xi[1];
    for (int c = 0; c < 3; ++c) {
      if (Ke[c] != 0.0 && !error_limited) e.xdot[kAttitudeIntegralIndex + c] = error[c];
    }
    return e;
  }

  AscentModes modes_;
  const vehicle::Vehicle& vehicle_;
  const env::WindProfile* wind_;
  double quaternion_gain_;
  const gnc::AutopilotSchedule& autopilot_;
  std::vector<double> autopilot_breaks_;
  env::AtmosphereFit atmosphere_;
  double load_relief_start_;
  double load_relief_end_;
  double staging_threshold_ = 0.0;
  double heating_threshold_ = 0.0;
  double max_q_at_event_ = 0.0;

  mutable Evaluation cache_;
  mutable double cache_t_ = std::numeric_limits<double>::quiet_NaN();
  mutable Eigen::VectorXd cache_x_;
};

// ---- Autopilot design along the calm 3-DOF reference flight -------------------------------

// The closed-loop pole pattern of the design: a pair at natural frequency w_n with damping
// zeta per channel, |lambda| = w_n, so |lambda| h = w_n h <= 1 for h = 0.5 s when w_n <= 2.
constexpr double kPitchYawNaturalFrequency = 1.0;  // [rad/s]
constexpr double kRollNaturalFrequency = 1.0;      // [rad/s]
constexpr double kDamping = 0.7;
// Under closed-loop guidance a real pole at -p joins the pair (attitude-error integral).
constexpr double kIntegralPole = 0.3;  // [rad/s]

}  // namespace

ChannelPlants LinearisedPlant(const mission::Mission& mission, const FlightSample& sample,
                              Configuration configuration, bool srm_burning, double srm_ignition,
                              bool stage1_burning, bool stage2_burning) {
  const auto& vehicle = mission.vehicle();
  const auto& model = vehicle.model(configuration);
  const auto mp = model.mass_properties.Evaluate(sample.mass);
  const env::AtmosphereFit atmosphere;
  const double p_amb = atmosphere.Evaluate(std::max(sample.altitude, 0.0)).pressure;
  // Control moment per rad of deflection about each axis, summed over the engines.
  double pitch_moment = 0.0;  // [N m / rad]
  double yaw_moment = 0.0;
  double roll_moment = 0.0;
  double thrust = 0.0;
  auto add = [&](double f, const Eigen::Vector3d& point) {
    const Eigen::Vector3d r = point - mp.cg_B;
    pitch_moment += f * -r.x();
    yaw_moment += f * -r.x();
    roll_moment += f * RollMix(point).dot(Eigen::Vector2d(r.y(), r.z()));
    thrust += f;
  };
  if (srm_burning) {
    for (int k = 0; k < vehicle.srm().count(); ++k) {
      const double f = vehicle.srm().MotorThrust(k, sample.t - srm_ignition, p_amb).thrust;
      add(f, vehicle.srm().motors()[static_cast<std::size_t>(k)].thrust_point_B);
    }
  }
  double roll_jet = 0.0;
  for (int s = 0; s < 2; ++s) {
    if (!(s == 0 ? stage1_burning : stage2_burning)) continue;
    for (const auto& engine : vehicle.stage(s).engines) {
      add(engine.Thrust(p_amb).thrust, engine.gimbal_point_B());
    }
    roll_jet = std::max(roll_jet, vehicle.stage(s).roll_control_max_torque);
  }
  roll_moment += roll_jet / kRollJetFullCommand;
  const auto c = model.aerodynamics.Evaluate(sample.mach, 0.0, 0.0);
  const double qS = sample.dynamic_pressure * model.aerodynamics.reference().area;
  ChannelPlants plants;
  // Pitch: theta'' = mu_alpha alpha + mu_delta delta, the normal force qS C_N_alpha alpha acting
  // at the centre of pressure; yaw alike with the side force (C_Y_beta < 0 for beta = -alpha_y).
  const double pitch_arm = c.x_cp_normal.value - mp.cg_B.x();
  const double yaw_arm = c.x_cp_side.value - mp.cg_B.x();
  plants.channel[gnc::kPitch] = {qS * c.normal.d_alpha * pitch_arm / mp.inertia_B(1, 1),
                                 pitch_moment / mp.inertia_B(1, 1),
                                 qS * c.normal.d_alpha / sample.mass, -thrust / sample.mass};
  plants.channel[gnc::kYaw] = {-qS * c.side.d_beta * yaw_arm / mp.inertia_B(2, 2),
                               yaw_moment / mp.inertia_B(2, 2), -qS * c.side.d_beta / sample.mass,
                               -thrust / sample.mass};
  plants.channel[gnc::kRoll] = {0.0, roll_moment / mp.inertia_B(0, 0), 0.0, 0.0};
  return plants;
}

gnc::AutopilotSchedule DesignAutopilot(const mission::Mission& mission,
                                       const FlightOptions& options) {
  const environment::WindProfile* calm = nullptr;
  // The reference need not reach the orbit (controls far from nominal may not): its flight
  // conditions up to where it ends serve, as long as it staged into stage II.
  const FlightResult reference = Fly3Dof(mission, calm, options, true);
  auto event_time = [&](const char* name) {
    for (const auto& e : reference.events) {
      if (e.name == name) return e.t;
    }
    if (std::string_view(name) == "stage2_shutdown" && !reference.history.empty()) {
      return reference.history.back().t;
    }
    throw std::invalid_argument(
        std::string("DesignAutopilot: the calm 3-DOF reference flight has no event ") + name +
        (reference.completed ? "" : " (it failed: " + reference.message + ")"));
  };
  const double srm_ignition = event_time("srm_ignition");
  const double stage1_ignition = event_time("stage1_ignition");
  const double srm_separation = event_time("srm_separation");
  const double fairing_separation = event_time("fairing_separation");
  const double stage1_shutdown = event_time("stage1_shutdown");
  const double stage12_separation = event_time("stage12_separation");
  const double stage2_shutdown = event_time("stage2_shutdown");
  // Design points per phase, just inside each phase's span (every engine of the phase burning).
  auto grid = [](double a, double b, double step) {
    std::vector<double> t;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / step)));
    for (int k = 0; k <= n; ++k) t.push_back(a + (b - a) * k / n);
    return t;
  };
  constexpr double kInside = 0.05;  // [s]
  std::array<std::vector<double>, gnc::kAutopilotPhaseCount> points;
  using gnc::AutopilotPhase;
  // SRMs alone: every 5 s, every second through the tail-off (thrust falls from 105 s).
  const double tail_off = srm_ignition + 104.0;
  points[static_cast<int>(AutopilotPhase::kSrm)] = grid(srm_ignition + 1.0, tail_off, 5.0);
  for (double t : grid(tail_off + 1.0, stage1_ignition - kInside, 1.0)) {
    points[static_cast<int>(AutopilotPhase::kSrm)].push_back(t);
  }
  points[static_cast<int>(AutopilotPhase::kSrmAndStage1)] =
      grid(stage1_ignition + kInside, srm_separation - kInside, 1.0);
  points[static_cast<int>(AutopilotPhase::kStage1)] =
      grid(srm_separation + kInside, stage1_shutdown - kInside, 10.0);
  points[static_cast<int>(AutopilotPhase::kStage2)] =
      grid(stage12_separation + kInside, stage2_shutdown - kInside, 10.0);
  std::array<gnc::GainTable, gnc::kAutopilotPhaseCount> tables;
  for (int phase = 0; phase < gnc::kAutopilotPhaseCount; ++phase) {
    const auto& times = points[static_cast<std::size_t>(phase)];
    if (times.empty()) continue;
    std::vector<gnc::AutopilotGains> gains;
    for (double t : times) {
      const auto it = std::min_element(reference.history.begin(), reference.history.end(),
                                       [t](const FlightSample& a, const FlightSample& b) {
                                         return std::abs(a.t - t) < std::abs(b.t - t);
                                       });
      Configuration config = Configuration::kStage2;
      if (t < srm_separation) {
        config = Configuration::kStage0;
      } else if (t < fairing_separation) {
        config = Configuration::kStage1WithFairing;
      } else if (t < stage12_separation) {
        config = Configuration::kStage1;
      }
      const auto p = static_cast<AutopilotPhase>(phase);
      const bool srm = p == AutopilotPhase::kSrm || p == AutopilotPhase::kSrmAndStage1;
      const bool s1 = p == AutopilotPhase::kSrmAndStage1 || p == AutopilotPhase::kStage1;
      const bool s2 = p == AutopilotPhase::kStage2;
      FlightSample sample = *it;
      sample.t = t;
      const ChannelPlants plants =
          LinearisedPlant(mission, sample, config, srm, srm_ignition, s1, s2);
      gnc::AutopilotGains g;
      for (int c = 0; c < 3; ++c) {
        const auto& plant = plants.channel[static_cast<std::size_t>(c)];
        if (!(plant.mu_delta > 0.0)) continue;  // no authority: the channel stays open
        const double wn = c == gnc::kRoll ? kRollNaturalFrequency : kPitchYawNaturalFrequency;
        auto& ch = g.channel[static_cast<std::size_t>(c)];
        // theta'' = mu_alpha theta + mu_delta (K_a e + K_e z - K_r theta'), z' = e: with the
        // integral, s^3 + mu_delta K_r s^2 + (mu_delta K_a - mu_alpha) s + mu_delta K_e =
        // (s^2 + 2 zeta w_n s + w_n^2)(s + p); without it (p = 0) the pair alone.
        const bool integral = p == AutopilotPhase::kStage1 || p == AutopilotPhase::kStage2;
        const double pole = integral ? kIntegralPole : 0.0;
        ch.attitude = (wn * wn + 2.0 * kDamping * wn * pole + plant.mu_alpha) / plant.mu_delta;
        ch.rate = (2.0 * kDamping * wn + pole) / plant.mu_delta;
        ch.attitude_integral = wn * wn * pole / plant.mu_delta;
      }
      gains.push_back(g);
    }
    tables[static_cast<std::size_t>(phase)] = gnc::GainTable(times, std::move(gains));
  }
  return gnc::AutopilotSchedule(std::move(tables));
}

namespace {}  // namespace

FlightResult Fly6Dof(const mission::Mission& mission, const environment::WindProfile* wind,
                     const FlightOptions& options, bool keep_history,
                     const gnc::AutopilotSchedule* autopilot) {
  std::string why;
  if (!options.integrator.Validate(&why)) throw std::invalid_argument(why);
  if (options.use_cvodes && !options.cvodes.Validate(&why)) throw std::invalid_argument(why);
  gnc::AutopilotSchedule designed;
  if (autopilot == nullptr) {
    designed = DesignAutopilot(mission, options);
    autopilot = &designed;
  }
  if (autopilot->empty()) throw std::invalid_argument("Fly6Dof: the autopilot schedule is empty");
  Flight6Dof flight(mission, wind, options, *autopilot);
  double staging = 0.0;
  double heating = 0.0;
  const auto specs = MissionEventSpecs(mission, &staging, &heating);
  flight.set_thresholds(staging, heating);
  const double t0 = mission.event(EventId::kGoInertial).time;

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
  };
  SequenceResult run;
  try {
    run = options.use_cvodes ? RunSequence(options.cvodes, flight, t0, flight.InitialState(t0),
                                           specs, options.t_max, observe)
                             : RunSequence(options.integrator, flight, t0, flight.InitialState(t0),
                                           specs, options.t_max, observe);
  } catch (const std::runtime_error& e) {
    result.completed = false;
    result.message = e.what();
    return result;
  }
  for (const auto& e : run.events) result.events.push_back({e.name, e.t});
  result.max_dynamic_pressure = std::max(result.max_dynamic_pressure, flight.max_q_at_event());
  result.steps = run.steps;
  result.derivative_evaluations = run.derivative_evaluations;
  result.poi = flight.Sample(run.t, run.x);
  const auto& failure = flight.modes().guidance_failure();
  result.completed = run.terminated && failure.empty();
  if (!run.terminated) {
    result.message =
        "the flight did not reach upper-stage separation by t = " + std::to_string(run.t) + " s";
  }
  if (!failure.empty()) result.message = failure;
  result.cutoff_mass = flight.modes().cutoff_mass();
  result.margin = mission.propellant_margin().Margin(result.cutoff_mass);
  return result;
}

}  // namespace titan::sim
