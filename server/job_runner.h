#pragma once
// Running one job on a worker thread: a simulation (one flight) or an optimisation (SQP over
// the mission's targeting controls, targeting::Solve, then the flight of the result point), to
// the wire result. Timings (queue_s, run_s) are left for the caller.

#include <functional>
#include <string>

#include "common/targeting/solver.h"
#include "server/job.h"
#include "server/worker_pool.h"
#include "titan.h"

namespace titan::server {

//! The flight of a simulate job: the mission's steering, or job.controls applied to it when the
//! request had seeds; 6-DOF with the mission's autopilot schedule or 3-DOF. SIMULATED or FAILED
//! (result_builder.h); a flight that throws is FAILED with the exception's message.
titan::Result RunSimulation(const Job& job, const std::string& server_id);

//! The optimisation of job (job.spec set, job.controls the seed): the stage II propellant margin
//! maximised over the controls subject to the constraints, finite-difference gradients
//! (job.scheme, steps of kRelativeStep of each control's scale) in pool.size() column
//! partitions (at least 1) run by pool.ParallelFor (shared with the other running jobs), or with
//! gradient_method "nave" the NAVE partials (targeting/nave_problem.h: the variational passes on
//! the same pool, central differences where a point is not covered), the
//! iteration, time and tolerance limits of the job. `progress` is called on this thread after
//! every iteration. Stops (within about one trajectory) once job.stop is requested: CANCELLED
//! with the reason. Otherwise the status maps the solver's termination (OptimisationStatus) and
//! the message is its termination message. The result point is flown again (as titan-top
//! optimize does) for the events, POI, margin, loads, optional history and the constraint rows;
//! objective [kg], iterations and the solver's trajectory evaluations are set.
titan::Result RunOptimisation(
    const Job& job, const std::string& server_id, WorkerPool& pool,
    const std::function<void(const targeting::IterationReport&)>& progress);

}  // namespace titan::server
