#include "common/sim/flight3dof.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "common/dynamics/air_data.h"
#include "common/environment/earth_frames.h"
#include "common/environment/wgs84.h"
#include "common/math/quaternion.h"
#include "common/sim/ascent_modes.h"
#include "common/sim/flight_runner.h"
#include "common/sim/tangent_flight.h"
#include "common/sim/tangent_models.h"
#include "common/sim/tangent_tracker.h"
#include "common/util/messages.h"

namespace titan::sim {

namespace {

namespace env = titan::environment;
using mission::EventId;
using mission::EventTrigger;
using vehicle::Configuration;

constexpr int kStateSize = kCommonStateSize;  // p(3) v(3) m(1) q_cmd(4)

// Everything the equations of motion give at one (t, x), for derivatives and conditions.
struct Evaluation {
  Eigen::Matrix<double, kStateSize, 1> xdot;
  dynamics::AirData air;
  Eigen::Matrix3d R_IB;
  double thrust = 0.0;        // [N]
  double flow = 0.0;          // [kg/s]
  double sensed_axial = 0.0;  // [m/s^2]
  double weight = 0.0;        // [N] local gravity times mass
};

template <int W>
class Flight3Dof final : public HybridSystem, public TangentSystem<W> {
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
  using TangentForceCoefficients = sim::TangentForceCoefficients<W>;
  using TangentThrust = sim::TangentThrust<W>;

  Flight3Dof(const mission::Mission& mission, const env::WindProfile* wind,
             const FlightOptions& options)
      : modes_(
            mission, options.guidance, options.steering.value_or(mission.stage0_steering()),
            options.stage1_aim.value_or(mission.stage1_burnout_aim()),
            options.stage2_cutoff_true_anomaly.value_or(mission.park_orbit().cutoff_true_anomaly)),
        vehicle_(mission.vehicle()),
        wind_(wind),
        quaternion_gain_(EffectiveQuaternionGain(options)),
        ideal_load_relief_(options.ideal_load_relief),
        mission_epoch_angle_(mission.epoch_earth_rotation_angle()),
        load_relief_start_(mission.event(EventId::kLoadReliefStart).time),
        load_relief_end_(mission.event(EventId::kLoadReliefEnd).time) {}

  int size() const override { return kStateSize; }

  // The first stage of a step is taken at the previous step's end, where the conditions and the
  // observer have just evaluated the equations of motion in the same mode: it reuses that
  // evaluation (the cache is invalidated at every mode change).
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
    InvalidateCache();  // the mode changes
    if (name == "max_q") max_q_at_event_ = CachedEvaluate(t, x).air.dynamic_pressure;
    if (name == "load_relief_end" && ideal_load_relief_) {
      // The open-loop program goes on from the relieved attitude (no swing back to the command
      // the rates inside load relief would have made).
      x.segment<4>(kCommandQuaternionIndex) =
          math::QuaternionFromRotationMatrix(CachedEvaluate(t, x).R_IB);
    }
    modes_.OnEvent(name, t, x);
    InvalidateCache();
  }

  std::vector<double> BreakTimes(double t, double t_max) const override {
    std::vector<double> times;
    AppendBreakTimes(t, t_max, times);
    return times;
  }

  void AppendBreakTimes(double t, double t_max, std::vector<double>& times) const override {
    modes_.AppendBreakTimes(t, t_max, times);
    if (!ideal_load_relief_) return;
    // Steps land on the ramp's end, so that no step straddles its kink.
    const double b = load_relief_start_ + kLoadReliefRampDuration;
    if (b > t && b <= t_max) times.push_back(b);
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
    s.q_IB = math::QuaternionFromRotationMatrix(e.R_IB);
    s.thrust = e.thrust;
    s.sensed_axial_acceleration = e.sensed_axial;
    s.heating_rate = HeatingRate(air);
    return s;
  }

  Eigen::VectorXd InitialState(double t0) const {
    Eigen::VectorXd x(kStateSize);
    modes_.SetInitialState(t0, x);
    return x;
  }

