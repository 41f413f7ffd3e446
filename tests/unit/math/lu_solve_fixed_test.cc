#include "common/math/lu_solve_fixed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace titan::math {
namespace {

// Random systems of the guidance's fixed-point size (15 x 15, 8 columns), entries over six
// decades, some with zeros on the diagonal (pivoting needed): the solve agrees with Eigen's
// PartialPivLU to rounding (its residual as small) and solves the system.
TEST(PartialPivLuSolveFixed, AgreesWithEigensLuAndSolvesTheSystem) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    Eigen::Matrix<double, 15, 15> a;
    for (int i = 0; i < 15 * 15; ++i) a(i) = u(rng) * std::pow(10.0, 3.0 * u(rng));
    if (n % 3 == 0) {
      for (int i = 0; i < 15; i += 2) a(i, i) = 0.0;
    }
    Eigen::Matrix<double, 15, 8> b;
    for (int i = 0; i < 15 * 8; ++i) b(i) = u(rng) * 1e4;
    const Eigen::Matrix<double, 15, 8> got = PartialPivLuSolveFixed<15, 8>(a, b);
    const Eigen::Matrix<double, 15, 8> want = a.partialPivLu().solve(b);
    const double cond = a.norm() * a.inverse().norm();
    ASSERT_LE((got - want).norm(), 1e-13 * cond * want.norm()) << "case " << n;
    ASSERT_LE((a * got - b).norm(), 1e-13 * (a.norm() * got.norm() + b.norm())) << "case " << n;
  }
}

// The pivot is the largest |entry| of its column: a system whose first column has its largest
// entry last is solved exactly where the unpivoted elimination would divide by a tiny pivot.
TEST(PartialPivLuSolveFixed, PivotsOnTheLargestEntry) {
  Eigen::Matrix2d a;
  a << 1e-20, 1.0, 1.0, 1.0;
  const Eigen::Vector2d b(1.0, 2.0);
  const Eigen::Vector2d x = PartialPivLuSolveFixed<2, 1>(a, b);
  EXPECT_NEAR(x[0], 1.0, 1e-15);
  EXPECT_NEAR(x[1], 1.0, 1e-15);
}

// A singular matrix gives non-finite entries (as Eigen's solve), never a finite wrong answer.
TEST(PartialPivLuSolveFixed, SingularGivesNonFinite) {
  Eigen::Matrix3d a;
  a << 1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 0.0, 1.0;
  const Eigen::Vector3d x = PartialPivLuSolveFixed<3, 1>(a, Eigen::Vector3d(1.0, 1.0, 1.0));
  EXPECT_FALSE(x.allFinite());
}

}  // namespace
}  // namespace titan::math
