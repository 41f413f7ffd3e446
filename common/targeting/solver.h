#pragma once
// Problem-independent nonlinear programming solve of a Problem (problem.h) with NLopt: maximise
// the objective over the controls within their bounds subject to the constraints' bounds.
//
// Scaling (scaling.h): the solver works in u = (x - seed) / scale with the constraints
// multiplied by row weights normalising the constraint Jacobian at the seed and the objective
// by objective_scale / ||d objective / du|| at the seed. The seed's Jacobian is computed before
// the solver starts (it is cached and reused by the solver's first gradient request).
//
// Constraints to NLopt (all at once through vector-valued constraints): lower == upper: one
// equality w (c - lower) = 0; both bounds finite and different: two inequalities
// w (c - upper) <= 0 and w (lower - c) <= 0; one finite bound: one inequality. NLopt's
// tolerance per row is w_i * tolerance_i, tolerance_i = ConstraintInfo::tolerance if > 0, else
// constraint_tolerance / w_i (so the scaled tolerance is constraint_tolerance).
//
// Evaluations: one cache entry per point, keyed by the exact u NLopt passes: the problem is
// evaluated once per distinct point and its Jacobian (finite differences from the cached value,
// or analytic) once per point where NLopt asks for gradients. With use_problem_gradients every
// new point is evaluated by EvaluateWithGradients (one trajectory gives value and derivatives),
// or, with problem_gradients_on_request, by Evaluate, and EvaluateWithGradients is called only
// where NLopt asks for gradients (its value is not used: the point keeps its cached one).
// `evaluations` counts every Evaluate and EvaluateWithGradients call.
//
// Iterations: NLopt's SLSQP has no iteration callback; iteration k is the k-th new point at
// which gradients are requested after the first (iteration 0 = the seed). At each one an
// IterationReport goes to `progress` and to the history; max_iterations: when iteration
// max_iterations is reached the solve stops there (kMaxIterations) without its Jacobian.
//
// Result point: the latest iterate if it is feasible (each constraint within its tolerance);
// otherwise the best point the solver evaluated (finite-difference points excluded): a feasible
// one with the highest objective, else the one of smallest violation in tolerances. (Not
// simply "the feasible point of highest objective", NLopt's own rule: that prefers early
// points which spend the tolerance on a higher objective over the converged iterate.) Its
// evaluation is returned (always cached).
//
// Failed trial points (SLSQP): past the seed, a point whose evaluation fails (ok false, a
// non-finite value, an exception: a flight whose guidance has no solution, say) is a rejected
// step: the solver sees an infinite objective there, and SLSQP's line search tries a shorter
// step along the same direction. They are counted (SolverSummary::failed_trial_points), never a
// result. Nine in a row, a failure at the seed, or any with kAuglagLbfgs end the solve.
//
// Termination: stop_requested (polled in every callback) -> kStopped; max_time_s (NLopt's
// maxtime, plus this code's own check against the caller's clock in every callback) ->
// kMaxTime; iteration limit -> kMaxIterations; an evaluation failure that is not a rejected
// trial point (above), a Jacobian failure, or an exception thrown by the problem's derivatives
// -> kFailure with its message. Otherwise NLopt's end
// (success, ftol, xtol, roundoff-limited, NLopt failure) -> kConverged if the result point is
// feasible, kInfeasible if not; except an NLopt failure or invalid-argument at a feasible
// point -> kFailure. No NLopt exception escapes Solve.
//
// common/ reads no clock: elapsed times come from SolverOptions::clock_s (the caller's
// monotonic clock in s); without it they are 0 and only NLopt's maxtime limits the time.

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "common/targeting/finite_differences.h"
#include "common/targeting/problem.h"

