#include "common/targeting/scaling.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

namespace titan::targeting {

ProblemScaling ComputeScaling(const Eigen::VectorXd& d_objective,
                              const Eigen::MatrixXd& d_constraints,
                              const Eigen::VectorXd& control_scale, bool scale_constraints,
                              bool scale_objective) {
  ProblemScaling s;
  const Eigen::Index m = d_constraints.rows();
  s.constraint_weight = Eigen::VectorXd::Ones(m);
  if (scale_constraints) {
    for (Eigen::Index i = 0; i < m; ++i) {
      const double norm = d_constraints.row(i).cwiseProduct(control_scale.transpose()).norm();
      if (norm > 0.0 && std::isfinite(norm)) s.constraint_weight(i) = 1.0 / norm;
    }
  }
  if (scale_objective) {
    const double norm = d_objective.cwiseProduct(control_scale).norm();
    if (norm > 0.0 && std::isfinite(norm)) s.objective_weight = 1.0 / norm;
  }
  return s;
}

double ConditionNumber(const Eigen::MatrixXd& a) {
  if (a.size() == 0) return 1.0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  const Eigen::VectorXd& sigma = svd.singularValues();  // descending
  const double largest = sigma(0);
  const double smallest = sigma(sigma.size() - 1);
  const double eps = std::numeric_limits<double>::epsilon();
  if (!(largest > 0.0) ||
      smallest <= static_cast<double>(std::max(a.rows(), a.cols())) * eps * largest) {
    return std::numeric_limits<double>::infinity();
  }
  return largest / smallest;
}

}  // namespace titan::targeting
