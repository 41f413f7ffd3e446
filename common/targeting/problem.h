#pragma once
// The optimisation problem as the solver sees it: named, bounded controls with a typical
// magnitude each, named constraints with lower and upper bounds, and one evaluation (objective,
// maximised, and all constraints at once) per point. Problem-independent: the trajectory
// problem implements it; tests implement analytic ones.

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace titan::targeting {

//! One constraint lower <= c(x) <= upper, in the constraint's own unit.
struct ConstraintInfo {
  std::string name;  //!< unique, non-empty
  double lower;      //!< lower bound [constraint unit]; -inf allowed; lower == upper: equality
  double upper;      //!< upper bound [constraint unit]; +inf allowed
  //! Feasibility tolerance [constraint unit], finite, >= 0; 0 = use the solver's
  //! SolverOptions::constraint_tolerance (scaled units) mapped back through the row weight.
  double tolerance = 0.0;
};

//! One control (optimisation variable), in its own unit.
struct ControlInfo {
  std::string name;  //!< unique, non-empty
  double lower;      //!< lower bound [control unit], finite
  double upper;      //!< upper bound [control unit], finite, >= lower (== lower: fixed)
  double scale;      //!< typical magnitude [control unit], finite, > 0: unit of the scaled
                     //!< variable and base of the finite-difference step
};

//! Value of the problem at one point.
struct Evaluation {
  double objective = 0.0;       //!< objective [problem unit], MAXIMISED (e.g. propellant margin)
  Eigen::VectorXd constraints;  //!< c(x), one per ConstraintInfo, same order [their units]
  bool ok = true;               //!< false: the point could not be evaluated (see message)
  std::string message;          //!< why not ok (empty when ok)
};

//! The problem interface. Thread-safe: Evaluate may be called concurrently from several threads
//! with different x, and must return the same result for the same x (bit for bit) whichever
//! thread calls it; the finite differences rely on that for their determinism.
class Problem {
 public:
  virtual ~Problem() = default;
  virtual const std::vector<ControlInfo>& controls() const = 0;
  virtual const std::vector<ConstraintInfo>& constraints() const = 0;
  //! Objective and constraints at x (controls' own units, within their bounds).
  virtual Evaluation Evaluate(const Eigen::VectorXd& x) const = 0;
  //! Optional analytic derivatives; default: not available.
  virtual bool HasGradients() const { return false; }
  //! Value and derivatives at x: d_objective (n), d_constraints (m x n, row i = dc_i/dx).
  //! Returns false if not available.
  virtual bool EvaluateWithGradients(const Eigen::VectorXd& /*x*/, Evaluation* /*value*/,
                                     Eigen::VectorXd* /*d_objective*/,
                                     Eigen::MatrixXd* /*d_constraints*/) const {
    return false;
  }
};

//! Checks the problem's definition and the seed; throws std::invalid_argument naming the control
//! or constraint (index and name), the rule and the value. Rules: at least one control; names
//! non-empty and unique (controls among controls, constraints among constraints); control bounds
//! finite with lower <= upper; scale finite and > 0; constraint bounds not NaN, lower <= upper,
//! lower < +inf, upper > -inf, at least one finite; tolerance finite and >= 0; seed of size n,
//! finite and within the bounds.
void ValidateProblem(const Problem& problem, const Eigen::VectorXd& seed);

//! True if the evaluation is usable: ok, finite objective, m finite constraints; otherwise false
//! with *why naming the defect.
bool CheckEvaluation(const Evaluation& value, int constraints, std::string* why);

}  // namespace titan::targeting
