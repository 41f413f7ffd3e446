#pragma once
// The 3-DOF (point-mass) flight of a mission from go-inertial to upper-stage separation: the
// translational equations of motion in ECI with the gross mass, thrust of every engine along the
// commanded attitude, aerodynamics from the air-relative velocity, J2 gravity; the stage 0
// open-loop body-rate schedule and the stage I/II closed-loop steering; the mission's events.
//
// State x = (p_I [m], v_I [m/s], mass [kg], q_cmd (4)): q_cmd is the commanded attitude of the
// open-loop schedule (integrated from the commanded body rates; in 3-DOF the attitude IS the
// command). Once closed-loop steering flies, the attitude is built from the guidance thrust
// direction (x_B) with z_B towards the local down direction (the belly down, as on the pad's
// convention of docs/models.md), and q_cmd is no longer integrated.
//
// Modes change only at events and break times (sim/event_sequencer.h): on the pad until the
// thrust exceeds the weight (the vehicle then moves with the Earth), SRMs, stage I and stage II
// burning, the configuration, the steering mode and the held steering parameters.

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "common/environment/atmosphere_fit.h"
#include "common/environment/gravity.h"
#include "common/environment/wind_profile.h"
#include "common/gnc/ascent_guidance.h"
#include "common/gnc/open_loop_steering.h"
#include "common/mission/mission.h"
#include "common/sim/event_sequencer.h"

namespace titan::sim {

//! Everything at one instant of the flight (for constraints, reports and time histories).
struct FlightSample {
  double t = 0.0;                                 //!< [s]
  Eigen::Vector3d p_I = Eigen::Vector3d::Zero();  //!< [m]
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();  //!< [m/s]
  double mass = 0.0;                              //!< [kg]
  double altitude = 0.0;                          //!< geodetic height [m]
  double mach = 0.0;                              //!< [-]
  double dynamic_pressure = 0.0;                  //!< [Pa]
  double alpha = 0.0;                             //!< [rad]
  double beta = 0.0;                              //!< [rad]
  double thrust = 0.0;                            //!< [N] total
  double sensed_axial_acceleration = 0.0;         //!< [m/s^2] non-gravitational, along x_B
  double heating_rate = 0.0;                      //!< 0.5 rho V^3 [W/m^2]
  // Six-DOF only (zero in 3-DOF):
  Eigen::Vector4d q_IB = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0);  //!< attitude, scalar first
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();               //!< [rad/s] body rate
  Eigen::Vector3d attitude_error_B = Eigen::Vector3d::Zero();  //!< [rad] roll, pitch, yaw
  //! [rad] the autopilot's channel commands (roll, pitch, yaw), before each engine's limit
  Eigen::Vector3d control = Eigen::Vector3d::Zero();
  double max_deflection = 0.0;      //!< [rad] largest |deflection| of any engine after the limits
  bool deflection_limited = false;  //!< an engine's deflection was clamped at its limit
  Eigen::Vector2d pseudo_integral = Eigen::Vector2d::Zero();    //!< [m/s] xi, pitch and yaw
  Eigen::Vector3d attitude_integral = Eigen::Vector3d::Zero();  //!< [rad s] z, roll-pitch-yaw
};

