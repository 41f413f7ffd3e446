#include "common/math/llt_solve3.h"

namespace titan::math {

Eigen::Matrix3d LltSolve3(const Eigen::LLT<Eigen::Matrix3d>& llt, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d& l = llt.matrixLLT();  // L in the lower triangle
  const double a0 = 1.0 / l(0, 0);
  const double a1 = 1.0 / l(1, 1);
  const double a2 = 1.0 / l(2, 2);
  Eigen::Matrix3d x;
  for (int j = 0; j < 3; ++j) {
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
