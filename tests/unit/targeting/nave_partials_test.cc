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
// same problem (central differences, a sweep of four steps): every covered entry agrees to
// 1e-5 relative at one of the steps, or within the spread of the central differences over the
// sweep where those are noise-limited; the constraint values are the problem's own. (The
// park-orbit semi-major axis rows are near-cancellations whose differences scatter by 1e-5
// from step to step: 47.0527 to 47.0563 over steps 1e-1 to 1e-3 for the calm yaw_rate_1 entry,
// NAVE 47.0549; the step 3e-2 gives 47.0550.)
// The largest |a - b| / max(|a|, |b|) over the entries (0 where both are 0, or NaN); infinity
// where one is NaN and the other not, or the shapes differ.
double LargestRelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return HUGE_VAL;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double u = a.data()[i], v = b.data()[i];
    if (std::isnan(u) || std::isnan(v)) {
      if (std::isnan(u) != std::isnan(v)) return HUGE_VAL;
      continue;
    }
    const double scale = std::max(std::abs(u), std::abs(v));
    if (scale > 0.0) worst = std::max(worst, std::abs(u - v) / scale);
  }
  return worst;
}

void CheckAgainstCentralDifferences(FlightModel model, const std::string& wind_name) {
  const auto wind = Wind(wind_name);
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, &wind, model, {},
                                  model == FlightModel::k6Dof ? &Autopilot() : nullptr);
  const Eigen::VectorXd x = problem.Seed();
  // One thread: one wide pass of the 15 controls covered.
  const NavePartials nave = ComputeNavePartials(problem, x);
  const Evaluation at_x = problem.Evaluate(x);
  ASSERT_TRUE(at_x.ok) << at_x.message;
  EXPECT_EQ(nave.constraints, at_x.constraints);
  EXPECT_EQ(nave.passes, 1);
  EXPECT_EQ(nave.width, sim::kWideTangentWidth);
  EXPECT_EQ(nave.objective, at_x.objective);
  // The narrow passes (two of 8) give the same partials bit for bit: each direction's
  // derivatives are computed apart from the others'.
  NavePartialsOptions narrow_options;
  narrow_options.width = sim::kTangentWidth;
  const NavePartials narrow = ComputeNavePartials(problem, x, {}, narrow_options);
  EXPECT_EQ(narrow.passes, 2);
  EXPECT_EQ(narrow.width, sim::kTangentWidth);
  const double d_jacobian = LargestRelativeDifference(narrow.jacobian, nave.jacobian);
  const double d_gradient =
      LargestRelativeDifference(narrow.jacobian_objective, nave.jacobian_objective);
  std::printf(
      "[ measure ] %s %s: narrow against wide passes, largest relative difference %.1e "
      "(Jacobian), %.1e (gradient)\n",
      model == FlightModel::k6Dof ? "6dof" : "3dof", wind_name.c_str(), d_jacobian, d_gradient);
  EXPECT_EQ(d_jacobian, 0.0);
  EXPECT_EQ(d_gradient, 0.0);
  EXPECT_EQ(narrow.constraints, nave.constraints);
  EXPECT_EQ(narrow.objective, nave.objective);

  for (std::size_t i = 0; i < spec.constraints.size(); ++i) {
    for (std::size_t j = 0; j < spec.controls.size(); ++j) {
      const double v = nave.jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      EXPECT_EQ(std::isnan(v), !(nave.constraint_covered[i] && nave.control_covered[j]))
          << spec.constraints[i].name << " / " << spec.controls[j].name;
    }
  }
  FiniteDifferenceOptions threads;
  threads.threads = 2;
  const PartialCheck check = CheckNavePartials(problem, x, nave, {1e-1, 3e-2, 1e-2, 1e-3}, threads);
  const int covered = static_cast<int>(check.entries.size());
  const int by_relative = check.within_relative, by_spread = check.within_spread;
  const double worst = check.worst_relative;
  for (const auto& e : check.entries) {
    const std::string row =
        e.constraint < spec.constraints.size() ? spec.constraints[e.constraint].name : "margin";
    // The park-orbit rows too, although they are near-cancellations (the guidance steers the
    // orbit onto the target: the semi-major axis's partials are 1e-5 of the position and
    // velocity terms they are made of), so a term of 1e-8 of those shows in them: in calm wind
    // the cutoff's located speed lies 3.5e-9 m/s past the aim, a residual that moves with the
    // controls, and the rows agree only because the variational pass follows the located
    // cutoff time rather than the root of |v| = v_aim (sim/tangent_tracker.h).
    EXPECT_TRUE(e.agrees) << row << " / " << spec.controls[e.control].name << ": NAVE " << e.nave
                          << ", central " << e.central[2];
    if (e.best_relative >= PartialCheck::kAgreement) {
      std::printf("[ measure ]   by spread: %s / %s: NAVE %.9e, central %.9e (spread %.1e)\n",
                  row.c_str(), spec.controls[e.control].name.c_str(), e.nave, e.central[2],
                  e.spread);
    }
  }
  std::printf(
      "[ measure ] NAVE Jacobian, %s %s: %d entries, %d within 1e-5 relative of "
      "central differences (worst %.1e), %d within their spread\n",
      FlightModelName(model), wind_name.c_str(), covered, by_relative, worst, by_spread);
  // Every constraint and the objective, against every control: the 12 stage 0 controls, the
  // stage I aim (radius, radius rate) and the stage II cutoff's true anomaly.
  EXPECT_EQ(spec.controls.size(), 15u);
  EXPECT_EQ(covered, (static_cast<int>(spec.constraints.size()) + 1) * 15);
  EXPECT_EQ(check.within_loose, 0);
  EXPECT_GE(by_relative, covered * 80 / 100);
}

