#pragma once
// The report of one flight, shared by titan-top simulate and optimize: the JSON object of
// `simulate --json` and the readable event table, injection conditions and loads.

#include <string>
#include <vector>

#include "common/environment/wind_profile.h"
#include "common/mission/mission.h"
#include "common/sim/flight3dof.h"
#include "common/targeting/solution_table.h"
#include "common/targeting/solver.h"
#include "common/util/command_line.h"
#include "common/util/json.h"

namespace titan::client {

//! The mission and wind of a command's --mission, --wind and --data options (defaults: the
//! bundled Titan IV mission and `default_wind` under the data directory).
struct FlightInputs {
  mission::Mission mission;
  environment::WindProfile wind;
  std::string wind_file;
};
//! The option specs of LoadFlightInputs: --mission, --wind (default_wind under the data
//! directory) and --data.
std::vector<util::OptionSpec> FlightInputOptions(const char* default_wind = "winds/calm.csv");

//! --model: "6dof" (the default) or "3dof"; throws std::invalid_argument naming the option.
std::string ReadModelName(const util::CommandLine& cl);
//! --threads: 1..64 (default 2); throws std::invalid_argument naming the option.
int ReadThreads(const util::CommandLine& cl);

//! The option specs of ReadSolverLimits.
std::vector<util::OptionSpec> SolverLimitOptions(int default_max_iterations);

//! --threads (1..64, default 2), --fd-step (in (0, 0.1], default 1e-6) and --max-iterations
//! (>= 0) into options; throws std::invalid_argument naming the option.
void ReadSolverLimits(const util::CommandLine& cl, int default_max_iterations,
                      targeting::SolverOptions* options);

//! `seed` with the controls of the JSON file given by option `option` ({"controls": {name:
//! value}}, each control's own unit) applied, or `seed` if the option is absent; throws
//! std::invalid_argument naming the file and the control.
Eigen::VectorXd ControlsFromOption(const util::CommandLine& cl, const std::string& option,
                                   const targeting::TargetingSpec& spec, Eigen::VectorXd seed);

//! v, or null where it is not finite (JSON has no infinity or NaN).
util::Json NumberOrNull(double v);

FlightInputs LoadFlightInputs(const util::CommandLine& cl, const char* bundled_data_dir,
                              const char* default_wind = "winds/calm.csv");

//! status ("SIMULATED" or "FAILED" unless given), message, model, events, poi, margin_lb, loads
//! (and the 6-DOF maxima), steps, derivative_evaluations.
util::Json FlightJson(const sim::FlightResult& r, const std::string& model,
                      const std::string& status = "");

//! Solution rows as JSON arrays: controls {name, unit, value, seed, lower, upper}, constraints
//! {name, unit, value (null if not finite), lower and upper (where finite), satisfied}.
util::Json ControlRowsJson(const std::vector<targeting::ControlRow>& rows);
util::Json ConstraintRowsJson(const std::vector<targeting::ConstraintRow>& rows);

//! Event table, injection conditions, margin and loads, on stdout.
void PrintFlightReport(const sim::FlightResult& r);

}  // namespace titan::client
