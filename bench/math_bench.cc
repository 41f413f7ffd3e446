// Cost of the math kernels of the equations of motion and of the orbit constraints.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string>

#include "common/math/cubic_spline.h"
#include "common/math/grid_table.h"
#include "common/math/orbital_elements.h"
#include "common/math/quaternion.h"
#include "common/math/spline_fit.h"
#include "common/mission/csv_table.h"

namespace {

namespace tm = titan::math;

void BM_SrmThrustSpline44Knots(benchmark::State& state) {
  const auto table = titan::mission::CsvTable::Read(std::string(TITAN_DATA_DIR) +
                                                    "/missions/titan4/srm_thrust.csv");
  const auto& t = table.Column("time_s");
  const auto& f = table.Column("thrust_vac_N");
  const auto spline = tm::FitLeastSquaresSpline(t, f, tm::ChooseKnots(t, f, 44));
  double x = 0.0;
  for (auto _ : state) {
    x = x > 122.0 ? 0.0 : x + 0.37;
    benchmark::DoNotOptimize(spline.Evaluate(x));
  }
}
BENCHMARK(BM_SrmThrustSpline44Knots);

void BM_QuaternionRateAndRotation(benchmark::State& state) {
  tm::Quaternion q = tm::QuaternionFromAxisAngle(Eigen::Vector3d(0.3, -0.5, 0.8), 0.7);
  const Eigen::Vector3d w(0.01, -0.02, 0.005);
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(tm::QuaternionRate(q, w, 1.0));
    benchmark::DoNotOptimize(tm::RotationMatrix(q));
  }
}
BENCHMARK(BM_QuaternionRateAndRotation);

void BM_OrbitConstraintsAndJacobian(benchmark::State& state) {
  const tm::KeplerianElements park{6378137.0 + 187.5e3, 0.0044, 0.4995, 0.53, 1.47, 0.2};
  const auto s = tm::StateFromKeplerianElements(park);
  for (auto _ : state) {
    benchmark::DoNotOptimize(tm::OrbitConstraintValues(s.p_I, s.v_I));
    benchmark::DoNotOptimize(tm::OrbitConstraintJacobian(s.p_I, s.v_I));
  }
}
BENCHMARK(BM_OrbitConstraintsAndJacobian);

}  // namespace

namespace {

// A 3-D aerodynamic-coefficient-like table: Mach x alpha x beta, 10 nodes each, queried along
// a slowly moving path as in a trajectory.
titan::math::Table3 MakeAeroTable(titan::math::GridInterpolation method) {
  std::array<std::vector<double>, 3> axes;
  for (int k = 0; k < 10; ++k) {
    axes[0].push_back(0.5 * k);
    axes[1].push_back(-10.0 + 2.2 * k);
    axes[2].push_back(-10.0 + 2.2 * k);
  }
  std::vector<double> values;
  for (double m : axes[0]) {
    for (double a : axes[1]) {
      for (double b : axes[2]) values.push_back(0.3 + 0.1 * std::sin(m) + 0.05 * a - 0.01 * a * b);
    }
  }
  return titan::math::Table3("bench", axes, values, method);
}

// With the gradient (GridTable::Evaluate) or the value alone (GridTable::Value, as the flights
// read most tables).
template <bool kValueOnly = false>
void RunTable(benchmark::State& state, const titan::math::Table3& table) {
  double s = 0.0;
  for (auto _ : state) {
    s = s > 1.0 ? 0.0 : s + 1e-4;
    const std::array<double, 3> point = {4.4 * s, -9.0 + 17.0 * s, 8.0 - 15.0 * s};
    if constexpr (kValueOnly) {
      benchmark::DoNotOptimize(table.Value(point));
    } else {
      benchmark::DoNotOptimize(table.Evaluate(point));
    }
  }
}

void BM_Table3Linear(benchmark::State& state) {
  RunTable(state, MakeAeroTable(titan::math::GridInterpolation::kLinear));
}
BENCHMARK(BM_Table3Linear);

void BM_Table3MonotoneCubic(benchmark::State& state) {
  RunTable(state, MakeAeroTable(titan::math::GridInterpolation::kMonotoneCubic));
}
BENCHMARK(BM_Table3MonotoneCubic);

void BM_Table3CubicHermite(benchmark::State& state) {
  RunTable(state, MakeAeroTable(titan::math::GridInterpolation::kCubicHermite));
}
BENCHMARK(BM_Table3CubicHermite);

void BM_Table3MonotoneCubicValue(benchmark::State& state) {
  RunTable<true>(state, MakeAeroTable(titan::math::GridInterpolation::kMonotoneCubic));
}
BENCHMARK(BM_Table3MonotoneCubicValue);

void BM_Table3CubicHermiteValue(benchmark::State& state) {
  RunTable<true>(state, MakeAeroTable(titan::math::GridInterpolation::kCubicHermite));
}
BENCHMARK(BM_Table3CubicHermiteValue);

}  // namespace
