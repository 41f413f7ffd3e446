#pragma once
// The targeting problem of a mission (the paper's Table 1), defined in the mission file's
// "targeting" section: the controls (stage 0 body rates and angular accelerations per segment,
// the roll rate, the stage I burnout aim) with units, scales and bounds, and the constraints
// (maximum dynamic pressure, q-alpha and q-beta over load relief, alpha at stage 0-I
// separation, the park orbit at POI) with their bounds and tolerances. The objective is the
// stage II propellant margin, maximised.
//
// The park-orbit constraints are windows ("equals": "park_orbit" with a "window"): the
// closed-loop guidance nulls the orbit errors itself, so what is left of them is its cutoff
// residual, flat in the controls between small jumps where a control moves a guidance cycle or
// the cutoff across a step (measured on the bundled 3-DOF flight, pitch_rate_2 in steps of
// 2e-4 deg/s: the node stays at 30.286754 deg, then jumps to 30.286933 deg; the semi-major axis
// error moves 4e-4 m per step, then jumps by 0.09 m). A central difference of 1e-7 deg/s across
// such a jump is 1e5 times the slope beside it, and as equalities those rows are little else.
// As windows wider than the residual they are met and inactive while the guidance reaches the
// orbit, and bind only when it cannot.
//
// Controls and constraints are in SI inside (rad/s, rad/s^2, m, m/s, Pa, Pa rad, rad, -); each
// keeps the unit it was written in for reports.

#include <string>
#include <vector>

#include "common/mission/mission.h"

namespace titan::targeting {

//! What a control sets.
enum class ControlQuantity {
  kRollRate,             //!< the roll maneuver's rate [rad/s]
  kPitchRate,            //!< pitch rate of a stage 0 segment [rad/s]
  kPitchAcceleration,    //!< pitch angular acceleration of a segment [rad/s^2]
  kYawRate,              //!< yaw rate of a segment [rad/s]
  kYawAcceleration,      //!< yaw angular acceleration of a segment [rad/s^2]
  kStage1AimRadius,      //!< stage I burnout aim radius [m]
  kStage1AimRadiusRate,  //!< stage I burnout aim radius rate [m/s]
  //! stage II cutoff aim: the true anomaly on the park orbit at which the guidance cuts off
  //! [rad] (where along the orbit the vehicle injects; the orbit itself is the target's)
  kStage2CutoffTrueAnomaly,
};

//! The file name of a quantity ("roll_rate", "pitch_rate", ..., "stage1_aim_radius_rate").
const char* ControlQuantityName(ControlQuantity quantity);

struct ControlDefinition {
  std::string name;
  ControlQuantity quantity = ControlQuantity::kRollRate;
  int segment = 0;           //!< 1-based stage 0 segment for the segment quantities, else 0
  double lower = 0.0;        //!< [SI]
  double upper = 0.0;        //!< [SI]
  double scale = 1.0;        //!< [SI] typical magnitude, > 0
  std::string unit;          //!< unit of the file, for reports
  double unit_factor = 1.0;  //!< SI per unit of the file
};

//! What a constraint limits.
enum class ConstraintQuantity {
  kMaxDynamicPressure,  //!< max q over stage 0 [Pa]
  kQAlpha,              //!< Kreisselmeier-Steinhauser bound of |q alpha| over load relief [Pa rad]
  kQBeta,               //!< the same for |q beta| [Pa rad]
  kAlphaAtSeparation,   //!< angle of attack at stage 0-I (SRM) separation [rad]
  kSemiMajorAxis,       //!< of the orbit at POI [m]
  kECosArgPerigee,      //!< e cos(omega) at POI [-]
  kESinArgPerigee,      //!< e sin(omega) at POI [-]
  kInclination,         //!< [rad]
  kNode,                //!< longitude of the ascending node [rad]
};

//! The file name of a quantity ("max_dynamic_pressure", "q_alpha", ..., "node").
const char* ConstraintQuantityName(ConstraintQuantity quantity);

struct ConstraintDefinition {
  std::string name;
  ConstraintQuantity quantity = ConstraintQuantity::kMaxDynamicPressure;
  double lower = 0.0;      //!< [SI], may be -inf
  double upper = 0.0;      //!< [SI], may be +inf; lower == upper: equality
  double tolerance = 0.0;  //!< [SI] > 0
  std::string unit;        //!< unit of the file, for reports
  double unit_factor = 1.0;
};

//! Which form of load limit the problem has. kLoads: the constraints as listed (q-alpha and
//! q-beta over load relief, the paper's 6-DOF form). kClassical: the classical 3-DOF form, the
//! paper's "alpha and beta = 0" over load relief: the q_alpha and q_beta constraints are left
//! out, and the 3-DOF flight flies alpha = beta = 0 over load relief by construction
//! (FlightOptions::ideal_load_relief, set by TrajectoryProblem); the other constraints stay.
enum class TargetingForm { kLoads, kClassical };

//! "loads" or "classical".
const char* TargetingFormName(TargetingForm form);

struct TargetingSpec {
  std::vector<ControlDefinition> controls;
  std::vector<ConstraintDefinition> constraints;
  //! Kreisselmeier-Steinhauser parameter rho of the q-alpha and q-beta aggregates (> 0): the
  //! aggregate of s_i = (q alpha_i / limit)^2 over the step ends in load relief is
  //! max + ln(sum exp(rho (s_i - max))) / rho, which bounds the maximum from above by at most
  //! ln(N) / rho and is smooth where peaks tie.
  double ks_rho = 100.0;
  TargetingForm form = TargetingForm::kLoads;  //!< the form it was loaded in
};

//! The targeting section of the mission file `mission_dir`/mission.json. Throws
//! std::invalid_argument naming file, field and reason: a missing section, an unknown quantity,
//! a segment that the mission does not have, reversed bounds, a control whose mission value
//! lies outside its bounds, a non-positive scale or tolerance, a duplicate name, more than 50
//! controls or 22 constraints.
TargetingSpec LoadTargetingSpec(const mission::Mission& mission,
                                TargetingForm form = TargetingForm::kLoads);

//! The control vector of a mission (SI, in spec order) as its data stand.
std::vector<double> MissionControlValues(const mission::Mission& mission,
                                         const TargetingSpec& spec);

//! The steering, stage I aim and stage II cutoff true anomaly with the controls x (SI, spec
//! order) applied to the caller's (normally the mission's). Throws std::invalid_argument if x
//! has the wrong size, or if the spec has a stage II cutoff control and
//! stage2_cutoff_true_anomaly is null (a caller that cannot fly it must not drop it).
void ApplyControls(const TargetingSpec& spec, const std::vector<double>& x,
                   mission::Stage0Steering* steering, mission::BurnoutAim* stage1_aim,
                   double* stage2_cutoff_true_anomaly = nullptr);

}  // namespace titan::targeting
