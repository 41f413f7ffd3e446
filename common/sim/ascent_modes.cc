#include "common/sim/ascent_modes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/environment/earth_frames.h"
#include "common/environment/wgs84.h"
#include "common/math/quaternion.h"

namespace titan::sim {

namespace env = titan::environment;
using mission::EventId;
using mission::EventTrigger;
using vehicle::Configuration;

const env::AtmosphereFit& SharedAtmosphere() {
  static const env::AtmosphereFit fit(env::StandardAtmosphere1976(), kFlightAtmosphereTop);
  return fit;
}

dynamics::AirData SampleAirData(const dynamics::AirData& air, dynamics::AirDataInputs in,
                                const env::WindProfile* wind) {
  if (!air.above_top) return air;
  in.geodetic_angles = false;  // as the flights' own: the height alone
  in.skip_above_top = false;
  return dynamics::ComputeAirData(in, SharedAtmosphere(), wind);
}

double HeatingRate(const dynamics::AirData& air) {
  return 0.5 * air.atmosphere.density * air.airspeed * air.airspeed * air.airspeed;
}

double MaxQCondition(const Eigen::VectorXd& x, const Eigen::Vector3d& a_I,
                     const dynamics::AirData& air) {
  const Eigen::Vector3d w_E = env::EarthAngularVelocity();
  const Eigen::Vector3d p = x.segment<3>(kPositionIndex);
  const Eigen::Vector3d v = x.segment<3>(kVelocityIndex);
  const double hdot = p.normalized().dot(v - w_E.cross(p));
  Eigen::Vector3d a_air = a_I - w_E.cross(v);
  a_air -= air.R_IL * air.dwind_dh_L * hdot;
  const double V = air.airspeed;
  return 0.5 * air.atmosphere.ddensity_dh * hdot * V * V +
         air.atmosphere.density * air.v_air_I.dot(a_air);
}

std::vector<EventSpec> MissionEventSpecs(const mission::Mission& m, double* staging,
                                         double* heating) {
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
  // A safeguard: a flight that falls back below the ground ends there ("ground", the geodetic
  // height plus 10 m, falling through zero), rather than in the atmosphere's or a table's range
  // error further down.
  EventSpec impact =
      EventSpec::When("ground_impact", "ground", EventDirection::kFalling, "liftoff");
  impact.terminal = true;
  specs.push_back(std::move(impact));
  return specs;
}

AscentModes::AscentModes(const mission::Mission& mission,
                         const gnc::AscentGuidanceOptions& guidance,
                         const mission::Stage0Steering& steering,
                         const mission::BurnoutAim& stage1_aim, double stage2_cutoff_true_anomaly)
    : mission_(mission),
      vehicle_(mission.vehicle()),
      guidance_(guidance),
      schedule_(steering.Schedule()),
      schedule_breaks_(schedule_.BreakTimes()),
      stage2_cutoff_true_anomaly_(stage2_cutoff_true_anomaly),
      phase_time_(-std::numeric_limits<double>::infinity()) {
  const auto& park = mission.park_orbit();
  const double a = env::wgs84::kSemiMajorAxis;
  stage2_aim_ =
      gnc::OrbitInjectionAim(a + park.perigee_altitude, a + park.apogee_altitude, park.inclination,
                             park.longitude_of_ascending_node, stage2_cutoff_true_anomaly,
                             env::wgs84::kGravitationalParameter);
  stage1_aim_.radius = stage1_aim.radius;
  stage1_aim_.radius_rate = stage1_aim.radius_rate;
  stage1_aim_.orbit_normal_I = stage2_aim_.orbit_normal_I;
}

bool AscentModes::IsStateCondition(std::string_view name) const {
  return name == "stage1_propellant" || name == "stage2_propellant" || name == "stage2_cutoff";
}

double AscentModes::StateCondition(std::string_view name, double t,
                                   const Eigen::VectorXd& x) const {
  if (name == "stage1_propellant") {
    return vehicle_.stage(0).depletable_propellant() -
           vehicle_.stage(0).total_flow() * (t - stage1_ignition_);
  }
  if (name == "stage2_propellant") return x[kMassIndex] - Stage2DepletionMass();
  return gnc::CutoffFunction(stage2_aim_, x.segment<3>(kPositionIndex),
                             x.segment<3>(kVelocityIndex));
}

void AscentModes::OnEvent(std::string_view name, double t, Eigen::VectorXd& x) {
  if (name == "liftoff") on_pad_ = false;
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
    x[kMassIndex] -= vehicle_.srm_inert_pair_mass();
    configuration_ = Configuration::kStage1WithFairing;
  }
  if (name == "stage1_guidance_start") {
    // The commanded attitude so far, continued until the first solve.
    hold_direction_ =
        math::RotationMatrix(x.segment<4>(kCommandQuaternionIndex)).col(0).normalized();
    steering_ = Steering::kStage1;
    first_cycle_ = t;
    RunGuidance(t, x);
  }
  if (name == "fairing_separation") {
    x[kMassIndex] -= vehicle_.fairing_mass();
    if (configuration_ == Configuration::kStage1WithFairing) {
      configuration_ = Configuration::kStage1;
    }
  }
  if (name == "stage1_shutdown") {
    hold_direction_ = CommandAttitude(t, x).col(0);
    stage1_burning_ = false;
    steering_ = Steering::kHold;
    stage2_burning_ = true;  // the paper's "stage I shutdown, stage II ignition"
  }
  if (name == "stage12_separation") {
    x[kMassIndex] -= vehicle_.stage1_jettison_mass();
    configuration_ = Configuration::kStage2;
  }
  if (name == "stage2_guidance_start") {
    steering_ = Steering::kStage2;
    held_ = gnc::SteeringParameters{};
    first_cycle_ = t;
    RunGuidance(t, x);
  }
  if (name == "ground_impact" && failure_.kind == Failure::kNone) {
    failure_ = {Failure::kGroundImpact, false, t, {}};
  }
  if (name == "stage2_depletion") {
    stage2_burning_ = false;
    double thrust = 0.0, flow = 0.0;
    for (const auto& engine : vehicle_.stage(1).engines) {
      const auto f = engine.Thrust(0.0);
      thrust += f.thrust;
      flow += f.flow;
    }
    const double dv = stage2_aim_.speed - x.segment<3>(kVelocityIndex).norm();
    if (dv > 0.0 && flow > 0.0) shortfall_mass_ = x[kMassIndex] * std::expm1(dv * flow / thrust);
    if (failure_.kind == Failure::kNone) failure_ = {Failure::kDepleted, false, t, {}};
  }
  if (name == "stage2_shutdown") {
    hold_direction_ = CommandAttitude(t, x).col(0);
    stage2_burning_ = false;
    steering_ = Steering::kHold;
    cutoff_mass_ = x[kMassIndex];
  }
}

