#pragma once
// The discrete side of an ascent flight, shared by the 3-DOF and 6-DOF flights: which engines
// burn, the configuration, the steering mode with the held guidance parameters, and the commanded
// attitude. Modes change only at the mission's events and at break times (sim/event_sequencer.h).
//
// Every flight state starts with p_I (3) [m], v_I (3) [m/s], mass [kg] and q_cmd (4), the
// open-loop commanded attitude (integrated from the stage 0 rate schedule); the flights append
// their own states after these 11.

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/dynamics/air_data.h"
#include "common/environment/atmosphere_fit.h"
#include "common/gnc/ascent_guidance.h"
#include "common/gnc/open_loop_steering.h"
#include "common/mission/mission.h"
#include "common/sim/event_sequencer.h"
#include "common/sim/tangent.h"

namespace titan::sim {

//! Indices of the state entries every flight shares.
inline constexpr int kPositionIndex = 0;
inline constexpr int kVelocityIndex = 3;
inline constexpr int kMassIndex = 6;
inline constexpr int kCommandQuaternionIndex = 7;
inline constexpr int kCommonStateSize = 11;
//! Load relief ramps in over this long after its start and out before its end [s] (the
//! autopilot's relief gains in 6-DOF, the ideal relief of the classical 3-DOF form).
inline constexpr double kLoadReliefRampDuration = 5.0;

//! How the attitude command is formed.
enum class Steering { kOpenLoop, kStage1, kHold, kStage2 };

//! Where the flights' atmosphere ends (environment::AtmosphereTop): density and pressure fade
//! out from 120 km and are 0 from 140 km, where q on the bundled flights is below 0.04 Pa
//! (docs/models.md gives what this changes). Above it the equations of motion read no air data
//! and no aerodynamic table.
inline constexpr environment::AtmosphereTop kFlightAtmosphereTop{120.0e3, 140.0e3};

//! The atmosphere fit the flights use, ending at kFlightAtmosphereTop. It depends on no input
//! and costs a good part of a flight to build, so it is built once, on first use (immutable
//! afterwards; thread-safe start).
const environment::AtmosphereFit& SharedAtmosphere();

//! The air data a sample reports: `air` (from the equations of motion at the inputs `in`) itself,
//! or, where those skipped them above the atmosphere's top (AirData::above_top), the full
//! computation at the same inputs (with the shared atmosphere; q is 0 there either way).
dynamics::AirData SampleAirData(const dynamics::AirData& air, dynamics::AirDataInputs in,
                                const environment::WindProfile* wind);

//! Free-molecular heating rate 0.5 rho V^3 [W/m^2] (the fairing-separation criterion).
double HeatingRate(const dynamics::AirData& air);

//! The max-q condition dq/dt = 0.5 rho' hdot V^2 + rho v_air . a_air at state x (p_I, v_I first)
//! with the inertial acceleration a_I from the equations of motion (Earth rotation and wind
//! shear to first order): it falls through zero at the maximum.
double MaxQCondition(const Eigen::VectorXd& x, const Eigen::Vector3d& a_I,
                     const dynamics::AirData& air);

//! The mission's events as sequencer specs, plus "liftoff" (thrust exceeds weight, condition
//! "liftoff") and the terminal safeguards "stage2_depletion" and "ground_impact" (condition
//! "ground": geodetic height + 10 m). Conditions the flight must provide: liftoff, max_q,
//! axial_acceleration, heating, ground, stage1_propellant, stage2_cutoff, stage2_propellant. Sets
//! *staging_threshold [m/s^2] and *heating_threshold [W/m^2].
std::vector<EventSpec> MissionEventSpecs(const mission::Mission& mission, double* staging_threshold,
                                         double* heating_threshold);

class AscentModes {
 public:
  //! The mission flown with `steering` in stage 0 and `stage1_aim` for stage I.
  //! stage2_cutoff_true_anomaly [rad]: where on the park orbit the stage II guidance cuts off.
  AscentModes(const mission::Mission& mission, const gnc::AscentGuidanceOptions& guidance,
              const mission::Stage0Steering& steering, const mission::BurnoutAim& stage1_aim,
              double stage2_cutoff_true_anomaly);

