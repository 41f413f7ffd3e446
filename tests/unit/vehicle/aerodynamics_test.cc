#include "common/vehicle/aerodynamics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/vehicle/aero_coefficient_table.h"
#include "common/vehicle/air_angles.h"

namespace titan::vehicle {
namespace {

using testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

const std::vector<double> kMachAxis{0.0, 0.8, 1.2, 3.0};
const std::vector<double> kAngleAxis{-10 * kDeg, -2 * kDeg, 0.0, 3 * kDeg, 10 * kDeg};

// Values of f on the grid of `axes` (row-major, last axis fastest); the other coordinates 0.
std::vector<double> Sample(const std::vector<std::vector<double>>& grid,
                           double (*f)(double, double, double), const std::vector<int>& axes) {
  std::size_t total = 1;
  for (const auto& g : grid) total *= g.size();
  std::vector<double> v;
  for (std::size_t flat = 0; flat < total; ++flat) {
    std::array<double, 3> p{0.0, 0.0, 0.0};
    std::size_t rest = flat;
    for (std::size_t d = grid.size(); d-- > 0;) {
      p.at(static_cast<std::size_t>(axes.at(d))) = grid[d].at(rest % grid[d].size());
      rest /= grid[d].size();
    }
    v.push_back(f(p[0], p[1], p[2]));
  }
  return v;
}

TEST(AeroCoefficientTable, TwoDimensionalOnAlphaBetaIsExactOnBilinearData) {
  // Tensor PCHIP reproduces data linear along each axis exactly (monotone_cubic.h).
  const auto f = [](double, double a, double b) { return 2.0 * a + 3.0 * b + a * b; };
  const std::vector<std::vector<double>> grid{kAngleAxis, kAngleAxis};
  const AeroCoefficientTable t("c_roll", {kAlpha, kBeta}, grid, Sample(grid, +f, {kAlpha, kBeta}));
  for (double a : {-0.1, 0.01, 0.12}) {
    for (double b : {-0.07, 0.0, 0.03}) {
      const AeroValue v = t.Evaluate(2.5, a, b);
      EXPECT_NEAR(v.value, f(0, a, b), 1e-15);
      EXPECT_NEAR(v.d_alpha, 2.0 + b, 1e-13);
      EXPECT_NEAR(v.d_beta, 3.0 + a, 1e-13);
      EXPECT_EQ(v.d_mach, 0.0);
    }
  }
}

TEST(AeroCoefficientTable, OneDimensionalInMachAndConstant) {
  const auto f = [](double m, double, double) { return 0.3 + 0.1 * m; };
  const AeroCoefficientTable t("c_axial", {kMach}, {kMachAxis}, Sample({kMachAxis}, +f, {kMach}));
  const AeroValue v = t.Evaluate(1.7, 0.05, -0.02);
  EXPECT_NEAR(v.value, 0.47, 1e-15);
  EXPECT_NEAR(v.d_mach, 0.1, 1e-14);
  EXPECT_EQ(v.d_alpha, 0.0);
  EXPECT_EQ(v.d_beta, 0.0);
  // Clamped outside the grid: edge value, zero slope along the clamped axis.
  const AeroValue high = t.Evaluate(7.0, 0.0, 0.0);
  EXPECT_NEAR(high.value, 0.6, 1e-15);
  EXPECT_EQ(high.d_mach, 0.0);
  const AeroCoefficientTable c("c_roll", 0.0);
  EXPECT_EQ(c.Evaluate(1.0, 0.1, 0.1).value, 0.0);
  EXPECT_TRUE(c.axes().empty());
}

TEST(AeroCoefficientTable, ThreeDimensionalGradientMatchesCentralDifferences) {
  const auto f = [](double m, double a, double b) {
    return (0.05 + 0.02 * std::sin(m)) * std::sin(a) * std::cos(b) + 0.3 * a * std::abs(a);
  };
  const std::vector<std::vector<double>> grid{kMachAxis, kAngleAxis, kAngleAxis};
  const AeroCoefficientTable t("c_normal", {kMach, kAlpha, kBeta}, grid,
                               Sample(grid, +f, {kMach, kAlpha, kBeta}));
  // Inside cells (away from knots, where the interpolant is C1 along every axis): central
  // differences with h = 1e-6 agree to ~h^2 |f'''| + 1e-16 / h.
  for (const auto& p : {std::array<double, 3>{0.5, 0.02, -0.01}, {2.0, -0.1, 0.07}}) {
    const AeroValue v = t.Evaluate(p[0], p[1], p[2]);
    const double h = 1e-6;
    const double dm =
        (t.Evaluate(p[0] + h, p[1], p[2]).value - t.Evaluate(p[0] - h, p[1], p[2]).value) / (2 * h);
    const double da =
        (t.Evaluate(p[0], p[1] + h, p[2]).value - t.Evaluate(p[0], p[1] - h, p[2]).value) / (2 * h);
    const double db =
        (t.Evaluate(p[0], p[1], p[2] + h).value - t.Evaluate(p[0], p[1], p[2] - h).value) / (2 * h);
    EXPECT_NEAR(v.d_mach, dm, 1e-8);
    EXPECT_NEAR(v.d_alpha, da, 1e-8);
    EXPECT_NEAR(v.d_beta, db, 1e-8);
  }
}

TEST(AeroCoefficientTable, AxesMustBeDistinctAndOrdered) {
  try {
    AeroCoefficientTable("c_side", {kBeta, kAlpha}, {kAngleAxis, kAngleAxis},
                         std::vector<double>(25, 0.0));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("aerodynamic coefficient 'c_side': axes must be distinct, in "
                                    "the order mach, alpha, beta"));
  }
}

AerodynamicsModel ConstantModel(double ca, double cy, double cn, double cl, double x_cp_n,
                                double x_cp_s, const AeroReference& ref) {
  const double x_mrp = ref.moment_reference_point_B.x();
  std::vector<AeroCoefficientTable> t;
  t.emplace_back("c_axial", ca);
  t.emplace_back("c_side", cy);
  t.emplace_back("c_normal", cn);
  t.emplace_back("c_roll", cl);
  t.emplace_back("c_pitch", cn * (x_cp_n - x_mrp) / ref.length);
  t.emplace_back("c_yaw", cy * (x_cp_s - x_mrp) / ref.length);
  t.emplace_back("x_cp_normal", x_cp_n);
  t.emplace_back("x_cp_side", x_cp_s);
  return AerodynamicsModel("test", ref, std::move(t));
}

TEST(AerodynamicsModel, LoadsFollowTheSignConventions) {
  // Invariant: the moment about the cg equals the moments of the normal force at x_cp_normal,
  // the side force at x_cp_side and the axial force on the axis, plus the roll moment.
  AeroReference ref;
  ref.area = 36.0;
  ref.length = 3.05;
  ref.moment_reference_point_B = Eigen::Vector3d(2.0, 0.0, 0.0);
  const AerodynamicsModel model = ConstantModel(0.4, -0.05, 0.12, 1e-4, 31.0, 29.0, ref);
  const AeroCoefficients c = model.Evaluate(1.0, 0.02, 0.01);
  const double q = 30000.0;
  const Eigen::Vector3d cg(16.0, 0.02, -0.03);
  const AeroLoads loads = model.Loads(c, q, cg);
  const double qs = q * ref.area;
  EXPECT_NEAR(loads.force_B.x(), -qs * 0.4, 1e-6);
  EXPECT_NEAR(loads.force_B.y(), -qs * 0.05, 1e-6);
  EXPECT_NEAR(loads.force_B.z(), -qs * 0.12, 1e-6);  // C_N > 0 pushes along -Z_B
  const Eigen::Vector3d fa(-qs * 0.4, 0.0, 0.0);
  const Eigen::Vector3d fy(0.0, -qs * 0.05, 0.0);
  const Eigen::Vector3d fn(0.0, 0.0, -qs * 0.12);
  const Eigen::Vector3d expected =
      (Eigen::Vector3d(2.0, 0, 0) - cg).cross(fa) + (Eigen::Vector3d(29.0, 0, 0) - cg).cross(fy) +
      (Eigen::Vector3d(31.0, 0, 0) - cg).cross(fn) + Eigen::Vector3d(qs * ref.length * 1e-4, 0, 0);
  EXPECT_LT((loads.moment_cg_B - expected).norm(), 1e-6 * expected.norm());
  // cp ahead of the cg with C_N > 0 (positive alpha): nose-up (positive pitch) moment, i.e.
  // statically unstable; C_Y < 0 (positive beta) with the side cp ahead: nose-left (negative
  // yaw), which increases beta, also unstable.
  EXPECT_GT(loads.moment_cg_B.y(), 0.0);
  EXPECT_LT(loads.moment_cg_B.z(), 0.0);
}

TEST(AerodynamicsModel, ForcesOnlyEqualTheFullEvaluation) {
  AeroReference ref;
  ref.area = 36.0;
  ref.length = 3.05;
  const AerodynamicsModel model = ConstantModel(0.4, -0.05, 0.12, 1e-4, 31.0, 29.0, ref);
  const AeroCoefficients full = model.Evaluate(1.2, 0.03, -0.01);
  const AeroCoefficients forces = model.EvaluateForces(1.2, 0.03, -0.01);
  EXPECT_EQ(forces.axial.value, full.axial.value);
  EXPECT_EQ(forces.side.value, full.side.value);
  EXPECT_EQ(forces.normal.value, full.normal.value);
  EXPECT_EQ(forces.roll.value, 0.0);
}

// A model whose tables lie on three different grids, so that the value path must locate each
// group of tables on its own: c_side, c_pitch and x_cp_normal on grid A, c_normal and c_yaw on
// grid B (another Mach axis), c_roll on (alpha, beta), c_axial against Mach, x_cp_side constant.
AerodynamicsModel MixedGridModel() {
  const std::vector<std::vector<double>> grid_a{kMachAxis, kAngleAxis, kAngleAxis};
  const std::vector<double> mach_b{0.0, 0.5, 1.0, 2.0, 4.0};
  const std::vector<std::vector<double>> grid_b{mach_b, kAngleAxis, kAngleAxis};
  const std::vector<int> all{kMach, kAlpha, kBeta};
  auto f1 = [](double m, double a, double b) { return 0.1 * m - 2.0 * b + a * b + 0.3 * m * m; };
  auto f2 = [](double m, double a, double b) { return 3.0 * a - m * a + std::sin(4.0 * b); };
  auto f3 = [](double m, double a, double b) { return 25.0 + m - 10.0 * a * a + 0.0 * b; };
  std::vector<AeroCoefficientTable> t;
  t.emplace_back("c_axial", std::vector<int>{kMach}, std::vector<std::vector<double>>{kMachAxis},
                 std::vector<double>{0.3, 0.5, 0.7, 0.4});
  t.emplace_back("c_side", all, grid_a, Sample(grid_a, f1, all));
  t.emplace_back("c_normal", all, grid_b, Sample(grid_b, f2, all));
  t.emplace_back("c_roll", std::vector<int>{kAlpha, kBeta},
                 std::vector<std::vector<double>>{kAngleAxis, kAngleAxis},
                 Sample({kAngleAxis, kAngleAxis}, f1, {kAlpha, kBeta}));
  t.emplace_back("c_pitch", all, grid_a, Sample(grid_a, f2, all));
  t.emplace_back("c_yaw", all, grid_b, Sample(grid_b, f3, all));
  t.emplace_back("x_cp_normal", all, grid_a, Sample(grid_a, f3, all));
  t.emplace_back("x_cp_side", 24.0);
  AeroReference ref;
  ref.area = 36.0;
  ref.length = 3.05;
  return AerodynamicsModel("mixed", ref, std::move(t));
}

TEST(AerodynamicsModel, ValuePathsEqualTheFullEvaluationExactly) {
  const AerodynamicsModel model = MixedGridModel();
  EXPECT_TRUE(model.table(kSideForce).SameGrid(model.table(kPitchMoment)));
  EXPECT_FALSE(model.table(kSideForce).SameGrid(model.table(kNormalForce)));
  EXPECT_FALSE(model.table(kCpSide).SameGrid(model.table(kCpSide)));  // a constant
  // Inside the grids, at their knots and beyond them (clamped).
  for (double mach : {-0.5, 0.0, 0.3, 0.8, 1.1, 1.9, 2.6, 3.0, 3.5, 4.5}) {
    for (double alpha : {-14.0, -10.0, -4.0, 0.0, 1.3, 3.0, 7.7, 12.0}) {
      for (double beta : {-11.0, -2.0, -0.6, 0.0, 2.9, 10.0, 20.0}) {
        const double a = alpha * kDeg;
        const double b = beta * kDeg;
        const AeroCoefficients full = model.Evaluate(mach, a, b);
        const AeroCoefficients loads = model.LoadValues(mach, a, b);
        const AeroCoefficients forces = model.ForceValues(mach, a, b);
        const AeroCoefficients with_partials = model.EvaluateLoads(mach, a, b);
        for (int id = 0; id < kAeroCoefficientCount; ++id) {
          const std::string where = std::string(AeroCoefficientName(id)) + " at " +
                                    std::to_string(mach) + ", " + std::to_string(alpha) + ", " +
                                    std::to_string(beta);
          const double want = full[id].value;
          EXPECT_EQ(loads[id].value, id < kCpNormal ? want : 0.0) << where;
          EXPECT_EQ(forces[id].value, id < kRollMoment ? want : 0.0) << where;
          EXPECT_EQ(model.table(id).Value(mach, a, b), want) << where;
          // The partials from a location shared by the tables on one grid are each table's own.
          const AeroValue own = model.table(id).Evaluate(mach, a, b);
          EXPECT_EQ(full[id].value, own.value) << where;
          EXPECT_EQ(full[id].d_mach, own.d_mach) << where;
          EXPECT_EQ(full[id].d_alpha, own.d_alpha) << where;
          EXPECT_EQ(full[id].d_beta, own.d_beta) << where;
          const AeroCoefficients force_partials = model.EvaluateForces(mach, a, b);
          EXPECT_EQ(force_partials[id].d_alpha, id < kRollMoment ? own.d_alpha : 0.0) << where;
          EXPECT_EQ(force_partials[id].d_beta, id < kRollMoment ? own.d_beta : 0.0) << where;
          // EvaluateLoads: the force and moment coefficients with their partials, bit for bit.
          const bool read = id < kCpNormal;
          EXPECT_EQ(with_partials[id].value, read ? want : 0.0) << where;
          EXPECT_EQ(with_partials[id].d_mach, read ? full[id].d_mach : 0.0) << where;
          EXPECT_EQ(with_partials[id].d_alpha, read ? full[id].d_alpha : 0.0) << where;
          EXPECT_EQ(with_partials[id].d_beta, read ? full[id].d_beta : 0.0) << where;
          EXPECT_EQ(loads[id].d_mach, 0.0) << where;
          EXPECT_EQ(loads[id].d_alpha, 0.0) << where;
          EXPECT_EQ(loads[id].d_beta, 0.0) << where;
        }
      }
    }
  }
}

TEST(AerodynamicsModel, ValidationNamesTheRule) {
  AeroReference ref{0.0, 3.0, Eigen::Vector3d::Zero()};
  try {
    ConstantModel(0.4, 0, 0, 0, 1, 1, ref);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("aerodynamics 'test': reference_area must be positive, got 0"));
  }
  EXPECT_STREQ(AeroCoefficientName(kCpSide), "x_cp_side");
  EXPECT_STREQ(AeroAxisName(kBeta), "beta");
}