namespace titan::targeting {

//! State after one iteration (see the file comment for the definition).
struct IterationReport {
  int iteration = 0;           //!< 0 = the seed, then 1, 2, ... strictly increasing
  double objective = 0.0;      //!< objective at x [problem unit] (maximised)
  double max_violation = 0.0;  //!< max_i violation of constraint i [its own unit]
  double step_norm = 0.0;      //!< ||u - u_previous iteration||_2 [scaled, -]; 0 at iteration 0
  int evaluations = 0;         //!< problem evaluations (trajectories) so far, incl. derivatives
  double elapsed_s = 0.0;      //!< time since Solve started [s] (0 without clock_s)
  Eigen::VectorXd x;           //!< the iterate [control units]
};

//! Options of Solve.
struct SolverOptions {
  //! kSlsqp: NLopt LD_SLSQP (sequential quadratic programming, BFGS Hessian).
  //! kAuglagLbfgs: NLopt AUGLAG (augmented Lagrangian on every constraint) with the local
  //! bound-constrained LD_LBFGS; much slower, a cross-check.
  enum Algorithm { kSlsqp, kAuglagLbfgs };
  Algorithm algorithm = kSlsqp;
  int max_iterations = 100;  //!< iterations (see the file comment), >= 0
  double max_time_s = 0.0;   //!< wall-time limit [s], >= 0; 0 = none
  //! NLopt ftol_rel: relative change of the scaled objective between iterations, >= 0
  double ftol_rel = 1e-8;
  //! Step tolerance relative to each control's scale (NLopt xtol_abs on u), >= 0
  double xtol_rel = 1e-8;
  //! Feasibility tolerance of the scaled constraints [-], > 0 (see ConstraintInfo::tolerance)
  double constraint_tolerance = 1e-6;
  bool scale_constraints = true;  //!< row weights (false: weight 1, the raw units)
  bool scale_objective = true;    //!< objective weight (false: 1)
  //! Multiplies the objective's weight (finite, > 0): the scaled objective's gradient at the
  //! seed has this norm (with scale_objective). The SQP's quasi-Newton matrix starts as the
  //! identity, so this sets its first steps against the curvature. docs/benchmarks.md ("What
  //! the iteration count answers to") measures 20 on the bundled optimisations: fewer
  //! iterations and higher optima, but other optima of the classical 3-DOF form too; 1 stays
  //! the default until those are understood.
  double objective_scale = 1.0;
  FiniteDifferenceOptions gradients;   //!< finite differences when not using the problem's
  bool use_problem_gradients = false;  //!< use EvaluateWithGradients (needs HasGradients())
  //! With use_problem_gradients: every point by Evaluate, and the derivatives by
  //! EvaluateWithGradients only at the points where the solver asks for them (derivatives that
  //! cost more than a value: the line search's trial points get none). false: every point by
  //! EvaluateWithGradients.
  bool problem_gradients_on_request = false;
  //! Called after every iteration (on the solving thread).
  std::function<void(const IterationReport&)> progress;
  //! Polled in every callback; true stops the solve (kStopped) with the best point so far.
  std::function<bool()> stop_requested;
  //! The caller's monotonic clock [s]; empty: elapsed times 0, no own max_time check.
  std::function<double()> clock_s;

  //! True if every field is valid; otherwise false with *why naming the field, rule and value.
  bool Validate(std::string* why) const;
};

//! Outcome of Solve.
struct SolverSummary {
  enum Termination { kConverged, kMaxIterations, kMaxTime, kStopped, kInfeasible, kFailure };
  Termination termination = kFailure;
  std::string termination_message;       //!< what ended the solve, with NLopt's result name
  Eigen::VectorXd x;                     //!< result point [control units] (see the file comment)
  Evaluation at_x;                       //!< the problem's evaluation at x
  int iterations = 0;                    //!< last iteration number reached
  int evaluations = 0;                   //!< problem evaluations (trajectories), all of them
  int failed_trial_points = 0;           //!< of which trial points that failed (rejected steps)
  double wall_s = 0.0;                   //!< duration [s] (0 without clock_s)
  std::vector<IterationReport> history;  //!< every iteration report, iteration 0 first
  //! 2-norm condition number of the constraint Jacobian at the seed in raw units (dc/dx) and
  //! as the solver sees it (diag(w) dc/dx diag(scale)); +inf if rank-deficient, 1 if m = 0
  double condition_before = 1.0;
  double condition_after = 1.0;
  double max_violation = 0.0;         //!< max_i violation of constraint i at x [its own unit]
  int worst_constraint = -1;          //!< index of the constraint with the largest violation / tol
  bool feasible = false;              //!< every constraint within its tolerance at x
  Eigen::VectorXd constraint_weight;  //!< the row weights used [1 / constraint unit]
  double objective_weight = 1.0;      //!< the objective weight used [1 / objective unit]

  //! One line: termination, objective, violation, iterations, evaluations.
  std::string BriefReport() const;
  //! BriefReport, the condition numbers and weights, and one line per iteration.
  std::string FullReport() const;
};

//! Name of a termination ("CONVERGED", "MAX_ITERATIONS", ...).
const char* TerminationName(SolverSummary::Termination termination);

//! Maximises problem's objective from seed. Throws std::invalid_argument for invalid options
//! (naming the SolverOptions field), an invalid problem or seed (ValidateProblem), or
//! use_problem_gradients with a problem without gradients; every outcome of the solve itself,
//! including evaluation failures and NLopt errors, is a termination in the summary.
SolverSummary Solve(const Problem& problem, const Eigen::VectorXd& seed,
                    const SolverOptions& options);

}  // namespace titan::targeting
