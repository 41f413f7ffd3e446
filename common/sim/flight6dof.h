#pragma once
// The six-DOF flight of a mission from go-inertial to upper-stage separation: the 3-DOF flight's
// translational equations, events and guidance (flight3dof.h), plus the rotational dynamics of
// the paper's Eq. 5 (attitude quaternion and body rates with the thrust and aerodynamic moments
// about the moving cg, the inertia-rate term and w x (I w)), thrust-vector control of every
// engine, and the analog autopilot (gnc/autopilot.h) that steers the attitude to the guidance
// command, with load relief from the lateral accelerometers.
//
// State x (23): p_I (3) [m], v_I (3) [m/s], mass [kg], q_cmd (4) (the open-loop commanded
// attitude, as in 3-DOF), q_IB (4), w_IB_B (3) [rad/s], and the pitch and yaw pseudo integrals
// of the lateral specific force (2) [m/s], the integral of the attitude error (3) [rad s].

#include <array>

#include "common/gnc/autopilot.h"
#include "common/sim/flight3dof.h"

namespace titan::sim {

//! The linearised rigid-body plant of one autopilot channel at one flight condition:
//!   theta'' = mu_alpha alpha + mu_delta delta,   n = z_alpha alpha + z_delta delta,
//! with alpha the channel's flow angle (pitch: alpha; yaw: -beta; roll: none) and n its lateral
//! specific force (pitch -a_z, yaw +a_y).
struct ChannelPlant {
  double mu_alpha = 0.0;  //!< [1/s^2] aerodynamic moment per rad over inertia (> 0 unstable)
  double mu_delta = 0.0;  //!< [1/s^2] control moment per rad of command over inertia
  double z_alpha = 0.0;   //!< [m/s^2 per rad] lateral specific force per rad of flow angle
  double z_delta = 0.0;   //!< [m/s^2 per rad] lateral specific force per rad of deflection
};
struct ChannelPlants {
  std::array<ChannelPlant, 3> channel;  //!< roll, pitch, yaw (gnc::AutopilotChannel)
};

//! The plants at a flight sample of the given configuration and burning engines.
ChannelPlants LinearisedPlant(const mission::Mission& mission, const FlightSample& sample,
                              vehicle::Configuration configuration, bool srm_burning,
                              double srm_ignition, bool stage1_burning, bool stage2_burning);

//! Designs the autopilot's gain schedule for a mission: at break points along the calm 3-DOF
//! flight (options' integrator), the rigid-body plant of each channel is linearised from the
//! vehicle's mass properties, aerodynamics and thrust, and the gains are placed for the stated
//! closed-loop poles (docs/models.md, "Autopilot"). Deterministic; compute it once per mission.
gnc::AutopilotSchedule DesignAutopilot(const mission::Mission& mission,
                                       const FlightOptions& options = {});

//! Flies the mission in 6-DOF with the given wind (null: calm) and autopilot schedule (null:
//! DesignAutopilot(mission, options)). Errors as Fly3Dof.
FlightResult Fly6Dof(const mission::Mission& mission, const environment::WindProfile* wind,
                     const FlightOptions& options = {}, bool keep_history = false,
                     const gnc::AutopilotSchedule* autopilot = nullptr);

}  // namespace titan::sim
