#include "common/gnc/ascent_guidance.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/util/messages.h"

namespace titan::gnc {

namespace {

using util::Fail;
using util::Str;

AscentGuidanceOptions Checked(const AscentGuidanceOptions& options) {
  std::string why;
  if (!options.Validate(&why)) throw std::invalid_argument("AscentGuidance: " + why);
  return options;
}

}  // namespace

bool AscentGuidanceOptions::Validate(std::string* why) const {
  if (!(std::isfinite(cycle_period) && cycle_period > 0.0)) {
    return Fail(why, "AscentGuidanceOptions.cycle_period must be positive and finite, got " +
                         Str(cycle_period) + " s");
  }
  if (!(std::isfinite(freeze_time_to_go) && freeze_time_to_go >= 0.0)) {
    return Fail(why, "AscentGuidanceOptions.freeze_time_to_go must be >= 0 and finite, got " +
                         Str(freeze_time_to_go) + " s");
  }
  std::string solver_why;
  if (!solver.Validate(&solver_why)) {
    return Fail(why, "AscentGuidanceOptions.solver: " + solver_why);
  }
  return true;
}

std::string_view ToString(CycleAction action) {
  switch (action) {
    case CycleAction::kSolved:
      return "solved";
    case CycleAction::kFrozen:
      return "frozen";
    case CycleAction::kHeldNoSolution:
      return "held (no solution)";
  }
  return "unknown";
}

AscentGuidance::AscentGuidance(const AscentGuidanceOptions& options) : options_(Checked(options)) {}

bool AscentGuidance::IsFrozen(const SteeringParameters& held, double t) const {
  return held.valid && held.TimeToGo(t) < options_.freeze_time_to_go;
}

double AscentGuidance::NextCycleTime(double first_cycle, double t) const {
  if (!std::isfinite(first_cycle) || !std::isfinite(t)) {
    throw std::invalid_argument(
        "AscentGuidance::NextCycleTime: first_cycle and t must be "
        "finite, got " +
        Str(first_cycle) + " and " + Str(t) + " s");
  }
  if (t < first_cycle) return first_cycle;
  double k = std::floor((t - first_cycle) / options_.cycle_period) + 1.0;
  // Rounding can put t_k at or just below t, or skip one; step to the first one after t.
  while (first_cycle + (k - 1.0) * options_.cycle_period > t) k -= 1.0;
  while (first_cycle + k * options_.cycle_period <= t) k += 1.0;
  return first_cycle + k * options_.cycle_period;
}

GuidanceCycleResult AscentGuidance::Cycle(const StageAim& aim, double t, const Eigen::Vector3d& p_I,
                                          const Eigen::Vector3d& v_I,
                                          const VehiclePerformance& performance, double mu,
                                          const SteeringParameters& held, bool burn_to_depletion,
                                          double burnout_time, SteeringSolveRecord* record) const {
  GuidanceCycleResult result;
  if (record != nullptr) record->valid = false;
  if (IsFrozen(held, t)) {
    // Inputs are still checked so that misuse is reported whatever the phase of the burn.
    ValidateSteeringInputs("AscentGuidance::Cycle", aim, t, p_I, v_I, performance, mu, held,
                           burn_to_depletion, burnout_time, options_.solver);
    result.parameters = held;
    result.action = CycleAction::kFrozen;
    result.solve_status = SolveStatus::kConverged;
    result.iterations = 0;
    return result;
  }
  const SteeringSolution solution =
      SolveSteering(aim, t, p_I, v_I, performance, mu, held, burn_to_depletion, burnout_time,
                    options_.solver, record);
  result.parameters = solution.parameters;
  result.solve_status = solution.status;
  result.iterations = solution.iterations;
  result.action = solution.status == SolveStatus::kConverged ? CycleAction::kSolved
                                                             : CycleAction::kHeldNoSolution;
  return result;
}

double CutoffFunction(const StageAim& aim, const Eigen::Vector3d& p_I, const Eigen::Vector3d& v_I) {
  std::string why;
  if (!aim.Validate(&why)) throw std::invalid_argument("CutoffFunction: " + why);
  if (aim.SpeedIsFree()) {
    throw std::invalid_argument(
        "CutoffFunction: StageAim.speed is free (NaN): a burn to depletion has no cutoff "
        "function; it ends at its burnout time");
  }
  if (!p_I.allFinite() || !v_I.allFinite()) {
    throw std::invalid_argument("CutoffFunction: p_I and v_I must be finite");
  }
  return v_I.norm() - aim.speed;
}

}  // namespace titan::gnc
