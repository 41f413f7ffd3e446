#include "server/stoppable_problem.h"

namespace titan::server {

StoppableProblem::StoppableProblem(const targeting::Problem& inner, const JobStop& stop)
    : inner_(inner), stop_(stop) {}

targeting::Evaluation StoppableProblem::Evaluate(const Eigen::VectorXd& x) const {
  if (stop_.Requested()) {
    targeting::Evaluation stopped;
    stopped.ok = false;
    stopped.message = "the job was asked to stop";
    return stopped;
  }
  return inner_.Evaluate(x);
}

bool StoppableProblem::EvaluateWithGradients(const Eigen::VectorXd& x, targeting::Evaluation* value,
                                             Eigen::VectorXd* d_objective,
                                             Eigen::MatrixXd* d_constraints) const {
  if (stop_.Requested()) {
    *value = targeting::Evaluation{};
    value->ok = false;
    value->message = "the job was asked to stop";
    const auto n = static_cast<Eigen::Index>(controls().size());
    *d_objective = Eigen::VectorXd::Zero(n);
    *d_constraints = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(constraints().size()), n);
    return true;
  }
  return inner_.EvaluateWithGradients(x, value, d_objective, d_constraints);
}

}  // namespace titan::server
