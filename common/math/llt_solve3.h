#pragma once
// Solve of a 3x3 symmetric positive definite system for a 3x3 right-hand side from its
// Cholesky factor: the arithmetic of Eigen's LLT::solve on a matrix (column-form forward
// substitution, dot-form back substitution, both multiplying by the reciprocals of the
// diagonal), bit for bit, without the blocked triangular-solve machinery it goes through for a
// matrix right-hand side (packing, dynamic-size kernels), which costs several times the
// arithmetic at this size.

#include <Eigen/Dense>

namespace titan::math {

//! X with A X = B for the factor llt of A (llt.info() == Eigen::Success); equals
//! llt.solve(B) bit for bit. Units: X has those of B over those of A.
Eigen::Matrix3d LltSolve3(const Eigen::LLT<Eigen::Matrix3d>& llt, const Eigen::Matrix3d& b);

}  // namespace titan::math