  // --- The variational pass (sim/tangent.h).

  //! The jets of the schedule's rates and accelerations: constants, plus the seeds.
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

  void TangentJump(std::string_view name, const TangentScalar& t, TangentVector& x) override {
    modes_.TangentOnEvent(name, t, x);
  }

  void TangentBreakTime(const TangentScalar& t, const TangentVector& x) override {
    modes_.TangentOnBreakTime(t, x);
  }

  std::string_view BreakTimeOrigin(double b) const override { return modes_.BreakTimeOrigin(b); }

  bool TangentSeedsAct(double /*t0*/, double t1) const override {
    return seed_activity_.Acts(t1, modes_.steering() != Steering::kOpenLoop);
  }

  //! The sample quantities the constraints read, in jets.
  TangentSample TangentSampleAt(const TangentScalar& t, const TangentVector& x) const {
    const TangentMatrix3 R_IB = modes_.TangentCommandAttitude(t, x);
    const TangentAirData air = TangentAir(t, x, R_IB);
    return {t, air.dynamic_pressure, air.alpha, air.beta};
  }

  void set_thresholds(double staging, double heating) {
    staging_threshold_ = staging;
    heating_threshold_ = heating;
  }
  const AscentModes& modes() const { return modes_; }
  double max_q_at_event() const { return max_q_at_event_; }  //!< [Pa], 0 if none

 private:
  void InvalidateCache() const { cache_t_ = std::numeric_limits<double>::quiet_NaN(); }

  // The conditions are evaluated one after another at the same (t, x) after every step: they
  // share one evaluation of the equations of motion. The cache is per flight (this object is
  // the per-run workspace, never shared between threads).
  const Evaluation& CachedEvaluate(double t, const Eigen::VectorXd& x) const {
    if (!(t == cache_t_ && x == cache_x_)) {
      cache_ = Evaluate(t, x);
      cache_t_ = t;
      cache_x_ = x;
    }
    return cache_;
  }

  // Ideal load relief: x_B turned toward the air-relative velocity by r of the angle between
  // them, about their common normal; e.R_IB and e.air (made with the unrelieved attitude)
  // updated.
  void Relieve(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v, double r,
               Evaluation& e) const {
    if (!(e.air.airspeed > 0.0) || !(r > 0.0)) return;
    const Eigen::Vector3d u = e.air.v_air_B / e.air.airspeed;
    const Eigen::Vector3d n(0.0, -u.z(), u.y());  // x_B x u
    const double sin_angle = n.norm();
    if (!(sin_angle > 0.0)) return;
    const double angle = std::atan2(sin_angle, u.x());
    e.R_IB = e.R_IB * Eigen::AngleAxisd(r * angle, n / sin_angle).toRotationMatrix();
    e.air =
        dynamics::ComputeAirData({p, v, e.R_IB, modes_.EarthAngle(t), false}, atmosphere_, wind_);
  }

