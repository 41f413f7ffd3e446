#include "common/math/jet.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>

namespace titan::math {
namespace {

using J = Jet<2>;

// d f / dx at x by a central difference (step 1e-6, error O(1e-12) for these smooth functions).
double Central(const std::function<double(double)>& f, double x) {
  const double h = 1e-6;
  return (f(x + h) - f(x - h)) / (2 * h);
}

TEST(Jet, ElementaryFunctionsCarryTheirDerivatives) {
  struct Case {
    const char* name;
    std::function<J(const J&)> jet;
    std::function<double(double)> value;
    double x;
  };
  const Case cases[] = {
      {"sqrt", [](const J& x) { return sqrt(x); }, [](double x) { return std::sqrt(x); }, 2.3},
      {"sin", [](const J& x) { return sin(x); }, [](double x) { return std::sin(x); }, 0.7},
      {"cos", [](const J& x) { return cos(x); }, [](double x) { return std::cos(x); }, 0.7},
      {"tan", [](const J& x) { return tan(x); }, [](double x) { return std::tan(x); }, 0.4},
      {"asin", [](const J& x) { return asin(x); }, [](double x) { return std::asin(x); }, 0.3},
      {"acos", [](const J& x) { return acos(x); }, [](double x) { return std::acos(x); }, 0.3},
      {"atan", [](const J& x) { return atan(x); }, [](double x) { return std::atan(x); }, 1.3},
      {"exp", [](const J& x) { return exp(x); }, [](double x) { return std::exp(x); }, 0.9},
      {"expm1", [](const J& x) { return expm1(x); }, [](double x) { return std::expm1(x); }, 0.2},
      {"log", [](const J& x) { return log(x); }, [](double x) { return std::log(x); }, 3.1},
      {"pow", [](const J& x) { return pow(x, 2.5); }, [](double x) { return std::pow(x, 2.5); },
       1.7},
      {"abs<0", [](const J& x) { return abs(x); }, [](double x) { return std::abs(x); }, -1.2},
      {"quotient", [](const J& x) { return (x * x + 1.0) / (3.0 - x); },
       [](double x) { return (x * x + 1.0) / (3.0 - x); }, 0.8},
      {"reciprocal", [](const J& x) { return 2.0 / x; }, [](double x) { return 2.0 / x; }, 0.8},
  };
  for (const Case& c : cases) {
    const J y = c.jet(J::Seed(c.x, 1));
    EXPECT_DOUBLE_EQ(y.a, c.value(c.x)) << c.name;
    EXPECT_NEAR(y.v[1], Central(c.value, c.x), 1e-8 * (1 + std::abs(y.v[1]))) << c.name;
    EXPECT_EQ(y.v[0], 0.0) << c.name;  // the other direction is untouched
  }
}

TEST(Jet, Atan2HasBothPartials) {
  const J y = J::Seed(0.4, 0), x = J::Seed(-1.1, 1);
  const J a = atan2(y, x);
  EXPECT_DOUBLE_EQ(a.a, std::atan2(0.4, -1.1));
  EXPECT_NEAR(a.v[0], Central([](double s) { return std::atan2(s, -1.1); }, 0.4), 1e-9);
  EXPECT_NEAR(a.v[1], Central([](double s) { return std::atan2(0.4, s); }, -1.1), 1e-9);
}

TEST(Jet, ComparisonsLookAtTheValueOnly) {
  EXPECT_TRUE(J(1.0, J::Vector(5.0, 0.0)) == J(1.0));
  EXPECT_TRUE(J::Seed(1.0, 0) < 2.0);
  EXPECT_FALSE(J::Seed(1.0, 0) > 1.0);
}

TEST(Jet, EigenVectorsOfJetsMixWithDoubles) {
  Eigen::Matrix<J, 3, 1> v(J::Seed(1.0, 0), J(2.0), J::Seed(-0.5, 1));
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix<J, 3, 1> w = R * v;  // double matrix times jet vector
  // d(Rv)/dv_0 is R's first column, d/dv_2 its third.
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(w[i].v[0], R(i, 0));
    EXPECT_DOUBLE_EQ(w[i].v[1], R(i, 2));
  }
  const J n = sqrt(v.squaredNorm());
  EXPECT_NEAR(n.v[0], 1.0 / n.a, 1e-15);  // d|v|/dv_0 = v_0 / |v|
  const Eigen::Matrix<J, 3, 1> c = v.cross(w);
  EXPECT_NEAR(c[0].a, (Eigen::Vector3d(1, 2, -0.5).cross(R * Eigen::Vector3d(1, 2, -0.5)))[0],
              1e-15);
}

TEST(Jet, LiftChainsAFunctionsOwnPartials) {
  Eigen::Matrix<J, 2, 1> args(J::Seed(1.0, 0), J(3.0, J::Vector(0.5, 2.0)));
  // f(a, b) with df/da = 4, df/db = -1 at the point.
  const J f = Lift<2, 2>(7.0, Eigen::Vector2d(4.0, -1.0), args);
  EXPECT_EQ(f.a, 7.0);
  EXPECT_EQ(f.v[0], 4.0 * 1.0 - 1.0 * 0.5);
  EXPECT_EQ(f.v[1], -1.0 * 2.0);
}

}  // namespace
}  // namespace titan::math
