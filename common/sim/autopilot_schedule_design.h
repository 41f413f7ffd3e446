#pragma once
// The autopilot's gain schedule for a mission, designed along its calm 3-DOF flight: at break
// points in each phase (gnc::AutopilotPhase) the rigid-body plant of every channel is
// linearised from the vehicle's mass properties, aerodynamics and thrust, and the gains are
// designed for it (gnc/autopilot_design.h in the atmosphere; docs/models.md, "Autopilot").

#include <array>
#include <string>
#include <vector>

#include "common/gnc/autopilot.h"
#include "common/gnc/autopilot_design.h"
#include "common/mission/mission.h"
#include "common/sim/flight3dof.h"

namespace titan::sim {

//! Plants of the three channels (roll, pitch, yaw; gnc::AutopilotChannel). Pitch:
//!   theta'' = mu_alpha alpha + mu_delta c,  n = -a_z = z_alpha alpha + z_delta c;
//! yaw alike with the flow angle -beta and n = +a_y; roll: phi'' = mu_delta c (mu_alpha,
//! z_alpha, z_delta zero). c is the channel command of gnc/autopilot.h.
using ChannelPlants = std::array<gnc::AxisPlant, 3>;

//! The plants at a flight sample of the given configuration and burning engines (srm_time: time
//! from SRM ignition [s]).
ChannelPlants LinearisedPlant(const vehicle::Vehicle& vehicle, const FlightSample& sample,
                              vehicle::Configuration configuration, bool srm, double srm_time,
                              bool stage1, bool stage2);

//! What the design aims for. The poles are placed at |lambda| h = spec.pole_step_product (0.5:
//! 1 rad/s at the 0.5 s step; the 0.5 s flight then follows the 0.04 s one to 0.3 % in alpha
//! and body rate, where |lambda| h = 1 everywhere gave 0.9 %), raised where the airframe's own
//! divergence needs a faster loop to unstable_pole_factor times the unstable pole, up to
//! max_pole_step_product (1: the limit of the 0.5 s step); 6 dB and 30 deg margins; load relief
//! removing half of the wind's quasi-steady alpha; under guidance an attitude-error integral
//! with its real pole at integral_pole.
struct AutopilotDesignOptions {
  gnc::AxisDesignSpec spec{0.5, 0.5, 6.0, 30.0, 0.7, 1.0, false, 0.5};
  double max_pole_step_product = 1.0;  //!< [-] >= spec.pole_step_product
  double unstable_pole_factor = 1.8;   //!< [-] > 0
  double integral_pole = 0.3;          //!< [rad/s] under guidance, >= 0 (0: no integral)
};

//! One design point of the schedule.
struct AutopilotDesignPoint {
  gnc::AutopilotPhase phase = gnc::AutopilotPhase::kSrm;
  double t = 0.0;  //!< [s]
  vehicle::Configuration configuration = vehicle::Configuration::kStage0;
  double dynamic_pressure = 0.0;  //!< [Pa] of the reference flight
  double mach = 0.0;
  ChannelPlants plant;
  double pole_limit = 0.0;                //!< [rad/s] the |lambda| the design placed the poles at
  std::array<gnc::AxisDesign, 3> design;  //!< without load relief (roll, pitch, yaw)
  std::array<gnc::AxisDesign, 3> relief;  //!< with load relief (pitch, yaw; roll = design)
};

struct AutopilotScheduleDesign {
  gnc::AutopilotSchedule schedule;
  std::vector<AutopilotDesignPoint> points;
  //! Every design point of which a channel missed the spec, with why (empty when all met).
  std::vector<std::string> misses;
};

//! The schedule and its design report. Throws std::invalid_argument if the calm 3-DOF flight
//! does not stage into stage II (its conditions are the design's).
AutopilotScheduleDesign DesignAutopilotSchedule(const mission::Mission& mission,
                                                const FlightOptions& options = {},
                                                const AutopilotDesignOptions& design = {});

//! DesignAutopilotSchedule(...).schedule.
gnc::AutopilotSchedule DesignAutopilot(const mission::Mission& mission,
                                       const FlightOptions& options = {});

}  // namespace titan::sim
