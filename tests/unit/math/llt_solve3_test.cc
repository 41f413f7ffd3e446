#include "common/math/llt_solve3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace titan::math {
namespace {

// Random symmetric positive definite matrices over twelve decades (inertia tensors of a launch
// vehicle span 1e3 to 1e8 kg m^2) and random right-hand sides, zeros and signed zeros among
// them: the solve equals Eigen's LLT::solve bit for bit, and solves the system.
template <int K>
void ExpectEigensSolveBitForBit(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 20000; ++n) {
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i) a(i) = u(rng) * std::pow(10.0, 6.0 * u(rng));
    const Eigen::Matrix3d spd =
        a * a.transpose() + Eigen::Matrix3d::Identity() * std::abs(u(rng)) * 1e6;
    Eigen::Matrix<double, 3, K> b;
    for (int i = 0; i < 3 * K; ++i) {
      const int pick = static_cast<int>(rng() % 10);
      b(i) = pick == 0 ? 0.0 : pick == 1 ? -0.0 : u(rng) * 1e7;
    }
    const Eigen::LLT<Eigen::Matrix3d> llt = spd.llt();
    ASSERT_EQ(llt.info(), Eigen::Success);
    const Eigen::Matrix<double, 3, K> want = llt.solve(b);
    const Eigen::Matrix<double, 3, K> got = LltSolve3<K>(llt, b);
    for (int i = 0; i < 3 * K; ++i) {
      ASSERT_EQ(got(i), want(i)) << "case " << n << " entry " << i;
      ASSERT_EQ(std::signbit(got(i)), std::signbit(want(i))) << "case " << n << " entry " << i;
    }
    ASSERT_LE((spd * got - b).norm(), 1e-6 * (spd.norm() * got.norm() + b.norm())) << n;
  }
}

// Three columns (the moment Jacobian of the autopilot loop) and eight (the jet directions of
// the variational pass).
TEST(LltSolve3, EqualsEigensMatrixSolveBitForBit) {
  ExpectEigensSolveBitForBit<3>(5);
  ExpectEigensSolveBitForBit<8>(6);
}

}  // namespace
}  // namespace titan::math
