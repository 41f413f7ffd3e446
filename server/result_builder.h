#pragma once
// Wire results (titan::Result) from the outcome of a job.

#include <Eigen/Dense>
#include <string>

#include "common/sim/flight3dof.h"
#include "common/targeting/solver.h"
#include "common/targeting/targeting_spec.h"
#include "server/job.h"
#include "titan.h"

namespace titan::server {

//! A result without a flight (REJECTED, CANCELLED, FAILED before flying).
titan::Result AnswerResult(const std::string& request_id, const std::string& client_id,
                           const std::string& server_id, const std::string& status,
                           const std::string& message);

//! The result of a simulate job: SIMULATED if the flight reached upper-stage separation, else
//! FAILED with the flight's message; events, POI conditions, margin, loads, one evaluation, and
//! the time history sampled every job.history_interval_s of flight time (the first step end
//! and every later one at least the interval after the last row kept; the last step end always)
//! when the interval is positive. Timings are left for the caller.
titan::Result SimulationResult(const Job& job, const std::string& server_id,
                               const sim::FlightResult& flight);

//! The result status of an optimisation that ended with `termination`: CONVERGED,
//! NOT_CONVERGED (iteration or time limit), INFEASIBLE, CANCELLED (stopped on request) or
//! FAILED.
const char* OptimisationStatus(targeting::SolverSummary::Termination termination);

//! Adds the solution rows of an optimisation to `result`: its controls x (SI, spec order) in the
//! mission file's units, and, when `g` has one value per constraint (SI, spec order), the
//! constraints in their units with their bounds (infinite for a one-sided one) and whether each
//! is met within its tolerance (targeting::ControlRows, ConstraintRows: the rows titan-top
//! optimize reports). An x of the wrong size adds no controls.
void AddSolutionRows(const targeting::TargetingSpec& spec, const Eigen::VectorXd& x,
                     const Eigen::VectorXd& g, titan::Result* result);

}  // namespace titan::server
