// titan-top table6: the paper's Table 6 for a mission, with no wind and with a wind: the
// classical flow (3-DOF optimisation with alpha = beta = 0 over load relief, then the 6-DOF
// simulation of its controls), the 6-DOF optimisation with finite-difference partials seeded
// from the 3-DOF optimum, the same with NAVE partials, and the 3-DOF optimisation with the q-alpha
// and q-beta limits (which separates the constraint form from the model). The calm 3-DOF
// optimisations start from the mission's controls, the windy ones from the calm optimum of the same
// method (the day-of-launch update of the prelaunch design); each 6-DOF optimisation from the
// classical 3-DOF optimum of its column turned into rates. A table like the paper's beside its
// numbers; for every row the mission's constraints (q-alpha and q-beta limits included) judged on
// its controls flown in 6-DOF, and how fast each optimisation gained its margin. --json prints it
// all as one object.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "client/flight_report.h"
#include "client/report_units.h"
#include "client/top_commands.h"
#include "common/gnc/autopilot.h"
#include "common/sim/autopilot_schedule_design.h"
#include "common/targeting/classical_controls.h"
#include "common/targeting/nave_problem.h"
#include "common/targeting/solution_table.h"
#include "common/targeting/solver.h"
#include "common/targeting/trajectory_problem.h"
#include "common/util/command_line.h"
#include "common/util/json.h"

