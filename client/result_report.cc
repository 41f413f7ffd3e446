#include "client/result_report.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "client/report_units.h"

namespace titan::client {

int ExitCodeOf(const std::string& status) {
  if (status == "CONVERGED" || status == "SIMULATED") return 0;
  if (status == "REJECTED") return 2;
  if (status == "CANCELLED") return 4;
  return 1;
}

void WriteHistoryCsv(const titan::Result& result, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write the history file '" + path + "'");
  std::fprintf(f, "t_s,altitude_m,mach,q_pa,alpha_deg,beta_deg,thrust_n,mass_kg\n");
  for (const auto& h : result.history()) {
    std::fprintf(f, "%.3f,%.3f,%.6f,%.3f,%.6f,%.6f,%.3f,%.3f\n", h.t_s(), h.altitude_m(), h.mach(),
                 h.q_pa(), h.alpha_rad() * kDegPerRad, h.beta_rad() * kDegPerRad, h.thrust_n(),
                 h.mass_kg());
  }
  const bool ok = std::fflush(f) == 0 && !std::ferror(f);
  if (std::fclose(f) != 0 || !ok) {
    throw std::runtime_error("cannot write the history file '" + path + "'");
  }
}

util::Json ResultJson(const titan::Result& r, const ClientTimings& timings) {
  util::Json j = util::Json::Object();
  j["request_id"] = r.request_id();
  j["client_id"] = r.client_id();
  j["server_id"] = r.server_id();
  j["status"] = r.status();
  j["message"] = r.message();
  j["model"] = r.model();
  if (r.has_flight()) {
    util::Json events = util::Json::Array();
    for (const auto& e : r.events()) {
      util::Json ej = util::Json::Object();
      ej["name"] = e.name();
      ej["time_s"] = e.time_s();
      events.push_back(std::move(ej));
    }
    j["events"] = std::move(events);
    const auto& p = r.poi();
    util::Json pj = util::Json::Object();
    pj["time_s"] = p.time_s();
    pj["perigee_alt_nmi"] = p.perigee_altitude_m() / kNmi;
    pj["apogee_alt_nmi"] = p.apogee_altitude_m() / kNmi;
    pj["inclination_deg"] = p.inclination_rad() * kDegPerRad;
    pj["raan_deg"] = p.node_rad() * kDegPerRad;
    pj["arg_perigee_deg"] = p.arg_perigee_rad() * kDegPerRad;
    pj["radius_m"] = p.radius_m();
    pj["speed_mps"] = p.speed_mps();
    pj["flight_path_angle_deg"] = p.flight_path_angle_rad() * kDegPerRad;
    j["poi"] = std::move(pj);
    j["margin_lb"] = r.margin_kg() / kLb;
    j["max_q_psf"] = r.max_q_pa() / kPsf;
    j["max_qalpha_psf_deg"] = r.max_q_alpha_pa_rad() / kPsf * kDegPerRad;
    j["max_qbeta_psf_deg"] = r.max_q_beta_pa_rad() / kPsf * kDegPerRad;
  }
  util::Json controls = util::Json::Array();
  for (const auto& c : r.controls()) {
    util::Json cj = util::Json::Object();
    cj["name"] = c.name();
    cj["value"] = c.value();
    controls.push_back(std::move(cj));
  }
  j["controls"] = std::move(controls);
  util::Json constraints = util::Json::Array();
  for (const auto& c : r.constraints()) {
    util::Json cj = util::Json::Object();
    cj["name"] = c.name();
    cj["value"] = c.value();
    // JSON has no infinity: a one-sided constraint has no lower or no upper.
    if (std::isfinite(c.lower())) cj["lower"] = c.lower();
    if (std::isfinite(c.upper())) cj["upper"] = c.upper();
    cj["satisfied"] = c.satisfied();
    constraints.push_back(std::move(cj));
  }
  j["constraints"] = std::move(constraints);
  j["objective"] = r.objective();
  if (!r.controls().empty()) j["objective_lb"] = r.objective() / kLb;
  j["iterations"] = r.iterations();
  j["evaluations"] = r.evaluations();
  util::Json t = util::Json::Object();
  t["queue_s"] = r.queue_s();
  t["run_s"] = r.run_s();
  j["timings"] = std::move(t);
  if (!r.history().empty()) {
    util::Json rows = util::Json::Array();
    for (const auto& h : r.history()) {
      util::Json hj = util::Json::Object();
      hj["t_s"] = h.t_s();
      hj["altitude_m"] = h.altitude_m();
      hj["mach"] = h.mach();
      hj["q_pa"] = h.q_pa();
      hj["alpha_deg"] = h.alpha_rad() * kDegPerRad;
      hj["beta_deg"] = h.beta_rad() * kDegPerRad;
      hj["thrust_n"] = h.thrust_n();
      hj["mass_kg"] = h.mass_kg();
      rows.push_back(std::move(hj));
    }
    j["history"] = std::move(rows);
  }
  util::Json c = util::Json::Object();
  c["progress_messages"] = timings.progress_messages;
  c["first_progress_s"] = timings.first_progress_s;
  c["round_trip_s"] = timings.round_trip_s;
  c["foreign_messages"] = timings.foreign_messages;
  j["client"] = std::move(c);
  return j;
}

void PrintReport(const titan::Result& r, std::FILE* out) {
  std::fprintf(out, "Request %s on server %s: %s%s%s\n", r.request_id().c_str(),
               r.server_id().c_str(), r.status().c_str(), r.message().empty() ? "" : ": ",
               r.message().c_str());
  if (!r.controls().empty()) {
    std::fprintf(out, "\n%-26s %14s   (the mission file's units)\n", "control", "value");
    for (const auto& c : r.controls()) {
      std::fprintf(out, "%-26s %14.8g\n", c.name().c_str(), c.value());
    }
  }
  if (!r.constraints().empty()) {
    int violated = 0;
    for (const auto& c : r.constraints()) violated += c.satisfied() ? 0 : 1;
    std::fprintf(out, "\n%-26s %14s %14s %14s  %s\n", "constraint", "value", "lower", "upper",
                 "met");
    for (const auto& c : r.constraints()) {
      std::fprintf(out, "%-26s %14.8g %14.8g %14.8g  %s\n", c.name().c_str(), c.value(), c.lower(),
                   c.upper(), c.satisfied() ? "yes" : "NO");
    }
    if (violated == 0) {
      std::fprintf(out, "all %zu constraints met\n", r.constraints().size());
    } else {
      std::fprintf(out, "%d of %zu constraints violated\n", violated, r.constraints().size());
    }
  }
  if (!r.controls().empty()) {
    std::fprintf(out,
                 "\nObjective (stage II propellant margin) %.1f lb after %d iterations, %d "
                 "evaluations (trajectories, or NAVE values and Jacobians)\n",
                 r.objective() / kLb, r.iterations(), r.evaluations());
  }
  if (!r.has_flight()) return;
  std::fprintf(out, "\n%-26s %10s\n", "event", "time_s");
  for (const auto& e : r.events())
    std::fprintf(out, "%-26s %10.3f\n", e.name().c_str(), e.time_s());
  const auto& p = r.poi();
  std::fprintf(out,
               "\nInjection (t = %.3f s): perigee %.3f nmi, apogee %.3f nmi, inclination %.3f "
               "deg,\n  node %.3f deg, argument of perigee %.3f deg, radius %.1f m, speed %.3f "
               "m/s,\n  flight-path angle %.4f deg\n",
               p.time_s(), p.perigee_altitude_m() / kNmi, p.apogee_altitude_m() / kNmi,
               p.inclination_rad() * kDegPerRad, p.node_rad() * kDegPerRad,
               p.arg_perigee_rad() * kDegPerRad, p.radius_m(), p.speed_mps(),
               p.flight_path_angle_rad() * kDegPerRad);
  std::fprintf(out,
               "Stage II propellant margin %.1f lb; max q %.1f psf; max |q alpha| %.0f psf deg; "
               "max |q beta| %.0f psf deg\n",
               r.margin_kg() / kLb, r.max_q_pa() / kPsf, r.max_q_alpha_pa_rad() / kPsf * kDegPerRad,
               r.max_q_beta_pa_rad() / kPsf * kDegPerRad);
  std::fprintf(out, "%d evaluation(s); queued %.3f s, ran %.3f s on the server\n", r.evaluations(),
               r.queue_s(), r.run_s());
}

}  // namespace titan::client
