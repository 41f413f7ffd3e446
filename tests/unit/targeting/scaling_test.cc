#include "common/targeting/scaling.h"

#include <gtest/gtest.h>

#include <cmath>

namespace titan::targeting {
namespace {

TEST(ConditionNumber, IsTheSingularValueRatio) {
  EXPECT_DOUBLE_EQ(ConditionNumber(Eigen::Vector2d(1.0, 1e3).asDiagonal().toDenseMatrix()), 1e3);
  // Rotation times diag(2, 0.5): singular values 2 and 0.5.
  const double c = std::cos(0.3);
  const double s = std::sin(0.3);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  EXPECT_NEAR(ConditionNumber(r * Eigen::Vector2d(2.0, 0.5).asDiagonal()), 4.0, 1e-14);
  // Wide (2 x 3) matrix with orthogonal rows of norms 3 and 1: the condition number is 3.
  Eigen::MatrixXd wide(2, 3);
  wide << 3, 0, 0, 0, 0.6, 0.8;
  EXPECT_NEAR(ConditionNumber(wide), 3.0, 1e-14);
}

TEST(ConditionNumber, RankDeficientIsInfiniteAndEmptyIsOne) {
  Eigen::MatrixXd a(2, 2);
  a << 1, 2, 2, 4;
  EXPECT_TRUE(std::isinf(ConditionNumber(a)));
  EXPECT_TRUE(std::isinf(ConditionNumber(Eigen::MatrixXd::Zero(2, 3))));
  EXPECT_EQ(ConditionNumber(Eigen::MatrixXd(0, 3)), 1.0);
}

TEST(ComputeScaling, NormalisesRowsInScaledVariables) {
  Eigen::MatrixXd dc(2, 2);
  dc << 3e6, 4e2, 0, 0;  // second row zero: weight 1
  const Eigen::Vector2d scale(1e-6, 1e-2);
  const ProblemScaling s = ComputeScaling(Eigen::Vector2d(0.0, 500.0), dc, scale, true, true);
  // Row 0 in u: (3, 4), norm 5.
  EXPECT_DOUBLE_EQ(s.constraint_weight(0), 0.2);
  EXPECT_EQ(s.constraint_weight(1), 1.0);
  EXPECT_DOUBLE_EQ(s.objective_weight, 1.0 / 5.0);  // gradient in u: (0, 5)
  const ProblemScaling off = ComputeScaling(Eigen::Vector2d(0.0, 500.0), dc, scale, false, false);
  EXPECT_EQ(off.constraint_weight(0), 1.0);
  EXPECT_EQ(off.objective_weight, 1.0);
}

}  // namespace
}  // namespace titan::targeting
