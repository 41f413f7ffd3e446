#include "common/sim/flight3dof.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/dynamics/air_data.h"
#include "common/environment/earth_frames.h"
#include "common/environment/wgs84.h"
#include "common/math/quaternion.h"
#include "common/util/messages.h"

namespace titan::sim {

namespace {

namespace env = titan::environment;
using mission::EventId;
using mission::EventTrigger;
using vehicle::Configuration;

constexpr int kStateSize = 11;  // p(3) v(3) m(1) q_cmd(4)

enum class Steering { kOpenLoop, kStage1, kHold, kStage2 };

// Free-molecular heating rate 0.5 rho V^3 [W/m^2] (the fairing-separation criterion).
double HeatingRate(const dynamics::AirData& air) {
  return 0.5 * air.atmosphere.density * air.airspeed * air.airspeed * air.airspeed;
}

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

// The atmosphere fit depends on no input, and building it costs as much as a good part of a
// flight: it is built once, on first use (immutable afterwards; thread-safe initialisation).
const env::AtmosphereFit& SharedAtmosphere() {
  static const env::AtmosphereFit fit;
  return fit;
}

class Flight3Dof final : public HybridSystem {
 public:
  Flight3Dof(const mission::Mission& mission, const env::WindProfile* wind,
             const FlightOptions& options)
      : mission_(mission),
        vehicle_(mission.vehicle()),
        wind_(wind),
        options_(options),
        quaternion_gain_(EffectiveQuaternionGain(options)),
        guidance_(options.guidance),
        schedule_(mission.stage0_steering().Schedule()),
        schedule_breaks_(schedule_.BreakTimes()) {
    const auto& park = mission.park_orbit();
    const double a = env::wgs84::kSemiMajorAxis;
    stage2_aim_ =
        gnc::OrbitInjectionAim(a + park.perigee_altitude, a + park.apogee_altitude,
                               park.inclination, park.longitude_of_ascending_node,
                               park.cutoff_true_anomaly, env::wgs84::kGravitationalParameter);
    const auto& b = mission.stage1_burnout_aim();
    stage1_aim_.radius = b.radius;
    stage1_aim_.radius_rate = b.radius_rate;
    stage1_aim_.orbit_normal_I = stage2_aim_.orbit_normal_I;
  }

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
    return name == "liftoff" || name == "max_q" || name == "axial_acceleration" ||
           name == "heating" || name == "stage1_propellant" || name == "stage2_cutoff" ||
           name == "stage2_propellant";
  }

  double Condition(std::string_view name, double t, const Eigen::VectorXd& x) const override {
    if (name == "stage1_propellant") {
      return vehicle_.stage(0).depletable_propellant() -
             vehicle_.stage(0).total_flow() * (t - stage1_ignition_);
    }
    if (name == "stage2_propellant") return x[6] - Stage2DepletionMass();
    if (name == "stage2_cutoff") {
      return gnc::CutoffFunction(stage2_aim_, x.head<3>(), x.segment<3>(3));
    }
    const Evaluation& e = CachedEvaluate(t, x);
    if (name == "liftoff") return e.thrust - e.weight;
    if (name == "axial_acceleration") return e.sensed_axial - staging_threshold_;
    if (name == "heating") {
      return HeatingRate(e.air) - heating_threshold_;
    }
    // max_q: dq/dt = 0.5 rho' hdot V^2 + rho v_air . a_air, with the air-relative acceleration
    // from the equations of motion (Earth rotation and wind shear included to first order).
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
    InvalidateCache();  // the mode changes
    if (name == "liftoff") on_pad_ = false;
    if (name == "max_q") max_q_at_event_ = CachedEvaluate(t, x).air.dynamic_pressure;
    if (name == "srm_ignition") {
      srm_burning_ = true;
      srm_ignition_ = t;
    }
    if (name == "stage1_ignition") {
      stage1_burning_ = true;
      stage1_ignition_ = t;
    }
    if (name == "srm_separation") {
      srm_burning_ = false;
      x[6] -= vehicle_.srm_inert_pair_mass();
      configuration_ = Configuration::kStage1WithFairing;
    }
    if (name == "stage1_guidance_start") {
      // The attitude so far, continued until the first solve.
      hold_direction_ = (math::RotationMatrix(x.segment<4>(7)).col(0)).normalized();
      steering_ = Steering::kStage1;
      first_cycle_ = t;
      RunGuidance(t, x);
    }
    if (name == "fairing_separation") {
      x[6] -= vehicle_.fairing_mass();
      if (configuration_ == Configuration::kStage1WithFairing) {
        configuration_ = Configuration::kStage1;
      }
    }
    if (name == "stage1_shutdown") {
      hold_direction_ = Attitude(t, x).col(0);
      stage1_burning_ = false;
      steering_ = Steering::kHold;
      stage2_burning_ = true;  // the paper's "stage I shutdown, stage II ignition"
    }
    if (name == "stage12_separation") {
      x[6] -= vehicle_.stage1_jettison_mass();
      configuration_ = Configuration::kStage2;
    }
    if (name == "stage2_guidance_start") {
      steering_ = Steering::kStage2;
      held_ = gnc::SteeringParameters{};
      first_cycle_ = t;
      RunGuidance(t, x);
    }
    if (name == "stage2_depletion") {
      stage2_burning_ = false;
      if (failure_.kind == Failure::kNone) failure_ = {Failure::kDepleted, false, t, {}};
    }
    if (name == "stage2_shutdown") {
      hold_direction_ = Attitude(t, x).col(0);
      stage2_burning_ = false;
      steering_ = Steering::kHold;
      cutoff_mass_ = x[6];
    }
  }