std::vector<double> AscentModes::BreakTimes(double t, double t_max) const {
  std::vector<double> times;
  AppendBreakTimes(t, t_max, times);
  return times;
}

void AscentModes::AppendBreakTimes(double t, double t_max, std::vector<double>& times) const {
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

void AscentModes::OnBreakTime(double t, const Eigen::VectorXd& x) {
  phase_time_ = t;
  if (steering_ == Steering::kStage1 || steering_ == Steering::kStage2) RunGuidance(t, x);
}

Eigen::Matrix3d AscentModes::CommandAttitude(double t, const Eigen::VectorXd& x) const {
  Eigen::Vector3d x_B = hold_direction_;
  switch (steering_) {
    case Steering::kOpenLoop:
      return math::RotationMatrix(x.segment<4>(kCommandQuaternionIndex).normalized());
    case Steering::kHold:
      break;
    case Steering::kStage1:
    case Steering::kStage2:
      x_B = held_.valid ? gnc::ThrustDirection(held_, t) : hold_direction_;
      break;
  }
  const Eigen::Vector3d down = -x.segment<3>(kPositionIndex).normalized();
  Eigen::Vector3d z_B = down - down.dot(x_B) * x_B;
  z_B.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x_B;
  R.col(1) = z_B.cross(x_B);
  R.col(2) = z_B;
  return R;
}

Eigen::Vector3d AscentModes::OpenLoopRate(double t) const {
  if (steering_ != Steering::kOpenLoop || on_pad_) return Eigen::Vector3d::Zero();
  return schedule_.CommandedRate(t, phase_time_);
}

Eigen::Vector3d AscentModes::CommandRate(double t, const Eigen::Matrix3d& R_cmd) const {
  if (steering_ == Steering::kOpenLoop) return OpenLoopRate(t);
  if (steering_ == Steering::kHold || !held_.valid) return Eigen::Vector3d::Zero();
  constexpr double kDt = 1e-3;  // [s]
  const Eigen::Vector3d u = gnc::ThrustDirection(held_, t);
  const Eigen::Vector3d u_dot =
      (gnc::ThrustDirection(held_, t + kDt) - gnc::ThrustDirection(held_, t - kDt)) / (2.0 * kDt);
  return R_cmd.transpose() * u.cross(u_dot);
}

void AscentModes::SetInitialState(double t0, Eigen::VectorXd& x) const {
  const auto& site = mission_.launch_site();
  const double theta = EarthAngle(t0);
  const auto pad = env::GroundPointInertial(site.geodetic, theta);
  x.segment<3>(kPositionIndex) = pad.position;
  x.segment<3>(kVelocityIndex) = pad.velocity;
  x[kMassIndex] = vehicle_.liftoff_mass();
  x.segment<4>(kCommandQuaternionIndex) = gnc::PadAttitude(site.geodetic, site.pad_heading, theta);
}

double AscentModes::EarthAngle(double t) const {
  return env::EarthRotationAngle(mission_.epoch_earth_rotation_angle(), t);
}

double AscentModes::Stage2DepletionMass() const {
  return vehicle_.stage(1).dry_mass + vehicle_.payload().mass + vehicle_.stage(1).residual;
}

std::string AscentModes::guidance_failure() const {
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
    case Failure::kGroundImpact:
      return "the vehicle fell back to the ground at t = " + std::to_string(failure_.t) + " s";
  }
  return "";
}