  Evaluation Evaluate(double t, const Eigen::VectorXd& x) const {
    Evaluation e;
    e.xdot.setZero();
    const Eigen::Vector3d p = x.head<3>();
    const Eigen::Vector3d v = x.segment<3>(3);
    const double m = x[kMassIndex];
    e.R_IB = modes_.CommandAttitude(t, x);
    // The flight reads the geodetic height alone: no latitude and longitude.
    e.air =
        dynamics::ComputeAirData({p, v, e.R_IB, modes_.EarthAngle(t), false}, atmosphere_, wind_);
    if (ideal_load_relief_ && t > load_relief_start_ && t <= load_relief_end_) {
      const double r = std::min(1.0, (t - load_relief_start_) / kLoadReliefRampDuration);
      Relieve(t, p, v, r, e);
    }
    const double p_amb = e.air.atmosphere.pressure;
    if (modes_.srm_burning()) {
      for (int k = 0; k < vehicle_.srm().count(); ++k) {
        const auto f = vehicle_.srm().MotorThrust(k, t - modes_.srm_ignition(), p_amb);
        e.thrust += f.thrust;
        e.flow += f.flow;
      }
    }
    for (int s = 0; s < 2; ++s) {
      if (!modes_.stage_burning(s)) continue;
      for (const auto& engine : vehicle_.stage(s).engines) {
        const auto f = engine.Thrust(p_amb);
        e.thrust += f.thrust;
        e.flow += f.flow;
      }
    }
    const auto& aero = vehicle_.model(modes_.configuration()).aerodynamics;
    // Without air (q = 0: above the atmosphere's top) the force is zero: no table is read.
    const auto c = e.air.dynamic_pressure == 0.0
                       ? vehicle::AeroCoefficients{}
                       : aero.ForceValues(e.air.mach, e.air.alpha, e.air.beta);
    const double qS = e.air.dynamic_pressure * aero.reference().area;
    const Eigen::Vector3d aero_B(-qS * c.axial.value, qS * c.side.value, -qS * c.normal.value);
    const Eigen::Vector3d force_B = Eigen::Vector3d(e.thrust, 0.0, 0.0) + aero_B;
    e.sensed_axial = force_B.x() / m;
    const Eigen::Vector3d g = env::GravityAcceleration(p);
    e.weight = m * g.norm();
    const Eigen::Vector3d w_E = env::EarthAngularVelocity();
    e.xdot[kMassIndex] = -e.flow;
    const auto q_cmd = x.segment<4>(kCommandQuaternionIndex);
    if (modes_.on_pad()) {
      // Held on the pad: moves with the Earth, attitude fixed to the ground.
      e.xdot.segment<3>(0) = v;
      e.xdot.segment<3>(3) = w_E.cross(v);
      e.xdot.segment<4>(kCommandQuaternionIndex) =
          math::QuaternionRate(q_cmd, e.R_IB.transpose() * w_E, quaternion_gain_);
      return e;
    }
    e.xdot.segment<3>(0) = v;
    e.xdot.segment<3>(3) = e.R_IB * force_B / m + g;
    if (modes_.steering() == Steering::kOpenLoop) {
      e.xdot.segment<4>(kCommandQuaternionIndex) =
          math::QuaternionRate(q_cmd, modes_.OpenLoopRate(t), quaternion_gain_);
    }
    return e;
  }

  // The air data in jets at (t, x) with the attitude R_IB.
  TangentAirData TangentAir(const TangentScalar& t, const TangentVector& x,
                            const TangentMatrix3& R_IB) const {
    const TangentVector3 p(x[0], x[1], x[2]);
    const TangentVector3 v(x[3], x[4], x[5]);
    const TangentScalar theta = mission_epoch_angle_ + environment::wgs84::kRotationRate * t;
    return ComputeTangentAirData<W>(p, v, R_IB, theta, atmosphere_, wind_);
  }

