#include "server/request_validation.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/targeting/solution_table.h"
#include "common/util/json.h"

namespace titan::server {

namespace {

std::string Num(double v) { return util::Json::FormatNumber(v); }

[[noreturn]] void Reject(const std::string& message) { throw std::invalid_argument(message); }

void CheckId(const std::string& value, const char* field) {
  if (value.empty()) Reject(std::string(field) + ": must not be empty");
  if (value.size() > kMaxIdLength) {
    Reject(std::string(field) + ": " + std::to_string(value.size()) +
           " characters, more than the " + std::to_string(kMaxIdLength) + " accepted");
  }
}

void CheckNonNegative(double value, const char* field) {
  if (!std::isfinite(value))
    Reject(std::string(field) + ": not a finite number (" + Num(value) + ")");
  if (value < 0.0) Reject(std::string(field) + ": " + Num(value) + " is negative");
}

std::vector<environment::WindRow> CheckWind(const std::vector<titan::WindRow>& wind) {
  if (wind.empty()) {
    Reject("wind: empty (send at least " + std::to_string(environment::WindProfile::kMinRows) +
           " rows; a calm profile is two rows of speed 0)");
  }
  if (wind.size() < environment::WindProfile::kMinRows) {
    Reject("wind: " + std::to_string(wind.size()) + " row, fewer than the " +
           std::to_string(environment::WindProfile::kMinRows) + " needed");
  }
  if (wind.size() > kMaxWindRows) {
    Reject("wind: " + std::to_string(wind.size()) + " rows, more than the " +
           std::to_string(kMaxWindRows) + " accepted");
  }
  std::vector<environment::WindRow> rows;
  rows.reserve(wind.size());
  for (std::size_t i = 0; i < wind.size(); ++i) {
    const auto& w = wind[i];
    const std::string at = "wind[" + std::to_string(i) + "].";
    if (!std::isfinite(w.altitude_m())) {
      Reject(at + "altitude_m: not a finite number (" + Num(w.altitude_m()) + ")");
    }
    if (i > 0 && !(w.altitude_m() > wind[i - 1].altitude_m())) {
      Reject(at + "altitude_m: " + Num(w.altitude_m()) + " is not above the previous row's " +
             Num(wind[i - 1].altitude_m()) + " (altitudes must increase strictly)");
    }
    if (!std::isfinite(w.speed_mps())) {
      Reject(at + "speed_mps: not a finite number (" + Num(w.speed_mps()) + ")");
    }
    if (w.speed_mps() < 0.0) Reject(at + "speed_mps: " + Num(w.speed_mps()) + " is negative");
    if (!std::isfinite(w.direction_deg()) || w.direction_deg() < 0.0 ||
        w.direction_deg() >= 360.0) {
      Reject(at + "direction_deg: " + Num(w.direction_deg()) + " is outside [0, 360)");
    }
    rows.push_back({w.altitude_m(), w.speed_mps(), w.direction_deg()});
  }
  return rows;
}

}  // namespace

Job ValidateRequest(const titan::TargetingRequest& request, const MissionCatalog& missions,
                    const std::string& server_id) {
  CheckId(request.request_id(), "request_id");
  CheckId(request.client_id(), "client_id");
  if (request.target_server_id().empty()) {
    Reject(
        "target_server_id: empty; a request must name the server that is to run it (pick one "
        "from titan/server/status)");
  }
  if (request.target_server_id() != server_id) {
    Reject("target_server_id: '" + request.target_server_id() + "' is not this server ('" +
           server_id + "')");
  }
  Job job;
  job.request_id = request.request_id();
  job.client_id = request.client_id();
  job.mission_name = request.mission();
  job.mission = missions.Find(request.mission());
  if (job.mission == nullptr) {
    std::string known;
    for (const auto& name : missions.Names()) known += (known.empty() ? "" : ", ") + name;
    Reject("mission: unknown mission '" + request.mission() + "' (this server has: " + known + ")");
  }

  const auto& o = request.options();
  if (o.model() != "3dof" && o.model() != "6dof") {
    Reject("options.model: unknown model '" + o.model() + "' (expected 3dof or 6dof)");
  }
  job.model = o.model();
  job.autopilot = missions.Autopilot(request.mission());
  job.simulate_only = o.simulate_only();
  job.spec = missions.Targeting(request.mission());
  const std::string& gradient = o.gradient_method();
  if (!gradient.empty() && gradient != "nave" && gradient != "forward" && gradient != "central") {
    Reject("options.gradient_method: unknown method '" + gradient +
           "' (expected nave, central, forward or empty for the default)");
  }
  if (!job.simulate_only) {
    if (job.spec == nullptr) {
      Reject("options.simulate_only is false: mission '" + request.mission() +
             "' defines no targeting problem, so it can only be simulated (" +
             missions.TargetingError(request.mission()) + ")");
    }
    if (gradient == "nave" && job.model == "3dof" &&
        job.spec->form == targeting::TargetingForm::kClassical) {
      Reject("options.gradient_method: nave is not available for mission '" + request.mission() +
             "' in 3dof: its targeting problem has the classical form (ideal load relief), "
             "which has no variational pass; use central or forward finite differences");
    }
  }
  job.scheme = gradient == "forward" ? targeting::FiniteDifferenceOptions::kForward
                                     : targeting::FiniteDifferenceOptions::kCentral;
  // The default: NAVE, except for the classical 3-DOF form, which has no variational pass.
  const bool classical_3dof = job.model == "3dof" && job.spec != nullptr &&
                              job.spec->form == targeting::TargetingForm::kClassical;
  job.gradient_method = !gradient.empty() ? gradient : classical_3dof ? "central" : "nave";
  if (o.max_iterations() < 0) {
    Reject("options.max_iterations: " + std::to_string(o.max_iterations()) + " is negative");
  }
  job.max_iterations = o.max_iterations() == 0 ? kDefaultMaxIterations : o.max_iterations();
  CheckNonNegative(o.max_time_s(), "options.max_time_s");
  job.max_time_s = o.max_time_s();
  CheckNonNegative(o.tolerance(), "options.tolerance");
  job.ftol_rel = o.tolerance() == 0.0 ? kDefaultTolerance : o.tolerance();
  CheckNonNegative(o.history_interval_s(), "options.history_interval_s");
  job.history_interval_s = o.history_interval_s();
  job.cancel_on_disconnect = o.cancel_on_disconnect();

  if (!request.seeds().empty() && job.spec == nullptr) {
    Reject("seeds: mission '" + request.mission() +
           "' defines no targeting problem, so it has no controls to seed (" +
           missions.TargetingError(request.mission()) + ")");
  }
  if (job.spec != nullptr && (!job.simulate_only || !request.seeds().empty())) {
    std::vector<targeting::NamedControlValue> values;
    values.reserve(request.seeds().size());
    for (const auto& seed : request.seeds()) values.push_back({seed.name(), seed.value()});
    const auto mission_values = targeting::MissionControlValues(*job.mission, *job.spec);
    Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(
        mission_values.data(), static_cast<Eigen::Index>(mission_values.size()));
    job.controls = targeting::ApplyNamedControls(*job.spec, values, std::move(x), "seeds");
  }

  auto rows = CheckWind(request.wind());
  try {
    job.wind = std::make_shared<const environment::WindProfile>(std::move(rows));
  } catch (const std::invalid_argument& e) {
    Reject(std::string("wind: ") + e.what());
  }
  return job;
}

}  // namespace titan::server