TEST(AirAngles, DefinitionsAndGradients) {
  // alpha = atan2(w, u), beta = asin(v / |V|).
  const AirAngles a = ComputeAirAngles(Eigen::Vector3d(100.0, 0.0, 10.0));
  EXPECT_NEAR(a.alpha, std::atan(0.1), 1e-15);
  EXPECT_EQ(a.beta, 0.0);
  const AirAngles b = ComputeAirAngles(Eigen::Vector3d(100.0, 10.0, 0.0));
  EXPECT_NEAR(b.beta, std::asin(10.0 / std::sqrt(10100.0)), 1e-15);
  EXPECT_EQ(b.alpha, 0.0);
  // Gradients against central differences (h = 1e-4 m/s; second derivatives ~1/V^2).
  for (const Eigen::Vector3d& v :
       {Eigen::Vector3d(250.0, -12.0, 31.0), Eigen::Vector3d(-40.0, 15.0, 5.0)}) {
    const AirAngles g = ComputeAirAngles(v);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-4;
      Eigen::Vector3d dv = Eigen::Vector3d::Zero();
      dv[k] = h;
      const AirAngles hi = ComputeAirAngles(v + dv);
      const AirAngles lo = ComputeAirAngles(v - dv);
      EXPECT_NEAR(g.d_alpha_d_v[k], (hi.alpha - lo.alpha) / (2 * h), 1e-9);
      EXPECT_NEAR(g.d_beta_d_v[k], (hi.beta - lo.beta) / (2 * h), 1e-9);
      EXPECT_NEAR(g.d_speed_d_v[k], (hi.speed - lo.speed) / (2 * h), 1e-9);
    }
  }
  // Degenerate cases.
  const AirAngles zero = ComputeAirAngles(Eigen::Vector3d::Zero());
  EXPECT_EQ(zero.speed, 0.0);
  EXPECT_EQ(zero.d_alpha_d_v, Eigen::Vector3d::Zero());
  const AirAngles side = ComputeAirAngles(Eigen::Vector3d(0.0, -5.0, 0.0));
  EXPECT_NEAR(side.beta, -std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(side.d_beta_d_v, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace titan::vehicle