void AscentModes::RunGuidance(double t, const Eigen::VectorXd& x) {
  const bool stage1 = steering_ == Steering::kStage1;
  const auto& stage = vehicle_.stage(stage1 ? 0 : 1);
  gnc::VehiclePerformance perf{stage.total_thrust_vac(), x[kMassIndex], stage.total_flow()};
  // Stage II may burn into its reserve: the solve is bounded by depletion (residual left).
  const double burnout = stage1 ? stage1_ignition_ + stage.depletion_burn_time()
                                : t + (x[kMassIndex] - Stage2DepletionMass()) / stage.total_flow();
  if (!(burnout > t)) {
    if (failure_.kind == Failure::kNone) failure_ = {Failure::kNoPropellant, stage1, t, {}};
    return;
  }
  const auto r =
      guidance_.Cycle(stage1 ? stage1_aim_ : stage2_aim_, t, x.segment<3>(kPositionIndex),
                      x.segment<3>(kVelocityIndex), perf, env::wgs84::kGravitationalParameter,
                      held_, stage1, burnout, tangent_.any() ? &last_solve_ : nullptr);
  held_ = r.parameters;
  if (!held_.valid) {
    // No parameters to fly yet: the attitude holds; a later converged cycle clears this.
    failure_ = {Failure::kNoSolution, stage1, t, r.solve_status};
  } else if (r.action == gnc::CycleAction::kSolved && failure_.kind == Failure::kNoSolution) {
    failure_ = {};
  }
}

}  // namespace titan::sim