TEST(NavePartials, SixDofCalmJacobianAgreesWithCentralDifferences) {
  CheckAgainstCentralDifferences(FlightModel::k6Dof, "calm");
}

TEST(NavePartials, SixDofSevereWindJacobianAgreesWithCentralDifferences) {
  CheckAgainstCentralDifferences(FlightModel::k6Dof, "severe");
}

TEST(NavePartials, ThreeDofJacobianAgreesWithCentralDifferences) {
  CheckAgainstCentralDifferences(FlightModel::k3Dof, "calm");
}

// The width by the cost model rounds x (overhead + width): the narrow one for at most 8
// directions, the wide one on one thread for 9 to 16 (one pass instead of two), the narrow
// one on two threads for 9 to 16 (two passes at once), the wide one for 50 directions on two
// threads (2 rounds of 2 wide passes against 4 rounds of 2 narrow ones).
TEST(NavePartials, ChoosesTheCheaperWidth) {
  EXPECT_EQ(ChooseTangentWidth(1, 1), sim::kTangentWidth);
  EXPECT_EQ(ChooseTangentWidth(8, 1), sim::kTangentWidth);
  EXPECT_EQ(ChooseTangentWidth(9, 1), sim::kWideTangentWidth);
  EXPECT_EQ(ChooseTangentWidth(15, 1), sim::kWideTangentWidth);
  EXPECT_EQ(ChooseTangentWidth(15, 2), sim::kTangentWidth);
  EXPECT_EQ(ChooseTangentWidth(16, 2), sim::kTangentWidth);
  EXPECT_EQ(ChooseTangentWidth(50, 2), sim::kWideTangentWidth);
  EXPECT_EQ(ChooseTangentWidth(15, 8), sim::kTangentWidth);
  EXPECT_THAT([] { (void)ChooseTangentWidth(0, 1); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("directions 0")));
  EXPECT_THAT([] { (void)ChooseTangentWidth(3, 0); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("threads 0")));
}

TEST(NavePartials, RejectsBadOptions) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k3Dof);
  NavePartialsOptions o;
  o.width = 12;
  EXPECT_THAT([&] { (void)ComputeNavePartials(problem, problem.Seed(), {}, o); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("NavePartialsOptions.width is 12")));
  o = {};
  o.threads = 0;
  EXPECT_THAT([&] { (void)ComputeNavePartials(problem, problem.Seed(), {}, o); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("NavePartialsOptions.threads is 0")));
}

TEST(NavePartials, RejectsAControlVectorOfTheWrongSize) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k3Dof);
  EXPECT_THAT([&] { (void)ComputeNavePartials(problem, Eigen::VectorXd::Zero(3)); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("3 entries")));
}

}  // namespace
}  // namespace titan::targeting
