// Whole-flight cost in 6-DOF: the bundled Titan IV mission from go-inertial to upper-stage
// separation, with the autopilot schedule designed once (as the server keeps it).
#include <benchmark/benchmark.h>

#include <string>

#include "common/mission/mission.h"
#include "common/mission/wind_file.h"
#include "common/sim/flight6dof.h"

namespace {

void Run6Dof(benchmark::State& state, bool cvodes) {
  const auto mission =
      titan::mission::LoadMission(std::string(TITAN_DATA_DIR) + "/missions/titan4");
  const auto wind =
      titan::mission::ReadWindProfile(std::string(TITAN_DATA_DIR) + "/winds/calm.csv");
  titan::sim::FlightOptions options;
  options.use_cvodes = cvodes;
  const auto autopilot = titan::sim::DesignAutopilot(mission);
  long long steps = 0;
  for (auto _ : state) {
    const auto r = titan::sim::Fly6Dof(mission, &wind, options, false, &autopilot);
    if (!r.completed) state.SkipWithError(r.message.c_str());
    steps = r.steps;
    benchmark::DoNotOptimize(r.margin);
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["per_step_ns"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

void BM_Trajectory6Dof(benchmark::State& state) { Run6Dof(state, false); }
void BM_Trajectory6DofCvodes(benchmark::State& state) { Run6Dof(state, true); }
BENCHMARK(BM_Trajectory6Dof)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Trajectory6DofCvodes)->Unit(benchmark::kMillisecond);

// The autopilot design: a calm 3-DOF reference flight and the gains at every break point.
void BM_DesignAutopilot(benchmark::State& state) {
  const auto mission =
      titan::mission::LoadMission(std::string(TITAN_DATA_DIR) + "/missions/titan4");
  for (auto _ : state) {
    const auto a = titan::sim::DesignAutopilot(mission);
    benchmark::DoNotOptimize(a.empty());
  }
}
BENCHMARK(BM_DesignAutopilot)->Unit(benchmark::kMillisecond);

}  // namespace
