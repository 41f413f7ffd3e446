#include "client/flight_report.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "client/report_units.h"
#include "common/math/orbital_elements.h"
#include "common/mission/wind_file.h"
#include "common/util/data_paths.h"

namespace titan::client {

namespace {

struct Poi {
  double perigee_nmi, apogee_nmi, inclination_deg, raan_deg, arg_perigee_deg;
};

Poi PoiOf(const sim::FlightSample& s) {
  const auto el = math::OrbitalElementsFromState(s.p_I, s.v_I);
  return {el.perigee_altitude / kNmi, el.apogee_altitude / kNmi, el.inclination * kDegPerRad,
          el.longitude_of_ascending_node * kDegPerRad, el.argument_of_perigee * kDegPerRad};
}

}  // namespace

std::vector<util::OptionSpec> FlightInputOptions(const char* default_wind) {
  return {
      {"mission", true, "mission directory (default: <data>/missions/titan4)", "DIR"},
      {"wind", true,
       std::string("wind file, CSV or TEXT:LIST sounding (default: <data>/") + default_wind + ")",
       "FILE"},
      {"data", true, "data directory (default: $TITAN_DATA_DIR or the bundled data)", "DIR"}};
}

std::vector<util::OptionSpec> SolverLimitOptions(int default_max_iterations) {
  return {{"threads", true, "trajectory evaluations in parallel (default: 2)", "N"},
          {"max-iterations", true,
           "iteration limit (default: " + std::to_string(default_max_iterations) + ")", "N"},
          {"fd-step", true,
           "finite-difference step as a fraction of each control's scale (default: 1e-6)", "F"},
          {"objective-scale", true,
           "the scaled objective's gradient norm at the seed, which sets the SQP's first steps "
           "(default: 1; docs/benchmarks.md measures 20)",
           "K"}};
}

std::string ReadModelName(const util::CommandLine& cl) {
  const std::string model = cl.GetString("model", "6dof");
  if (model != "3dof" && model != "6dof") {
    throw std::invalid_argument("option --model: '" + model + "' is not 6dof or 3dof");
  }
  return model;
}

int ReadThreads(const util::CommandLine& cl) {
  const long threads = cl.GetInt("threads", 2);
  if (threads < 1 || threads > 64)
    throw std::invalid_argument("option --threads: must be in 1..64");
  return static_cast<int>(threads);
}

void ReadSolverLimits(const util::CommandLine& cl, int default_max_iterations,
                      targeting::SolverOptions* options) {
  options->gradients.threads = ReadThreads(cl);
  // Steps of 1e-6 of each control's scale by default (the solver's default); measured on the
  // bundled calm problem, 1e-4 ended infeasible where 1e-6 converged (docs/validation.md).
  options->gradients.relative_step = cl.GetDouble("fd-step", 1e-6);
  if (!(options->gradients.relative_step > 0.0) || options->gradients.relative_step > 0.1) {
    throw std::invalid_argument("option --fd-step: must be in (0, 0.1]");
  }
  options->max_iterations = static_cast<int>(cl.GetInt("max-iterations", default_max_iterations));
  if (options->max_iterations < 0) throw std::invalid_argument("option --max-iterations: >= 0");
  options->objective_scale = cl.GetDouble("objective-scale", options->objective_scale);
  if (!(options->objective_scale > 0.0) || !std::isfinite(options->objective_scale)) {
    throw std::invalid_argument("option --objective-scale: must be finite and > 0");
  }
}

util::Json NumberOrNull(double v) { return std::isfinite(v) ? util::Json(v) : util::Json(); }

Eigen::VectorXd ControlsFromOption(const util::CommandLine& cl, const std::string& option,
                                   const targeting::TargetingSpec& spec, Eigen::VectorXd seed) {
  if (!cl.Has(option)) return seed;
  const std::string path = cl.GetString(option, "");
  return targeting::ApplyNamedControls(spec, targeting::ReadNamedControlsFile(path),
                                       std::move(seed), path + ": controls");
}

FlightInputs LoadFlightInputs(const util::CommandLine& cl, const char* bundled_data_dir,
                              const char* default_wind) {
  std::string data;
  auto data_dir = [&]() {
    if (data.empty()) data = util::ResolveDataDir(cl.GetString("data", ""), bundled_data_dir);
    return data;
  };
  const std::string mission_dir =
      cl.Has("mission") ? cl.GetString("mission", "") : data_dir() + "/missions/titan4";
  std::string wind_file =
      cl.Has("wind") ? cl.GetString("wind", "") : data_dir() + "/" + default_wind;
  mission::Mission mission = mission::LoadMission(mission_dir);
  environment::WindProfile wind = mission::ReadWindFile(wind_file);
  return {std::move(mission), std::move(wind), std::move(wind_file)};
}

util::Json ControlRowsJson(const std::vector<targeting::ControlRow>& rows) {
  util::Json out = util::Json::Array();
  for (const auto& row : rows) {
    util::Json c = util::Json::Object();
    c["name"] = row.name;
    c["unit"] = row.unit;
    c["value"] = row.value;
    c["seed"] = row.seed;
    c["lower"] = row.lower;
    c["upper"] = row.upper;
    out.push_back(std::move(c));
  }
  return out;
}

util::Json ConstraintRowsJson(const std::vector<targeting::ConstraintRow>& rows) {
  util::Json out = util::Json::Array();
  for (const auto& row : rows) {
    util::Json c = util::Json::Object();
    c["name"] = row.name;
    c["unit"] = row.unit;
    c["value"] = NumberOrNull(row.value);
    if (std::isfinite(row.lower)) c["lower"] = row.lower;
    if (std::isfinite(row.upper)) c["upper"] = row.upper;
    c["satisfied"] = row.satisfied;
    out.push_back(std::move(c));
  }
  return out;
}

util::Json FlightJson(const sim::FlightResult& r, const std::string& model,
                      const std::string& status) {
  const Poi poi = PoiOf(r.poi);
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
  j["max_qalpha_psf_deg"] = r.max_q_alpha / kPsf * kDegPerRad;
  j["max_qbeta_psf_deg"] = r.max_q_beta / kPsf * kDegPerRad;
  if (model == "6dof") {
    j["max_alpha_deg"] = r.max_alpha * kDegPerRad;
    j["max_beta_deg"] = r.max_beta * kDegPerRad;
    j["max_deflection_deg"] = r.max_deflection * kDegPerRad;
    j["max_attitude_error_deg"] = r.max_attitude_error * kDegPerRad;
    j["max_quaternion_norm_error"] = r.max_quaternion_norm_error;
  }
  j["steps"] = static_cast<double>(r.steps);
  j["derivative_evaluations"] = static_cast<double>(r.derivative_evaluations);
  if (!status.empty()) j["status"] = status;
  return j;
}

void PrintFlightReport(const sim::FlightResult& r) {
  const Poi poi = PoiOf(r.poi);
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
      r.margin / kLb, r.max_dynamic_pressure / kPsf, r.max_q_alpha / kPsf * kDegPerRad,
      r.max_q_beta / kPsf * kDegPerRad);
  std::printf("%lld steps, %lld derivative evaluations\n", r.steps, r.derivative_evaluations);
}

}  // namespace titan::client