  std::vector<double> BreakTimes(double t, double t_max) const override {
    std::vector<double> times;
    AppendBreakTimes(t, t_max, times);
    return times;
  }

  void AppendBreakTimes(double t, double t_max, std::vector<double>& times) const override {
    for (double b : schedule_breaks_) {
      if (b > t && b <= t_max) times.push_back(b);
    }
    if (srm_burning_) {
      // The paper: the SRM table is reduced to the spline's break points so that steps can be
      // long; steps land on them, so no step straddles a change of the cubic piece.
      for (double knot : vehicle_.srm().thrust_fit().knots()) {
        const double b = srm_ignition_ + knot;
        if (b > t && b <= t_max) times.push_back(b);
      }
    }
    if (steering_ == Steering::kStage1 || steering_ == Steering::kStage2) {
      const double next = guidance_.NextCycleTime(first_cycle_, t);
      if (next <= t_max) times.push_back(next);
    }
  }

  void OnBreakTime(double t, Eigen::VectorXd& x) override {
    InvalidateCache();
    phase_time_ = t;
    if (steering_ == Steering::kStage1 || steering_ == Steering::kStage2) RunGuidance(t, x);
  }

  double EarthAngle(double t) const {
    return env::EarthRotationAngle(mission_.epoch_earth_rotation_angle(), t);
  }

  FlightSample Sample(double t, const Eigen::VectorXd& x) const {
    const Evaluation& e = CachedEvaluate(t, x);
    FlightSample s;
    s.t = t;
    s.p_I = x.head<3>();
    s.v_I = x.segment<3>(3);
    s.mass = x[6];
    s.altitude = e.air.position.height;
    s.mach = e.air.mach;
    s.dynamic_pressure = e.air.dynamic_pressure;
    s.alpha = e.air.alpha;
    s.beta = e.air.beta;
    s.thrust = e.thrust;
    s.sensed_axial_acceleration = e.sensed_axial;
    s.heating_rate = HeatingRate(e.air);
    return s;
  }

  Eigen::VectorXd InitialState(double t0) const {
    const auto& site = mission_.launch_site();
    const double theta = EarthAngle(t0);
    const auto pad = env::GroundPointInertial(site.geodetic, theta);
    Eigen::VectorXd x(kStateSize);
    x.head<3>() = pad.position;
    x.segment<3>(3) = pad.velocity;
    x[6] = vehicle_.liftoff_mass();
    x.segment<4>(7) = gnc::PadAttitude(site.geodetic, site.pad_heading, theta);
    return x;
  }

