// titan-top jacobian: the constraint Jacobian and the margin's gradient of the mission's
// targeting problem at one point (the mission's controls or those of a --controls file), by the
// variational pass (NAVE) or by central or forward differences. Entries NAVE does not cover are
// left empty (null in JSON) and listed, never filled in by differences.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "client/flight_report.h"
#include "client/top_commands.h"
#include "common/targeting/finite_differences.h"
#include "common/targeting/nave_partials.h"
#include "common/targeting/solution_table.h"
#include "common/targeting/trajectory_problem.h"
#include "common/util/command_line.h"
#include "common/util/json.h"

namespace titan::client {

namespace {

// The derivatives of one point, SI (spec order); NaN where not covered.
struct JacobianAtPoint {
  Eigen::VectorXd constraints;  // [SI]
  double objective = 0.0;       // the margin [kg]
  Eigen::MatrixXd jacobian;     // d constraint_i / d control_j [SI / SI]
  Eigen::VectorXd gradient;     // d margin / d control_j [kg / SI]
  std::vector<bool> row_covered;
  bool objective_covered = true;
  std::vector<bool> column_covered;
  int trajectories = 0;
};

JacobianAtPoint ByNave(const targeting::TrajectoryProblem& problem, const Eigen::VectorXd& x,
                       int threads) {
  // One thread per pass, at most `threads` at a time, the width chosen for them.
  targeting::FiniteDifferenceOptions::ParallelFor parallel;
  if (threads > 1) parallel = targeting::ThreadPerTaskExecutor(threads);
  targeting::NavePartialsOptions options;
  options.threads = threads;
  const targeting::NavePartials p = targeting::ComputeNavePartials(problem, x, parallel, options);
  JacobianAtPoint out;
  out.constraints = p.constraints;
  out.objective = p.objective;
  out.jacobian = p.jacobian;
  out.gradient = p.jacobian_objective;
  out.row_covered = p.constraint_covered;
  out.objective_covered = p.objective_covered;
  out.column_covered = p.control_covered;
  out.trajectories = p.passes;
  return out;
}

JacobianAtPoint ByDifferences(const targeting::TrajectoryProblem& problem, const Eigen::VectorXd& x,
                              const targeting::FiniteDifferenceOptions& options) {
  const targeting::Evaluation at_x = problem.Evaluate(x);
  std::string why;
  if (!targeting::CheckEvaluation(at_x, static_cast<int>(problem.constraints().size()), &why)) {
    throw std::runtime_error("the flight at the controls cannot be differenced: " + why);
  }
  const targeting::FiniteDifferenceResult r =
      targeting::FiniteDifferenceJacobian(problem, x, at_x, options);
  if (!r.ok) throw std::runtime_error("finite differences: " + r.message);
  JacobianAtPoint out;
  out.constraints = at_x.constraints;
  out.objective = at_x.objective;
  out.jacobian = r.d_constraints;
  out.gradient = r.d_objective;
  out.row_covered.assign(problem.spec().constraints.size(), true);
  out.column_covered.assign(problem.spec().controls.size(), true);
  out.trajectories = r.evaluations + 1;
  return out;
}

// An entry in the constraint's unit per the control's unit, NaN where not covered.
double Entry(const JacobianAtPoint& d, const targeting::TargetingSpec& spec, std::size_t i,
             std::size_t j) {
  if (!d.row_covered[i] || !d.column_covered[j]) return std::nan("");
  return d.jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) *
         spec.controls[j].unit_factor / spec.constraints[i].unit_factor;
}

// A gradient entry in kg per the control's unit, NaN where not covered.
double GradientEntry(const JacobianAtPoint& d, const targeting::TargetingSpec& spec,
                     std::size_t j) {
  if (!d.objective_covered || !d.column_covered[j]) return std::nan("");
  return d.gradient[static_cast<Eigen::Index>(j)] * spec.controls[j].unit_factor;
}

std::string UnitOrDash(const std::string& unit) { return unit.empty() ? "-" : unit; }

}  // namespace

