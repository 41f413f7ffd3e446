// Cost of the environment models called in every derivative pass of a trajectory.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <string>

#include "common/dynamics/air_data.h"
#include "common/environment/atmosphere_fit.h"
#include "common/environment/gravity.h"
#include "common/environment/standard_atmosphere.h"
#include "common/environment/wgs84.h"
#include "common/environment/wind_profile.h"
#include "common/mission/wind_file.h"

namespace {

using titan::environment::GravityAcceleration;
using titan::environment::GravityJacobian;

// A point of a Titan ascent: about 40 km up over Cape Canaveral.
const Eigen::Vector3d kPosition(5.46e5, -5.55e6, 3.08e6);

void BM_GravityJ2(benchmark::State& state) {
  Eigen::Vector3d r = kPosition;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(GravityAcceleration(r));
  }
}
BENCHMARK(BM_GravityJ2);

void BM_GravityJ2Jacobian(benchmark::State& state) {
  Eigen::Vector3d r = kPosition;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(GravityJacobian(r));
  }
}
BENCHMARK(BM_GravityJ2Jacobian);

void BM_WindSevereMonotoneCubic(benchmark::State& state) {
  const auto wind =
      titan::mission::ReadWindProfile(std::string(TITAN_DATA_DIR) + "/winds/severe.csv");
  double h = 0.0;
  for (auto _ : state) {
    h = h > 30000.0 ? 0.0 : h + 7.3;
    benchmark::DoNotOptimize(wind.Evaluate(h));
  }
}
BENCHMARK(BM_WindSevereMonotoneCubic);

}  // namespace

namespace {

// Altitudes swept as along an ascent (coherent), 0 to 120 km.
template <class Model>
void SweepAtmosphere(benchmark::State& state, const Model& model) {
  double h = 0.0;
  for (auto _ : state) {
    h = h > 120000.0 ? 0.0 : h + 61.7;
    benchmark::DoNotOptimize(model.Evaluate(h));
  }
}

void BM_Atmosphere1976Exact(benchmark::State& state) {
  const titan::environment::StandardAtmosphere1976 exact;
  SweepAtmosphere(state, exact);
}
BENCHMARK(BM_Atmosphere1976Exact);

void BM_Atmosphere1976Fit(benchmark::State& state) {
  const titan::environment::AtmosphereFit fit;
  SweepAtmosphere(state, fit);
}
BENCHMARK(BM_Atmosphere1976Fit);

}  // namespace

namespace {

// Earth-fixed points of an ascent: the ascent point above, raised from 0 to 200 km (coherent).
void BM_EarthFixedToGeodetic(benchmark::State& state) {
  const Eigen::Vector3d up = kPosition.normalized();
  double h = 0.0;
  for (auto _ : state) {
    h = h > 200e3 ? 0.0 : h + 97.3;
    const Eigen::Vector3d p = kPosition + h * up;
    benchmark::DoNotOptimize(titan::environment::EarthFixedToGeodetic(p));
  }
}
BENCHMARK(BM_EarthFixedToGeodetic);

// The air data of one derivative pass (geodetic position, atmosphere fit, severe wind, local
// frame, air-relative velocity and angles), along the same climb.
void BM_AirData(benchmark::State& state) {
  const titan::environment::AtmosphereFit fit;
  const auto wind =
      titan::mission::ReadWindProfile(std::string(TITAN_DATA_DIR) + "/winds/severe.csv");
  const Eigen::Vector3d up = kPosition.normalized();
  titan::dynamics::AirDataInputs in;
  in.v_I = Eigen::Vector3d(900.0, 400.0, 1200.0);
  in.R_IB = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 0.9, 0.1).normalized()).toRotationMatrix();
  in.earth_angle = 0.7;
  double h = 0.0;
  for (auto _ : state) {
    h = h > 30e3 ? 0.0 : h + 7.3;
    in.p_I = kPosition + h * up;
    benchmark::DoNotOptimize(titan::dynamics::ComputeAirData(in, fit, &wind));
  }
}
BENCHMARK(BM_AirData);

}  // namespace
