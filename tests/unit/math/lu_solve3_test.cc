#include "common/math/lu_solve3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace titan::math {
namespace {

// Bit for bit Eigen's PartialPivLU solve: for random matrices, for matrices whose pivots need
// every row exchange, for a tie between two candidate pivots (the first is taken) and for a
// singular matrix (both give the same non-finite entries).
void ExpectSameAsEigen(const Eigen::Matrix3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ours = PartialPivLuSolve3(a, b);
  const Eigen::Vector3d eigen = a.partialPivLu().solve(b);
  for (int i = 0; i < 3; ++i) {
    if (std::isnan(eigen[i])) {
      EXPECT_TRUE(std::isnan(ours[i])) << i << "\n" << a;
    } else {
      EXPECT_EQ(ours[i], eigen[i]) << i << "\n" << a;
    }
  }
}

TEST(PartialPivLuSolve3, EqualsEigenBitForBitOnRandomSystems) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int k = 0; k < 2000; ++k) {
    Eigen::Matrix3d a;
    Eigen::Vector3d b;
    for (int i = 0; i < 9; ++i) a.data()[i] = u(rng);
    for (int i = 0; i < 3; ++i) b[i] = u(rng);
    ExpectSameAsEigen(a, b);
    // And it solves the system.
    EXPECT_LT((a * PartialPivLuSolve3(a, b) - b).norm(),
              1e-9 * (1.0 + b.norm()) * (1.0 + a.norm() * a.inverse().norm()));
  }
}

TEST(PartialPivLuSolve3, PivotsTiesAndSingularMatricesAsEigen) {
  Eigen::Matrix3d permuted;
  permuted << 0.0, 0.0, 2.0, 0.0, 3.0, 1.0, 5.0, 1.0, 1.0;  // every column needs a row exchange
  ExpectSameAsEigen(permuted, Eigen::Vector3d(1.0, 2.0, 3.0));
  Eigen::Matrix3d tie;
  tie << 2.0, 1.0, 0.0, -2.0, 4.0, 1.0, 1.0, 0.0, 3.0;  // |2| = |-2|: the first is the pivot
  ExpectSameAsEigen(tie, Eigen::Vector3d(-1.0, 0.5, 2.0));
  Eigen::Matrix3d singular;
  singular << 1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 1.0, 0.0, 1.0;  // row 2 = 2 row 1
  ExpectSameAsEigen(singular, Eigen::Vector3d(1.0, 2.0, 3.0));
  // A known solution.
  Eigen::Matrix3d a;
  a << 4.0, -2.0, 1.0, -2.0, 4.0, -2.0, 1.0, -2.0, 4.0;
  const Eigen::Vector3d x(1.0, -2.0, 3.0);
  EXPECT_LT((PartialPivLuSolve3(a, a * x) - x).norm(), 1e-14);
}

}  // namespace
}  // namespace titan::math
