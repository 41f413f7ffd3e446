#include "common/targeting/nave_partials.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/targeting/finite_differences.h"
#include "tests/unit/sim/bundled_mission.h"

namespace titan::targeting {
namespace {

using sim::testing_support::Autopilot;
using sim::testing_support::Titan4;
using sim::testing_support::Wind;

// The NAVE partials of the stage 0 constraints against the finite-difference Jacobian of the
// same problem (central differences, a sweep of three steps): every covered entry agrees to
// 1e-5 relative at one of the steps, or within the spread of the central differences over the
// sweep where those are noise-limited; the constraint values are the problem's own.
void CheckAgainstCentralDifferences(FlightModel model, const std::string& wind_name) {
  const auto wind = Wind(wind_name);
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, &wind, model, {},
                                  model == FlightModel::k6Dof ? &Autopilot() : nullptr);
  const Eigen::VectorXd x = problem.Seed();
  const NavePartials nave = StageZeroNavePartials(problem, x);
  const Evaluation at_x = problem.Evaluate(x);
  ASSERT_TRUE(at_x.ok) << at_x.message;
  EXPECT_EQ(nave.constraints, at_x.constraints);
  EXPECT_EQ(nave.passes, 2);  // 12 stage 0 controls, 8 per pass

  for (std::size_t i = 0; i < spec.constraints.size(); ++i) {
    for (std::size_t j = 0; j < spec.controls.size(); ++j) {
      const double v = nave.jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      EXPECT_EQ(std::isnan(v), !(nave.constraint_covered[i] && nave.control_covered[j]))
          << spec.constraints[i].name << " / " << spec.controls[j].name;
    }
  }
  FiniteDifferenceOptions threads;
  threads.threads = 2;
  const PartialCheck check = CheckNavePartials(problem, x, nave, {1e-1, 1e-2, 1e-3}, threads);
  const int covered = static_cast<int>(check.entries.size());
  const int by_relative = check.within_relative, by_spread = check.within_spread;
  const double worst = check.worst_relative;
  for (const auto& e : check.entries) {
    EXPECT_TRUE(e.agrees) << spec.constraints[e.constraint].name << " / "
                          << spec.controls[e.control].name << ": NAVE " << e.nave << ", central "
                          << e.central[1];
    if (e.best_relative >= PartialCheck::kAgreement) {
      std::printf("[ measure ]   by spread: %s / %s: NAVE %.9e, central %.9e (spread %.1e)\n",
                  spec.constraints[e.constraint].name.c_str(),
                  spec.controls[e.control].name.c_str(), e.nave, e.central[1], e.spread);
    }
  }
  std::printf(
      "[ measure ] NAVE stage 0 Jacobian, %s %s: %d entries, %d within 1e-5 relative of "
      "central differences (worst %.1e), %d within their spread\n",
      FlightModelName(model), wind_name.c_str(), covered, by_relative, worst, by_spread);
  EXPECT_EQ(covered, 4 * 12);
  EXPECT_GE(by_relative, covered - 2);
}

TEST(NavePartials, SixDofCalmStageZeroJacobianAgreesWithCentralDifferences) {
  CheckAgainstCentralDifferences(FlightModel::k6Dof, "calm");
}

TEST(NavePartials, SixDofSevereWindStageZeroJacobianAgreesWithCentralDifferences) {
  CheckAgainstCentralDifferences(FlightModel::k6Dof, "severe");
}

TEST(NavePartials, ThreeDofStageZeroJacobianAgreesWithCentralDifferences) {
  CheckAgainstCentralDifferences(FlightModel::k3Dof, "calm");
}

TEST(NavePartials, RejectsAControlVectorOfTheWrongSize) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k3Dof);
  EXPECT_THAT([&] { (void)StageZeroNavePartials(problem, Eigen::VectorXd::Zero(3)); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("3 entries")));
}

}  // namespace
}  // namespace titan::targeting
