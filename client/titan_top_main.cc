// titan-top: the engine's command line. Uses titan::core directly (no DDS): curve-fit reports
// of the bundled tables, the atmosphere model, and (as they land) simulation and optimisation.

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "client/plot_command.h"
#include "client/top_commands.h"
#include "common/util/command_line.h"

namespace {

constexpr const char* kUsage =
    "Usage: titan-top COMMAND [OPTIONS]\n"
    "\n"
    "The six-DOF trajectory targeting engine, run locally (no server).\n"
    "\n"
    "Commands:\n"
    "  fit-report   Fit the SRM thrust and flow table with a least-squares cubic spline and\n"
    "               print the paper's Table 2 accuracy metrics.\n"
    "  atmosphere   Print the US Standard Atmosphere 1976 along an altitude grid, with the\n"
    "               fast curve fit beside it and the fit's measured error.\n"
    "  simulate     Fly the bundled Titan IV mission (or --mission DIR) with a wind profile:\n"
    "               event table, injection conditions, margin and loads (--json for JSON);\n"
    "               6-DOF by default, --model 3dof for the point-mass flight.\n"
    "  autopilot    Design the autopilot's gain schedule along the calm flight and print\n"
    "               every design point: plants, gains, poles and stability margins.\n"
    "  optimize     Maximise the stage II propellant margin over the mission's targeting\n"
    "               controls subject to its constraints (SQP, finite differences in parallel).\n"
    "  table6       The paper's Table 6: 3-DOF optimisation, 6-DOF simulation of its controls,\n"
    "               6-DOF optimisation, without and with a wind (minutes).\n"
    "  plot         Draw one figure (PNG and SVG, gnuplot): thrust-fit (Fig. 2), wind\n"
    "               (Fig. 4), alpha (Fig. 5), pitch-rate (Fig. 6), loads, convergence;\n"
    "               from its own flights and fits, or from history files.\n"
    "  dossier      Rerun the validation: the report with Tables 2, 4, 5 and 6 beside the\n"
    "               paper's, and its figures, into --out DIR (--quick: short optimisations).\n"
    "  partials     NAVE partials of the constraints and the margin (the variational pass\n"
    "               of the flight) beside central differences, with their agreement and cost.\n"
    "  jacobian     The constraint Jacobian and the margin's gradient at one point (the\n"
    "               mission's controls or --controls FILE) by NAVE, central or forward\n"
    "               differences (--json for JSON).\n"
    "\n"
    "Run 'titan-top COMMAND --help' for a command's options.\n"
    "Exit codes: 0 success, 1 the job failed (a flight that did not reach orbit, an\n"
    "optimisation that did not converge to a feasible point),\n"
    "2 bad arguments or input files.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "titan-top " << titan::client::kVersion << "\n";
    return 0;
  }
  try {
    if (command == "fit-report") return titan::client::RunFitReport(argc, argv);
    if (command == "atmosphere") return titan::client::RunAtmosphere(argc, argv);
    if (command == "simulate") return titan::client::RunSimulate(argc, argv);
    if (command == "autopilot") return titan::client::RunAutopilot(argc, argv);
    if (command == "optimize") return titan::client::RunOptimize(argc, argv);
    if (command == "table6") return titan::client::RunTable6(argc, argv);
    if (command == "partials") return titan::client::RunPartials(argc, argv);
    if (command == "jacobian") return titan::client::RunJacobian(argc, argv);
    if (command == "plot") return titan::client::RunPlot(argc, argv, true);
    if (command == "dossier") return titan::client::RunDossier(argc, argv);
    std::cerr << "titan-top: unknown command '" << command << "'\n\n" << kUsage;
    return 2;
  } catch (const std::invalid_argument& e) {
    // Bad arguments or input files.
    std::cerr << "titan-top " << command << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "titan-top " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}
