#include "server/result_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/math/orbital_elements.h"
#include "common/targeting/solution_table.h"

namespace titan::server {

titan::Result AnswerResult(const std::string& request_id, const std::string& client_id,
                           const std::string& server_id, const std::string& status,
                           const std::string& message) {
  titan::Result r;
  r.request_id(request_id);
  r.client_id(client_id);
  r.server_id(server_id);
  r.status(status);
  r.message(message);
  r.has_flight(false);
  return r;
}

titan::Result SimulationResult(const Job& job, const std::string& server_id,
                               const sim::FlightResult& flight) {
  titan::Result r = AnswerResult(job.request_id, job.client_id, server_id,
                                 flight.completed ? "SIMULATED" : "FAILED", flight.message);
  r.model(job.model);
  r.has_flight(true);
  std::vector<titan::EventTime> events;
  for (const auto& e : flight.events) {
    titan::EventTime et;
    et.name(e.name);
    et.time_s(e.t);
    events.push_back(std::move(et));
  }
  r.events(std::move(events));

  const auto& s = flight.poi;
  titan::PoiConditions poi;
  poi.time_s(s.t);
  const double radius = s.p_I.norm();
  const double speed = s.v_I.norm();
  poi.radius_m(radius);
  poi.speed_mps(speed);
  if (radius > 0.0 && speed > 0.0) {
    poi.flight_path_angle_rad(
        std::asin(std::clamp(s.p_I.dot(s.v_I) / (radius * speed), -1.0, 1.0)));
    try {
      const auto el = math::OrbitalElementsFromState(s.p_I, s.v_I);
      poi.perigee_altitude_m(el.perigee_altitude);
      poi.apogee_altitude_m(el.apogee_altitude);
      poi.inclination_rad(el.inclination);
      poi.node_rad(el.longitude_of_ascending_node);
      poi.arg_perigee_rad(el.argument_of_perigee);
    } catch (const std::invalid_argument&) {
      // Rectilinear motion (a flight that failed on the pad): no orbit, elements left at 0.
    }
  }
  r.poi(poi);
  r.margin_kg(flight.margin);
  r.max_q_pa(flight.max_dynamic_pressure);
  r.max_q_alpha_pa_rad(flight.max_q_alpha);
  r.max_q_beta_pa_rad(flight.max_q_beta);
  r.iterations(0);
  r.evaluations(1);

  if (job.history_interval_s > 0.0 && !flight.history.empty()) {
    std::vector<titan::HistoryRow> rows;
    auto add = [&rows](const sim::FlightSample& h) {
      titan::HistoryRow row;
      row.t_s(h.t);
      row.altitude_m(h.altitude);
      row.mach(h.mach);
      row.q_pa(h.dynamic_pressure);
      row.alpha_rad(h.alpha);
      row.beta_rad(h.beta);
      row.thrust_n(h.thrust);
      row.mass_kg(h.mass);
      rows.push_back(std::move(row));
    };
    double last_t = 0.0;
    for (std::size_t i = 0; i < flight.history.size(); ++i) {
      const auto& h = flight.history[i];
      const bool last = i + 1 == flight.history.size();
      if (rows.empty() || h.t >= last_t + job.history_interval_s || last) {
        if (!rows.empty() && h.t == last_t) continue;
        add(h);
        last_t = h.t;
      }
    }
    r.history(std::move(rows));
  }
  return r;
}

const char* OptimisationStatus(targeting::SolverSummary::Termination termination) {
  using S = targeting::SolverSummary;
  switch (termination) {
    case S::kConverged:
      return "CONVERGED";
    case S::kMaxIterations:
    case S::kMaxTime:
      return "NOT_CONVERGED";
    case S::kInfeasible:
      return "INFEASIBLE";
    case S::kStopped:
      return "CANCELLED";
    case S::kFailure:
      return "FAILED";
  }
  return "FAILED";
}

void AddSolutionRows(const targeting::TargetingSpec& spec, const Eigen::VectorXd& x,
                     const Eigen::VectorXd& g, titan::Result* result) {
  const auto n = static_cast<Eigen::Index>(spec.controls.size());
  if (x.size() == n) {
    std::vector<titan::ControlValue> controls;
    for (const auto& row : targeting::ControlRows(spec, x, x)) {
      titan::ControlValue c;
      c.name(row.name);
      c.value(row.value);
      controls.push_back(std::move(c));
    }
    result->controls(std::move(controls));
  }
  if (g.size() == static_cast<Eigen::Index>(spec.constraints.size()) && g.size() > 0) {
    std::vector<titan::ConstraintValue> constraints;
    for (const auto& row : targeting::ConstraintRows(spec, g)) {
      titan::ConstraintValue c;
      c.name(row.name);
      c.value(row.value);
      c.lower(row.lower);
      c.upper(row.upper);
      c.satisfied(row.satisfied);
      constraints.push_back(std::move(c));
    }
    result->constraints(std::move(constraints));
  }
}

}  // namespace titan::server