struct FlightOptions {
  PropagatorOptions integrator;  //!< RKL3 at 0.5 s by default
  //! Fly with the CVODES reference integrator (cvodes options) instead of `integrator`.
  bool use_cvodes = false;
  //! Tight by default; the internal step is capped so that conditions are not stepped over.
  CvodesOptions cvodes{1e-10, 1e-8, CvodesOptions::kMaxAdamsOrder, 0.25, 0.0, 10'000'000};
  gnc::AscentGuidanceOptions guidance;
  //! [1/s] gain k of the norm stabilisation of q_cmd (math::QuaternionRate). The norm error
  //! decays with the pole -2k, so on the fixed-step integrators 2 k h must lie inside the
  //! method's stability region (RKL3 on the real axis: 2.51). Unset: k = min(1 /s, 0.5 / h), so
  //! |lambda| h <= 1 at every step size; 1 /s with CVODES. See EffectiveQuaternionGain.
  std::optional<double> quaternion_gain;
  double t_max = 2000.0;  //!< [s] safety stop
  //! The stage 0 steering (roll rate, pitch and yaw rates and accelerations per segment) to fly
  //! instead of the mission's: the optimiser's controls. Unset: the mission's.
  std::optional<mission::Stage0Steering> steering;
  //! The stage I burnout aim instead of the mission's. Unset: the mission's.
  std::optional<mission::BurnoutAim> stage1_aim;
  //! [rad] The stage II cutoff aim instead of the mission's: the true anomaly on the park orbit
  //! at which the guidance cuts off. Unset: the park orbit's cutoff_true_anomaly.
  std::optional<double> stage2_cutoff_true_anomaly;
  //! 3-DOF only (Fly6Dof rejects it): ideal load relief, the classical 3-DOF form of the
  //! paper's "alpha and beta = 0" over load relief. From load_relief_start the attitude is the
  //! command attitude turned toward the air-relative velocity by the fraction r of the angle
  //! between them (about their common normal, so the roll stays), r rising from 0 to 1 over
  //! kLoadReliefRampDuration and 1 until load_relief_end: alpha = beta = 0 from then on. At
  //! load_relief_end the command is set to the relieved attitude, and the open-loop program
  //! goes on from there. (The rates of the program inside load relief then act only over the
  //! ramp; the classical flow turns the relieved attitude into rates afterwards, see
  //! targeting/classical_controls.h.)
  bool ideal_load_relief = false;
};

struct FlightEvent {
  std::string name;
  double t = 0.0;  //!< [s]
};

struct FlightResult {
  bool completed = false;           //!< reached upper-stage separation
  std::string message;              //!< why not, when not completed
  std::vector<FlightEvent> events;  //!< in the order they fired
  FlightSample poi;                 //!< at upper_stage_separation (or the last state)
  double cutoff_mass = 0.0;  //!< [kg] gross mass at stage II shutdown (where it ended, if none)
  double margin = 0.0;       //!< [kg] stage II propellant margin
  double max_dynamic_pressure = 0.0;  //!< [Pa] over stage 0 (step ends and events)
  double max_q_alpha = 0.0;           //!< [Pa rad] |q alpha| max over load relief
  double max_q_beta = 0.0;            //!< [Pa rad] |q beta| max over load relief
  // Six-DOF only (zero in 3-DOF), over the powered flight from liftoff:
  double max_alpha = 0.0;                  //!< [rad] |alpha| max after the tower (t > 10 s)
  double max_beta = 0.0;                   //!< [rad] |beta| max after the tower
  double max_deflection = 0.0;             //!< [rad] largest engine deflection
  double max_attitude_error = 0.0;         //!< [rad] largest |attitude error|
  double max_quaternion_norm_error = 0.0;  //!< | |q_IB| - 1 | max at step ends
  long long steps = 0;
  long long derivative_evaluations = 0;
  std::vector<FlightSample> history;  //!< step ends, when asked for
};

//! The norm-stabilisation gain the flight uses [1/s]: options.quaternion_gain when set (finite,
//! >= 0 and, on the fixed-step integrators, 2 k h <= 2), otherwise the default above. Throws
//! std::invalid_argument naming the field and the value.
double EffectiveQuaternionGain(const FlightOptions& options);

//! Flies the mission in 3-DOF with the given wind (null: calm). Throws std::invalid_argument for
//! invalid options; an expected failure (guidance cannot meet its aim, the step limit) is
//! reported in FlightResult::completed and message.
FlightResult Fly3Dof(const mission::Mission& mission, const environment::WindProfile* wind,
                     const FlightOptions& options = {}, bool keep_history = false);

}  // namespace titan::sim