  void set_thresholds(double staging, double heating) {
    staging_threshold_ = staging;
    heating_threshold_ = heating;
  }
  double cutoff_mass() const { return cutoff_mass_; }
  double max_q_at_event() const { return max_q_at_event_; }  //!< [Pa], 0 if none
  bool in_stage0() const { return configuration_ == Configuration::kStage0; }
  //! Why the flight failed ("" if it did not); the message is built only here.
  std::string guidance_failure() const {
    const std::string stage = failure_.stage1 ? "stage I" : "stage II";
    switch (failure_.kind) {
      case Failure::kNone:
        return "";
      case Failure::kDepleted:
        return "stage II propellant depleted at t = " + std::to_string(failure_.t) +
               " s before the guidance cutoff";
      case Failure::kNoPropellant:
        return stage + " has no propellant left for guidance at t = " + std::to_string(failure_.t) +
               " s";
      case Failure::kNoSolution:
        return stage + " guidance has no solution at t = " + std::to_string(failure_.t) + " s (" +
               std::string(gnc::ToString(failure_.status)) + ")";
    }
    return "";
  }

 private:
  // Stage II mass when its engines starve: dry mass, payload and the trapped residual (the
  // reserve can be burnt).
  double Stage2DepletionMass() const {
    return vehicle_.stage(1).dry_mass + vehicle_.payload().mass + vehicle_.stage(1).residual;
  }

  // Attitude R_IB at (t, x) for the current steering mode.
  Eigen::Matrix3d Attitude(double t, const Eigen::VectorXd& x) const {
    Eigen::Vector3d x_B = hold_direction_;
    switch (steering_) {
      case Steering::kOpenLoop:
        return math::RotationMatrix(x.segment<4>(7).normalized());
      case Steering::kHold:
        break;
      case Steering::kStage1:
      case Steering::kStage2:
        x_B = held_.valid ? gnc::ThrustDirection(held_, t) : hold_direction_;
        break;
    }
    const Eigen::Vector3d down = -x.head<3>().normalized();
    Eigen::Vector3d z_B = down - down.dot(x_B) * x_B;
    z_B.normalize();
    Eigen::Matrix3d R;
    R.col(0) = x_B;
    R.col(1) = z_B.cross(x_B);
    R.col(2) = z_B;
    return R;
  }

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

  Evaluation Evaluate(double t, const Eigen::VectorXd& x) const {
    Evaluation e;
    e.xdot.setZero();
    const Eigen::Vector3d p = x.head<3>();
    const Eigen::Vector3d v = x.segment<3>(3);
    const double m = x[6];
    const double theta = EarthAngle(t);
    e.R_IB = Attitude(t, x);
    e.air = dynamics::ComputeAirData({p, v, e.R_IB, theta}, atmosphere_, wind_);
    const double p_amb = e.air.atmosphere.pressure;
    if (srm_burning_) {
      for (int k = 0; k < vehicle_.srm().count(); ++k) {
        const auto f = vehicle_.srm().MotorThrust(k, t - srm_ignition_, p_amb);
        e.thrust += f.thrust;
        e.flow += f.flow;
      }
    }
    for (int s = 0; s < 2; ++s) {
      if (!(s == 0 ? stage1_burning_ : stage2_burning_)) continue;
      for (const auto& engine : vehicle_.stage(s).engines) {
        const auto f = engine.Thrust(p_amb);
        e.thrust += f.thrust;
        e.flow += f.flow;
      }
    }
    const auto c = vehicle_.model(configuration_)
                       .aerodynamics.EvaluateForces(e.air.mach, e.air.alpha, e.air.beta);
    const double qS =
        e.air.dynamic_pressure * vehicle_.model(configuration_).aerodynamics.reference().area;
    const Eigen::Vector3d aero_B(-qS * c.axial.value, qS * c.side.value, -qS * c.normal.value);
    const Eigen::Vector3d force_B = Eigen::Vector3d(e.thrust, 0.0, 0.0) + aero_B;
    e.sensed_axial = force_B.x() / m;
    const Eigen::Vector3d g = env::GravityAcceleration(p);
    e.weight = m * g.norm();
    const Eigen::Vector3d w_E = env::EarthAngularVelocity();
    e.xdot[6] = -e.flow;
    if (on_pad_) {
      // Held on the pad: moves with the Earth, attitude fixed to the ground.
      e.xdot.segment<3>(0) = v;
      e.xdot.segment<3>(3) = w_E.cross(v);
      e.xdot.segment<4>(7) =
          math::QuaternionRate(x.segment<4>(7), e.R_IB.transpose() * w_E, quaternion_gain_);
      return e;
    }
    e.xdot.segment<3>(0) = v;
    e.xdot.segment<3>(3) = e.R_IB * force_B / m + g;
    if (steering_ == Steering::kOpenLoop) {
      e.xdot.segment<4>(7) = math::QuaternionRate(
          x.segment<4>(7), schedule_.CommandedRate(t, phase_time_), quaternion_gain_);
    }
    return e;
  }

