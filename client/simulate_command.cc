// titan-top simulate: flies the mission once (6-DOF or 3-DOF) with a wind profile and prints the
// event table, the injection conditions and the loads; --json prints one JSON object instead.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "client/flight_report.h"
#include "client/top_commands.h"
#include "common/environment/wgs84.h"
#include "common/mission/mission.h"
#include "common/sim/flight3dof.h"
#include "common/sim/flight6dof.h"
#include "common/util/command_line.h"
#include "common/util/json.h"

namespace titan::client {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
}  // namespace

int RunSimulate(int argc, const char* const* argv) {
  std::vector<util::OptionSpec> specs = FlightInputOptions();
  const std::vector<util::OptionSpec> own = {
      {"model", true, "6dof or 3dof (default: 6dof)", "MODEL"},
      {"integrator", true, "rkl3, rk4 or cvodes (the tight reference; default: rkl3)", "NAME"},
      {"step", true, "integration step [s] (default: 0.5)", "S"},
      {"history", true, "write the time history (one row per step) to this CSV file", "FILE"},
      {"json", false, "print one JSON object instead of the report", ""},
      {"help", false, "show this help", ""}};
  specs.insert(specs.end(), own.begin(), own.end());
  const util::CommandLine cl(argc, argv, 2, specs);
  if (cl.Has("help")) {
    std::cout << "Usage: titan-top simulate [OPTIONS]\n\n" << cl.OptionsHelp();
    return 0;
  }
  if (!cl.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
  }
  const std::string model = ReadModelName(cl);
  sim::FlightOptions options;
  const std::string integrator = cl.GetString("integrator", "rkl3");
  if (integrator == "rk4") {
    options.integrator.tableau = sim::Rk4();
  } else if (integrator == "cvodes") {
    options.use_cvodes = true;
  } else if (integrator != "rkl3") {
    throw std::invalid_argument("option --integrator: '" + integrator +
                                "' is not rkl3, rk4 or cvodes");
  }
  options.integrator.nominal_step = cl.GetDouble("step", 0.5);
  if (!(options.integrator.nominal_step > 0.0) || options.integrator.nominal_step > 10.0) {
    throw std::invalid_argument("option --step: must be in (0, 10] s");
  }
  const FlightInputs inputs = LoadFlightInputs(cl, TITAN_DATA_DIR);
  const mission::Mission& mission = inputs.mission;
  const environment::WindProfile& wind = inputs.wind;
  const std::string& wind_file = inputs.wind_file;
  const std::string history_file = cl.GetString("history", "");

  const bool keep = !history_file.empty();
  const auto r = model == "6dof" ? sim::Fly6Dof(mission, &wind, options, keep)
                                 : sim::Fly3Dof(mission, &wind, options, keep);
  if (!history_file.empty()) {
    std::ofstream out(history_file);
    if (!out) throw std::invalid_argument("option --history: cannot write '" + history_file + "'");
    out << "time_s,altitude_m,speed_mps,mass_kg,mach,q_Pa,alpha_deg,beta_deg,thrust_N,"
           "axial_accel_mps2";
    if (model == "6dof") {
      out << ",q0,q1,q2,q3,p_dps,q_dps,r_dps,roll_error_deg,pitch_error_deg,yaw_error_deg,"
             "roll_cmd_deg,pitch_cmd_deg,yaw_cmd_deg,max_deflection_deg,limited,xi_pitch_mps,"
             "xi_yaw_mps,z_roll_deg_s,z_pitch_deg_s,z_yaw_deg_s";
    }
    out << "\n";
    for (const auto& s : r.history) {
      char line[512];
      std::snprintf(line, sizeof(line), "%.3f,%.2f,%.3f,%.2f,%.4f,%.2f,%.4f,%.4f,%.1f,%.4f", s.t,
                    s.altitude, s.v_I.norm(), s.mass, s.mach, s.dynamic_pressure, s.alpha * kDeg,
                    s.beta * kDeg, s.thrust, s.sensed_axial_acceleration);
      out << line;
      if (model == "6dof") {
        std::snprintf(line, sizeof(line),
                      ",%.9f,%.9f,%.9f,%.9f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%d,"
                      "%.5f,%.5f,%.6f,%.6f,%.6f",
                      s.q_IB[0], s.q_IB[1], s.q_IB[2], s.q_IB[3], s.w_B.x() * kDeg,
                      s.w_B.y() * kDeg, s.w_B.z() * kDeg, s.attitude_error_B.x() * kDeg,
                      s.attitude_error_B.y() * kDeg, s.attitude_error_B.z() * kDeg,
                      s.control.x() * kDeg, s.control.y() * kDeg, s.control.z() * kDeg,
                      s.max_deflection * kDeg, s.deflection_limited ? 1 : 0, s.pseudo_integral.x(),
                      s.pseudo_integral.y(), s.attitude_integral.x() * kDeg,
                      s.attitude_integral.y() * kDeg, s.attitude_integral.z() * kDeg);
        out << line;
      }
      out << "\n";
    }
  }
  if (cl.Has("json")) {
    std::cout << FlightJson(r, model).Dump() << "\n";
    return r.completed ? 0 : 1;
  }
  std::printf("Mission %s, wind %s, %s, %s at %.3g s\n\n", mission.name().c_str(),
              wind_file.c_str(), model.c_str(), integrator.c_str(),
              options.integrator.nominal_step);
  PrintFlightReport(r);
  if (!r.completed) {
    std::fprintf(stderr, "titan-top simulate: the flight failed: %s\n", r.message.c_str());
    return 1;
  }
  return 0;
}

}  // namespace titan::client
