// Optimisation cost on the bundled Titan IV mission in 6-DOF: one central-difference Jacobian
// and gradient (15 controls, 9 constraints: 30 trajectories), and the whole 6-DOF optimisation
// in the severe wind from the classical 3-DOF seed (the classical 3-DOF optimum in that wind,
// its attitude turned into open-loop rates, computed outside the timing), each with 1 and 2
// threads.
#include <benchmark/benchmark.h>

#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "common/mission/mission.h"
#include "common/mission/wind_file.h"
#include "common/sim/autopilot_schedule_design.h"
#include "common/targeting/classical_controls.h"
#include "common/targeting/finite_differences.h"
#include "common/targeting/nave_partials.h"
#include "common/targeting/solver.h"
#include "common/targeting/trajectory_problem.h"

namespace {

namespace tg = titan::targeting;

struct Setup {
  titan::mission::Mission mission =
      titan::mission::LoadMission(std::string(TITAN_DATA_DIR) + "/missions/titan4");
  titan::environment::WindProfile severe =
      titan::mission::ReadWindProfile(std::string(TITAN_DATA_DIR) + "/winds/severe.csv");
  titan::gnc::AutopilotSchedule autopilot = titan::sim::DesignAutopilot(mission);
  tg::TargetingSpec loads = tg::LoadTargetingSpec(mission, tg::TargetingForm::kLoads);
  tg::TargetingSpec classical = tg::LoadTargetingSpec(mission, tg::TargetingForm::kClassical);
};

const Setup& Shared() {
  static const Setup setup;
  return setup;
}

tg::SolverOptions CentralOptions(int threads) {
  tg::SolverOptions o;
  o.gradients.scheme = tg::FiniteDifferenceOptions::kCentral;
  o.gradients.threads = threads;
  o.max_iterations = 150;
  return o;
}

void BM_JacobianCentral(benchmark::State& state) {
  const Setup& s = Shared();
  const tg::TrajectoryProblem problem(s.mission, s.loads, nullptr, tg::FlightModel::k6Dof, {},
                                      &s.autopilot);
  const Eigen::VectorXd x = problem.Seed();
  const tg::Evaluation at_x = problem.Evaluate(x);
  const auto options = CentralOptions(static_cast<int>(state.range(0))).gradients;
  int evaluations = 0;
  for (auto _ : state) {
    const auto j = tg::FiniteDifferenceJacobian(problem, x, at_x, options);
    if (!j.ok) state.SkipWithError(j.message.c_str());
    evaluations = j.evaluations;
    benchmark::DoNotOptimize(j.d_constraints.data());
  }
  state.counters["trajectories"] = evaluations;
}
BENCHMARK(BM_JacobianCentral)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The Jacobian and gradient by the variational pass (every constraint and the margin against
// the 14 controls it covers: the stage 0 rates and the stage I aim): two passes of 8 directions
// over the whole flight, one after the other (1) or on two threads (2). Compare with
// BM_JacobianCentral (all 15 columns, 30 trajectories).
void BM_Nave6Dof(benchmark::State& state) {
  const Setup& s = Shared();
  const tg::TrajectoryProblem problem(s.mission, s.loads, nullptr, tg::FlightModel::k6Dof, {},
                                      &s.autopilot);
  const Eigen::VectorXd x = problem.Seed();
  tg::FiniteDifferenceOptions::ParallelFor parallel;
  if (state.range(0) > 1) {
    parallel = [](int count, const std::function<void(int)>& task) {
      std::vector<std::thread> threads;
      for (int k = 1; k < count; ++k) threads.emplace_back(task, k);
      task(0);
      for (auto& t : threads) t.join();
    };
  }
  int passes = 0;
  for (auto _ : state) {
    const auto p = tg::ComputeNavePartials(problem, x, parallel);
    passes = p.passes;
    benchmark::DoNotOptimize(p.jacobian.data());
  }
  state.counters["passes"] = passes;
}
BENCHMARK(BM_Nave6Dof)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Optimize6DofSevereCentral(benchmark::State& state) {
  const Setup& s = Shared();
  // The 3-DOF seed: the classical 3-DOF optimum in the same wind (from the calm one, as
  // titan-top table6 does), turned into rates.
  const tg::TrajectoryProblem calm(s.mission, s.classical, nullptr, tg::FlightModel::k3Dof);
  const tg::TrajectoryProblem three(s.mission, s.classical, &s.severe, tg::FlightModel::k3Dof);
  const auto c0 = tg::Solve(calm, calm.Seed(), CentralOptions(2));
  const auto c3 = tg::Solve(three, c0.x, CentralOptions(2));
  const auto seed = tg::FitOpenLoopControls(s.classical, s.mission, three.Fly(c3.x), c3.x).x;
  const tg::TrajectoryProblem six(s.mission, s.loads, &s.severe, tg::FlightModel::k6Dof, {},
                                  &s.autopilot);
  tg::SolverSummary summary;
  for (auto _ : state) {
    summary = tg::Solve(six, seed, CentralOptions(static_cast<int>(state.range(0))));
    benchmark::DoNotOptimize(summary.x.data());
  }
  if (summary.termination != tg::SolverSummary::kConverged) {
    state.SkipWithError(tg::TerminationName(summary.termination));
  }
  state.counters["iterations"] = summary.iterations;
  state.counters["trajectories"] = summary.evaluations;
  state.counters["margin_lb"] = summary.at_x.objective / 0.45359237;
}
BENCHMARK(BM_Optimize6DofSevereCentral)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
