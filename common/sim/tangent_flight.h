#pragma once
// A flight with its variational pass (sim/tangent_tracker.h): the seeds it differentiates with
// respect to, and the jets it returns at the samples the constraints read.
//
// The pass follows the flight from go-inertial to the event `stop_after` (SRM separation by
// default; "upper_stage_separation" for the whole flight, through the closed-loop guidance:
// each guidance cycle's solve in jets, the held parameters carried between cycles).

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "common/environment/wind_profile.h"
#include "common/gnc/autopilot.h"
#include "common/gnc/open_loop_steering.h"
#include "common/mission/mission.h"
#include "common/sim/flight3dof.h"
#include "common/sim/tangent.h"
#include "common/sim/tangent_models.h"

namespace titan::sim {

struct TangentSeeds {
  std::vector<OpenLoopSeed> open_loop;
  int stage1_aim_radius = -1;       //!< direction of the stage I aim radius (-1: none)
  int stage1_aim_radius_rate = -1;  //!< direction of the stage I aim radius rate (-1: none)
  //! direction of the stage II cutoff's true anomaly on the park orbit (-1: none)
  int stage2_cutoff_true_anomaly = -1;
  //! dx0/ds: the derivatives of the initial state along the directions (state size x the
  //! pass's width), for the columns of the state transition matrix; empty: none.
  Eigen::MatrixXd initial_state;
  //! The pass follows the flight until this event has fired.
  std::string stop_after = "srm_separation";

  //! Throws std::invalid_argument naming the seed and the rule: directions in [0, width) and
  //! used once, axes 0..2, segments within the schedule, initial_state sized (state size x
  //! width), width a built one (kTangentWidth or kWideTangentWidth).
  void Validate(std::size_t schedule_segments, int state_size, int width) const;
};

//! When the seeds of a pass can first enter a flight's derivatives (TangentSystem::
//! TangentSeedsAct): a seeded open-loop segment from its start time (a step ending there is
//! flown with the segments active at its start), an aim once closed-loop guidance steers,
//! seeds on the initial state from the start.
struct SeedActivity {
  double open_loop_start = std::numeric_limits<double>::infinity();  //!< [s]
  bool aims = false;
  bool initial_state = false;

  static SeedActivity Of(const TangentSeeds& seeds, const gnc::OpenLoopSchedule& schedule);
  //! Whether they can act in a step ending at t1 [s], guided: closed-loop guidance steers.
  bool Acts(double t1, bool guided) const {
    return initial_state || t1 > open_loop_start || (aims && guided);
  }
};

//! The jets of one sample (a step end) of the flight.
template <int W>
struct TangentSample {
  TangentScalar<W> t;                 //!< [s]
  TangentScalar<W> dynamic_pressure;  //!< [Pa]
  TangentScalar<W> alpha;             //!< [rad]
  TangentScalar<W> beta;              //!< [rad]
};

template <int W>
struct TangentFlightResult {
  FlightResult flight;  //!< the double flight, as Fly3Dof gives it with its history
  //! One per history sample up to the end of the pass (samples[i] belongs to history[i]).
  std::vector<TangentSample<W>> samples;
  TangentScalar<W> t_end;  //!< time jet where the pass ended (just after stop_after)
  TangentVector<W> x_end;  //!< state jets there
  //! Time jets of the events the pass saw fire, in order.
  std::vector<std::pair<std::string, TangentScalar<W>>> event_times;
};

//! The 6-DOF flight with its variational pass (the autopilot's algebraic loop differentiated
//! through its converged solution: dc = -J^-1 d(residual), J the loop's own Newton matrix).
//! autopilot null: designed along the flight as Fly6Dof does. Throws as Fly3DofTangent. W (for
//! both flights): the jets' width, kTangentWidth or kWideTangentWidth (the widths built).
template <int W>
TangentFlightResult<W> Fly6DofTangent(const mission::Mission& mission,
                                      const environment::WindProfile* wind,
                                      const FlightOptions& options, const TangentSeeds& seeds,
                                      const gnc::AutopilotSchedule* autopilot = nullptr);

//! The 3-DOF flight with its variational pass. Throws std::invalid_argument for bad seeds or
//! options (CVODES or ideal load relief are not differentiated) and std::logic_error if the
//! pass reaches a mode it does not cover.
template <int W>
TangentFlightResult<W> Fly3DofTangent(const mission::Mission& mission,
                                      const environment::WindProfile* wind,
                                      const FlightOptions& options, const TangentSeeds& seeds);

}  // namespace titan::sim