  //! The conditions that depend on the state alone: stage1_propellant, stage2_propellant,
  //! stage2_cutoff. False for the others.
  bool IsStateCondition(std::string_view name) const;
  double StateCondition(std::string_view name, double t, const Eigen::VectorXd& x) const;

  //! Applies a mission event: mode changes and mass jumps (jettisons) on x.
  void OnEvent(std::string_view name, double t, Eigen::VectorXd& x);
  //! Break times in (t, t_max]: the rate schedule's segment ends, the SRM spline's knots while
  //! the SRMs burn, the next guidance cycle while guidance steers.
  std::vector<double> BreakTimes(double t, double t_max) const;
  //! The same, appended to `times` (no allocation once it has grown).
  void AppendBreakTimes(double t, double t_max, std::vector<double>& times) const;
  //! At a break time: the phase time advances and guidance cycles.
  void OnBreakTime(double t, const Eigen::VectorXd& x);

  //! The commanded attitude R_IB at (t, x): the open-loop q_cmd in stage 0, otherwise the
  //! guidance (or held) thrust direction as x_B with z_B towards the local down direction.
  Eigen::Matrix3d CommandAttitude(double t, const Eigen::VectorXd& x) const;
  //! The open-loop commanded body rate [rad/s] (zero unless steering is open loop): the rate
  //! q_cmd is integrated with.
  Eigen::Vector3d OpenLoopRate(double t) const;
  //! The angular velocity of CommandAttitude in its own axes [rad/s] (the autopilot's rate
  //! feed-forward): the open-loop rate in stage 0; under guidance the turn of the thrust
  //! direction u, u x du/dt (du/dt by a central difference over +-1e-3 s of the smooth law),
  //! without the slow roll of z_B with the local vertical; zero while the direction is held.
  //! R_cmd is CommandAttitude(t, x), which the caller has already formed.
  Eigen::Vector3d CommandRate(double t, const Eigen::Matrix3d& R_cmd) const;

  //! Initial common state at t0 on the pad (moving with the Earth), the rest of x untouched;
  //! x must have at least kCommonStateSize entries.
  void SetInitialState(double t0, Eigen::VectorXd& x) const;
  double EarthAngle(double t) const;  //!< [rad]
  //! Stage II mass when its engines starve: dry mass, payload and the trapped residual.
  double Stage2DepletionMass() const;

  bool on_pad() const { return on_pad_; }
  bool srm_burning() const { return srm_burning_; }
  bool stage_burning(int stage) const { return stage == 0 ? stage1_burning_ : stage2_burning_; }
  double srm_ignition() const { return srm_ignition_; }  //!< [s]
  double phase_time() const { return phase_time_; }      //!< [s] last break time or event
  vehicle::Configuration configuration() const { return configuration_; }
  Steering steering() const { return steering_; }
  bool in_stage0() const { return configuration_ == vehicle::Configuration::kStage0; }
  double cutoff_mass() const { return cutoff_mass_; }
  //! [kg] for a flight whose stage II starved before its cutoff: the propellant the missing
  //! speed would have needed, m (exp(dv / c) - 1) at depletion (dv = aim speed - speed, c the
  //! engines' vacuum exhaust speed; gravity and steering losses of that burn left out); 0
  //! otherwise. The margin of such a flight is minus the reserve minus this, so it goes on
  //! falling (and an optimiser sees which way is up) where the propellant has run out.
  double shortfall_mass() const { return shortfall_mass_; }
  //! Why the flight failed (guidance without solution, depletion, ground impact); empty if not.
  //! The message is built only here.
  std::string guidance_failure() const;
  const gnc::OpenLoopSchedule& schedule() const { return schedule_; }  //!< stage 0 rates

  // ---- The variational pass (sim/tangent.h; ascent_modes_tangent.cc) ------------------------
  // The jets of the discrete state the modes hold (the guidance's held parameters, the held
  // direction, stage I's ignition time), kept beside the doubles and updated
  // after them: every Tangent* call follows the double call of the same event or break time.

