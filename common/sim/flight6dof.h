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

#include "common/gnc/autopilot.h"
#include "common/sim/autopilot_schedule_design.h"
#include "common/sim/flight3dof.h"

namespace titan::sim {

//! Flies the mission in 6-DOF with the given wind (null: calm) and autopilot schedule (null:
//! DesignAutopilot(mission, options)). Errors as Fly3Dof.
FlightResult Fly6Dof(const mission::Mission& mission, const environment::WindProfile* wind,
                     const FlightOptions& options = {}, bool keep_history = false,
                     const gnc::AutopilotSchedule* autopilot = nullptr);

}  // namespace titan::sim
