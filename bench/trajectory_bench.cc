// Whole-flight cost: the bundled Titan IV mission from go-inertial to upper-stage separation.
#include <benchmark/benchmark.h>

#include <string>

#include "common/mission/mission.h"
#include "common/mission/wind_file.h"
#include "common/sim/flight3dof.h"

namespace {

void BM_Trajectory3Dof(benchmark::State& state) {
  const auto mission =
      titan::mission::LoadMission(std::string(TITAN_DATA_DIR) + "/missions/titan4");
  const auto wind =
      titan::mission::ReadWindProfile(std::string(TITAN_DATA_DIR) + "/winds/calm.csv");
  long long steps = 0;
  for (auto _ : state) {
    const auto r = titan::sim::Fly3Dof(mission, &wind);
    if (!r.completed) state.SkipWithError(r.message.c_str());
    steps = r.steps;
    benchmark::DoNotOptimize(r.margin);
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["per_step_ns"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_Trajectory3Dof)->Unit(benchmark::kMillisecond);

// The force coefficients of one 3-DOF derivative pass (stage 0 aerodynamics: axial against
// Mach, side and normal force over Mach x alpha x beta, monotone cubic), along a path inside the
// grid (arg 0) or with alpha beyond the grid, clamped, as in the upper-stage part of the flight
// (arg 1): with gradients (EvaluateForces) or values only, the side and normal force tables
// sharing the location of the query (ForceValues, what the 3-DOF flight uses).
template <bool kValuesOnly>
void AeroForcePath(benchmark::State& state) {
  const auto mission =
      titan::mission::LoadMission(std::string(TITAN_DATA_DIR) + "/missions/titan4");
  const auto& aero = mission.vehicle().model(titan::vehicle::Configuration::kStage0).aerodynamics;
  const double deg = 0.017453292519943295;
  const double alpha0 = state.range(0) == 0 ? -8.0 * deg : 12.0 * deg;
  double s = 0.0;
  for (auto _ : state) {
    s = s > 1.0 ? 0.0 : s + 1e-4;
    const double mach = 0.2 + 6.0 * s, alpha = alpha0 + 4.0 * deg * s, beta = (3.0 - 5.0 * s) * deg;
    if constexpr (kValuesOnly) {
      benchmark::DoNotOptimize(aero.ForceValues(mach, alpha, beta));
    } else {
      benchmark::DoNotOptimize(aero.EvaluateForces(mach, alpha, beta));
    }
  }
}
void BM_AeroForceCoefficients(benchmark::State& state) { AeroForcePath<false>(state); }
void BM_AeroForceValues(benchmark::State& state) { AeroForcePath<true>(state); }
BENCHMARK(BM_AeroForceCoefficients)->Arg(0)->Arg(1);
BENCHMARK(BM_AeroForceValues)->Arg(0)->Arg(1);

}  // namespace