namespace titan::client {

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// One method in one wind.
struct Cell {
  std::string termination;  // of the optimisation; "SIMULATED" for the 6-DOF simulation
  double margin_lb = 0.0;   // of the method's own flight (its model)
  int iterations = 0;
  int evaluations = 0;
  double wall_s = 0.0;
  // The first iteration whose margin is within 5 % of the gain from the seed to the result,
  // and the first whose largest violation is within 5 % of the seed's; -1 if none.
  int iteration_95_margin = -1;
  int iteration_95_violation = -1;
  Eigen::VectorXd x;  // the controls [SI]
  // The mission's constraints (loads form) on x flown in 6-DOF (judged = false: not flown).
  bool judged = false;
  double margin_6dof_lb = 0.0;
  std::vector<targeting::ConstraintRow> constraints_6dof;
  double worst_in_tolerances = 0.0;  // largest violation / tolerance, 0 when all are met
  std::string worst_name;
  int nave_passes = -1;     // variational passes (NAVE rows only)
  int nave_fallbacks = -1;  // points whose Jacobian came from differences (NAVE rows only)
};

struct Method {
  const char* key;
  const char* name;
  double paper_calm_lb;  // the paper's Table 6 (NaN where it has no figure)
  double paper_wind_lb;
};

constexpr Method kMethods[] = {
    {"three_dof_classical", "Three-DOF optimization (alpha = beta = 0)", 2119.0, 2124.4},
    {"six_dof_of_three_dof", "Six-DOF simulation (three-DOF controls)", 2090.2, 2088.7},
    {"six_dof_central", "Six-DOF TOP, finite differencing partials", 2138.5, 2185.2},
    {"six_dof_nave", "Six-DOF TOP, NAVE partials", 2145.2, kNone},
    {"three_dof_loads", "Three-DOF optimization (q-alpha, q-beta limits)", kNone, kNone},
};
constexpr int kMethodCount = 5;
constexpr int kSixDofNave = 3;
constexpr int kThreeDofLoads = 4;

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Cell Optimise(const targeting::Problem& problem, const Eigen::VectorXd& seed,
              targeting::SolverOptions options, const std::string& label) {
  const auto start = std::chrono::steady_clock::now();
  options.clock_s = [start] { return Seconds(start); };
  options.progress = [&label](const targeting::IterationReport& r) {
    std::fprintf(stderr,
                 "%-34s iteration %3d  margin %9.2f lb  max violation %10.4g  evaluations %5d  "
                 "%7.1f s\n",
                 label.c_str(), r.iteration, r.objective / kLb, r.max_violation, r.evaluations,
                 r.elapsed_s);
  };
  const targeting::SolverSummary s = targeting::Solve(problem, seed, options);
  Cell c;
  c.termination = targeting::TerminationName(s.termination);
  c.margin_lb = s.at_x.objective / kLb;
  c.iterations = s.iterations;
  c.evaluations = s.evaluations;
  c.wall_s = s.wall_s;
  c.x = s.x;
  if (!s.history.empty()) {
    const auto& first = s.history.front();
    const double gain = s.at_x.objective - first.objective;
    for (const auto& r : s.history) {
      if (c.iteration_95_margin < 0 && r.objective - first.objective >= 0.95 * gain) {
        c.iteration_95_margin = r.iteration;
      }
      if (c.iteration_95_violation < 0 && r.max_violation <= 0.05 * first.max_violation) {
        c.iteration_95_violation = r.iteration;
      }
    }
  }
  return c;
}

// The mission's constraints on the cell's controls flown in 6-DOF (the loads problem's flight).
void JudgeIn6Dof(const mission::Mission& mission, const targeting::TrajectoryProblem& six_dof,
                 Cell* cell) {
  const sim::FlightResult flight = six_dof.Fly(cell->x);
  cell->judged = true;
  cell->margin_6dof_lb = flight.margin / kLb;
  const Eigen::VectorXd g = targeting::ConstraintValues(six_dof.spec(), mission, flight);
  cell->constraints_6dof = targeting::ConstraintRows(six_dof.spec(), g);
  for (const auto& row : cell->constraints_6dof) {
    const double over = std::max({row.lower - row.value, row.value - row.upper, 0.0});
    const double ratio = std::isnan(row.value) ? kNone : over / row.tolerance;
    if (!(ratio <= cell->worst_in_tolerances)) {
      cell->worst_in_tolerances = ratio;
      cell->worst_name = row.name;
    }
  }
}

util::Json CellJson(const Cell& c) {
  util::Json j = util::Json::Object();
  j["termination"] = c.termination;
  j["margin_lb"] = c.margin_lb;
  j["iterations"] = c.iterations;
  j["evaluations"] = c.evaluations;
  j["wall_s"] = c.wall_s;
  j["iteration_95_margin"] = c.iteration_95_margin;
  j["iteration_95_violation"] = c.iteration_95_violation;
  j["judged_in_6dof"] = c.judged;
  j["margin_6dof_lb"] = c.margin_6dof_lb;
  j["worst_6dof_in_tolerances"] = NumberOrNull(c.worst_in_tolerances);
  j["worst_6dof_constraint"] = c.worst_name;
  j["constraints_6dof"] = ConstraintRowsJson(c.constraints_6dof);
  util::Json x = util::Json::Array();
  for (Eigen::Index k = 0; k < c.x.size(); ++k) x.push_back(c.x[k]);
  j["x_si"] = std::move(x);
  if (c.nave_passes >= 0) {
    j["nave_passes"] = c.nave_passes;
    j["nave_fallbacks"] = c.nave_fallbacks;
  }
  return j;
}

std::string Figure(double v) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

}  // namespace

