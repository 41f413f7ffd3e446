// titan-top fit-report: least-squares cubic-spline fits of a thrust/flow table and the paper's
// Table 2 metrics (sum of squared errors, % of maximum deviation, % difference in area), then
// those of every fit a mission makes at load time (its SRM splines and its mass-property
// polynomials), and how far the interpolant of its aerodynamic tables is from sequential PCHIP.

#include <cstdio>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "client/top_commands.h"
#include "common/math/cubic_spline.h"
#include "common/math/fit_report.h"
#include "common/math/spline_fit.h"
#include "common/mission/csv_table.h"
#include "common/mission/mission.h"
#include "common/util/command_line.h"
#include "common/util/data_paths.h"
#include "common/vehicle/vehicle.h"

namespace titan::client {

namespace {

void FitColumn(const mission::CsvTable& table, const std::string& x_name, const std::string& y_name,
               std::size_t knot_count, bool show_knots) {
  const auto& x = table.Column(x_name);
  const auto& y = table.Column(y_name);
  const auto knots = math::ChooseKnots(x, y, knot_count);
  const auto spline = math::FitLeastSquaresSpline(x, y, knots);
  const auto report = math::CompareFit(
      x, y, [&spline](double t) { return spline.Evaluate(t).value; }, knots.size());
  std::cout << report.Format("Cubic spline fit: " + y_name + " against " + x_name);
  if (y_name.starts_with("thrust")) {
    // The paper's Table 2, "Stage 0, SRM" row (its own table, 200+ points, 44 knots).
    std::cout << "Paper, Table 2, Stage 0 SRM thrust: sum of squared errors 2.861E-4, "
                 "% of max. deviation 2.860E-1, difference in area -2.274E-2 %\n";
  }
  std::cout << "\n";
  if (show_knots) {
    std::cout << "knots [" << x_name << "]:";
    for (double k : knots) std::printf(" %.3f", k);
    std::cout << "\n\n";
  }
}

// The aerodynamic tables of two and three axes: how far their cubic Hermite cells are from the
// sequential PCHIP of the same data.
void PrintAeroInterpolants(const vehicle::Vehicle& v) {
  std::cout << "Aerodynamic tables of two and three axes: cubic Hermite cells (the interpolant "
               "flown) against sequential PCHIP of the same data, at t = 1/4, 1/2, 3/4 of each "
               "axis inside every cell\n";
  for (int c = 0; c < vehicle::kConfigurationCount; ++c) {
    const auto configuration = static_cast<vehicle::Configuration>(c);
    const vehicle::AerodynamicsModel& aero = v.model(configuration).aerodynamics;
    for (int id = 0; id < vehicle::kAeroCoefficientCount; ++id) {
      const vehicle::AeroCoefficientTable& table = aero.table(id);
      const vehicle::InterpolantDifference d = table.DifferenceFromSequentialPchip();
      if (d.points == 0) continue;
      std::printf(
          "  %-15s %-12s %6d points: largest |difference| %.3e (%.3e of the table's range "
          "%.4g) at Mach %.3f, alpha %.2f deg, beta %.2f deg\n",
          vehicle::ConfigurationName(configuration), vehicle::AeroCoefficientName(id), d.points,
          d.largest, d.value_range > 0.0 ? d.largest / d.value_range : 0.0, d.value_range,
          d.at[vehicle::kMach], d.at[vehicle::kAlpha] * 180.0 / std::numbers::pi,
          d.at[vehicle::kBeta] * 180.0 / std::numbers::pi);
    }
  }
  std::cout << "\n";
}

}  // namespace

int RunFitReport(int argc, const char* const* argv) {
  const util::CommandLine cl(
      argc, argv, 2,
      {{"data", true, "data directory (default: $TITAN_DATA_DIR or the bundled data)", "DIR"},
       {"table", true, "CSV table (default: <data>/missions/titan4/srm_thrust.csv)", "FILE"},
       {"x", true, "abscissa column (default: time_s)", "NAME"},
       {"columns", true, "comma-separated columns to fit (default: thrust_vac_N,flow_kg_s)",
        "LIST"},
       {"knots", true, "spline knots per fit (default: 44, as in the paper)", "N"},
       {"show-knots", false, "print the chosen knot locations", ""},
       {"mission", true,
        "mission directory whose load-time fits (the SRM splines and the mass-property "
        "polynomials of every configuration) are printed after the table's (default: "
        "<data>/missions/titan4; 'none' for the table alone)",
        "DIR"},
       {"help", false, "show this help", ""}});
  if (cl.Has("help")) {
    std::cout << "Usage: titan-top fit-report [OPTIONS]\n\n" << cl.OptionsHelp();
    return 0;
  }
  if (!cl.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
  }
  const long knots = cl.GetInt("knots", 44);
  if (knots < 4) {
    throw std::invalid_argument("option --knots: " + std::to_string(knots) +
                                " is too few (a cubic spline fit needs at least 4)");
  }
  std::string path = cl.GetString("table", "");
  if (path.empty()) {
    path = util::ResolveDataDir(cl.GetString("data", ""), TITAN_DATA_DIR) +
           "/missions/titan4/srm_thrust.csv";
  }
  const auto table = mission::CsvTable::Read(path);
  std::cout << "Table " << path << ": " << table.rows() << " rows\n\n";
  const std::string columns = cl.GetString("columns", "thrust_vac_N,flow_kg_s");
  std::size_t start = 0;
  while (start <= columns.size()) {
    const std::size_t comma = columns.find(',', start);
    const std::string name =
        columns.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!name.empty()) {
      FitColumn(table, cl.GetString("x", "time_s"), name, static_cast<std::size_t>(knots),
                cl.Has("show-knots"));
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  const std::string mission_dir = cl.GetString("mission", "");
  if (mission_dir != "none") {
    const std::string dir =
        mission_dir.empty()
            ? util::ResolveDataDir(cl.GetString("data", ""), TITAN_DATA_DIR) + "/missions/titan4"
            : mission_dir;
    const mission::Mission mission = mission::LoadMission(dir);
    std::cout << "Mission " << mission.name() << " (" << dir
              << "): the fits made at load time, each against its own table\n\n";
    for (const auto& f : mission.fit_reports()) {
      std::cout << f.report.Format("Mission fit: " + f.label) << "\n";
    }
    PrintAeroInterpolants(mission.vehicle());
  }
  return 0;
}

}  // namespace titan::client