  //! Starts the jets; the stage I aim's radius and radius rate and the stage II cutoff's true
  //! anomaly (through the stage II aim's radius, radius rate and speed) take the seed
  //! directions given (-1: none).
  template <int W>
  void EnableTangent(int stage1_aim_radius_direction, int stage1_aim_radius_rate_direction,
                     int stage2_cutoff_true_anomaly_direction);
  //! After OnEvent(name, t, x): the jets of its effects (t, x the jets there).
  template <int W>
  void TangentOnEvent(std::string_view name, const TangentScalar<W>& t, const TangentVector<W>& x);
  //! After OnBreakTime(t, x): a guidance cycle's new parameters, in jets.
  template <int W>
  void TangentOnBreakTime(const TangentScalar<W>& t, const TangentVector<W>& x);
  //! CommandAttitude in jets.
  template <int W>
  TangentMatrix3<W> TangentCommandAttitude(const TangentScalar<W>& t,
                                           const TangentVector<W>& x) const;
  //! CommandRate in jets, off open-loop steering (the open-loop rate is the flight's, with its
  //! seeds); R_cmd is TangentCommandAttitude(t, x).
  template <int W>
  TangentVector3<W> TangentGuidedCommandRate(const TangentScalar<W>& t,
                                             const TangentMatrix3<W>& R_cmd) const;
  //! The event a break time b moves with: the guidance start for a guidance cycle (they are
  //! counted from it), else empty (fixed).
  std::string_view BreakTimeOrigin(double b) const;
  //! StateCondition in jets.
  template <int W>
  TangentScalar<W> TangentStateCondition(std::string_view name, const TangentScalar<W>& t,
                                         const TangentVector<W>& x) const;
  const mission::Mission& mission() const { return mission_; }
  const vehicle::Vehicle& vehicle() const { return vehicle_; }

 private:
  void RunGuidance(double t, const Eigen::VectorXd& x);

  const mission::Mission& mission_;
  const vehicle::Vehicle& vehicle_;
  gnc::AscentGuidance guidance_;
  gnc::OpenLoopSchedule schedule_;
  std::vector<double> schedule_breaks_;  // the schedule's segment boundaries [s]
  gnc::StageAim stage1_aim_;
  gnc::StageAim stage2_aim_;
  double stage2_cutoff_true_anomaly_;  // [rad] the stage II aim's place on the park orbit

  bool on_pad_ = true;
  bool srm_burning_ = false;
  bool stage1_burning_ = false;
  bool stage2_burning_ = false;
  double srm_ignition_ = 0.0;
  double stage1_ignition_ = 0.0;
  double phase_time_;
  double first_cycle_ = 0.0;
  vehicle::Configuration configuration_ = vehicle::Configuration::kStage0;
  Steering steering_ = Steering::kOpenLoop;
  gnc::SteeringParameters held_;
  Eigen::Vector3d hold_direction_ = Eigen::Vector3d::UnitX();
  double cutoff_mass_ = 0.0;
  double shortfall_mass_ = 0.0;
  // Why the flight failed, kept as data (a failing guidance cycle repeats every second; the
  // message is built once, by guidance_failure()).
  struct Failure {
    enum Kind { kNone, kDepleted, kNoPropellant, kNoSolution, kGroundImpact } kind = kNone;
    bool stage1 = false;
    double t = 0.0;  // [s]
    gnc::SolveStatus status = gnc::SolveStatus::kConverged;
  };
  Failure failure_;

  template <int W>
  void TangentRunGuidance(const TangentScalar<W>& t, const TangentVector<W>& x);
  template <int W>
  struct TangentState {
    gnc::TangentSteeringParameters<W> held;
    TangentVector3<W> hold_direction;
    TangentScalar<W> stage1_ignition;
    gnc::TangentStageAim<W> stage1_aim;
    gnc::TangentStageAim<W> stage2_aim;
  };
  TangentPerWidth<TangentState> tangent_;  // the pass's, in its width
  // The pass's state (EnableTangent<W> ran).
  template <int W>
  TangentState<W>& jets() {
    return *tangent_.template get<W>();
  }
  template <int W>
  const TangentState<W>& jets() const {
    return *tangent_.template get<W>();
  }
  // With the variational pass: the last guidance cycle's double solve, which the pass's solve
  // of the same cycle takes instead of solving again.
  gnc::SteeringSolveRecord last_solve_;
};

}  // namespace titan::sim
