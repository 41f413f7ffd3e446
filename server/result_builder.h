#pragma once
// Wire results (titan::Result) from the outcome of a job.

#include <string>

#include "common/sim/flight3dof.h"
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

}  // namespace titan::server
