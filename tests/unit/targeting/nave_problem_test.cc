#include "common/targeting/nave_problem.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/targeting/nave_partials.h"
#include "common/targeting/solver.h"
#include "tests/unit/sim/bundled_mission.h"

namespace titan::targeting {
namespace {

using sim::testing_support::Titan4;
using sim::testing_support::Wind;

NaveProblem::Options CentralFallback() {
  NaveProblem::Options o;
  o.fallback.scheme = FiniteDifferenceOptions::kCentral;
  return o;
}

// The problem's value is the plain flight's, bit for bit, and its derivatives are the NAVE
// partials; a fixed control gets a zero column, as in the finite differences.
TEST(NaveProblem, GivesThePlainValueAndTheNavePartials) {
  const auto wind = Wind("calm");
  TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem free_problem(Titan4(), spec, &wind, FlightModel::k3Dof);
  const Eigen::VectorXd x = free_problem.Seed();
  const NavePartials partials = ComputeNavePartials(free_problem, x);
  ASSERT_NE(partials.jacobian.col(1).norm(), 0.0);
  spec.controls[1].lower = spec.controls[1].upper = x[1];  // pitch_rate_1 fixed at its seed
  const TrajectoryProblem problem(Titan4(), spec, &wind, FlightModel::k3Dof);
  const NaveProblem nave(problem, CentralFallback());
  ASSERT_TRUE(nave.HasGradients());

  Evaluation value;
  Eigen::VectorXd d_objective;
  Eigen::MatrixXd d_constraints;
  ASSERT_TRUE(nave.EvaluateWithGradients(x, &value, &d_objective, &d_constraints));
  const Evaluation plain = problem.Evaluate(x);
  ASSERT_TRUE(value.ok) << value.message;
  EXPECT_EQ(value.objective, plain.objective);
  EXPECT_EQ(value.constraints, plain.constraints);
  for (Eigen::Index j = 0; j < d_constraints.cols(); ++j) {
    if (j == 1) {
      EXPECT_EQ(d_constraints.col(j).norm(), 0.0);
      EXPECT_EQ(d_objective[j], 0.0);
      continue;
    }
    EXPECT_EQ(d_constraints.col(j), partials.jacobian.col(j)) << spec.controls[j].name;
    EXPECT_EQ(d_objective[j], partials.jacobian_objective[j]) << spec.controls[j].name;
  }
  const NaveProblem::Counters c = nave.counters();
  EXPECT_EQ(c.gradients, 1);
  EXPECT_EQ(c.passes, 1);  // one thread: one wide pass of the 15 controls
  EXPECT_EQ(c.width, sim::kWideTangentWidth);
  EXPECT_EQ(c.fallbacks, 0);
  EXPECT_EQ(c.fallback_evaluations, 0);
}

// With passes_with_values (the default) a point's Evaluate runs the passes: its value is the
// plain flight's bit for bit, and the derivatives asked for next at that point are those passes'
// (no pass more); another point's derivatives run their own passes. Without it Evaluate flies
// no pass.
TEST(NaveProblem, KeepsThePassesOfAPointsValueForItsDerivatives) {
  const auto wind = Wind("calm");
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, &wind, FlightModel::k3Dof);
  const Eigen::VectorXd x = problem.Seed();
  const NaveProblem nave(problem, CentralFallback());
  const Evaluation plain = problem.Evaluate(x);
  const Evaluation value = nave.Evaluate(x);
  ASSERT_TRUE(value.ok) << value.message;
  EXPECT_EQ(value.objective, plain.objective);
  EXPECT_EQ(value.constraints, plain.constraints);
  EXPECT_EQ(value.message, plain.message);
  EXPECT_EQ(nave.counters().passes, 1);

  Evaluation with;
  Eigen::VectorXd d_objective;
  Eigen::MatrixXd d_constraints;
  ASSERT_TRUE(nave.EvaluateWithGradients(x, &with, &d_objective, &d_constraints));
  const NavePartials partials = ComputeNavePartials(problem, x);
  EXPECT_EQ(d_constraints, partials.jacobian);
  EXPECT_EQ(d_objective, partials.jacobian_objective);
  EXPECT_EQ(with.objective, plain.objective);
  NaveProblem::Counters c = nave.counters();
  EXPECT_EQ(c.gradients, 1);
  EXPECT_EQ(c.kept, 1);
  EXPECT_EQ(c.passes, 1);

  // Kept once: the same point's derivatives again, or another point's, run passes.
  Eigen::VectorXd y = x;
  y[1] += 0.01 * spec.controls[1].scale;
  ASSERT_TRUE(nave.EvaluateWithGradients(x, &with, &d_objective, &d_constraints));
  ASSERT_TRUE(nave.EvaluateWithGradients(y, &with, &d_objective, &d_constraints));
  c = nave.counters();
  EXPECT_EQ(c.gradients, 3);
  EXPECT_EQ(c.kept, 1);
  EXPECT_EQ(c.passes, 3);
  EXPECT_NE(with.objective, plain.objective);

