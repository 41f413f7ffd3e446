#include "common/math/lu_solve3.h"

#include <cmath>
#include <utility>

namespace titan::math {

Eigen::Vector3d PartialPivLuSolve3(const Eigen::Matrix3d& a, const Eigen::Vector3d& b) {
  double lu[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) lu[i][j] = a(i, j);
  }
  double x[3] = {b[0], b[1], b[2]};
  // Columns 0 and 1 (Eigen handles the last diagonal entry without a step of its own).
  for (int k = 0; k < 2; ++k) {
    int pivot = k;
    double biggest = std::abs(lu[k][k]);
    for (int i = k + 1; i < 3; ++i) {
      const double score = std::abs(lu[i][k]);
      if (score > biggest) {
        biggest = score;
        pivot = i;
      }
    }
    if (biggest != 0.0) {
      if (pivot != k) {
        for (int j = 0; j < 3; ++j) std::swap(lu[k][j], lu[pivot][j]);
      }
      for (int i = k + 1; i < 3; ++i) lu[i][k] /= lu[k][k];
    }
    // The row transposition applies to the right-hand side in the same order (P b).
    std::swap(x[k], x[pivot]);
    for (int i = k + 1; i < 3; ++i) {
      for (int j = k + 1; j < 3; ++j) lu[i][j] -= lu[i][k] * lu[k][j];
    }
  }
  // L y = P b, L unit lower triangular.
  x[1] -= lu[1][0] * x[0];
  x[2] -= lu[2][0] * x[0] + lu[2][1] * x[1];
  // U x = y.
  x[2] /= lu[2][2];
  x[1] -= lu[1][2] * x[2];
  x[1] /= lu[1][1];
  x[0] -= lu[0][1] * x[1] + lu[0][2] * x[2];
  x[0] /= lu[0][0];
  return {x[0], x[1], x[2]};
}

}  // namespace titan::math