  void RunGuidance(double t, const Eigen::VectorXd& x) {
    const bool stage1 = steering_ == Steering::kStage1;
    const auto& stage = vehicle_.stage(stage1 ? 0 : 1);
    gnc::VehiclePerformance perf{stage.total_thrust_vac(), x[6], stage.total_flow()};
    // Stage II may burn into its reserve: the solve is bounded by depletion (residual left).
    const double burnout = stage1 ? stage1_ignition_ + stage.depletion_burn_time()
                                  : t + (x[6] - Stage2DepletionMass()) / stage.total_flow();
    if (!(burnout > t)) {
      if (failure_.kind == Failure::kNone) failure_ = {Failure::kNoPropellant, stage1, t, {}};
      return;
    }
    const auto r =
        guidance_.Cycle(stage1 ? stage1_aim_ : stage2_aim_, t, x.head<3>(), x.segment<3>(3), perf,
                        env::wgs84::kGravitationalParameter, held_, stage1, burnout);
    held_ = r.parameters;
    if (!held_.valid) {
      // No parameters to fly yet: the attitude holds; a later converged cycle clears this.
      failure_ = {Failure::kNoSolution, stage1, t, r.solve_status};
    } else if (r.action == gnc::CycleAction::kSolved) {
      failure_ = {};
    }
  }

  const mission::Mission& mission_;
  const vehicle::Vehicle& vehicle_;
  const env::WindProfile* wind_;
  FlightOptions options_;
  double quaternion_gain_;
  gnc::AscentGuidance guidance_;
  gnc::OpenLoopSchedule schedule_;
  std::vector<double> schedule_breaks_;  // the schedule's segment boundaries [s]
  const env::AtmosphereFit& atmosphere_ = SharedAtmosphere();
  gnc::StageAim stage1_aim_;
  gnc::StageAim stage2_aim_;
  double staging_threshold_ = 0.0;
  double heating_threshold_ = 0.0;

  // Discrete state (modes), changed only at events and break times.
  bool on_pad_ = true;
  bool srm_burning_ = false;
  bool stage1_burning_ = false;
  bool stage2_burning_ = false;
  double srm_ignition_ = 0.0;
  double stage1_ignition_ = 0.0;
  double phase_time_ = -std::numeric_limits<double>::infinity();
  double first_cycle_ = 0.0;
  Configuration configuration_ = Configuration::kStage0;
  Steering steering_ = Steering::kOpenLoop;
  gnc::SteeringParameters held_;
  Eigen::Vector3d hold_direction_ = Eigen::Vector3d::UnitX();
  double cutoff_mass_ = 0.0;
  double max_q_at_event_ = 0.0;
  // Why the flight failed, kept as data (a failing guidance cycle repeats every second; the
  // message is built once, by guidance_failure()).
  struct Failure {
    enum Kind { kNone, kDepleted, kNoPropellant, kNoSolution } kind = kNone;
    bool stage1 = false;
    double t = 0.0;  // [s]
    gnc::SolveStatus status = gnc::SolveStatus::kConverged;
  };
  Failure failure_;

