#pragma once
// The report of one flight, shared by titan-top simulate and optimize: the JSON object of
// `simulate --json` and the readable event table, injection conditions and loads.

#include <string>

#include "common/sim/flight3dof.h"
#include "common/util/json.h"

namespace titan::client {

//! status ("SIMULATED" or "FAILED" unless given), message, model, events, poi, margin_lb, loads
//! (and the 6-DOF maxima), steps, derivative_evaluations.
util::Json FlightJson(const sim::FlightResult& r, const std::string& model,
                      const std::string& status = "");

//! Event table, injection conditions, margin and loads, on stdout.
void PrintFlightReport(const sim::FlightResult& r);

}  // namespace titan::client