  TangentEvaluation TangentEvaluate(const TangentScalar& t, const TangentVector& x) const {
    if (ideal_load_relief_) {
      throw std::logic_error("the variational pass does not cover ideal load relief yet");
    }
    TangentEvaluation e;
    e.xdot.resize(kStateSize);
    for (int i = 0; i < kStateSize; ++i) e.xdot[i] = TangentScalar(0.0);
    const TangentVector3 p(x[0], x[1], x[2]);
    const TangentVector3 v(x[3], x[4], x[5]);
    const TangentScalar& m = x[kMassIndex];
    const TangentVector4 q_cmd(x[7], x[8], x[9], x[10]);
    const TangentMatrix3 R_IB = modes_.TangentCommandAttitude(t, x);
    e.air = TangentAir(t, x, R_IB);
    const TangentScalar& p_amb = e.air.pressure;
    TangentScalar flow(0.0);
    e.thrust = TangentScalar(0.0);
    if (modes_.srm_burning()) {
      const TangentScalar since = t - modes_.srm_ignition();
      for (int k = 0; k < vehicle_.srm().count(); ++k) {
        const auto f = LiftThrust<W>(vehicle_.srm().MotorThrust(k, since.a, p_amb.a), since, p_amb);
        e.thrust += f.thrust;
        flow += f.flow;
      }
    }
    for (int s = 0; s < 2; ++s) {
      if (!modes_.stage_burning(s)) continue;
      for (const auto& engine : vehicle_.stage(s).engines) {
        const auto f = LiftThrust<W>(engine.Thrust(p_amb.a), TangentScalar(0.0), p_amb);
        e.thrust += f.thrust;
        flow += f.flow;
      }
    }
    const auto& aero = vehicle_.model(modes_.configuration()).aerodynamics;
    // Above the atmosphere's top q is 0 with all its derivatives: no table is read.
    const auto c = e.air.above_top
                       ? TangentForceCoefficients{}
                       : TangentForceCoefficientsAt<W>(aero, e.air.mach, e.air.alpha, e.air.beta);
    const TangentScalar qS = e.air.dynamic_pressure * aero.reference().area;
    const TangentVector3 force_B(e.thrust - qS * c.axial, qS * c.side, -qS * c.normal);
    e.sensed_axial = force_B.x() / m;
    const TangentVector3 g = TangentGravity<W>(p);
    e.weight = m * sqrt(g.squaredNorm());
    const Eigen::Vector3d w_E = env::EarthAngularVelocity();
    const TangentVector3 w_E_jet = TangentConstant<W>(w_E);
    e.xdot[kMassIndex] = -flow;
    TangentVector3 v_dot;
    TangentVector4 q_dot;
    if (modes_.on_pad()) {
      v_dot = w_E_jet.cross(v);
      q_dot = TangentQuaternionRate<W>(q_cmd, R_IB.transpose() * w_E_jet, quaternion_gain_);
    } else {
      v_dot = R_IB * force_B / m + g;
      q_dot = modes_.steering() == Steering::kOpenLoop
                  ? TangentQuaternionRate<W>(q_cmd, OpenLoopRate(t), quaternion_gain_)
                  : TangentVector4::Constant(TangentScalar(0.0));
    }
    for (int i = 0; i < 3; ++i) {
      e.xdot[i] = v[i];
      e.xdot[3 + i] = v_dot[i];
    }
    for (int i = 0; i < 4; ++i) e.xdot[kCommandQuaternionIndex + i] = q_dot[i];
    return e;
  }

  // AscentModes::OpenLoopRate in jets (open-loop steering off the pad).
  TangentVector3 OpenLoopRate(const TangentScalar& t) const {
    if (!rate_jets_) throw std::logic_error("Flight3Dof: the tangent seeds were not set");
    return rate_jets_->Rate(t, modes_.phase_time());
  }

  AscentModes modes_;
  const vehicle::Vehicle& vehicle_;
  const env::WindProfile* wind_;
  double quaternion_gain_;
  bool ideal_load_relief_;
  double mission_epoch_angle_;
  std::optional<OpenLoopRateJets<W>> rate_jets_;  // the tangent pass's rate schedule
  SeedActivity seed_activity_;                    // when the pass's seeds can enter the derivatives
  double load_relief_start_;                      // [s]
  double load_relief_end_;                        // [s]
  const env::AtmosphereFit& atmosphere_ = SharedAtmosphere();
  double staging_threshold_ = 0.0;
  double heating_threshold_ = 0.0;
  double max_q_at_event_ = 0.0;

  mutable Evaluation cache_;
  mutable double cache_t_ = std::numeric_limits<double>::quiet_NaN();
  mutable Eigen::VectorXd cache_x_;
};

}  // namespace