  NaveProblem::Options o = CentralFallback();
  o.passes_with_values = false;
  const NaveProblem plain_values(problem, o);
  EXPECT_EQ(plain_values.Evaluate(x).objective, plain.objective);
  EXPECT_EQ(plain_values.counters().passes, 0);
}

TEST(NaveProblem, RejectsTheClassicalThreeDofForm) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4(), TargetingForm::kClassical);
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k3Dof);
  EXPECT_THAT([&] { const NaveProblem nave(problem, CentralFallback()); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("classical")));
}

TEST(NaveProblem, RejectsInvalidFallbackOptions) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k3Dof);
  NaveProblem::Options o = CentralFallback();
  o.fallback.relative_step = 0.0;
  EXPECT_THAT([&] { const NaveProblem nave(problem, o); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("fallback")));
}

TEST(NaveProblem, RejectsNoThreads) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k3Dof);
  NaveProblem::Options o = CentralFallback();
  o.threads = 0;
  EXPECT_THAT([&] { const NaveProblem nave(problem, o); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("NaveProblem.Options.threads is 0")));
}

// On two threads the passes are the narrow ones, two at once, with the same partials.
TEST(NaveProblem, TwoThreadsRunTheNarrowPassesAtOnce) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k3Dof);
  FiniteDifferenceOptions gradients = CentralFallback().fallback;
  gradients.threads = 2;
  const NaveProblem two(problem, NaveOptionsFrom(gradients));
  const NaveProblem one(problem, CentralFallback());
  const Eigen::VectorXd x = problem.Seed();
  Evaluation v2, v1;
  Eigen::VectorXd g2, g1;
  Eigen::MatrixXd J2, J1;
  ASSERT_TRUE(two.EvaluateWithGradients(x, &v2, &g2, &J2));
  ASSERT_TRUE(one.EvaluateWithGradients(x, &v1, &g1, &J1));
  EXPECT_EQ(two.counters().passes, 2);
  EXPECT_EQ(two.counters().width, sim::kTangentWidth);
  EXPECT_EQ(one.counters().passes, 1);
  EXPECT_EQ(one.counters().width, sim::kWideTangentWidth);
  EXPECT_EQ(J2, J1);
  EXPECT_EQ(g2, g1);
  EXPECT_EQ(v2.objective, v1.objective);
}

// The optimiser with NAVE partials takes the steps it takes with central differences: after
// five iterations of the 3-DOF calm problem the margins agree to 1e-7 relative, with a fraction
// of the trajectories. The central differences take steps of 1e-3 of each scale: their error is
// the flight's noise (about 1e-8 kg in the margin, from the event locator's and the guidance's
// tolerances) divided by the step plus the truncation error, and five SQP iterations carry it
// on. Measured: 2230.16799 kg with NAVE; with central differences 2230.16802 kg at steps of
// 1e-3 and 2230.16799 kg at 3e-3 (truncation takes over at 1e-2: 2230.569 kg), but anywhere
// from 2230.161 to 2230.194 kg at steps of 1e-4 to 3e-7 (the noise over the step). Partials
// with errors of 1e-3, as forward differences at 1e-6 have, end at 2230.089 kg.
TEST(NaveProblem, OptimisationFollowsTheCentralDifferenceOne) {
  const auto wind = Wind("calm");
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, &wind, FlightModel::k3Dof);
  SolverOptions o;
  o.max_iterations = 5;
  o.gradients.scheme = FiniteDifferenceOptions::kCentral;
  o.gradients.relative_step = 1e-3;
  const SolverSummary central = Solve(problem, problem.Seed(), o);
  const NaveProblem nave(problem, CentralFallback());
  const SolverSummary with_nave = Solve(nave, problem.Seed(), WithNaveGradients(o));
  ASSERT_EQ(with_nave.iterations, central.iterations) << with_nave.BriefReport();
  EXPECT_NEAR(with_nave.at_x.objective, central.at_x.objective,
              1e-7 * std::abs(central.at_x.objective));
  EXPECT_EQ(nave.counters().fallbacks, 0);
  // Derivatives at every iterate but the last (the iteration limit stops there without them).
  EXPECT_EQ(nave.counters().gradients, with_nave.iterations);
  EXPECT_LT(with_nave.evaluations, central.evaluations);
  std::printf(
      "[ measure ] 3-DOF calm, 5 iterations: margin %.6f kg (NAVE) against %.6f kg (central, "
      "steps of 1e-3), %d against %d evaluations\n",
      with_nave.at_x.objective, central.at_x.objective, with_nave.evaluations, central.evaluations);
}

}  // namespace
}  // namespace titan::targeting
