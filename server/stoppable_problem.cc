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

}  // namespace titan::server
