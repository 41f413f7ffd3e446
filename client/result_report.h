#pragma once
// A titan::Result for people and for files: the JSON object of `--json` and `--out` (feet,
// pounds, nautical miles, psf and degrees at this edge, as titan-top simulate --json writes
// them, so the two compare field for field) and the printed report.

#include <cstdio>

#include "common/util/json.h"
#include "titan.h"

namespace titan::client {

//! What the client measured while waiting (added to the JSON under "client").
struct ClientTimings {
  long progress_messages = 0;    //!< progress messages received before the result
  double first_progress_s = -1;  //!< [s] request written to first progress (-1: none)
  double round_trip_s = 0.0;     //!< [s] request written to result received
  //! Replies for other clients that reached this one (0 while the writer-side filter works;
  //! they are ignored either way)
  long foreign_messages = 0;
};

util::Json ResultJson(const titan::Result& result, const ClientTimings& timings);

//! Events table, injection conditions, margin and loads (flight results), or the status and
//! message; to `out`.
void PrintReport(const titan::Result& result, std::FILE* out);

//! The result's time history as CSV (header t_s, altitude_m, mach, q_pa, alpha_deg, beta_deg,
//! thrust_n, mass_kg; one row per history row) to `path`. Throws std::runtime_error naming the
//! file if it cannot be written.
void WriteHistoryCsv(const titan::Result& result, const std::string& path);

//! Exit code of a result status: 0 CONVERGED or SIMULATED, 1 NOT_CONVERGED, INFEASIBLE or
//! FAILED, 2 REJECTED, 4 CANCELLED (1 for an unknown status).
int ExitCodeOf(const std::string& status);

}  // namespace titan::client