  mutable Evaluation cache_;
  mutable double cache_t_ = std::numeric_limits<double>::quiet_NaN();
  mutable Eigen::VectorXd cache_x_;
};

// The mission's events as sequencer specs, plus "liftoff" (thrust exceeds weight).
std::vector<EventSpec> MakeSpecs(const mission::Mission& m, double* staging, double* heating) {
  std::vector<EventSpec> specs;
  for (const auto& e : m.events()) {
    const std::string name = mission::EventName(e.id);
    EventSpec s;
    switch (e.trigger) {
      case EventTrigger::kTime:
        s = EventSpec::AtTime(name, e.time);
        break;
      case EventTrigger::kAfter:
        s = EventSpec::After(name, mission::EventName(e.reference), e.delay);
        break;
      case EventTrigger::kMaxDynamicPressure:
        s = EventSpec::When(name, "max_q", EventDirection::kFalling, "liftoff");
        s.armed_time = 5.0;  // q rises from zero at liftoff: skip the first seconds
        break;
      case EventTrigger::kAxialAccelerationBelow:
        s = EventSpec::When(name, "axial_acceleration", EventDirection::kFalling);
        *staging = e.threshold;
        break;
      case EventTrigger::kHeatingRateBelow:
        s = EventSpec::When(name, "heating", EventDirection::kFalling);
        *heating = e.threshold;
        break;
      case EventTrigger::kPropellantDepletion:
        s = EventSpec::When(name, "stage1_propellant", EventDirection::kFalling);
        break;
      case EventTrigger::kGuidanceCutoff:
        s = EventSpec::When(name, "stage2_cutoff", EventDirection::kRising);
        break;
    }
    if (e.trigger != EventTrigger::kTime && e.trigger != EventTrigger::kAfter) {
      if (e.armed_after_event) s.armed_by = mission::EventName(*e.armed_after_event);
      s.armed_time = std::max(s.armed_time, e.armed_after_time);
    }
    specs.push_back(std::move(s));
  }
  // Guidance-driven conditions are armed by the events that start them.
  for (auto& s : specs) {
    if (s.name == "stage1_shutdown" && s.armed_by.empty()) s.armed_by = "stage1_ignition";
    if (s.name == "stage2_shutdown" && s.armed_by.empty()) s.armed_by = "stage2_guidance_start";
    if (s.name == "upper_stage_separation") s.terminal = true;
  }
  EventSpec liftoff =
      EventSpec::When("liftoff", "liftoff", EventDirection::kRising, "srm_ignition");
  specs.insert(specs.begin() + 2, std::move(liftoff));
  // A safeguard, not a mission event: stage II starving before its cutoff ends the flight.
  EventSpec depletion = EventSpec::When("stage2_depletion", "stage2_propellant",
                                        EventDirection::kFalling, "stage1_shutdown");
  depletion.terminal = true;
  specs.push_back(std::move(depletion));
  return specs;
}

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

FlightResult Fly3Dof(const mission::Mission& mission, const environment::WindProfile* wind,
                     const FlightOptions& options, bool keep_history) {
  std::string why;
  if (!options.integrator.Validate(&why)) throw std::invalid_argument(why);
  if (options.use_cvodes && !options.cvodes.Validate(&why)) throw std::invalid_argument(why);
  Flight3Dof flight(mission, wind, options);
  double staging = 0.0;
  double heating = 0.0;
  const auto specs = MakeSpecs(mission, &staging, &heating);
  flight.set_thresholds(staging, heating);
  const double t0 = mission.event(EventId::kGoInertial).time;
  const double load_relief_start = mission.event(EventId::kLoadReliefStart).time;
  const double load_relief_end = mission.event(EventId::kLoadReliefEnd).time;

  FlightResult result;
  auto observe = [&](double t, const Eigen::VectorXd& x) {
    // Outside stage 0 and the load-relief window a step end has nothing to record: no sample
    // (and no evaluation of the equations of motion for it).
    const bool relief = t >= load_relief_start && t <= load_relief_end;
    if (!keep_history && !relief && !flight.in_stage0()) return;
    const FlightSample s = flight.Sample(t, x);
    if (flight.in_stage0()) {
      result.max_dynamic_pressure = std::max(result.max_dynamic_pressure, s.dynamic_pressure);
    }
    if (t >= load_relief_start && t <= load_relief_end) {
      result.max_q_alpha = std::max(result.max_q_alpha, std::abs(s.dynamic_pressure * s.alpha));
      result.max_q_beta = std::max(result.max_q_beta, std::abs(s.dynamic_pressure * s.beta));
    }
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
  const std::string failure = flight.guidance_failure();
  result.completed = run.terminated && failure.empty();
  if (!run.terminated) {
    result.message =
        "the flight did not reach upper-stage separation by t = " + std::to_string(run.t) + " s";
  }
  if (!failure.empty()) result.message = failure;
  result.cutoff_mass = flight.cutoff_mass();
  result.margin = mission.propellant_margin().Margin(result.cutoff_mass);
  return result;
}

}  // namespace titan::sim