int RunTable6(int argc, const char* const* argv) {
  std::vector<util::OptionSpec> specs = FlightInputOptions("winds/severe.csv");
  const auto limits = SolverLimitOptions(200);
  specs.insert(specs.end(), limits.begin(), limits.end());
  specs.push_back({"json", false, "print one JSON object instead of the table", ""});
  specs.push_back({"help", false, "show this help", ""});
  const util::CommandLine cl(argc, argv, 2, specs);
  if (cl.Has("help")) {
    std::cout << "Usage: titan-top table6 [OPTIONS]\n\n"
                 "Runs the paper's Table 6 (five optimisations and a simulation in each "
                 "column; minutes on 2 cores).\n\n"
              << cl.OptionsHelp();
    return 0;
  }
  if (!cl.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
  }
  targeting::SolverOptions options;
  options.gradients.scheme = targeting::FiniteDifferenceOptions::kCentral;
  ReadSolverLimits(cl, 200, &options);

  // The windy column's wind is --wind, the severe profile unless given.
  const FlightInputs inputs = LoadFlightInputs(cl, TITAN_DATA_DIR, "winds/severe.csv");
  const mission::Mission& mission = inputs.mission;
  const auto loads = targeting::LoadTargetingSpec(mission, targeting::TargetingForm::kLoads);
  const auto classical =
      targeting::LoadTargetingSpec(mission, targeting::TargetingForm::kClassical);
  const gnc::AutopilotSchedule autopilot = sim::DesignAutopilot(mission, {});

  const auto start = std::chrono::steady_clock::now();
  Cell cells[kMethodCount][2];
  targeting::ClassicalControls fits[2];
  for (int column = 0; column < 2; ++column) {
    const environment::WindProfile* wind = column == 0 ? nullptr : &inputs.wind;
    const std::string where = column == 0 ? "no wind" : "wind";
    const targeting::TrajectoryProblem three_classical(mission, classical, wind,
                                                       targeting::FlightModel::k3Dof);
    const targeting::TrajectoryProblem three_loads(mission, loads, wind,
                                                   targeting::FlightModel::k3Dof);
    const targeting::TrajectoryProblem six(mission, loads, wind, targeting::FlightModel::k6Dof, {},
                                           &autopilot);
    Cell& c3 = cells[0][column];
    // The windy column starts from the calm column's optimum of the same method (the
    // day-of-launch update of the prelaunch design); the calm one from the mission's controls.
    c3 = Optimise(three_classical, column == 0 ? three_classical.Seed() : cells[0][0].x, options,
                  "3-DOF classical, " + where);
    // Its controls go to 6-DOF through the classical flow's transformation of the 3-DOF
    // attitude into open-loop rates (the next row), not as they are: inside load relief its
    // attitude is not their program.
    const targeting::ClassicalControls fitted =
        targeting::FitOpenLoopControls(classical, mission, three_classical.Fly(c3.x), c3.x);
    fits[column] = fitted;
    Cell& sim = cells[1][column];
    sim.termination = "SIMULATED";
    sim.x = fitted.x;
    sim.evaluations = 1;
    JudgeIn6Dof(mission, six, &sim);
    sim.margin_lb = sim.margin_6dof_lb;
    Cell& c6 = cells[2][column];
    c6 = Optimise(six, fitted.x, options, "6-DOF from 3-DOF, " + where);
    JudgeIn6Dof(mission, six, &c6);
    // The same optimisation with the NAVE partials (central differences at a point the
    // variational pass does not cover, counted).
    const targeting::NaveProblem six_nave(six, targeting::NaveOptionsFrom(options.gradients));
    const targeting::SolverOptions nave_solver = targeting::WithNaveGradients(options);
    Cell& cn = cells[kSixDofNave][column];
    cn = Optimise(six_nave, fitted.x, nave_solver, "6-DOF NAVE from 3-DOF, " + where);
    cn.nave_fallbacks = six_nave.counters().fallbacks;
    cn.nave_passes = six_nave.counters().passes;
    JudgeIn6Dof(mission, six, &cn);
    Cell& c3l = cells[kThreeDofLoads][column];
    c3l = Optimise(three_loads, column == 0 ? three_loads.Seed() : cells[kThreeDofLoads][0].x,
                   options, "3-DOF q-alpha limits, " + where);
    JudgeIn6Dof(mission, six, &c3l);
  }
  const double wall = Seconds(start);

  bool all_converged = true;
  for (int m = 0; m < kMethodCount; ++m) {
    for (int column = 0; column < 2; ++column) {
      const auto& t = cells[m][column].termination;
      all_converged = all_converged && (t == "CONVERGED" || t == "SIMULATED");
    }
  }

  if (cl.Has("json")) {
    util::Json j = util::Json::Object();
    j["mission"] = mission.name();
    j["wind"] = inputs.wind_file;
    j["wall_s"] = wall;
    util::Json rows = util::Json::Array();
    for (int m = 0; m < kMethodCount; ++m) {
      util::Json r = util::Json::Object();
      r["key"] = kMethods[m].key;
      r["name"] = kMethods[m].name;
      r["paper_calm_lb"] = NumberOrNull(kMethods[m].paper_calm_lb);
      r["paper_wind_lb"] = NumberOrNull(kMethods[m].paper_wind_lb);
      r["calm"] = CellJson(cells[m][0]);
      r["wind"] = CellJson(cells[m][1]);
      rows.push_back(std::move(r));
    }
    j["rows"] = std::move(rows);
    util::Json fit = util::Json::Array();
    for (const auto& f : fits) {
      util::Json o = util::Json::Object();
      o["segments"] = f.segments_fitted;
      o["clamped"] = f.clamped;
      o["max_pitch_error_deg"] = f.max_pitch_error * kDegPerRad;
      o["max_yaw_error_deg"] = f.max_yaw_error * kDegPerRad;
      fit.push_back(std::move(o));
    }
    j["classical_fit"] = std::move(fit);
    std::cout << j.Dump() << "\n";
    return all_converged ? 0 : 1;
  }

  std::printf("Table 6  Optimization performance: stage II propellant margin, lb\n");
  std::printf("Mission %s; with winds: %s\n\n", mission.name().c_str(), inputs.wind_file.c_str());
  std::printf("%-48s %10s %10s %10s %10s\n", "method", "no winds", "(paper)", "with winds",
              "(paper)");
  for (int m = 0; m < kMethodCount; ++m) {
    std::printf("%-48s %10s %10s %10s %10s\n", kMethods[m].name,
                Figure(cells[m][0].margin_lb).c_str(), Figure(kMethods[m].paper_calm_lb).c_str(),
                Figure(cells[m][1].margin_lb).c_str(), Figure(kMethods[m].paper_wind_lb).c_str());
  }
  std::printf(
      "\nEach method's controls flown in 6-DOF against the mission's constraints (q-alpha and "
      "q-beta limits included):\n\n");
  std::printf("%-48s %-6s %-16s %5s %6s %7s %9s %9s  %s\n", "method", "column", "termination",
              "iter", "evals", "wall s", "95% marg", "95% viol", "worst 6-DOF constraint");
  for (int m = 0; m < kMethodCount; ++m) {
    for (int column = 0; column < 2; ++column) {
      const Cell& c = cells[m][column];
      std::string worst = "all met";
      if (!c.judged) {
        worst = "(flown in 6-DOF as the next row)";
      } else if (c.worst_in_tolerances > 0.0 || std::isnan(c.worst_in_tolerances)) {
        worst = c.worst_name + " violated by " + Figure(c.worst_in_tolerances) + " tolerances";
      }
      std::printf("%-48s %-6s %-16s %5d %6d %7.1f %9d %9d  %s\n", kMethods[m].name,
                  column == 0 ? "calm" : "wind", c.termination.c_str(), c.iterations, c.evaluations,
                  c.wall_s, c.iteration_95_margin, c.iteration_95_violation, worst.c_str());
    }
  }
  for (int column = 0; column < 2; ++column) {
    std::printf(
        "\n%s: the 3-DOF attitude turned into open-loop rates over %d segments, largest "
        "residual pitch %.3f deg, yaw %.3f deg, %d values clamped to their bounds",
        column == 0 ? "No winds" : "With winds", fits[column].segments_fitted,
        fits[column].max_pitch_error * kDegPerRad, fits[column].max_yaw_error * kDegPerRad,
        fits[column].clamped);
  }
  std::printf("\n\n%.1f s in all\n", wall);
  return all_converged ? 0 : 1;
}

}  // namespace titan::client
