#pragma once
// Guidance-cycle logic of the closed-loop stages (stage I and stage II of the ascent): the
// steering is re-solved from the current state every guidance cycle, the previous parameters
// are held when a solve finds no solution, and they are frozen (no longer re-solved) once the
// time to go falls below a threshold, because the solve is singular at cutoff (lambda_dot grows
// as 1 / t_go^3 times the predicted miss; see docs/models.md). Also the cutoff function of a
// speed aim, for the integrator's event root finding.
//
// The held parameters (SteeringParameters) are explicit state: Cycle takes them and returns the
// new ones; AscentGuidance itself holds only its options.

#include <Eigen/Dense>
#include <string>
#include <string_view>

#include "common/gnc/aim_points.h"
#include "common/gnc/steering_law.h"

namespace titan::gnc {

//! Options of AscentGuidance.
struct AscentGuidanceOptions {
  double cycle_period = 1.0;  //!< [s] time between guidance cycles, > 0 and finite
  //! [s] the parameters are frozen at a cycle whose held time to go is below this; >= 0 and
  //! finite (0 never freezes). See docs/models.md for the choice of the default.
  double freeze_time_to_go = 8.0;
  SteeringSolverOptions solver;  //!< controls of each solve

  //! True if every field is valid; otherwise false with *why (if not null) naming the field,
  //! the rule and the value.
  bool Validate(std::string* why) const;
};

//! What one guidance cycle did.
enum class CycleAction {
  kSolved,          //!< the solve converged; new parameters
  kFrozen,          //!< held time to go below the threshold: parameters held, no solve
  kHeldNoSolution,  //!< the solve found no solution (solve_status says why): parameters held
};

//! "solved", "frozen" or "held (no solution)".
std::string_view ToString(CycleAction action);

//! Result of one guidance cycle.
struct GuidanceCycleResult {
  SteeringParameters parameters;                      //!< parameters to fly until the next cycle
  CycleAction action = CycleAction::kHeldNoSolution;  //!< what the cycle did
  //! Status of the solve (kConverged when frozen: no solve was attempted).
  SolveStatus solve_status = SolveStatus::kConverged;
  int iterations = 0;  //!< solve iterations (0 when frozen)
};

//! The cycle logic of one closed-loop stage. Holds only its options (see the file comment).
class AscentGuidance {
 public:
  //! Throws std::invalid_argument (with the message of AscentGuidanceOptions::Validate) if the
  //! options are invalid.
  explicit AscentGuidance(const AscentGuidanceOptions& options = {});

  const AscentGuidanceOptions& options() const { return options_; }

  //! True if held is valid and its time to go at t [s] is below freeze_time_to_go.
  bool IsFrozen(const SteeringParameters& held, double t) const;

  //! First cycle time first_cycle + k cycle_period (k >= 0 integer) strictly after t [s]; the
  //! schedule is not accumulated, so it does not drift. Throws std::invalid_argument if an
  //! argument is not finite.
  double NextCycleTime(double first_cycle, double t) const;

  //! One guidance cycle at time t [s] from the state (p_I [m], v_I [m/s]) and the current
  //! performance, mu [m^3/s^2]: frozen if IsFrozen(held, t), otherwise SolveSteering (see
  //! there for burn_to_depletion and burnout_time [s]) with held as the previous parameters.
  //! Throws std::invalid_argument as SolveSteering for invalid inputs (also when frozen).
  //! record (if not null): SolveSteering's record of this cycle's solve (valid false when
  //! frozen).
  GuidanceCycleResult Cycle(const StageAim& aim, double t, const Eigen::Vector3d& p_I,
                            const Eigen::Vector3d& v_I, const VehiclePerformance& performance,
                            double mu, const SteeringParameters& held, bool burn_to_depletion,
                            double burnout_time, SteeringSolveRecord* record = nullptr) const;

 private:
  AscentGuidanceOptions options_;
};

//! Cutoff function of a speed aim: |v_I| - aim.speed [m/s]. It is negative before cutoff and
//! RISES through zero at the cutoff state while thrust accelerates the vehicle (use
//! sim::EventDirection::kRising); smooth wherever v_I != 0. Throws std::invalid_argument if the
//! aim is invalid, its speed is free (a burn to depletion ends at its burnout time, not on a
//! function of the state), or p_I or v_I is not finite.
double CutoffFunction(const StageAim& aim, const Eigen::Vector3d& p_I, const Eigen::Vector3d& v_I);

}  // namespace titan::gnc