double EffectiveQuaternionGain(const FlightOptions& options) {
  using util::Str;
  const double h = options.integrator.nominal_step;
  if (!options.quaternion_gain) return options.use_cvodes ? 1.0 : std::min(1.0, 0.5 / h);
  const double k = *options.quaternion_gain;
  if (!std::isfinite(k) || k < 0.0) {
    throw std::invalid_argument("FlightOptions.quaternion_gain must be finite and >= 0; got " +
                                Str(k) + " /s");
  }
  if (!options.use_cvodes && k * h > 1.0) {
    throw std::invalid_argument(
        "FlightOptions.quaternion_gain times integrator.nominal_step must be <= 1 (the norm "
        "error's pole -2k would leave the step's stability region); got " +
        Str(k) + " /s x " + Str(h) + " s");
  }
  return k;
}

namespace {

// Fly3Dof, and with seeds (not null) its variational pass in jets of width W (see Fly6Dof's
// twin).
template <int W>
FlightResult Fly(const mission::Mission& mission, const environment::WindProfile* wind,
                 const FlightOptions& options, bool keep_history, const TangentSeeds* seeds,
                 TangentFlightResult<W>* tangent) {
  std::string why;
  if (!options.integrator.Validate(&why)) throw std::invalid_argument(why);
  if (options.use_cvodes && !options.cvodes.Validate(&why)) throw std::invalid_argument(why);
  Flight3Dof<W> flight(mission, wind, options);
  double staging = 0.0;
  double heating = 0.0;
  const auto specs = MissionEventSpecs(mission, &staging, &heating);
  flight.set_thresholds(staging, heating);
  const double load_relief_start = mission.event(EventId::kLoadReliefStart).time;
  const double load_relief_end = mission.event(EventId::kLoadReliefEnd).time;
  std::optional<TangentTracker<W>> tracker;
  if (seeds != nullptr) {
    if (options.use_cvodes) {
      throw std::invalid_argument(
          "FlightOptions.use_cvodes: the variational pass follows the fixed-step integrators "
          "only");
    }
    if (options.ideal_load_relief) {
      throw std::invalid_argument(
          "FlightOptions.ideal_load_relief: the variational pass does not cover it yet");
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
    // Outside stage 0 and the load-relief window a step end has nothing to record: no sample
    // (and no evaluation of the equations of motion for it).
    const bool relief = t >= load_relief_start && t <= load_relief_end;
    const bool stage0 = flight.modes().in_stage0();
    if (!keep_history && !relief && !stage0) return;
    const FlightSample s = flight.Sample(t, x);
    if (stage0) {
      result.max_dynamic_pressure = std::max(result.max_dynamic_pressure, s.dynamic_pressure);
    }
    if (relief) {
      result.max_q_alpha = std::max(result.max_q_alpha, std::abs(s.dynamic_pressure * s.alpha));
      result.max_q_beta = std::max(result.max_q_beta, std::abs(s.dynamic_pressure * s.beta));
    }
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

FlightResult Fly3Dof(const mission::Mission& mission, const environment::WindProfile* wind,
                     const FlightOptions& options, bool keep_history) {
  return Fly<kTangentWidth>(mission, wind, options, keep_history, nullptr, nullptr);
}

}  // namespace titan::sim

namespace titan::sim {

template <int W>
TangentFlightResult<W> Fly3DofTangent(const mission::Mission& mission,
                                      const environment::WindProfile* wind,
                                      const FlightOptions& options, const TangentSeeds& seeds) {
  TangentFlightResult<W> out;
  out.flight = Fly<W>(mission, wind, options, true, &seeds, &out);
  return out;
}

// The code above for each width the pass is built for (sim/tangent.h).
#define TITAN_INSTANTIATE_FLY3DOF_TANGENT(W)                                         \
  template TangentFlightResult<W> Fly3DofTangent<W>(const mission::Mission&,         \
                                                    const environment::WindProfile*, \
                                                    const FlightOptions&, const TangentSeeds&);
TITAN_FOR_EACH_TANGENT_WIDTH(TITAN_INSTANTIATE_FLY3DOF_TANGENT)
#undef TITAN_INSTANTIATE_FLY3DOF_TANGENT

}  // namespace titan::sim
