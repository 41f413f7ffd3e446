#pragma once
// Scaling of the optimisation problem at the seed, and the condition number that shows its
// effect.
//
// Variables: u_j = (x_j - seed_j) / scale_j (so u = 0 is the seed, bit for bit, and one unit
// of u is the control's typical magnitude); bounds map to [(lower - seed) / scale,
// (upper - seed) / scale]. Constraints: row i of the constraint Jacobian in u,
// J_u(i, :) = dc_i/dx * diag(scale), is normalised: weight_i = 1 / ||J_u(i, :)||_2 (1 for a
// zero row). Objective: weight = 1 / ||d objective / du||_2 at the seed (1 for a zero gradient).

#include <Eigen/Dense>

namespace titan::targeting {

//! Weights that normalise the problem at the seed.
struct ProblemScaling {
  Eigen::VectorXd constraint_weight;  //!< multiplies c_i [1 / constraint unit] (m)
  double objective_weight = 1.0;      //!< multiplies the objective [1 / objective unit]
};

//! Weights from the seed's derivatives (x units): d_objective (n), d_constraints (m x n) and the
//! control scales (n, > 0). scale_constraints / scale_objective false: weights 1.
ProblemScaling ComputeScaling(const Eigen::VectorXd& d_objective,
                              const Eigen::MatrixXd& d_constraints,
                              const Eigen::VectorXd& control_scale, bool scale_constraints,
                              bool scale_objective);

//! 2-norm condition number sigma_max / sigma_min of a (any shape; sigma_min the min(rows,
//! cols)-th singular value, Eigen JacobiSVD); +inf if sigma_min <= max(rows, cols) * eps *
//! sigma_max (numerically rank-deficient) or a is zero; 1 for an empty matrix.
double ConditionNumber(const Eigen::MatrixXd& a);

}  // namespace titan::targeting
