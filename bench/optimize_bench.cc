// Optimisation cost on the bundled Titan IV mission in 6-DOF: one central-difference Jacobian
// and gradient (15 controls, 9 constraints: 30 trajectories), and the whole 6-DOF optimisation
// in the severe wind from the classical 3-DOF seed (the classical 3-DOF optimum in that wind,
// its attitude turned into open-loop rates, computed outside the timing), each with 1 and 2
// threads; and the stage 0 block of the Jacobian (the stage 0 rows against the stage 0 rate
// controls) by the variational pass and by central differences; the whole Jacobian and the
// whole optimisation with the NAVE partials.
#include <benchmark/benchmark.h>

#include <string>
#include <utility>
#include <vector>

#include "common/mission/mission.h"
#include "common/mission/wind_file.h"
#include "common/sim/autopilot_schedule_design.h"
#include "common/targeting/classical_controls.h"
#include "common/targeting/finite_differences.h"
#include "common/targeting/nave_partials.h"
#include "common/targeting/nave_problem.h"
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

// The variational passes' executor: one after the other (1), or on threads.
tg::FiniteDifferenceOptions::ParallelFor Threads(long threads) {
  if (threads <= 1) return {};
  return tg::ThreadPerTaskExecutor(static_cast<int>(threads));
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
// all 15 controls) over the whole flight on N threads, the width chosen for them
// (ChooseTangentWidth: one pass of 16 directions on one thread, two of 8 at once on two).
// BM_JacobianNaveWidth/N/W: the same with the width W given. Compare with BM_JacobianCentral
// (the same entries, 30 trajectories).
void JacobianNave(benchmark::State& state, int width) {
  const Setup& s = Shared();
  const tg::TrajectoryProblem problem(s.mission, s.loads, nullptr, tg::FlightModel::k6Dof, {},
                                      &s.autopilot);
  const Eigen::VectorXd x = problem.Seed();
  const auto parallel = Threads(state.range(0));
  tg::NavePartialsOptions options;
  options.threads = static_cast<int>(state.range(0));
  options.width = width;
  tg::NavePartials p;
  for (auto _ : state) {
    p = tg::ComputeNavePartials(problem, x, parallel, options);
    benchmark::DoNotOptimize(p.jacobian.data());
  }
  state.counters["passes"] = p.passes;
  state.counters["width"] = p.width;
}
void BM_JacobianNave(benchmark::State& state) { JacobianNave(state, 0); }
void BM_JacobianNaveWidth(benchmark::State& state) {
  JacobianNave(state, static_cast<int>(state.range(1)));
}
BENCHMARK(BM_JacobianNave)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_JacobianNaveWidth)
    ->Args({1, 8})
    ->Args({1, 16})
    ->Args({2, 8})
    ->Args({2, 16})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The stage 0 rows (max q, the q-alpha and q-beta aggregates, alpha at SRM separation) against
// the stage 0 rate controls, the other controls held: the problem a stage 0 Jacobian by
// differences sees.
class Stage0Problem final : public tg::Problem {
 public:
  Stage0Problem(const tg::TrajectoryProblem& full, const Eigen::VectorXd& x,
                const tg::NavePartials& covered)
      : full_(full), x_(x) {
    for (std::size_t j = 0; j < covered.control_covered.size(); ++j) {
      if (!covered.control_covered[j]) continue;
      columns_.push_back(static_cast<Eigen::Index>(j));
      controls_.push_back(full.controls()[j]);
    }
    for (std::size_t i = 0; i < covered.constraint_covered.size(); ++i) {
      if (!covered.constraint_covered[i]) continue;
      rows_.push_back(static_cast<Eigen::Index>(i));
      constraints_.push_back(full.constraints()[i]);
    }
  }
  const std::vector<tg::ControlInfo>& controls() const override { return controls_; }
  const std::vector<tg::ConstraintInfo>& constraints() const override { return constraints_; }
  tg::Evaluation Evaluate(const Eigen::VectorXd& y) const override {
    Eigen::VectorXd x = x_;
    for (std::size_t k = 0; k < columns_.size(); ++k) {
      x[columns_[k]] = y[static_cast<Eigen::Index>(k)];
    }
    tg::Evaluation e = full_.Evaluate(x);
    if (!e.ok) return e;
    Eigen::VectorXd c(static_cast<Eigen::Index>(rows_.size()));
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      c[static_cast<Eigen::Index>(k)] = e.constraints[rows_[k]];
    }
    e.constraints = std::move(c);
    return e;
  }
  Eigen::VectorXd Restrict(const Eigen::VectorXd& x) const {
    Eigen::VectorXd y(static_cast<Eigen::Index>(columns_.size()));
    for (std::size_t k = 0; k < columns_.size(); ++k)
      y[static_cast<Eigen::Index>(k)] = x[columns_[k]];
    return y;
  }

 private:
  const tg::TrajectoryProblem& full_;
  Eigen::VectorXd x_;
  std::vector<Eigen::Index> columns_, rows_;
  std::vector<tg::ControlInfo> controls_;
  std::vector<tg::ConstraintInfo> constraints_;
};

