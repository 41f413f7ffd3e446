#pragma once
// The engines and motors burning at one instant, with their thrust points and TVC limits, and
// the thrust force and moment they give for the autopilot's channel commands (roll, pitch,
// yaw) through the mixing of docs/models.md: every engine takes the pitch and yaw commands,
// and engines off the centre line take the roll command as differential deflection.

#include <Eigen/Dense>
#include <array>

#include "common/vehicle/vehicle.h"

namespace titan::sim {

//! A roll command of 1 rad asks separate roll control (the stage II roll jets) for its full
//! torque.
inline constexpr double kRollJetFullCommand = 1.0;  // [rad]

//! One engine or motor burning now.
struct ActiveEngine {
  double thrust = 0.0;                                //!< [N]
  Eigen::Vector3d point_B = Eigen::Vector3d::Zero();  //!< [m] thrust point from O_R
  double max_deflection = 0.0;                        //!< [rad]
  //! Roll mixing: a roll command c_x adds roll_mix * c_x to the (pitch, yaw) deflections, so
  //! that the engine's deflection gives a positive roll moment (zero on the centre line).
  Eigen::Vector2d roll_mix = Eigen::Vector2d::Zero();
};

//! Every engine burning at one instant (at most 6: two SRMs and two stage I chambers overlap).
struct EngineSet {
  std::array<ActiveEngine, 6> engine;
  int count = 0;
  double thrust = 0.0;           //!< [N] total
  double flow = 0.0;             //!< [kg/s] total
  double roll_jet_torque = 0.0;  //!< [N m] full torque of separate roll control (0: none)
};

//! Roll mixing of an engine at lateral offset (y, z) from the centre line: the deflection moment
//! about X_B is T (y tan(pitch) + z tan(yaw)), so the unit roll direction is (y, z) / |(y, z)|
//! (zero within 0.1 m of the centre line).
Eigen::Vector2d RollMix(const Eigen::Vector3d& point_B);

//! The engines burning: the SRMs (at srm_time [s] from their ignition) when srm, stage I's and
//! stage II's when stage1, stage2, at ambient pressure p_ambient [Pa]. Allocation-free.
EngineSet ActiveEngines(const vehicle::Vehicle& vehicle, bool srm, double srm_time, bool stage1,
                        bool stage2, double p_ambient);

//! Thrust force and moment about the cg for channel commands c, with their Jacobians d/dc.
struct ThrustLoads {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();      //!< [N]
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();     //!< [N m] about the cg
  Eigen::Matrix3d d_force_dc = Eigen::Matrix3d::Zero();   //!< [N/rad]
  Eigen::Matrix3d d_moment_dc = Eigen::Matrix3d::Zero();  //!< [N m/rad]
  double max_deflection = 0.0;                            //!< [rad] largest engine deflection
  bool limited = false;  //!< a deflection (or the roll jets) sat on its limit
};

//! The thrust loads of `set` about cg_B [m] for channel commands c (roll, pitch, yaw) [rad];
//! `clamp` applies every engine's deflection limit (and the roll jets'). Without jacobians the
//! Jacobians are left zero (the force, moment and deflections are the same bit for bit).
ThrustLoads ThrustAt(const EngineSet& set, const Eigen::Vector3d& cg_B, const Eigen::Vector3d& c,
                     bool clamp, bool jacobians = true);

}  // namespace titan::sim
