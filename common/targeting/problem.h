#pragma once
// The optimisation problem as the solver sees it: controls with bounds and scales, constraints
// with bounds, and an evaluation that returns the objective (maximised) and the constraints.

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace titan::targeting {

//! One constraint: lower == upper is an equality; -inf or +inf leaves a side open.
struct ConstraintInfo {
  std::string name;
  double lower = 0.0;
  double upper = 0.0;
  double tolerance = 0.0;  //!< met within this, in the constraint's own unit, > 0
};

//! One control: finite bounds lower <= upper and a typical magnitude scale > 0 (own units).
struct ControlInfo {
  std::string name;
  double lower = 0.0;
  double upper = 0.0;
  double scale = 1.0;
};

//! The objective (maximised) and the constraint values at one point.
struct Evaluation {
  double objective = 0.0;
  Eigen::VectorXd constraints;
  bool ok = true;
  std::string message;
};

//! Thread-safe: Evaluate may run concurrently from several threads with different x.
class Problem {
 public:
  virtual ~Problem() = default;
  virtual const std::vector<ControlInfo>& controls() const = 0;
  virtual const std::vector<ConstraintInfo>& constraints() const = 0;
  //! x in the controls' own units.
  virtual Evaluation Evaluate(const Eigen::VectorXd& x) const = 0;
  //! Analytic derivatives (later); default: not available.
  virtual bool HasGradients() const { return false; }
  virtual bool EvaluateWithGradients(const Eigen::VectorXd& x, Evaluation* value,
                                     Eigen::VectorXd* d_objective,
                                     Eigen::MatrixXd* d_constraints) const {
    (void)x;
    (void)value;
    (void)d_objective;
    (void)d_constraints;
    return false;
  }
};

}  // namespace titan::targeting
