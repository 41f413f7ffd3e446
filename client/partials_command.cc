// titan-top partials: the NAVE partials of the mission's constraints and margin with respect to
// its controls (the variational pass of the flight), beside central differences of the same
// problem at a sweep of steps, with their agreement and the cost of each.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "client/flight_report.h"
#include "client/top_commands.h"
#include "common/targeting/nave_partials.h"
#include "common/targeting/solution_table.h"
#include "common/targeting/trajectory_problem.h"
#include "common/util/command_line.h"
#include "common/util/json.h"

namespace titan::client {

namespace {

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double> ParseSteps(const std::string& text) {
  std::vector<double> steps;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !(v > 0.0 && v <= 0.1)) {
      throw std::invalid_argument("option --steps: '" + item +
                                  "' is not a relative step in (0, 0.1]");
    }
    steps.push_back(v);
  }
  if (steps.empty()) throw std::invalid_argument("option --steps: no step given");
  return steps;
}

// A check row's name: the constraint's, or "margin" for the objective.
std::string RowName(const targeting::TargetingSpec& spec, std::size_t row) {
  return row < spec.constraints.size() ? spec.constraints[row].name : "margin";
}

}  // namespace

int RunPartials(int argc, const char* const* argv) {
  std::vector<util::OptionSpec> specs = FlightInputOptions();
  const std::vector<util::OptionSpec> own = {
      {"model", true, "6dof or 3dof (default: 6dof)", "MODEL"},
      {"controls", true,
       "JSON file {\"controls\": {name: value}} in the controls' own units, as optimize's "
       "--seeds (default: the mission's controls)",
       "FILE"},
      {"steps", true,
       "relative steps of the central differences, comma separated (default: 0.1,0.01,0.001)",
       "LIST"},
      {"threads", true, "threads for the passes and the differences (default: 2)", "N"},
      {"json", false, "print one JSON object instead of the table", ""},
      {"help", false, "show this help", ""}};
  specs.insert(specs.end(), own.begin(), own.end());
  const util::CommandLine cl(argc, argv, 2, specs);
  if (cl.Has("help")) {
    std::cout << "Usage: titan-top partials [OPTIONS]\n\n"
                 "NAVE partials of the constraints and the margin with respect to the controls\n"
                 "(the stage 0 rates, the stage I aim and the stage II cutoff), from the\n"
                 "variational pass of the whole flight at the mission's controls (or those of\n"
                 "--controls), beside central differences. Partials in SI units. Exit 1 if an\n"
                 "entry disagrees.\n\n"
              << cl.OptionsHelp();
    return 0;
  }
  if (!cl.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
  }
  const std::string model_name = ReadModelName(cl);
  const int threads = ReadThreads(cl);
  const std::vector<double> steps = ParseSteps(cl.GetString("steps", "0.1,0.01,0.001"));
  const FlightInputs inputs = LoadFlightInputs(cl, TITAN_DATA_DIR);
  const auto spec = targeting::LoadTargetingSpec(inputs.mission);
  const targeting::TrajectoryProblem problem(
      inputs.mission, spec, &inputs.wind,
      model_name == "6dof" ? targeting::FlightModel::k6Dof : targeting::FlightModel::k3Dof);
  const Eigen::VectorXd x = ControlsFromOption(cl, "controls", spec, problem.Seed());

  targeting::FiniteDifferenceOptions base;
  base.threads = threads;
  targeting::FiniteDifferenceOptions::ParallelFor parallel;
  if (threads > 1) parallel = targeting::ThreadPerTaskExecutor(threads);
  auto start = std::chrono::steady_clock::now();
  targeting::NavePartialsOptions nave_options;
  nave_options.threads = threads;
  const targeting::NavePartials nave =
      targeting::ComputeNavePartials(problem, x, parallel, nave_options);
  const double nave_s = Since(start);
  start = std::chrono::steady_clock::now();
  const targeting::PartialCheck check = targeting::CheckNavePartials(problem, x, nave, steps, base);
  const double central_s = Since(start);
  const int disagree = static_cast<int>(check.entries.size()) - check.within_relative -
                       check.within_spread - check.within_loose;

  if (cl.Has("json")) {
    util::Json j = util::Json::Object();
    j["model"] = model_name;
    j["wind"] = inputs.wind_file;
    j["nave_passes"] = nave.passes;
    j["nave_width"] = nave.width;
    j["nave_s"] = nave_s;
    j["central_trajectories"] = check.evaluations;
    j["central_s"] = central_s;
    util::Json s = util::Json::Array();
    for (double v : steps) s.push_back(v);
    j["relative_steps"] = std::move(s);
    j["entries"] = static_cast<double>(check.entries.size());
    j["within_relative"] = check.within_relative;
    j["within_spread"] = check.within_spread;
    j["within_loose"] = check.within_loose;
    j["worst_loose"] = check.worst_loose;
    j["disagree"] = disagree;
    j["worst_relative"] = check.worst_relative;
    util::Json rows = util::Json::Array();
    for (const auto& e : check.entries) {
      util::Json r = util::Json::Object();
      r["constraint"] = RowName(spec, e.constraint);
      r["control"] = spec.controls[e.control].name;
      r["nave"] = e.nave;
      util::Json c = util::Json::Array();
      for (double v : e.central) c.push_back(v);
      r["central"] = std::move(c);
      r["best_relative"] = NumberOrNull(e.best_relative);
      r["spread"] = e.spread;
      r["agrees"] = e.agrees;
      r["agrees_loosely"] = e.agrees_loosely;
      rows.push_back(std::move(r));
    }
    j["rows"] = std::move(rows);
    std::cout << j.Dump() << "\n";
  } else {
    std::printf("Mission %s, wind %s, %s: NAVE partials against central differences\n",
                inputs.mission.name().c_str(), inputs.wind_file.c_str(), model_name.c_str());
    std::printf(
        "(SI units of the constraint, and kg for the margin, per SI unit of the control)\n\n");
    std::printf("%-24s %-22s %16s %16s %10s %10s\n", "constraint", "control", "NAVE", "central",
                "best rel", "spread");
    for (const auto& e : check.entries) {
      std::printf("%-24s %-22s %+16.9e %+16.9e %10.1e %10.1e%s\n",
                  RowName(spec, e.constraint).c_str(), spec.controls[e.control].name.c_str(),
                  e.nave, e.central[e.central.size() / 2], e.best_relative, e.spread,
                  e.agrees ? "" : (e.agrees_loosely ? "  (within 5e-3 only)" : "  DISAGREES"));
    }
    std::printf(
        "\n%zu entries: %d within %.0e relative of central differences (worst %.1e), %d within "
        "the differences' spread over the steps, %d within %.0e only (worst %.1e), %d "
        "disagree\n",
        check.entries.size(), check.within_relative, targeting::PartialCheck::kAgreement,
        check.worst_relative, check.within_spread, check.within_loose,
        targeting::PartialCheck::kLooseAgreement, check.worst_loose, disagree);
    std::printf(
        "NAVE: %d passes of %d directions in %.3f s; central differences: %d trajectories in "
        "%.3f s\n",
        nave.passes, nave.width, nave_s, check.evaluations, central_s);
  }
  return disagree == 0 ? 0 : 1;
}

}  // namespace titan::client
