#include "client/plot_engine.h"

#include <chrono>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "client/report_units.h"
#include "common/sim/flight6dof.h"
#include "common/targeting/nave_problem.h"
#include "common/targeting/targeting_spec.h"
#include "common/targeting/trajectory_problem.h"

namespace titan::client {

namespace {

std::string StepText(double step_s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", step_s);
  return b;
}

RunTable Fly(const mission::Mission& mission, const environment::WindProfile* wind,
             const sim::FlightOptions& options, const std::string& label) {
  const sim::FlightResult r = sim::Fly6Dof(mission, wind, options, true);
  if (!r.completed) {
    throw std::runtime_error("the 6-DOF flight (" + label + ") failed: " + r.message);
  }
  return HistoryTable(r.history, label);
}

}  // namespace

ReferenceIntegrator ParseReference(const std::string& text) {
  if (text == "cvodes") return {true, 0.0, "6-DOF, CVODES reference"};
  std::size_t used = 0;
  double step = 0.0;
  try {
    step = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(step > 0.0) || step > 10.0) {
    throw std::invalid_argument("option --reference: '" + text +
                                "' is not cvodes or an RKL3 step in (0, 10] s");
  }
  return {false, step, "6-DOF, RKL3 " + StepText(step) + " s (reference)"};
}

RunTable Fly6DofHistory(const mission::Mission& mission, const environment::WindProfile* wind,
                        double step_s) {
  sim::FlightOptions options;
  options.integrator.nominal_step = step_s;
  return Fly(mission, wind, options, "6-DOF, RKL3 " + StepText(step_s) + " s");
}

RunTable Fly6DofReferenceHistory(const mission::Mission& mission,
                                 const environment::WindProfile* wind,
                                 const ReferenceIntegrator& reference) {
  sim::FlightOptions options;
  if (reference.cvodes) {
    options.use_cvodes = true;
  } else {
    options.integrator.nominal_step = reference.step_s;
  }
  return Fly(mission, wind, options, reference.label);
}

LoadLimits MissionLoadLimits(const mission::Mission& mission) {
  LoadLimits limits;
  const auto spec = targeting::LoadTargetingSpec(mission, targeting::TargetingForm::kLoads);
  for (const auto& c : spec.constraints) {
    if (c.quantity == targeting::ConstraintQuantity::kQAlpha) {
      limits.q_alpha_psf_deg = c.upper / kPsf * kDegPerRad;
    } else if (c.quantity == targeting::ConstraintQuantity::kQBeta) {
      limits.q_beta_psf_deg = c.upper / kPsf * kDegPerRad;
    }
  }
  limits.start_s = mission.event(mission::EventId::kLoadReliefStart).time;
  limits.end_s = mission.event(mission::EventId::kLoadReliefEnd).time;
  return limits;
}

RunTable OptimiseHistory(const mission::Mission& mission, const environment::WindProfile* wind,
                         targeting::SolverOptions options, const std::string& label,
                         targeting::SolverSummary* summary, bool nave) {
  const auto spec = targeting::LoadTargetingSpec(mission, targeting::TargetingForm::kLoads);
  const targeting::TrajectoryProblem problem(mission, spec, wind, targeting::FlightModel::k6Dof);
  std::optional<targeting::NaveProblem> with_nave;
  if (nave) {
    with_nave.emplace(problem, targeting::NaveOptionsFrom(options.gradients));
    options = targeting::WithNaveGradients(std::move(options));
  }
  const targeting::Problem& solved =
      with_nave ? static_cast<const targeting::Problem&>(*with_nave) : problem;
  const auto start = std::chrono::steady_clock::now();
  options.clock_s = [start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const targeting::SolverSummary s = targeting::Solve(solved, problem.Seed(), options);
  if (summary != nullptr) *summary = s;
  return IterationTable(s.history, label);
}

}  // namespace titan::client
