#pragma once
// A flight with its variational pass (sim/tangent_tracker.h): the seeds it differentiates with
// respect to, and the jets it returns at the samples the constraints read.
//
// So far the pass covers stage 0 (open-loop steering, no closed-loop guidance): it follows the
// flight from go-inertial to the event `stop_after` (SRM separation by default) and throws
// std::logic_error if asked to go into closed-loop steering.

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "common/environment/wind_profile.h"
#include "common/gnc/autopilot.h"
#include "common/mission/mission.h"
#include "common/sim/flight3dof.h"
#include "common/sim/tangent.h"
#include "common/sim/tangent_models.h"

namespace titan::sim {

struct TangentSeeds {
  std::vector<OpenLoopSeed> open_loop;
  //! dx0/ds: the derivatives of the initial state along the directions (state size x
  //! kTangentWidth), for the columns of the state transition matrix; empty: none.
  Eigen::MatrixXd initial_state;
  //! The pass follows the flight until this event has fired.
  std::string stop_after = "srm_separation";

  //! Throws std::invalid_argument naming the seed and the rule: directions in range and used
  //! once, axes 0..2, segments within the schedule, initial_state sized (state size x width).
  void Validate(std::size_t schedule_segments, int state_size) const;
};

//! The jets of one sample (a step end) of the flight.
struct TangentSample {
  TangentScalar t;                 //!< [s]
  TangentScalar dynamic_pressure;  //!< [Pa]
  TangentScalar alpha;             //!< [rad]
  TangentScalar beta;              //!< [rad]
};

struct TangentFlightResult {
  FlightResult flight;  //!< the double flight, as Fly3Dof gives it with its history
  //! One per history sample up to the end of the pass (samples[i] belongs to history[i]).
  std::vector<TangentSample> samples;
  TangentScalar t_end;  //!< time jet where the pass ended (just after stop_after)
  TangentVector x_end;  //!< state jets there
};

//! The 6-DOF flight with its variational pass (the autopilot's algebraic loop differentiated
//! through its converged solution: dc = -J^-1 d(residual), J the loop's own Newton matrix).
//! autopilot null: designed along the flight as Fly6Dof does. Throws as Fly3DofTangent.
TangentFlightResult Fly6DofTangent(const mission::Mission& mission,
                                   const environment::WindProfile* wind,
                                   const FlightOptions& options, const TangentSeeds& seeds,
                                   const gnc::AutopilotSchedule* autopilot = nullptr);

//! The 3-DOF flight with its variational pass. Throws std::invalid_argument for bad seeds or
//! options (CVODES or ideal load relief are not differentiated) and std::logic_error if the
//! pass reaches a mode it does not cover.
TangentFlightResult Fly3DofTangent(const mission::Mission& mission,
                                   const environment::WindProfile* wind,
                                   const FlightOptions& options, const TangentSeeds& seeds);

}  // namespace titan::sim