// The stage 0 block by the variational pass (NavePartialsOptions::stage0_only: the 12 stage 0
// rate controls, the jets stopping after SRM separation; the flight itself goes on to its end
// without them) on one thread (one pass of 16 directions) or two (two passes of at most 8 at
// once), 6-DOF calm at the mission's controls.
void BM_JacobianNaveStage0(benchmark::State& state) {
  const Setup& s = Shared();
  const tg::TrajectoryProblem problem(s.mission, s.loads, nullptr, tg::FlightModel::k6Dof, {},
                                      &s.autopilot);
  const Eigen::VectorXd x = problem.Seed();
  const auto parallel = Threads(state.range(0));
  tg::NavePartialsOptions options;
  options.stage0_only = true;
  options.threads = static_cast<int>(state.range(0));
  int passes = 0;
  for (auto _ : state) {
    const auto p = tg::ComputeNavePartials(problem, x, parallel, options);
    passes = p.passes;
    benchmark::DoNotOptimize(p.jacobian.data());
  }
  state.counters["passes"] = passes;
}
BENCHMARK(BM_JacobianNaveStage0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same rows and columns by central differences (2 trajectories per column, each a whole
// flight, at the solver's default step), 1 or 2 threads.
void BM_JacobianCentralStage0(benchmark::State& state) {
  const Setup& s = Shared();
  const tg::TrajectoryProblem problem(s.mission, s.loads, nullptr, tg::FlightModel::k6Dof, {},
                                      &s.autopilot);
  const Eigen::VectorXd x = problem.Seed();
  tg::NavePartialsOptions stage0;
  stage0.stage0_only = true;
  const Stage0Problem block(problem, x, tg::ComputeNavePartials(problem, x, {}, stage0));
  const Eigen::VectorXd y = block.Restrict(x);
  const tg::Evaluation at_y = block.Evaluate(y);
  const auto options = CentralOptions(static_cast<int>(state.range(0))).gradients;
  int evaluations = 0;
  for (auto _ : state) {
    const auto j = tg::FiniteDifferenceJacobian(block, y, at_y, options);
    if (!j.ok) state.SkipWithError(j.message.c_str());
    evaluations = j.evaluations;
    benchmark::DoNotOptimize(j.d_constraints.data());
  }
  state.counters["trajectories"] = evaluations;
  state.counters["rows"] = static_cast<double>(block.constraints().size());
  state.counters["columns"] = static_cast<double>(block.controls().size());
}
BENCHMARK(BM_JacobianCentralStage0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The 3-DOF seed of the severe-wind optimisations: the classical 3-DOF optimum in the same
// wind (from the calm one, as titan-top table6 does), turned into rates; computed once.
const Eigen::VectorXd& SevereSeed() {
  static const Eigen::VectorXd seed = [] {
    const Setup& s = Shared();
    const tg::TrajectoryProblem calm(s.mission, s.classical, nullptr, tg::FlightModel::k3Dof);
    const tg::TrajectoryProblem three(s.mission, s.classical, &s.severe, tg::FlightModel::k3Dof);
    const auto c0 = tg::Solve(calm, calm.Seed(), CentralOptions(2));
    const auto c3 = tg::Solve(three, c0.x, CentralOptions(2));
    return tg::FitOpenLoopControls(s.classical, s.mission, three.Fly(c3.x), c3.x).x;
  }();
  return seed;
}

void BM_Optimize6DofSevereCentral(benchmark::State& state) {
  const Setup& s = Shared();
  const Eigen::VectorXd& seed = SevereSeed();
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

// The same optimisation (seed, options, tolerances) with the NAVE partials: every point by the
// two variational passes, which give its value and keep its Jacobian for SLSQP's request at that
// point (kept), central differences at a point the passes do not cover (counted: fallbacks).
void BM_Optimize6DofSevereNave(benchmark::State& state) {
  const Setup& s = Shared();
  const Eigen::VectorXd& seed = SevereSeed();
  const tg::TrajectoryProblem six(s.mission, s.loads, &s.severe, tg::FlightModel::k6Dof, {},
                                  &s.autopilot);
  const int threads = static_cast<int>(state.range(0));
  const tg::SolverOptions options = tg::WithNaveGradients(CentralOptions(threads));
  const tg::NaveProblem::Options nave = tg::NaveOptionsFrom(options.gradients);
  tg::SolverSummary summary;
  tg::NaveProblem::Counters counters;
  for (auto _ : state) {
    const tg::NaveProblem problem(six, nave);
    summary = tg::Solve(problem, seed, options);
    counters = problem.counters();
    benchmark::DoNotOptimize(summary.x.data());
  }
  if (summary.termination != tg::SolverSummary::kConverged) {
    state.SkipWithError(tg::TerminationName(summary.termination));
  }
  state.counters["iterations"] = summary.iterations;
  state.counters["evaluations"] = summary.evaluations;
  state.counters["jacobians"] = counters.gradients;
  state.counters["kept"] = counters.kept;
  state.counters["passes"] = counters.passes;
  state.counters["width"] = counters.width;
  state.counters["fallbacks"] = counters.fallbacks;
  state.counters["margin_lb"] = summary.at_x.objective / 0.45359237;
}
BENCHMARK(BM_Optimize6DofSevereNave)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
