#include "common/math/grid_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/math/monotone_cubic.h"

namespace titan::math {
namespace {

using testing::HasSubstr;

constexpr GridInterpolation kLinear = GridInterpolation::kLinear;
constexpr GridInterpolation kCubic = GridInterpolation::kMonotoneCubic;
constexpr GridInterpolation kHermite = GridInterpolation::kCubicHermite;

// Message of the std::invalid_argument thrown by building a table (empty if none is thrown).
template <int N>
std::string ConstructionError(std::array<std::vector<double>, N> axes, std::vector<double> values,
                              std::array<std::string, N> names = {}) {
  try {
    GridTable<N> table("CA_test", std::move(axes), std::move(values), kCubic, OutOfGrid::kClamp,
                       std::move(names));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Random strictly increasing axis of n nodes starting at x0 with spacings in [0.2, 1].
std::vector<double> RandomAxis(std::mt19937& rng, std::size_t n, double x0) {
  std::uniform_real_distribution<double> spacing(0.2, 1.0);
  std::vector<double> x{x0};
  for (std::size_t i = 1; i < n; ++i) x.push_back(x.back() + spacing(rng));
  return x;
}

// Random node values of three kinds, to exercise every branch of the PCHIP slope rule:
// 0: continuous in [-1, 1] (sign changes, end-slope limiter); 1: quantised to multiples of 0.5
// (plateaus, zero secants); 2: increasing (harmonic-mean branch everywhere).
std::vector<double> RandomValues(std::mt19937& rng, std::size_t count, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(count);
  double run = 0.0;
  for (double& value : v) {
    if (kind == 0) {
      value = u(rng);
    } else if (kind == 1) {
      value = 0.5 * std::round(2.0 * u(rng));
    } else {
      run += 1.1 + u(rng);
      value = run;
    }
  }
  return v;
}

double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Whole-line PCHIP reference straight from monotone_cubic.h.
ValueSlope WholeLine(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  const std::vector<double> d = MonotoneSlopes(x, y);
  return HermiteEvaluate(x, y, d, FindInterval(x, xq), xq);
}

// ---------------------------------------------------------------------------------------------
// Validation

// The bucket index of the interval search gives FindInterval's interval everywhere in the range:
// at and next to every node (where rounding of the bucket number matters), at random points,
// on random axes, on an axis with intervals of very different lengths (the aerodynamic Mach
// grid) and on one whose shortest interval would need more buckets than the cap.
TEST(GridAxisIndexTest, FindIsFindIntervalOverTheRange) {
  std::mt19937 rng(71);
  std::vector<std::vector<double>> axes{{0.0, 0.5, 0.7, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.5,
                                         2.0, 2.5, 3.0, 3.5, 5.0, 6.0, 8.0, 10.0},
                                        {-1.0, 1.0},
                                        {0.0, 1e-6, 1.0, 2.0, 1e4}};
  for (std::size_t n : {2u, 3u, 5u, 9u, 19u}) axes.push_back(RandomAxis(rng, n, -3.0));
  for (const std::vector<double>& x : axes) {
    const GridAxisIndex index(x);
    std::vector<double> queries;
    for (double node : x) {
      queries.push_back(node);
      queries.push_back(std::nextafter(node, -1e300));
      queries.push_back(std::nextafter(node, 1e300));
    }
    for (int k = 0; k < 2000; ++k) queries.push_back(Uniform(rng, x.front(), x.back()));
    for (double xq : queries) {
      if (!(xq >= x.front() && xq <= x.back())) continue;
      ASSERT_EQ(index.Find(x, xq), FindInterval(x, xq)) << "axis of " << x.size() << " x " << xq;
    }
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      EXPECT_EQ(index.h[i], x[i + 1] - x[i]);
      EXPECT_EQ(index.inv_h[i], 1.0 / (x[i + 1] - x[i]));
    }
  }
}

TEST(GridTableValidation, AxisWithFewerThanTwoPointsThrowsNamingTheAxis) {
  const std::string named =
      ConstructionError<2>({{{0.0, 1.0}, {0.5}}}, {1.0, 2.0}, {"mach", "alpha"});
  EXPECT_THAT(named, HasSubstr("CA_test"));
  EXPECT_THAT(named, HasSubstr("axis 'alpha' (1)"));
  EXPECT_THAT(named, HasSubstr("has 1 point"));
  EXPECT_THAT(named, HasSubstr("at least 2"));
  const std::string unnamed = ConstructionError<1>({{{}}}, {});
  EXPECT_THAT(unnamed, HasSubstr("axis 0 has 0 point"));
}

TEST(GridTableValidation, NonFiniteAxisNodeThrowsNamingAxisAndIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::string e1 = ConstructionError<1>({{{0.0, 1.0, nan}}}, {1.0, 2.0, 3.0});
  EXPECT_THAT(e1, HasSubstr("CA_test"));
  EXPECT_THAT(e1, HasSubstr("axis 0 node 2 is not finite (nan)"));
  const std::string e2 =
      ConstructionError<2>({{{0.0, 1.0}, {-inf, 1.0}}}, {1.0, 2.0, 3.0, 4.0}, {"mach", "beta"});
  EXPECT_THAT(e2, HasSubstr("axis 'beta' (1) node 0 is not finite (-inf)"));
}

TEST(GridTableValidation, AxisNotStrictlyIncreasingThrowsNamingIndexAndValues) {
  const std::string equal = ConstructionError<1>({{{0.0, 0.5, 0.5, 1.0}}}, {1, 2, 3, 4});
  EXPECT_THAT(equal, HasSubstr("CA_test"));
  EXPECT_THAT(equal, HasSubstr("axis 0 is not strictly increasing at node 2"));
  EXPECT_THAT(equal, HasSubstr("x[1] = 0.5, x[2] = 0.5"));
  const std::string decreasing = ConstructionError<3>({{{0.0, 1.0}, {0.0, 1.0}, {2.0, 1.0}}},
                                                      std::vector<double>(8, 0.0), {"m", "a", "b"});
  EXPECT_THAT(decreasing, HasSubstr("axis 'b' (2) is not strictly increasing at node 1"));
  EXPECT_THAT(decreasing, HasSubstr("x[0] = 2, x[1] = 1"));
}

TEST(GridTableValidation, ValuesSizeMismatchThrowsGivingBothSizes) {
  const std::string e =
      ConstructionError<2>({{{0.0, 1.0, 2.0}, {0.0, 1.0}}}, std::vector<double>(5, 0.0));
  EXPECT_THAT(e, HasSubstr("CA_test"));
  EXPECT_THAT(e, HasSubstr("values has 5 entries but the axes need 6 (3 x 2)"));
}

TEST(GridTableValidation, NonFiniteValueThrowsNamingFlatIndexAndNode) {
  std::vector<double> v(12, 1.0);
  v[7] = std::numeric_limits<double>::infinity();  // node [1, 0, 1] of a 2 x 2 x 3 grid
  const std::string e = ConstructionError<3>({{{0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0, 2.0}}}, v);
  EXPECT_THAT(e, HasSubstr("CA_test"));
  EXPECT_THAT(e, HasSubstr("value at flat index 7 (node [1, 0, 1]) is not finite (inf)"));
  v[7] = 1.0;
  v[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(ConstructionError<3>({{{0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0, 2.0}}}, v),
              HasSubstr("flat index 0 (node [0, 0, 0]) is not finite (nan)"));
}

TEST(GridTableValidation, ValidTableBuildsAndKeepsItsData) {
  EXPECT_EQ(ConstructionError<2>({{{0.0, 1.0}, {0.0, 1.0}}}, {1, 2, 3, 4}), "");
  const Table2 t("CN", {{{0.5, 1.0, 2.0}, {-0.1, 0.1}}}, {1, 2, 3, 4, 5, 6}, kLinear,
                 OutOfGrid::kThrow, {"mach", "alpha"});
  EXPECT_EQ(t.name(), "CN");
  EXPECT_EQ(t.axis(0), (std::vector<double>{0.5, 1.0, 2.0}));
  EXPECT_EQ(t.axis_name(1), "alpha");
  EXPECT_EQ(t.values().size(), 6u);
  EXPECT_EQ(t.method(), kLinear);
  EXPECT_EQ(t.policy(), OutOfGrid::kThrow);
  EXPECT_EQ(t.NodeValue({2, 0}), 5.0);  // row-major, last axis fastest: 2 * 2 + 0
  EXPECT_EQ(t.NodeValue({1, 1}), 4.0);
  try {
    (void)t.NodeValue({3, 0});
    ADD_FAILURE() << "NodeValue did not throw";
  } catch (const std::out_of_range& e) {
    EXPECT_THAT(e.what(), HasSubstr("CN"));
    EXPECT_THAT(e.what(), HasSubstr("axis 'mach' (0) node index 3 is not below the axis size 3"));
  }
}

// ---------------------------------------------------------------------------------------------
// Out of grid

TEST(GridTableOutOfGrid, ClampUsesTheEdgeValueAndZeroesThatGradientComponent) {
  std::mt19937 rng(11);
  for (GridInterpolation method : {kLinear, kCubic, kHermite}) {
    const Table2 t("CA", {RandomAxis(rng, 5, 0.0), RandomAxis(rng, 4, -1.0)},
                   RandomValues(rng, 20, 0), method);
    const double x_hi = t.axis(0).back();
    const double y_lo = t.axis(1).front();
    const double y = -0.6;
    const auto edge = t.Evaluate({x_hi, y});
    const auto out = t.Evaluate({x_hi + 3.0, y});
    EXPECT_EQ(out.value, edge.value);
    EXPECT_EQ(out.gradient[0], 0.0);
    EXPECT_EQ(out.gradient[1], edge.gradient[1]);
    EXPECT_NE(edge.gradient[0], 0.0);  // random data: the edge interval has a nonzero slope
    const auto corner = t.Evaluate({-std::numeric_limits<double>::infinity(), y_lo - 1.0});
    const auto corner_edge = t.Evaluate({t.axis(0).front(), y_lo});
    EXPECT_EQ(corner.value, corner_edge.value);
    EXPECT_EQ(corner.value, t.NodeValue({0, 0}));
    EXPECT_EQ(corner.gradient[0], 0.0);
    EXPECT_EQ(corner.gradient[1], 0.0);
  }
}

// A clamped cubic axis reduces only its end node's line (the Hermite weights there are exactly
// those of the node value): the same value and other gradient components as the full
// interpolation at the edge coordinate, bit for bit, for each axis and each end of a 3-D table,
// and for two axes clamped at once.
TEST(GridTableOutOfGrid, ClampedCubicAxesGiveTheEdgeInterpolationExactly) {
  std::mt19937 rng(13);
  for (int kind = 0; kind < 3; ++kind) {
    const Table3 t("CN",
                   {RandomAxis(rng, 6, 0.0), RandomAxis(rng, 5, -1.0), RandomAxis(rng, 4, 2.0)},
                   RandomValues(rng, std::size_t{6} * 5 * 4, kind), kCubic);
    for (int n = 0; n < 50; ++n) {
      std::array<double, 3> p;
      for (std::size_t k = 0; k < 3; ++k)
        p[k] =
            Uniform(rng, t.axis(static_cast<int>(k)).front(), t.axis(static_cast<int>(k)).back());
      for (int mask = 1; mask < 8; ++mask) {
        if (mask == 7) continue;  // every axis clamped: a node value, checked elsewhere
        std::array<double, 3> edge = p;
        std::array<double, 3> out = p;
        for (std::size_t k = 0; k < 3; ++k) {
          if (!(mask & (1 << k))) continue;
          const std::vector<double>& x = t.axis(static_cast<int>(k));
          const bool high = (n + static_cast<int>(k)) % 2 == 0;
          edge[k] = high ? x.back() : x.front();
          out[k] = high ? x.back() + 0.5 : x.front() - 0.5;
        }
        const auto want = t.Evaluate(edge);
        const auto got = t.Evaluate(out);
        ASSERT_EQ(got.value, want.value) << "kind " << kind << " mask " << mask;
        for (std::size_t k = 0; k < 3; ++k) {
          if (mask & (1 << k)) {
            EXPECT_EQ(got.gradient[k], 0.0);
          } else {
            EXPECT_EQ(got.gradient[k], want.gradient[k]) << "kind " << kind << " mask " << mask;
          }
        }
      }
    }
  }
}

TEST(GridTableOutOfGrid, ThrowPolicyNamesTableAxisValueAndRange) {
  const Table2 t("CA_thrust", {{{0.5, 1.0, 2.0}, {-0.25, 0.25}}}, {1, 2, 3, 4, 5, 6}, kCubic,
                 OutOfGrid::kThrow, {"mach", "alpha"});
  EXPECT_NO_THROW(t.Evaluate({0.5, 0.25}));  // the range is closed
  EXPECT_NO_THROW(t.Evaluate({2.0, -0.25}));
  try {
    (void)t.Evaluate({1.5, 0.375});
    ADD_FAILURE() << "Evaluate did not throw";
  } catch (const std::out_of_range& e) {
    EXPECT_THAT(e.what(), HasSubstr("CA_thrust"));
    EXPECT_THAT(e.what(),
                HasSubstr("axis 'alpha' (1) query 0.375 is outside the range [-0.25, 0.25]"));
  }
  const Table1 u("drag", {{{0.0, 1.0}}}, {1, 2}, kLinear, OutOfGrid::kThrow);
  try {
    (void)u.Evaluate({-1e-9});
    ADD_FAILURE() << "Evaluate did not throw";
  } catch (const std::out_of_range& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("GridTable 'drag': axis 0 query -1e-09 is outside the range [0, 1]"));
  }
}

TEST(GridTableOutOfGrid, NaNQueryThrowsInvalidArgumentUnderBothPolicies) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (OutOfGrid policy : {OutOfGrid::kClamp, OutOfGrid::kThrow}) {
    const Table2 t("CY", {{{0.0, 1.0}, {0.0, 1.0}}}, {1, 2, 3, 4}, kCubic, policy,
                   {"mach", "beta"});
    try {
      (void)t.Evaluate({0.5, nan});
      ADD_FAILURE() << "Evaluate did not throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("GridTable 'CY': axis 'beta' (1) query coordinate is NaN"));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Exactness

// Both methods interpolate: at every grid node the value is the node's data. At t = 0 and t = 1
// the Hermite basis is exactly (1, 0, 0, 0) or (0, 0, 1, 0), so cubic is exact to the bit; the
// linear form y0 + s (x - x0) is exact to rounding, 1e-15 relative.
TEST(GridTableExactness, ReproducesNodeValues) {
  std::mt19937 rng(3);
  const std::array<std::vector<double>, 3> axes{RandomAxis(rng, 4, 0.0), RandomAxis(rng, 3, 1.0),
                                                RandomAxis(rng, 5, -2.0)};
  const std::vector<double> v = RandomValues(rng, 60, 0);
  for (GridInterpolation method : {kLinear, kCubic, kHermite}) {
    const Table3 t("C", axes, v, method);
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        for (std::size_t k = 0; k < 5; ++k) {
          const double got = t.Evaluate({axes[0][i], axes[1][j], axes[2][k]}).value;
          const double want = t.NodeValue({i, j, k});
          if (method == kCubic) {
            EXPECT_EQ(got, want);
          } else {
            EXPECT_NEAR(got, want, 1e-15);
          }
        }
      }
    }
  }
}

// Multilinear interpolation reproduces any function linear in each coordinate. Cubic does too:
// PCHIP is exact on linear data along each line, and the intermediate values along the earlier
// axes are again linear in that axis' coordinate. Values of order 10 and several operations per
// axis give rounding of a few 1e-15; tolerance 1e-12.
TEST(GridTableExactness, ReproducesMultilinearFunctions) {
  std::mt19937 rng(5);
  const auto f2 = [](double x, double y) { return 1.5 - 2.0 * x + 0.75 * y + 0.5 * x * y; };
  const std::array<std::vector<double>, 2> axes2{RandomAxis(rng, 6, -1.0), RandomAxis(rng, 5, 0.0)};
  std::vector<double> v2;
  for (double x : axes2[0]) {
    for (double y : axes2[1]) v2.push_back(f2(x, y));
  }
  const auto f3 = [](double x, double y, double z) {
    return 0.3 + x - 0.5 * y + 2.0 * z + 0.25 * x * y - 0.2 * y * z + 0.1 * x * z -
           0.05 * x * y * z;
  };
  const std::array<std::vector<double>, 3> axes3{RandomAxis(rng, 4, 0.0), RandomAxis(rng, 5, -2.0),
                                                 RandomAxis(rng, 3, 1.0)};
  std::vector<double> v3;
  for (double x : axes3[0]) {
    for (double y : axes3[1]) {
      for (double z : axes3[2]) v3.push_back(f3(x, y, z));
    }
  }
  for (GridInterpolation method : {kLinear, kCubic, kHermite}) {
    const Table2 t2("bilinear", axes2, v2, method);
    const Table3 t3("trilinear", axes3, v3, method);
    for (int n = 0; n < 500; ++n) {
      const double x = Uniform(rng, axes2[0].front(), axes2[0].back());
      const double y = Uniform(rng, axes2[1].front(), axes2[1].back());
      const auto r2 = t2.Evaluate({x, y});
      EXPECT_NEAR(r2.value, f2(x, y), 1e-12);
      EXPECT_NEAR(r2.gradient[0], -2.0 + 0.5 * y, 1e-12);
      EXPECT_NEAR(r2.gradient[1], 0.75 + 0.5 * x, 1e-12);
      const double a = Uniform(rng, axes3[0].front(), axes3[0].back());
      const double b = Uniform(rng, axes3[1].front(), axes3[1].back());
      const double c = Uniform(rng, axes3[2].front(), axes3[2].back());
      const auto r3 = t3.Evaluate({a, b, c});
      EXPECT_NEAR(r3.value, f3(a, b, c), 1e-12);
      EXPECT_NEAR(r3.gradient[0], 1.0 + 0.25 * b + 0.1 * c - 0.05 * b * c, 1e-12);
      EXPECT_NEAR(r3.gradient[1], -0.5 + 0.25 * a - 0.2 * c - 0.05 * a * c, 1e-12);
      EXPECT_NEAR(r3.gradient[2], 2.0 - 0.2 * b + 0.1 * a - 0.05 * a * b, 1e-12);
    }
  }
}

// Two-node axes: PCHIP's slopes are the secant, so cubic is the straight line (1e-15 rounding).
TEST(GridTableExactness, TwoNodeAxisCubicIsLinear) {
  const Table1 cubic("c", {{{1.0, 3.0}}}, {2.0, -1.0}, kCubic);
  const Table1 linear("l", {{{1.0, 3.0}}}, {2.0, -1.0}, kLinear);
  for (double x = 1.0; x <= 3.0; x += 0.125) {
    EXPECT_NEAR(cubic.Evaluate({x}).value, 2.0 - 1.5 * (x - 1.0), 1e-15);
    EXPECT_NEAR(cubic.Evaluate({x}).gradient[0], -1.5, 1e-15);
    EXPECT_NEAR(linear.Evaluate({x}).value, 2.0 - 1.5 * (x - 1.0), 1e-15);
  }
}

// Data monotone along every axis with sharp steps: the monotone cubic stays within the data's
// bounds everywhere (each 1-D PCHIP stays within its data's range, so each sequential stage
// does). The bounds are met to rounding, 1e-14.
TEST(GridTableExactness, MonotoneCubicDoesNotOvershootAStepTable) {
  const std::vector<double> ax{0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  const std::vector<double> ay{-2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0};
  const std::vector<double> az{0.0, 0.1, 0.2, 0.3, 1.0};
  std::vector<double> sum;
  std::vector<double> product;
  for (std::size_t i = 0; i < ax.size(); ++i) {
    for (std::size_t j = 0; j < ay.size(); ++j) {
      for (std::size_t k = 0; k < az.size(); ++k) {
        sum.push_back((i >= 3 ? 1.0 : 0.0) + (j >= 4 ? 2.0 : 0.0) + (k >= 2 ? 0.5 : 0.0));
        product.push_back((i >= 2 ? 1.0 : 0.0) * (j >= 3 ? 1.0 : 0.0) * (k >= 4 ? 1.0 : 0.0));
      }
    }
  }
  const Table3 t_sum("step_sum", {ax, ay, az}, sum, kCubic);
  const Table3 t_product("step_product", {ax, ay, az}, product, kCubic);
  double lo_sum = 1.0;
  double hi_sum = 0.0;
  for (double x = 0.0; x <= 5.0; x += 0.1) {
    for (double y = -2.0; y <= 2.0; y += 0.1) {
      for (double z = 0.0; z <= 1.0; z += 0.025) {
        const double s = t_sum.Evaluate({x, y, z}).value;
        const double p = t_product.Evaluate({x, y, z}).value;
        lo_sum = std::min(lo_sum, s);
        hi_sum = std::max(hi_sum, s);
        ASSERT_GE(s, -1e-14) << x << " " << y << " " << z;
        ASSERT_LE(s, 3.5 + 1e-14) << x << " " << y << " " << z;
        ASSERT_GE(p, -1e-14) << x << " " << y << " " << z;
        ASSERT_LE(p, 1.0 + 1e-14) << x << " " << y << " " << z;
      }
    }
  }
  EXPECT_NEAR(lo_sum, 0.0, 1e-14);  // the scan reaches both plateaus
  EXPECT_NEAR(hi_sum, 3.5, 1e-14);
  // In 1-D the interpolant is also monotone: slope never negative on a rising step.
  const Table1 step("step", {ax}, {0.0, 0.0, 1.0, 1.0, 3.0, 3.0}, kCubic);
  for (double x = 0.0; x <= 5.0; x += 0.01) {
    const auto r = step.Evaluate({x});
    EXPECT_GE(r.value, -1e-15);
    EXPECT_LE(r.value, 3.0 + 1e-15);
    EXPECT_GE(r.gradient[0], -1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// Local stencil equals whole-line PCHIP, bit for bit

// Query points: random, plus every knot and the two edges of each axis.
std::vector<double> Queries(std::mt19937& rng, const std::vector<double>& x, int random_count) {
  std::vector<double> q(x.begin(), x.end());
  for (int n = 0; n < random_count; ++n) q.push_back(Uniform(rng, x.front(), x.back()));
  return q;
}

TEST(GridTableWholeLine, OneDimensionMatchesMonotoneSlopesExactly) {
  std::mt19937 rng(17);
  for (std::size_t n : {2u, 3u, 4u, 5u, 6u, 9u}) {
    for (int kind = 0; kind < 3; ++kind) {
      for (int rep = 0; rep < 5; ++rep) {
        const std::vector<double> x = RandomAxis(rng, n, Uniform(rng, -3.0, 3.0));
        const std::vector<double> y = RandomValues(rng, n, kind);
        const Table1 t("line", {x}, y, kCubic);
        for (double xq : Queries(rng, x, 60)) {
          const ValueSlope want = WholeLine(x, y, xq);
          const auto got = t.Evaluate({xq});
          ASSERT_EQ(got.value, want.value) << "n=" << n << " kind=" << kind << " x=" << xq;
          ASSERT_EQ(got.gradient[0], want.slope) << "n=" << n << " kind=" << kind << " x=" << xq;
        }
      }
    }
  }
}

TEST(GridTableWholeLine, TwoDimensionsMatchSequentialWholeLinesExactly) {
  std::mt19937 rng(23);
  for (std::size_t nx : {2u, 3u, 4u, 7u}) {
    for (std::size_t ny : {2u, 3u, 5u, 8u}) {
      for (int kind = 0; kind < 3; ++kind) {
        const std::vector<double> ax = RandomAxis(rng, nx, 0.0);
        const std::vector<double> ay = RandomAxis(rng, ny, -1.0);
        const std::vector<double> v = RandomValues(rng, nx * ny, kind);
        const Table2 t("plane", {ax, ay}, v, kCubic);
        const std::vector<double> qx = Queries(rng, ax, 8);
        const std::vector<double> qy = Queries(rng, ay, 8);
        for (double xq : qx) {
          for (double yq : qy) {
            // Last axis first: PCHIP along y on every whole line x = ax[i], then along x.
            std::vector<double> g(nx);
            for (std::size_t i = 0; i < nx; ++i) {
              const std::vector<double> line(v.begin() + static_cast<long>(i * ny),
                                             v.begin() + static_cast<long>((i + 1) * ny));
              g[i] = WholeLine(ay, line, yq).value;
            }
            const ValueSlope want = WholeLine(ax, g, xq);
            const auto got = t.Evaluate({xq, yq});
            ASSERT_EQ(got.value, want.value) << nx << "x" << ny << " kind " << kind;
            ASSERT_EQ(got.gradient[0], want.slope) << nx << "x" << ny << " kind " << kind;
          }
        }
      }
    }
  }
}

TEST(GridTableWholeLine, ThreeDimensionsMatchSequentialWholeLinesExactly) {
  std::mt19937 rng(29);
  for (int kind = 0; kind < 3; ++kind) {
    const std::vector<double> ax = RandomAxis(rng, 5, 0.0);
    const std::vector<double> ay = RandomAxis(rng, 3, -1.0);
    const std::vector<double> az = RandomAxis(rng, 6, 2.0);
    const std::vector<double> v = RandomValues(rng, std::size_t{5} * 3 * 6, kind);
    const Table3 t("volume", {ax, ay, az}, v, kCubic);
    for (int n = 0; n < 300; ++n) {
      const double xq = Uniform(rng, ax.front(), ax.back());
      const double yq = Uniform(rng, ay.front(), ay.back());
      const double zq = n % 10 == 0 ? az[static_cast<std::size_t>(n / 10) % 6]
                                    : Uniform(rng, az.front(), az.back());
      std::vector<double> gx(5);
      for (std::size_t i = 0; i < 5; ++i) {
        std::vector<double> gy(3);
        for (std::size_t j = 0; j < 3; ++j) {
          const auto begin = v.begin() + static_cast<long>((i * 3 + j) * 6);
          gy[j] = WholeLine(az, std::vector<double>(begin, begin + 6), zq).value;
        }
        gx[i] = WholeLine(ay, gy, yq).value;
      }
      const ValueSlope want = WholeLine(ax, gx, xq);
      const auto got = t.Evaluate({xq, yq, zq});
      ASSERT_EQ(got.value, want.value) << "kind " << kind;
      ASSERT_EQ(got.gradient[0], want.slope) << "kind " << kind;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Gradient

// A random point inside the grid at least `margin` from every knot of every axis.
template <int N>
std::array<double, N> PointAwayFromKnots(std::mt19937& rng,
                                         const std::array<std::vector<double>, N>& axes,
                                         double margin) {
  std::array<double, N> p{};
  for (std::size_t k = 0; k < N; ++k) {
    const std::vector<double>& x = axes[k];
    bool ok = false;
    while (!ok) {
      p[k] = Uniform(rng, x.front() + margin, x.back() - margin);
      ok = std::all_of(x.begin(), x.end(), [&](double xi) { return std::abs(p[k] - xi) > margin; });
    }
  }
  return p;
}

// Central differences D(h) = (f(x + h) - f(x - h)) / 2h with h = 1e-6. Error budget:
// - truncation T(h) = C h^2 + O(h^4), estimated by step doubling: D(2h) - D(h) = 3 T(h), so
//   |D(2h) - D(h)| bounds it with a factor 3 to spare. It is not always small: near a point
//   where two intermediate secants approach zero together the harmonic-mean slope bends sharply
//   (third derivatives up to ~1e7 were seen), which a fixed tolerance would not allow for;
// - rounding: a few ulps of the data magnitude M over h, bounded by delta = 1e-8 max(1, M)
//   (16 eps M / h = 1.8e-9 M; about 3e-9 was seen for M = 1).
// So the check is |gradient - D(h)| <= |D(2h) - D(h)| + delta. It needs D in its asymptotic
// regime, D(4h) - D(2h) = 4 (D(2h) - D(h)); within 4h of a kink of the cubic (two intermediate
// lines crossing inside a cell) it is not, and such checks are skipped, but they must stay rare
// (below 1%; a few in 1e5 were seen). A wrong gradient is not skipped (its differences behave)
// and a dropped chain-rule term (the dependence of the PCHIP slopes on the earlier stages)
// gives errors of order 0.1.
template <int N>
void CheckGradientAgainstCentralDifferences(unsigned seed, std::array<std::size_t, N> sizes) {
  std::mt19937 rng(seed);
  std::array<std::vector<double>, N> axes;
  std::size_t count = 1;
  for (std::size_t k = 0; k < N; ++k) {
    axes[k] = RandomAxis(rng, sizes[k], Uniform(rng, -2.0, 2.0));
    count *= sizes[k];
  }
  for (int kind = 0; kind < 3; ++kind) {
    const std::vector<double> v = RandomValues(rng, count, kind);
    double magnitude = 1.0;
    for (double value : v) magnitude = std::max(magnitude, std::abs(value));
    const double delta = 1e-8 * magnitude;
    for (GridInterpolation method : {kLinear, kCubic, kHermite}) {
      const GridTable<N> t("fd", axes, v, method);
      int checks = 0;
      int skipped = 0;
      for (int n = 0; n < 400; ++n) {
        const std::array<double, N> p = PointAwayFromKnots<N>(rng, axes, 1e-4);
        const GridResult<N> r = t.Evaluate(p);
        for (std::size_t k = 0; k < N; ++k) {
          const auto central = [&](double h) {
            std::array<double, N> plus = p;
            std::array<double, N> minus = p;
            plus[k] += h;
            minus[k] -= h;
            return (t.Evaluate(plus).value - t.Evaluate(minus).value) / (2.0 * h);
          };
          const double d1 = central(1e-6);
          const double d2 = central(2e-6);
          const double d4 = central(4e-6);
          ++checks;
          if (std::abs((d4 - d2) - 4.0 * (d2 - d1)) > 0.5 * std::abs(d4 - d2) + 4.0 * delta) {
            ++skipped;
            continue;
          }
          ASSERT_NEAR(r.gradient[k], d1, std::abs(d2 - d1) + delta)
              << "N=" << N << " kind=" << kind << " cubic=" << (method == kCubic) << " axis " << k
              << " point #" << n;
        }
      }
      EXPECT_LE(skipped, checks / 100) << "N=" << N << " kind=" << kind;
    }
  }
}

TEST(GridTableGradient, MatchesCentralDifferences1D) {
  CheckGradientAgainstCentralDifferences<1>(31, {7});
  CheckGradientAgainstCentralDifferences<1>(32, {3});
}

TEST(GridTableGradient, MatchesCentralDifferences2D) {
  CheckGradientAgainstCentralDifferences<2>(37, {6, 5});
  CheckGradientAgainstCentralDifferences<2>(38, {3, 2});
}

TEST(GridTableGradient, MatchesCentralDifferences3D) {
  CheckGradientAgainstCentralDifferences<3>(41, {5, 4, 6});
  CheckGradientAgainstCentralDifferences<3>(42, {2, 3, 4});
}

// Across an interior knot of axis k (x_k and the double just below it, which falls in the
// interval to the left) the value is continuous for both methods. For the cubic every gradient
// component is continuous on data without exact ties (kinds 0 and 2). Where neighbouring lines
// tie exactly at a knot (quantised data, kind 1) the slope rule switches branch there and the
// components along the later axes may have a genuine kink (see DerivativeFromAboveAtKinks); the
// component along axis 0, the Hermite derivative of the last stage, stays continuous. For linear
// the components along the other axes are continuous while the one along axis k jumps.
// Second derivatives up to ~1e3 times a step of one ulp (~1e-16) stay far below 1e-11.
template <int N>
void CheckContinuityAcrossKnots(unsigned seed, std::array<std::size_t, N> sizes) {
  std::mt19937 rng(seed);
  std::array<std::vector<double>, N> axes;
  std::size_t count = 1;
  for (std::size_t k = 0; k < N; ++k) {
    axes[k] = RandomAxis(rng, sizes[k], 0.0);
    count *= sizes[k];
  }
  for (int kind = 0; kind < 3; ++kind) {
    const std::vector<double> v = RandomValues(rng, count, kind);
    for (GridInterpolation method : {kLinear, kCubic, kHermite}) {
      const GridTable<N> t("cont", axes, v, method);
      int kinks = 0;
      for (std::size_t k = 0; k < N; ++k) {
        for (std::size_t j = 1; j + 1 < axes[k].size(); ++j) {
          for (int n = 0; n < 20; ++n) {
            std::array<double, N> right = PointAwayFromKnots<N>(rng, axes, 1e-3);
            right[k] = axes[k][j];
            std::array<double, N> left = right;
            left[k] = std::nextafter(right[k], -1e300);
            const GridResult<N> a = t.Evaluate(left);
            const GridResult<N> b = t.Evaluate(right);
            ASSERT_NEAR(a.value, b.value, 1e-11);
            for (std::size_t m = 0; m < N; ++m) {
              if (method == kLinear && m == k) {
                kinks += std::abs(a.gradient[m] - b.gradient[m]) > 1e-6;
                continue;
              }
              // (The cubic Hermite cell is C1 everywhere: no exception.)
              if (method == kCubic && kind == 1 && m > 0) continue;
              ASSERT_NEAR(a.gradient[m], b.gradient[m], 1e-11)
                  << "N=" << N << " kind=" << kind << " knot " << j << " of axis " << k
                  << ", component " << m;
            }
          }
        }
      }
      // Random data: the linear interpolant does have kinks (the check above can see a jump).
      if (method == kLinear && kind == 0) {
        EXPECT_GT(kinks, 0);
      }
    }
  }
}

TEST(GridTableGradient, ContinuousAcrossInteriorKnots1D) { CheckContinuityAcrossKnots<1>(43, {8}); }

TEST(GridTableGradient, ContinuousAcrossInteriorKnots2D) {
  CheckContinuityAcrossKnots<2>(47, {5, 6});
}

TEST(GridTableGradient, ContinuousAcrossInteriorKnots3D) {
  CheckContinuityAcrossKnots<3>(53, {4, 5, 4});
}

// Antisymmetric data, CY(M, alpha, beta) = beta * c(M, alpha), on a beta axis with a knot at 0:
// every intermediate value is exactly zero at beta = 0, yet the interpolant is smooth along beta
// there (the PCHIP slope rule is odd and positively homogeneous, so the table equals
// beta * [sequential PCHIP of c]). Its beta derivative at beta = 0 is therefore the sequential
// PCHIP of c, including the dependence of the Mach and alpha slopes on the data. Both sides are
// the same formulas in different arithmetic order: agreement to 1e-14 (values of order 1).
TEST(GridTableGradient, ExactTieOfAntisymmetricDataAtZero) {
  std::mt19937 rng(59);
  const std::vector<double> mach = RandomAxis(rng, 6, 0.3);
  const std::vector<double> alpha = RandomAxis(rng, 5, -0.5);
  const std::vector<double> beta{-0.2, -0.1, 0.0, 0.1, 0.2};
  const std::vector<double> c = RandomValues(rng, std::size_t{6} * 5, 0);
  std::vector<double> cy3;
  std::vector<double> cy2;
  std::vector<double> c_line;
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < 5; ++j) {
      for (double b : beta) cy3.push_back(c[i * 5 + j] * b);
    }
    for (double b : beta) cy2.push_back(c[i * 5] * b);
    c_line.push_back(c[i * 5]);
  }
  const Table3 t3("CY", {mach, alpha, beta}, cy3, kCubic);
  const Table2 c2("c", {mach, alpha}, c, kCubic);
  const Table2 t2("CY_line", {mach, beta}, cy2, kCubic);
  const Table1 c1("c_line", {mach}, c_line, kCubic);
  const double h = 1e-6;
  for (int n = 0; n < 200; ++n) {
    const double m = Uniform(rng, mach.front(), mach.back());
    const double a = Uniform(rng, alpha.front(), alpha.back());
    const auto r3 = t3.Evaluate({m, a, 0.0});
    EXPECT_EQ(r3.value, 0.0);
    EXPECT_NEAR(r3.gradient[2], c2.Evaluate({m, a}).value, 1e-14);
    // Central difference, error budget as in MatchesCentralDifferences.
    const double fd = (t3.Evaluate({m, a, h}).value - t3.Evaluate({m, a, -h}).value) / (2 * h);
    EXPECT_NEAR(r3.gradient[2], fd, 1e-7);
    EXPECT_NEAR(t2.Evaluate({m, 0.0}).gradient[1], c1.Evaluate({m}).value, 1e-14);
  }
}

// Where the interpolant has a kink (linear at a knot; cubic where neighbouring lines tie exactly
// at a knot, which quantised data make common), gradient[k] is the derivative from above along
// axis k. Checked at knots against the Richardson-extrapolated forward difference
// R(h) = 2 D(h/2) - D(h), D(s) = (f(x + s) - f(x)) / s, h = 1e-5. Its truncation is
// T(h) = C h^2 + O(h^3), so R(2h) - R(h) = 3 T(h) bounds it (as in the central-difference
// check); rounding is about 8 eps M / h = 1e-10 M for data magnitude M, bounded by
// delta = 1e-9 max(1, M). Checks with another kink within 4h to the right (R not in its
// asymptotic regime) are skipped and must stay below 1%. At the kinks of the linear method
// (counted away from the lower edge, where the backward difference would leave the grid) the
// backward difference differs by more than 1e-3; the points must include some.
template <int N>
void CheckDerivativeFromAbove(unsigned seed, std::array<std::size_t, N> sizes) {
  std::mt19937 rng(seed);
  std::array<std::vector<double>, N> axes;
  std::size_t count = 1;
  for (std::size_t k = 0; k < N; ++k) {
    axes[k] = RandomAxis(rng, sizes[k], 0.0);
    count *= sizes[k];
  }
  const std::vector<double> v = RandomValues(rng, count, 1);
  double magnitude = 1.0;
  for (double value : v) magnitude = std::max(magnitude, std::abs(value));
  const double delta = 1e-9 * magnitude;
  for (GridInterpolation method : {kLinear, kCubic}) {
    const GridTable<N> t("kinks", axes, v, method);
    int kinks = 0;
    int checks = 0;
    int skipped = 0;
    for (int n = 0; n < 300; ++n) {
      // Each coordinate on a knot below the top one (half the time) or random.
      std::array<double, N> p = PointAwayFromKnots<N>(rng, axes, 1e-3);
      for (std::size_t k = 0; k < N; ++k) {
        if (rng() % 2 == 0) p[k] = axes[k][rng() % (axes[k].size() - 1)];
      }
      const GridResult<N> r = t.Evaluate(p);
      for (std::size_t k = 0; k < N; ++k) {
        const auto richardson = [&](double h) {
          const auto difference = [&](double step) {
            std::array<double, N> q = p;
            q[k] += step;
            return (t.Evaluate(q).value - r.value) / step;
          };
          return 2.0 * difference(0.5 * h) - difference(h);
        };
        const double r1 = richardson(1e-5);
        const double r2 = richardson(2e-5);
        const double r4 = richardson(4e-5);
        if (p[k] > axes[k].front()) kinks += std::abs(richardson(-1e-5) - r1) > 1e-3;
        ++checks;
        if (std::abs((r4 - r2) - 4.0 * (r2 - r1)) > 0.5 * std::abs(r4 - r2) + 4.0 * delta) {
          ++skipped;
          continue;
        }
        ASSERT_NEAR(r.gradient[k], r1, std::abs(r2 - r1) + delta)
            << "N=" << N << " cubic=" << (method == kCubic) << " axis " << k << " point #" << n;
      }
    }
    // Linear has kinks at every knot (the cubic only at ties, see DerivativeFromAboveAtATie).
    if (method == kLinear) {
      EXPECT_GT(kinks, 0) << "N=" << N;
    }
    EXPECT_LE(skipped, checks / 100) << "N=" << N << " cubic=" << (method == kCubic);
  }
}

// A cubic kink built by hand: lines x = 0 and x = 1 cross at the knot y = 1 (both 1 there, the
// first rising through it, the second flattening), so the PCHIP slope at x = 0 switches branch
// there and the y derivative at x = 0.5 jumps. gradient[1] is the derivative from above: it
// matches the forward Richardson difference (tolerance as in CheckDerivativeFromAbove; the
// truncation here is below 1e-8) and not the backward one, which differs by about 0.24. Just
// below the knot, gradient[1] matches the backward difference.
TEST(GridTableGradient, DerivativeFromAboveAtATie) {
  const Table2 t("tie", {{{0.0, 1.0, 2.0}, {0.0, 1.0, 2.0}}},
                 {0.0, 1.0, 1.5, 0.5, 1.0, 1.2, 2.0, 2.0, 2.0}, kCubic);
  const std::array<double, 2> p{0.5, 1.0};
  const double f = t.Evaluate(p).value;
  const auto richardson = [&](double h) {
    const auto difference = [&](double step) {
      return (t.Evaluate({p[0], p[1] + step}).value - f) / step;
    };
    return 2.0 * difference(0.5 * h) - difference(h);
  };
  const double forward = richardson(1e-5);
  const double backward = richardson(-1e-5);
  EXPECT_NEAR(t.Evaluate(p).gradient[1], forward, 1e-6);
  EXPECT_GT(std::abs(backward - forward), 0.2);
  EXPECT_NEAR(t.Evaluate({p[0], std::nextafter(p[1], 0.0)}).gradient[1], backward, 1e-6);
}

TEST(GridTableGradient, DerivativeFromAboveAtKinks1D) { CheckDerivativeFromAbove<1>(61, {7}); }

TEST(GridTableGradient, DerivativeFromAboveAtKinks2D) { CheckDerivativeFromAbove<2>(67, {5, 6}); }

TEST(GridTableGradient, DerivativeFromAboveAtKinks3D) {
  CheckDerivativeFromAbove<3>(71, {4, 5, 4});
}

// ---------------------------------------------------------------------------------------------
// Cubic Hermite cells

// In one dimension the cubic Hermite cell is PCHIP: the same node slopes and the same weights,
// summed in the same order, so bit for bit the monotone-cubic table, value and slope.
TEST(GridTableCubicHermite, OneDimensionIsMonotoneCubicBitForBit) {
  std::mt19937 rng(201);
  for (int kind = 0; kind < 3; ++kind) {
    const std::vector<double> x = RandomAxis(rng, 9, -1.0);
    const std::vector<double> v = RandomValues(rng, x.size(), kind);
    const Table1 hermite("h", {x}, v, kHermite);
    const Table1 pchip("p", {x}, v, kCubic);
    for (int n = 0; n < 300; ++n) {
      const double q = Uniform(rng, x.front() - 0.5, x.back() + 0.5);
      const auto a = hermite.Evaluate({q});
      const auto b = pchip.Evaluate({q});
      ASSERT_EQ(a.value, b.value) << "kind " << kind << " x " << q;
      ASSERT_EQ(a.gradient[0], b.gradient[0]) << "kind " << kind << " x " << q;
    }
  }
}

// On every grid line of a 3-D table (two coordinates at nodes, the third anywhere) the cubic
// Hermite cell is the 1-D PCHIP of the data along that line, value and slope along it; the
// slopes across the line are the PCHIP slopes across it interpolated along it. Off the lines it
// is a different interpolant from sequential PCHIP (the check at the end can see that).
TEST(GridTableCubicHermite, EqualsWholeLinePchipOnEveryGridLine) {
  std::mt19937 rng(203);
  const std::array<std::size_t, 3> sizes{5, 4, 6};
  std::array<std::vector<double>, 3> axes;
  for (std::size_t k = 0; k < 3; ++k) axes[k] = RandomAxis(rng, sizes[k], Uniform(rng, -1, 1));
  const std::array<std::size_t, 3> strides{sizes[1] * sizes[2], sizes[2], 1};
  for (int kind = 0; kind < 3; ++kind) {
    const std::vector<double> v = RandomValues(rng, sizes[0] * sizes[1] * sizes[2], kind);
    const Table3 hermite("h", axes, v, kHermite);
    const Table3 pchip("p", axes, v, kCubic);
    double largest_difference_off_lines = 0.0;
    for (int n = 0; n < 600; ++n) {
      const std::size_t free = static_cast<std::size_t>(n) % 3;
      std::array<std::size_t, 3> node{};
      std::array<double, 3> p{};
      for (std::size_t k = 0; k < 3; ++k) {
        node[k] = static_cast<std::size_t>(rng()) % sizes[k];
        p[k] = axes[k][node[k]];
      }
      p[free] = Uniform(rng, axes[free].front(), axes[free].back());
      std::vector<double> line;
      for (std::size_t j = 0; j < sizes[free]; ++j) {
        std::size_t f = 0;
        for (std::size_t k = 0; k < 3; ++k) f += (k == free ? j : node[k]) * strides[k];
        line.push_back(v[f]);
      }
      const ValueSlope expected = WholeLine(axes[free], line, p[free]);
      const auto r = hermite.Evaluate(p);
      ASSERT_NEAR(r.value, expected.value, 1e-13) << "kind " << kind << " axis " << free;
      ASSERT_NEAR(r.gradient[free], expected.slope, 1e-12) << "kind " << kind << " axis " << free;
      std::array<double, 3> off;
      for (std::size_t k = 0; k < 3; ++k) off[k] = Uniform(rng, axes[k].front(), axes[k].back());
      largest_difference_off_lines =
          std::max(largest_difference_off_lines, std::abs(hermite.Value(off) - pchip.Value(off)));
    }
    EXPECT_GT(largest_difference_off_lines, 1e-6) << "kind " << kind;
  }
}

// ---------------------------------------------------------------------------------------------
// Value path and shared locations

// Value, and ValueAt of a location found by another table on the same grid, equal Evaluate's
// value bit for bit: inside the grid, at the knots and edges, and clamped beyond both ends.
template <int N>
void CheckValuePath(unsigned seed, std::array<std::size_t, N> sizes, GridInterpolation method) {
  std::mt19937 rng(seed);
  for (int kind = 0; kind < 3; ++kind) {
    std::array<std::vector<double>, N> axes;
    std::size_t count = 1;
    for (std::size_t k = 0; k < N; ++k) {
      axes[k] = RandomAxis(rng, sizes[k], Uniform(rng, -2.0, 2.0));
      count *= sizes[k];
    }
    const GridTable<N> a("a", axes, RandomValues(rng, count, kind), method);
    const GridTable<N> b("b", axes, RandomValues(rng, count, (kind + 1) % 3), method);
    ASSERT_TRUE(a.SameGrid(b));
    for (int n = 0; n < 400; ++n) {
      std::array<double, N> p;
      for (std::size_t k = 0; k < N; ++k) {
        const std::vector<double>& x = axes[k];
        const double span = x.back() - x.front();
        const int pick = (n + static_cast<int>(k)) % 8;
        if (pick == 0) {
          p[k] = x[static_cast<std::size_t>(n) % x.size()];  // a knot
        } else if (pick == 1) {
          p[k] = x.front() - 0.3 * span;  // clamped below
        } else if (pick == 2) {
          p[k] = x.back() + 0.3 * span;  // clamped above
        } else {
          p[k] = Uniform(rng, x.front(), x.back());
        }
      }
      GridLocation<N> location;
      a.Locate(p, location);
      ASSERT_EQ(a.Value(p), a.Evaluate(p).value) << "kind " << kind << " n " << n;
      ASSERT_EQ(a.ValueAt(location), a.Evaluate(p).value) << "kind " << kind << " n " << n;
      ASSERT_EQ(b.ValueAt(location), b.Evaluate(p).value) << "kind " << kind << " n " << n;
    }
  }
}

TEST(GridTableValuePath, EqualsEvaluateValueExactly1D) {
  CheckValuePath<1>(104, {7}, kHermite);
  CheckValuePath<1>(101, {7}, kCubic);
  CheckValuePath<1>(102, {2}, kCubic);
  CheckValuePath<1>(103, {6}, kLinear);
}

TEST(GridTableValuePath, EqualsEvaluateValueExactly2D) {
  CheckValuePath<2>(110, {5, 6}, kHermite);
  CheckValuePath<2>(107, {5, 6}, kCubic);
  CheckValuePath<2>(108, {3, 2}, kCubic);
  CheckValuePath<2>(109, {4, 5}, kLinear);
}

TEST(GridTableValuePath, EqualsEvaluateValueExactly3D) {
  CheckValuePath<3>(116, {6, 4, 5}, kHermite);
  CheckValuePath<3>(117, {2, 3, 4}, kHermite);
  CheckValuePath<3>(113, {6, 4, 5}, kCubic);
  CheckValuePath<3>(114, {2, 3, 4}, kCubic);
  CheckValuePath<3>(115, {4, 3, 5}, kLinear);
}

TEST(GridTableValuePath, LocateAppliesTheTablesPolicyAndNaNCheck) {
  const Table2 t("CN_test", {std::vector<double>{0.0, 1.0, 2.0}, std::vector<double>{0.0, 1.0}},
                 {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}, kCubic, OutOfGrid::kThrow, {"mach", "alpha"});
  GridLocation<2> location;
  EXPECT_THROW(t.Locate({2.5, 0.5}, location), std::out_of_range);
  try {
    t.Locate({0.5, std::numeric_limits<double>::quiet_NaN()}, location);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("CN_test"));
    EXPECT_THAT(e.what(), HasSubstr("alpha"));
    EXPECT_THAT(e.what(), HasSubstr("NaN"));
  }
}

TEST(GridTableValuePath, SameGridNeedsEqualAxesMethodAndPolicy) {
  const std::vector<double> x{0.0, 1.0, 2.0};
  const std::vector<double> v{0.0, 1.0, 3.0};
  const Table1 t("t", {x}, v, kCubic, OutOfGrid::kClamp);
  EXPECT_TRUE(t.SameGrid(Table1("u", {x}, {5.0, 4.0, 4.0}, kCubic, OutOfGrid::kClamp)));
  EXPECT_FALSE(
      t.SameGrid(Table1("u", {std::vector<double>{0.0, 1.0, 2.5}}, v, kCubic, OutOfGrid::kClamp)));
  EXPECT_FALSE(t.SameGrid(Table1("u", {x}, v, kLinear, OutOfGrid::kClamp)));
  EXPECT_FALSE(t.SameGrid(Table1("u", {x}, v, kCubic, OutOfGrid::kThrow)));
}

}  // namespace
}  // namespace titan::math
