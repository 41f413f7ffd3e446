#pragma once
// Solve of a general 3x3 system by LU with partial (row) pivoting: the arithmetic of Eigen's
// PartialPivLU<Matrix3d> followed by solve on a vector, bit for bit (the first largest |entry|
// of a column as its pivot, the multipliers by division, the rank-one updates, then the unit
// lower forward substitution and the upper back substitution in Eigen's unrolled order),
// without the factorisation object (the permutation matrix, the L1 norm it also computes).

#include <Eigen/Dense>

namespace titan::math {

//! x with A x = b; equals a.partialPivLu().solve(b) bit for bit, including a singular A
//! (an exactly zero pivot is not divided by, and the solve divides by it as Eigen's does).
//! Units: x has those of b over those of A.
Eigen::Vector3d PartialPivLuSolve3(const Eigen::Matrix3d& a, const Eigen::Vector3d& b);

}  // namespace titan::math
