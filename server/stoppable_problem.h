#pragma once
// A targeting problem that can be stopped from another thread: every evaluation first checks
// the job's stop request and, once it is set, returns a failed evaluation at once instead of
// flying. The solver polls the same request in every callback, but a finite-difference Jacobian
// (one trajectory per column, or two) has no callback inside it; with this wrapper its remaining
// columns cost nothing, so a running optimisation stops within about one trajectory.

#include <Eigen/Dense>
#include <vector>

#include "common/targeting/problem.h"
#include "server/job.h"

namespace titan::server {

class StoppableProblem final : public targeting::Problem {
 public:
  //! Both must outlive this object.
  StoppableProblem(const targeting::Problem& inner, const JobStop& stop);

  const std::vector<targeting::ControlInfo>& controls() const override { return inner_.controls(); }
  const std::vector<targeting::ConstraintInfo>& constraints() const override {
    return inner_.constraints();
  }
  //! The inner problem's evaluation, or ok = false ("the job was asked to stop") once a stop is
  //! requested. Thread-safe as the inner problem is.
  targeting::Evaluation Evaluate(const Eigen::VectorXd& x) const override;
  bool HasGradients() const override { return inner_.HasGradients(); }
  //! The inner problem's, or a failed evaluation (zero derivatives) once a stop is requested.
  bool EvaluateWithGradients(const Eigen::VectorXd& x, targeting::Evaluation* value,
                             Eigen::VectorXd* d_objective,
                             Eigen::MatrixXd* d_constraints) const override;

 private:
  const targeting::Problem& inner_;
  const JobStop& stop_;
};

}  // namespace titan::server
