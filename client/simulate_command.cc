// titan-top simulate: flies the mission once (3-DOF for now) with a wind profile and prints the
// event table, the injection conditions and the loads; --json prints one JSON object instead.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "client/top_commands.h"
#include "common/environment/wgs84.h"
#include "common/math/orbital_elements.h"
#include "common/mission/mission.h"
#include "common/mission/wind_file.h"
#include "common/sim/flight3dof.h"
#include "common/util/command_line.h"
#include "common/util/data_paths.h"
#include "common/util/json.h"

namespace titan::client {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kNmi = 1852.0;
constexpr double kLb = 0.45359237;
constexpr double kPsf = 47.880258980335843;

struct Poi {
  double perigee_nmi, apogee_nmi, inclination_deg, raan_deg, arg_perigee_deg;
};

Poi PoiOf(const sim::FlightSample& s) {
  const auto el = math::OrbitalElementsFromState(s.p_I, s.v_I);
  return {el.perigee_altitude / kNmi, el.apogee_altitude / kNmi, el.inclination * kDeg,
          el.longitude_of_ascending_node * kDeg, el.argument_of_perigee * kDeg};
}

}  // namespace

int RunSimulate(int argc, const char* const* argv) {
  const util::CommandLine cl(
      argc, argv, 2,
      {{"mission", true, "mission directory (default: <data>/missions/titan4)", "DIR"},
       {"wind", true, "wind file, CSV or TEXT:LIST sounding (default: <data>/winds/calm.csv)",
        "FILE"},
       {"data", true, "data directory (default: $TITAN_DATA_DIR or the bundled data)", "DIR"},
       {"model", true, "3dof (6dof arrives with the rotational dynamics)", "MODEL"},
       {"integrator", true, "rkl3, rk4 or cvodes (the tight reference; default: rkl3)", "NAME"},
       {"step", true, "integration step [s] (default: 0.5)", "S"},
       {"history", true, "write the time history (one row per step) to this CSV file", "FILE"},
       {"json", false, "print one JSON object instead of the report", ""},
       {"help", false, "show this help", ""}});
  if (cl.Has("help")) {
    std::cout << "Usage: titan-top simulate [OPTIONS]\n\n" << cl.OptionsHelp();
    return 0;
  }
  if (!cl.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
  }
  const std::string model = cl.GetString("model", "3dof");
  if (model != "3dof") {
    throw std::invalid_argument("option --model: '" + model +
                                "' is not available (this version flies 3dof)");
  }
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
  std::string data;
  auto data_dir = [&]() {
    if (data.empty()) data = util::ResolveDataDir(cl.GetString("data", ""), TITAN_DATA_DIR);
    return data;
  };
  const std::string mission_dir =
      cl.Has("mission") ? cl.GetString("mission", "") : data_dir() + "/missions/titan4";
  const std::string wind_file =
      cl.Has("wind") ? cl.GetString("wind", "") : data_dir() + "/winds/calm.csv";
  const auto mission = mission::LoadMission(mission_dir);
  const auto wind = mission::ReadWindFile(wind_file);
  const std::string history_file = cl.GetString("history", "");

  const auto r = sim::Fly3Dof(mission, &wind, options, !history_file.empty());
  const Poi poi = PoiOf(r.poi);
  if (!history_file.empty()) {
    std::ofstream out(history_file);
    if (!out) throw std::invalid_argument("option --history: cannot write '" + history_file + "'");
    out << "time_s,altitude_m,speed_mps,mass_kg,mach,q_Pa,alpha_deg,beta_deg,thrust_N,"
           "axial_accel_mps2\n";
    for (const auto& s : r.history) {
      char line[256];
      std::snprintf(line, sizeof(line), "%.3f,%.2f,%.3f,%.2f,%.4f,%.2f,%.4f,%.4f,%.1f,%.4f\n", s.t,
                    s.altitude, s.v_I.norm(), s.mass, s.mach, s.dynamic_pressure, s.alpha * kDeg,
                    s.beta * kDeg, s.thrust, s.sensed_axial_acceleration);
      out << line;
    }
  }
  if (cl.Has("json")) {
    util::Json j = util::Json::Object();
    j["status"] = r.completed ? "SIMULATED" : "FAILED";
    j["message"] = r.message;
    j["model"] = model;
    util::Json events = util::Json::Array();
    for (const auto& e : r.events) {
      util::Json ej = util::Json::Object();
      ej["name"] = e.name;
      ej["time_s"] = e.t;
      events.push_back(std::move(ej));
    }
    j["events"] = std::move(events);
    util::Json pj = util::Json::Object();
    pj["time_s"] = r.poi.t;
    pj["perigee_alt_nmi"] = poi.perigee_nmi;
    pj["apogee_alt_nmi"] = poi.apogee_nmi;
    pj["inclination_deg"] = poi.inclination_deg;
    pj["raan_deg"] = poi.raan_deg;
    pj["arg_perigee_deg"] = poi.arg_perigee_deg;
    j["poi"] = std::move(pj);
    j["margin_lb"] = r.margin / kLb;
    j["max_q_psf"] = r.max_dynamic_pressure / kPsf;
    j["max_qalpha_psf_deg"] = r.max_q_alpha / kPsf * kDeg;
    j["max_qbeta_psf_deg"] = r.max_q_beta / kPsf * kDeg;
    j["steps"] = static_cast<double>(r.steps);
    j["derivative_evaluations"] = static_cast<double>(r.derivative_evaluations);
    std::cout << j.Dump() << "\n";
    return r.completed ? 0 : 1;
  }
  std::printf("Mission %s, wind %s, %s, %s at %.3g s\n\n", mission.name().c_str(),
              wind_file.c_str(), model.c_str(), integrator.c_str(),
              options.integrator.nominal_step);
  std::printf("%-26s %10s\n", "event", "time_s");
  for (const auto& e : r.events) std::printf("%-26s %10.3f\n", e.name.c_str(), e.t);
  std::printf(
      "\nInjection (t = %.3f s): perigee %.3f nmi, apogee %.3f nmi, inclination %.3f deg,\n"
      "  node %.3f deg, argument of perigee %.3f deg\n",
      r.poi.t, poi.perigee_nmi, poi.apogee_nmi, poi.inclination_deg, poi.raan_deg,
      poi.arg_perigee_deg);
  std::printf(
      "Stage II propellant margin %.1f lb; max q %.1f psf; max |q alpha| %.0f psf deg; "
      "max |q beta| %.0f psf deg\n",
      r.margin / kLb, r.max_dynamic_pressure / kPsf, r.max_q_alpha / kPsf * kDeg,
      r.max_q_beta / kPsf * kDeg);
  std::printf("%lld steps, %lld derivative evaluations\n", r.steps, r.derivative_evaluations);
  if (!r.completed) {
    std::fprintf(stderr, "titan-top simulate: the flight failed: %s\n", r.message.c_str());
    return 1;
  }
  return 0;
}

}  // namespace titan::client