int RunJacobian(int argc, const char* const* argv) {
  std::vector<util::OptionSpec> specs = FlightInputOptions();
  const std::vector<util::OptionSpec> own = {
      {"method", true, "nave (the variational pass), central or forward differences (required)",
       "NAME"},
      {"controls", true,
       "JSON file {\"controls\": {name: value}} in the controls' own units, as optimize's "
       "--seeds (default: the mission's controls)",
       "FILE"},
      {"model", true, "6dof or 3dof (default: 6dof)", "MODEL"},
      {"threads", true, "threads for the passes or the differences (default: 2)", "N"},
      {"fd-step", true,
       "finite-difference step as a fraction of each control's scale (default: 1e-6; central "
       "and forward)",
       "F"},
      {"json", false, "print one JSON object instead of the table", ""},
      {"help", false, "show this help", ""}};
  specs.insert(specs.end(), own.begin(), own.end());
  const util::CommandLine cl(argc, argv, 2, specs);
  if (cl.Has("help")) {
    std::cout
        << "Usage: titan-top jacobian --method nave|central|forward [OPTIONS]\n\n"
           "The Jacobian of the targeting constraints and the gradient of the margin with\n"
           "respect to the controls at one point: the mission's controls, or those of\n"
           "--controls. nave: the variational pass of the flight (every control; the rows of a\n"
           "flight that missed its cutoff are not covered: those entries are null and listed\n"
           "under not_covered, never filled in by differences); central or\n"
           "forward: finite differences of the same problem.\n\n"
           "Units: the controls and constraints in their own units (those of the mission file,\n"
           "as optimize prints them and --controls reads them), the margin in kg; a Jacobian\n"
           "entry is in the constraint's unit per the control's unit, a gradient entry in kg\n"
           "per the control's unit (JSON: \"units\").\n\n"
        << cl.OptionsHelp();
    return 0;
  }
  if (!cl.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
  }
  if (!cl.Has("method")) {
    throw std::invalid_argument("option --method: required (nave, central or forward)");
  }
  const std::string method = cl.GetString("method", "");
  if (method != "nave" && method != "central" && method != "forward") {
    throw std::invalid_argument("option --method: '" + method +
                                "' is not nave, central or forward");
  }
  const std::string model_name = ReadModelName(cl);
  const int threads = ReadThreads(cl);
  targeting::FiniteDifferenceOptions fd;
  fd.scheme = method == "forward" ? targeting::FiniteDifferenceOptions::kForward
                                  : targeting::FiniteDifferenceOptions::kCentral;
  fd.threads = threads;
  // The solver's default step (client/flight_report.cc, ReadSolverLimits).
  fd.relative_step = cl.GetDouble("fd-step", 1e-6);
  if (!(fd.relative_step > 0.0) || fd.relative_step > 0.1) {
    throw std::invalid_argument("option --fd-step: must be in (0, 0.1]");
  }
  const FlightInputs inputs = LoadFlightInputs(cl, TITAN_DATA_DIR);
  const auto spec = targeting::LoadTargetingSpec(inputs.mission);
  const targeting::TrajectoryProblem problem(
      inputs.mission, spec, &inputs.wind,
      model_name == "6dof" ? targeting::FlightModel::k6Dof : targeting::FlightModel::k3Dof);
  const Eigen::VectorXd x = ControlsFromOption(cl, "controls", spec, problem.Seed());

  const auto start = std::chrono::steady_clock::now();
  const JacobianAtPoint d =
      method == "nave" ? ByNave(problem, x, threads) : ByDifferences(problem, x, fd);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t m = spec.constraints.size();
  const std::size_t n = spec.controls.size();

  if (cl.Has("json")) {
    util::Json j = util::Json::Object();
    j["method"] = method;
    j["model"] = model_name;
    j["wind"] = inputs.wind_file;
    util::Json controls = util::Json::Object();
    util::Json control_units = util::Json::Object();
    for (std::size_t k = 0; k < n; ++k) {
      controls[spec.controls[k].name] =
          x[static_cast<Eigen::Index>(k)] / spec.controls[k].unit_factor;
      control_units[spec.controls[k].name] = spec.controls[k].unit;
    }
    j["controls"] = std::move(controls);
    util::Json constraints = util::Json::Object();
    util::Json constraint_units = util::Json::Object();
    for (std::size_t i = 0; i < m; ++i) {
      constraints[spec.constraints[i].name] = NumberOrNull(
          d.constraints[static_cast<Eigen::Index>(i)] / spec.constraints[i].unit_factor);
      constraint_units[spec.constraints[i].name] = spec.constraints[i].unit;
    }
    j["constraints"] = std::move(constraints);
    j["objective"] = NumberOrNull(d.objective);
    util::Json jacobian = util::Json::Object();
    for (std::size_t i = 0; i < m; ++i) {
      util::Json row = util::Json::Object();
      for (std::size_t k = 0; k < n; ++k) {
        row[spec.controls[k].name] = NumberOrNull(Entry(d, spec, i, k));
      }
      jacobian[spec.constraints[i].name] = std::move(row);
    }
    j["jacobian"] = std::move(jacobian);
    util::Json gradient = util::Json::Object();
    for (std::size_t k = 0; k < n; ++k) {
      gradient[spec.controls[k].name] = NumberOrNull(GradientEntry(d, spec, k));
    }
    j["gradient"] = std::move(gradient);
    util::Json rows = util::Json::Array();
    for (std::size_t i = 0; i < m; ++i) {
      if (!d.row_covered[i]) rows.push_back(spec.constraints[i].name);
    }
    if (!d.objective_covered) rows.push_back("objective");
    util::Json columns = util::Json::Array();
    for (std::size_t k = 0; k < n; ++k) {
      if (!d.column_covered[k]) columns.push_back(spec.controls[k].name);
    }
    util::Json not_covered = util::Json::Object();
    not_covered["rows"] = std::move(rows);
    not_covered["columns"] = std::move(columns);
    j["not_covered"] = std::move(not_covered);
    util::Json units = util::Json::Object();
    units["controls"] = std::move(control_units);
    units["constraints"] = std::move(constraint_units);
    units["objective"] = "kg";
    units["jacobian"] = "constraint unit per control unit";
    units["gradient"] = "kg per control unit";
    j["units"] = std::move(units);
    if (method != "nave") j["relative_step"] = fd.relative_step;
    j["trajectories"] = d.trajectories;
    j["wall_s"] = wall_s;
    std::cout << j.Dump() << "\n";
    return 0;
  }

  std::printf("Mission %s, wind %s, %s: %s\n", inputs.mission.name().c_str(),
              inputs.wind_file.c_str(), model_name.c_str(),
              method == "nave" ? "NAVE partials (the variational pass)"
                               : (method + " differences, relative step " +
                                  util::Json::FormatNumber(fd.relative_step))
                                     .c_str());
  std::printf("%d %s in %.3f s\n\n", d.trajectories,
              method == "nave" ? "passes (flights with jets)" : "trajectories", wall_s);
  std::printf("%-5s %-26s %14s  %s\n", "", "control", "value", "unit");
  for (std::size_t k = 0; k < n; ++k) {
    std::printf("x%-4zu %-26s %14.7g  %s%s\n", k + 1, spec.controls[k].name.c_str(),
                x[static_cast<Eigen::Index>(k)] / spec.controls[k].unit_factor,
                UnitOrDash(spec.controls[k].unit).c_str(),
                d.column_covered[k] ? "" : "  (not covered)");
  }
  std::printf("\n%-5s %-26s %14s  %s\n", "", "constraint", "value", "unit");
  for (std::size_t i = 0; i < m; ++i) {
    std::printf("g%-4zu %-26s %14.7g  %s%s\n", i + 1, spec.constraints[i].name.c_str(),
                d.constraints[static_cast<Eigen::Index>(i)] / spec.constraints[i].unit_factor,
                UnitOrDash(spec.constraints[i].unit).c_str(),
                d.row_covered[i] ? "" : "  (not covered)");
  }
  std::printf("%-5s %-26s %14.7g  kg%s\n", "", "margin (objective)", d.objective,
              d.objective_covered ? "" : "  (not covered)");
  std::printf(
      "\nd g_i / d x_j in the constraint's unit per the control's unit, d margin / d x_j in kg\n"
      "per the control's unit; '-' not covered\n\n");
  std::printf("%-26s", "control");
  for (std::size_t i = 0; i < m; ++i) std::printf("         g%-2zu", i + 1);
  std::printf(" %11s\n", "margin");
  const auto cell = [](double v) {
    if (std::isfinite(v)) {
      std::printf(" %+11.4e", v);
    } else {
      std::printf(" %11s", "-");
    }
  };
  for (std::size_t k = 0; k < n; ++k) {
    std::printf("%-26s", spec.controls[k].name.c_str());
    for (std::size_t i = 0; i < m; ++i) cell(Entry(d, spec, i, k));
    cell(GradientEntry(d, spec, k));
    std::printf("\n");
  }
  return 0;
}

}  // namespace titan::client
