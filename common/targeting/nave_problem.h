#pragma once
// A trajectory problem whose derivatives come from the NAVE partials (nave_partials.h): the
// solver's Jacobians from the variational pass of the flight instead of 2n (central) or n
// (forward) flights of finite differences.
//
// Entries the variational pass does not cover are never left out and never silently mixed in:
// where ComputeNavePartials marks a row or a column as not covered (a flight that missed its
// cutoff has no POI rows nor objective in jets), that point's whole Jacobian comes from finite
// differences (`fallback`), and the point is counted in NaveProblem::Counters::fallbacks. A
// flight the variational pass cannot follow (it ends before stage 0 does) is evaluated by the
// plain trajectory problem, whose evaluation then says why it failed.
//
// The passes fly the plain flight themselves (their double flight is the same flight, bit for
// bit), so with `passes_with_values` (the default) a new point's Evaluate runs the passes and
// returns their value, and keeps the derivatives for the EvaluateWithGradients call at that
// point that follows (NLopt's SLSQP asks for a point's value first, then at the same point for
// its derivatives): a point costs the passes only, not a plain flight more. The differences
// of a point the passes do not cover are computed only when its derivatives are asked for.
// Without it Evaluate is the plain flight and the passes run only in EvaluateWithGradients.

#include <Eigen/Dense>
#include <atomic>
#include <deque>
#include <mutex>
#include <vector>

#include "common/targeting/finite_differences.h"
#include "common/targeting/problem.h"
#include "common/targeting/solver.h"
#include "common/targeting/trajectory_problem.h"

namespace titan::targeting {

class NaveProblem final : public Problem {
 public:
  struct Options {
    //! Runs the variational passes; empty: one after another on the calling thread.
    FiniteDifferenceOptions::ParallelFor parallel_for;
    //! The threads parallel_for runs them on at once (>= 1): the passes' width is chosen for it
    //! (ChooseTangentWidth).
    int threads = 1;
    //! The differences of a point NAVE does not cover (see the file comment).
    FiniteDifferenceOptions fallback;
    //! Evaluate runs the passes and keeps the derivatives for the point (see the file comment);
    //! false: Evaluate is the plain flight.
    bool passes_with_values = true;
  };

  //! What the derivatives cost so far (thread-safe counts).
  struct Counters {
    int gradients = 0;             //!< EvaluateWithGradients calls
    int kept = 0;                  //!< of which served from the passes of the point's Evaluate
    int passes = 0;                //!< variational passes flown
    int width = 0;                 //!< their jet width (the last point's; 0 before any)
    int fallbacks = 0;             //!< points whose Jacobian came from finite differences
    int fallback_evaluations = 0;  //!< trajectories of those differences (and their values)
  };

  //! inner must outlive this object. Throws std::invalid_argument for the classical 3-DOF form
  //! (its ideal load relief has no variational pass) or invalid fallback options.
  NaveProblem(const TrajectoryProblem& inner, Options options);

  const std::vector<ControlInfo>& controls() const override { return inner_.controls(); }
  const std::vector<ConstraintInfo>& constraints() const override { return inner_.constraints(); }
  //! With passes_with_values the passes' value (the plain flight's, bit for bit), or the plain
  //! trajectory's evaluation where the passes do not cover the point; without it the plain
  //! trajectory's evaluation (TrajectoryProblem::Evaluate).
  Evaluation Evaluate(const Eigen::VectorXd& x) const override;
  bool HasGradients() const override { return true; }
  //! Value and derivatives at x from the variational pass (see the file comment). Always
  //! returns true; a point that cannot be evaluated is value->ok = false with the reason.
  bool EvaluateWithGradients(const Eigen::VectorXd& x, Evaluation* value,
                             Eigen::VectorXd* d_objective,
                             Eigen::MatrixXd* d_constraints) const override;

  Counters counters() const;

 private:
  // The passes' outcome at one point: value and derivatives if covered.
  struct Kept {
    Eigen::VectorXd x;
    bool covered = false;
    Evaluation value;
    Eigen::VectorXd d_objective;
    Eigen::MatrixXd d_constraints;
  };
  // Runs the passes at x: true with value and derivatives if they cover the point.
  bool Passes(const Eigen::VectorXd& x, Kept* out) const;

  const TrajectoryProblem& inner_;
  Options options_;
  mutable std::mutex kept_mutex_;
  mutable std::deque<Kept> kept_;  // the latest points' outcomes, newest last
  mutable std::atomic<int> gradients_{0};
  mutable std::atomic<int> kept_served_{0};
  mutable std::atomic<int> passes_{0};
  mutable std::atomic<int> width_{0};
  mutable std::atomic<int> fallbacks_{0};
  mutable std::atomic<int> fallback_evaluations_{0};
};

//! The solver options a NaveProblem is solved with: its derivatives (use_problem_gradients) on
//! request, so that a point is valued first (by its passes, with passes_with_values) and its
//! Jacobian then served from them.
SolverOptions WithNaveGradients(SolverOptions options);

//! Options that follow a solver's finite differences: `gradients` as the fallback, the passes on
//! its executor, or without one (and with more than one thread) on threads started per call.
NaveProblem::Options NaveOptionsFrom(const FiniteDifferenceOptions& gradients);

}  // namespace titan::targeting
