// titan-top optimize: maximises the stage II propellant margin of a mission over its targeting
// controls subject to its constraints (the mission file's "targeting" section), with SQP and
// finite-difference or NAVE partials in parallel; a progress line per iteration on stderr, a final
// report (controls, constraints, events, POI, margin), or one JSON object with --json.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "client/flight_report.h"
#include "client/report_units.h"
#include "client/top_commands.h"
#include "common/mission/mission.h"
#include "common/sim/flight6dof.h"
#include "common/targeting/nave_problem.h"
#include "common/targeting/solution_table.h"
#include "common/targeting/solver.h"
#include "common/targeting/trajectory_problem.h"
#include "common/util/command_line.h"
#include "common/util/json.h"

namespace titan::client {

int RunOptimize(int argc, const char* const* argv) {
  std::vector<util::OptionSpec> specs = FlightInputOptions();
  const std::vector<util::OptionSpec> own = {
      {"model", true, "6dof or 3dof (default: 6dof)", "MODEL"},
      {"form", true,
       "load constraints: loads (q-alpha, q-beta) or classical (|alpha|, |beta| over load "
       "relief; default: loads)",
       "NAME"},
      {"seeds", true, "JSON file {\"controls\": {name: value}} (default: the mission's)", "FILE"},
      {"gradients", true,
       "nave (the variational pass), or central or forward finite differences (default: nave; "
       "central for the 3-DOF classical form, which has no variational pass)",
       "NAME"},
      {"algorithm", true,
       "slsqp (SQP) or auglag (augmented Lagrangian around L-BFGS, a slower cross-check; "
       "default: slsqp)",
       "NAME"},
      {"json", false, "print one JSON object instead of the report", ""},
      {"help", false, "show this help", ""}};
  specs.insert(specs.end(), own.begin(), own.end());
  const auto limits = SolverLimitOptions(50);
  specs.insert(specs.end() - 2, limits.begin(), limits.end());
  const util::CommandLine cl(argc, argv, 2, specs);
  if (cl.Has("help")) {
    std::cout << "Usage: titan-top optimize [OPTIONS]\n\n" << cl.OptionsHelp();
    return 0;
  }
  if (!cl.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
  }
  const std::string model_name = ReadModelName(cl);
  const auto model =
      model_name == "6dof" ? targeting::FlightModel::k6Dof : targeting::FlightModel::k3Dof;
  const std::string form_name = cl.GetString("form", "loads");
  if (form_name != "loads" && form_name != "classical") {
    throw std::invalid_argument("option --form: '" + form_name + "' is not loads or classical");
  }
  targeting::SolverOptions options;
  // NAVE by default; the classical 3-DOF form (ideal load relief) has no variational pass.
  const bool classical_3dof = model == targeting::FlightModel::k3Dof && form_name == "classical";
  const std::string gradients = cl.GetString("gradients", classical_3dof ? "central" : "nave");
  if (gradients == "central" || gradients == "nave") {
    options.gradients.scheme = targeting::FiniteDifferenceOptions::kCentral;
  } else if (gradients == "forward") {
    options.gradients.scheme = targeting::FiniteDifferenceOptions::kForward;
  } else {
    throw std::invalid_argument("option --gradients: '" + gradients +
                                "' is not nave, central or forward");
  }
  const std::string algorithm = cl.GetString("algorithm", "slsqp");
  if (algorithm == "slsqp") {
    options.algorithm = targeting::SolverOptions::kSlsqp;
  } else if (algorithm == "auglag") {
    options.algorithm = targeting::SolverOptions::kAuglagLbfgs;
  } else {
    throw std::invalid_argument("option --algorithm: '" + algorithm + "' is not slsqp or auglag");
  }
  ReadSolverLimits(cl, 50, &options);

  const FlightInputs inputs = LoadFlightInputs(cl, TITAN_DATA_DIR);
  const mission::Mission& mission = inputs.mission;
  const environment::WindProfile& wind = inputs.wind;
  const std::string& wind_file = inputs.wind_file;
  const auto spec = targeting::LoadTargetingSpec(
      mission, form_name == "loads" ? targeting::TargetingForm::kLoads
                                    : targeting::TargetingForm::kClassical);
  const targeting::TrajectoryProblem problem(mission, spec, &wind, model);
  // NAVE: the variational passes on --threads threads, central differences (the same steps) at
  // the points the pass does not cover.
  std::optional<targeting::NaveProblem> nave;
  if (gradients == "nave") {
    nave.emplace(problem, targeting::NaveOptionsFrom(options.gradients));
    options = targeting::WithNaveGradients(std::move(options));
  }
  const targeting::Problem& solved = nave ? static_cast<const targeting::Problem&>(*nave) : problem;
  const Eigen::VectorXd seed = ControlsFromOption(cl, "seeds", spec, problem.Seed());

  const auto start = std::chrono::steady_clock::now();
  options.clock_s = [start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  options.progress = [](const targeting::IterationReport& r) {
    std::fprintf(stderr,
                 "iteration %3d  margin %9.2f lb  max violation %10.4g  step %9.3g  "
                 "evaluations %5d  %7.1f s\n",
                 r.iteration, r.objective / kLb, r.max_violation, r.step_norm, r.evaluations,
                 r.elapsed_s);
  };
  const targeting::SolverSummary summary = targeting::Solve(solved, seed, options);
  const sim::FlightResult flight = problem.Fly(summary.x);
  const Eigen::VectorXd g = targeting::ConstraintValues(spec, mission, flight);
  const std::string termination = targeting::TerminationName(summary.termination);
  const auto control_rows = targeting::ControlRows(spec, seed, summary.x);
  const auto constraint_rows = targeting::ConstraintRows(spec, g);

  if (cl.Has("json")) {
    util::Json j = FlightJson(flight, model_name, termination);
    j["controls"] = ControlRowsJson(control_rows);
    j["constraints"] = ConstraintRowsJson(constraint_rows);
    j["iterations"] = summary.iterations;
    j["evaluations"] = summary.evaluations;
    j["failed_trial_points"] = summary.failed_trial_points;
    j["objective_scale"] = options.objective_scale;
    j["gradients"] = gradients;
    if (nave) {
      const auto c = nave->counters();
      j["nave_jacobians"] = c.gradients;
      j["nave_jacobians_kept"] = c.kept;
      j["nave_passes"] = c.passes;
      j["nave_width"] = c.width;
      j["nave_fallbacks"] = c.fallbacks;
      j["nave_fallback_trajectories"] = c.fallback_evaluations;
    }
    j["wall_s"] = summary.wall_s;
    j["termination"] = termination;
    j["termination_message"] = summary.termination_message;
    // JSON has no infinity: a rank-deficient Jacobian's condition number is null.
    j["condition_before"] = NumberOrNull(summary.condition_before);
    j["condition_after"] = NumberOrNull(summary.condition_after);
    std::cout << j.Dump() << "\n";
  } else {
    std::printf("Mission %s, wind %s, %s, %s\n\n", mission.name().c_str(), wind_file.c_str(),
                model_name.c_str(), nave ? "NAVE partials" : (gradients + " differences").c_str());
    std::printf("%s: %s\n", termination.c_str(), summary.termination_message.c_str());
    std::printf(
        "%d iterations, %d %s, %.1f s; constraint Jacobian condition %.3g -> "
        "%.3g with the scaling\n\n",
        summary.iterations, summary.evaluations,
        nave ? "evaluations (values and Jacobians)" : "trajectories", summary.wall_s,
        summary.condition_before, summary.condition_after);
    if (nave) {
      const auto c = nave->counters();
      std::printf(
          "NAVE: %d Jacobians (%d kept from the passes of the point's value) from %d "
          "variational passes of %d directions; %d points by central differences (%d "
          "trajectories)\n\n",
          c.gradients, c.kept, c.passes, c.width, c.fallbacks, c.fallback_evaluations);
    }
    std::printf("%-26s %14s %14s %14s %14s  %s\n", "control", "seed", "value", "lower", "upper",
                "unit");
    for (const auto& row : control_rows) {
      std::printf("%-26s %14.6g %14.6g %14.6g %14.6g  %s\n", row.name.c_str(), row.seed, row.value,
                  row.lower, row.upper, row.unit.c_str());
    }
    std::printf("\n%-26s %14s %14s %14s  %-6s %s\n", "constraint", "value", "lower", "upper", "met",
                "unit");
    for (const auto& row : constraint_rows) {
      std::printf("%-26s %14.6g %14.6g %14.6g  %-6s %s\n", row.name.c_str(), row.value, row.lower,
                  row.upper, row.satisfied ? "yes" : "NO", row.unit.c_str());
    }
    std::printf("\n");
    PrintFlightReport(flight);
  }
  if (summary.termination == targeting::SolverSummary::kFailure) return 1;
  return summary.termination == targeting::SolverSummary::kConverged && summary.feasible ? 0 : 1;
}

}  // namespace titan::client
