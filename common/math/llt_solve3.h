#pragma once
// Solve of a 3x3 symmetric positive definite system for a 3xK right-hand side from its
// Cholesky factor: the arithmetic of Eigen's LLT::solve on a matrix (column-form forward
// substitution, dot-form back substitution, both multiplying by the reciprocals of the
// diagonal), bit for bit, without the blocked triangular-solve machinery it goes through for a
// matrix right-hand side (packing, dynamic-size kernels), which costs several times the
// arithmetic at this size.

#include <Eigen/Dense>

namespace titan::math {

//! X with A X = B for the factor llt of A (llt.info() == Eigen::Success); equals
//! llt.solve(B) bit for bit. Units: X has those of B over those of A.
template <int K>
Eigen::Matrix<double, 3, K> LltSolve3(const Eigen::LLT<Eigen::Matrix3d>& llt,
                                      const Eigen::Matrix<double, 3, K>& b) {
  const Eigen::Matrix3d& l = llt.matrixLLT();  // L in the lower triangle
  const double a0 = 1.0 / l(0, 0);
  const double a1 = 1.0 / l(1, 1);
  const double a2 = 1.0 / l(2, 2);
  Eigen::Matrix<double, 3, K> x;
  for (int j = 0; j < K; ++j) {
    // L y = b, column form (as Eigen's triangular_solve_matrix for a column-major factor).
    double y0 = b(0, j);
    double y1 = b(1, j);
    double y2 = b(2, j);
    y0 *= a0;
    y1 -= y0 * l(1, 0);
    y2 -= y0 * l(2, 0);
    y1 *= a1;
    y2 -= y1 * l(2, 1);
    y2 *= a2;
    // L^T x = y, dot form from the last row (the row-major view of the factor). The sums start
    // from +0 as Eigen's do: that decides the sign of a zero result.
    const double x2 = (y2 - 0.0) * a2;
    const double x1 = (y1 - (0.0 + l(2, 1) * x2)) * a1;
    const double x0 = (y0 - ((0.0 + l(1, 0) * x1) + l(2, 0) * x2)) * a0;
    x(0, j) = x0;
    x(1, j) = x1;
    x(2, j) = x2;
  }
  return x;
}

}  // namespace titan::math
