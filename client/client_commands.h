#pragma once
// The commands of titan-client. Each takes the parsed command line and returns the process
// exit code: 0 converged or simulated (status: servers found; cancel: cancelled), 1 not
// converged, infeasible or failed, 2 bad input or rejected, 3 no server or a timeout,
// 4 cancelled. Bad input throws std::invalid_argument (exit 2).

#include "common/util/command_line.h"

namespace titan::client {

int RunStatus(const util::CommandLine& cl);
//! simulate (optimize = false) or optimize: sends one targeting request and waits for its result.
int RunSubmit(const util::CommandLine& cl, bool optimize);
//! cancel REQUEST_ID: asks every server to cancel the request; waits for its answer.
int RunCancel(const util::CommandLine& cl);
//! latency: times --count simulate round trips and prints the service's overhead.
int RunLatency(const util::CommandLine& cl);

}  // namespace titan::client
