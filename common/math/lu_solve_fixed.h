#pragma once
// Solve of a small general system A X = B of fixed size (N x N, N x K right-hand sides) by LU
// with partial (row) pivoting in plain loops: the first largest |entry| of a column as its
// pivot, the multipliers by division, the rank-one updates, then the unit lower forward and the
// upper back substitution per column. Eigen's PartialPivLU does the same factorisation, but its
// solve for a matrix right-hand side goes through blocked triangular solves and packing that
// cost several times the arithmetic at these sizes (a 15 x 15 system with 8 columns); the
// results agree with it to rounding, not bit for bit (the substitutions sum in another order).

#include <Eigen/Dense>
#include <cmath>
#include <utility>

namespace titan::math {

//! X with A X = B. A singular A (an exactly zero pivot) gives non-finite entries, as Eigen's
//! solve does. Units: X has those of B over those of A.
template <int N, int K>
Eigen::Matrix<double, N, K> PartialPivLuSolveFixed(const Eigen::Matrix<double, N, N>& a,
                                                   const Eigen::Matrix<double, N, K>& b) {
  static_assert(N >= 1 && K >= 1);
  // Row-major copies: the updates run along rows.
  double lu[N][N];
  double x[N][K];
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) lu[i][j] = a(i, j);
    for (int c = 0; c < K; ++c) x[i][c] = b(i, c);
  }
  for (int k = 0; k < N; ++k) {
    int pivot = k;
    double biggest = std::abs(lu[k][k]);
    for (int i = k + 1; i < N; ++i) {
      const double score = std::abs(lu[i][k]);
      if (score > biggest) {
        biggest = score;
        pivot = i;
      }
    }
    if (pivot != k) {
      for (int j = 0; j < N; ++j) std::swap(lu[k][j], lu[pivot][j]);
      for (int c = 0; c < K; ++c) std::swap(x[k][c], x[pivot][c]);
    }
    if (biggest == 0.0) continue;  // singular: the back substitution divides by the zero
    for (int i = k + 1; i < N; ++i) {
      const double m = lu[i][k] / lu[k][k];
      lu[i][k] = m;
      for (int j = k + 1; j < N; ++j) lu[i][j] -= m * lu[k][j];
      // The forward substitution (L y = P b) along with the factorisation.
      for (int c = 0; c < K; ++c) x[i][c] -= m * x[k][c];
    }
  }
  // U x = y.
  for (int i = N - 1; i >= 0; --i) {
    for (int j = i + 1; j < N; ++j) {
      for (int c = 0; c < K; ++c) x[i][c] -= lu[i][j] * x[j][c];
    }
    for (int c = 0; c < K; ++c) x[i][c] /= lu[i][i];
  }
  Eigen::Matrix<double, N, K> out;
  for (int i = 0; i < N; ++i) {
    for (int c = 0; c < K; ++c) out(i, c) = x[i][c];
  }
  return out;
}

}  // namespace titan::math
