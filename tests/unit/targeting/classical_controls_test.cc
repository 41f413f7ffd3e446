#include "common/targeting/classical_controls.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/targeting/trajectory_problem.h"
#include "tests/unit/sim/bundled_mission.h"

namespace titan::targeting {
namespace {

using sim::testing_support::Titan4;
using sim::testing_support::Wind;
using testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

// A 3-DOF flight without relief flies its open-loop program: the fit gives the program back.
// With a yaw rate in the program the cumulative angles are not exact (rotations do not commute),
// so the program is flown with the mission's yaw rates (zero) and, separately, with yaw.
TEST(FitOpenLoopControls, RecoversTheProgramAFlightFlew) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k3Dof);
  Eigen::VectorXd x = problem.Seed();
  // Scramble the values to be fitted, so the fit cannot return them by doing nothing.
  Eigen::VectorXd scrambled = x;
  for (std::size_t k = 0; k < spec.controls.size(); ++k) {
    const auto& c = spec.controls[k];
    if (c.segment >= 2) scrambled[static_cast<Eigen::Index>(k)] = 0.5 * (c.lower + c.upper);
  }
  const ClassicalControls fit = FitOpenLoopControls(spec, Titan4(), problem.Fly(x), scrambled);
  EXPECT_EQ(fit.segments_fitted, 3);  // segments 2-4 end after load relief starts at 25 s
  EXPECT_EQ(fit.clamped, 0);
  for (std::size_t k = 0; k < spec.controls.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    // Rates to 1e-6 deg/s, accelerations to 1e-7 deg/s^2.
    const double tol = spec.controls[k].quantity == ControlQuantity::kPitchAcceleration
                           ? 1e-7 * kDeg
                           : 1e-6 * kDeg;
    EXPECT_NEAR(fit.x[i], x[i], tol) << spec.controls[k].name;
  }
  EXPECT_LT(fit.max_pitch_error, 1e-8);

  // With yaw: the fitted yaw rates within 2 % of the flown ones.
  for (std::size_t k = 0; k < spec.controls.size(); ++k) {
    if (spec.controls[k].quantity == ControlQuantity::kYawRate) {
      x[static_cast<Eigen::Index>(k)] = 0.05 * kDeg;
    }
  }
  const ClassicalControls yawing = FitOpenLoopControls(spec, Titan4(), problem.Fly(x), x);
  for (std::size_t k = 0; k < spec.controls.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    if (spec.controls[k].segment < 2) {
      EXPECT_EQ(yawing.x[i], x[i]);
    } else if (spec.controls[k].quantity == ControlQuantity::kYawRate) {
      EXPECT_NEAR(yawing.x[i], x[i], 0.02 * std::abs(x[i])) << spec.controls[k].name;
    }
  }
}

// The classical 3-DOF flight (ideal relief, severe wind) fitted: the residual says how far a
// program of linear rates follows the wind-relieved attitude (measured: 5.4 deg in pitch,
// 3.7 deg in yaw, the wind's shear being faster than a segment). A fit with a wrong sign or a
// lost segment start would leave tens of degrees.
TEST(FitOpenLoopControls, FitsTheWindRelievedAttitudeOfTheClassicalFlight) {
  const auto severe = Wind("severe");
  const TargetingSpec spec = LoadTargetingSpec(Titan4(), TargetingForm::kClassical);
  const TrajectoryProblem problem(Titan4(), spec, &severe, FlightModel::k3Dof);
  const Eigen::VectorXd x = problem.Seed();
  const auto flight = problem.Fly(x);
  const ClassicalControls fit = FitOpenLoopControls(spec, Titan4(), flight, x);
  std::printf("[ measure  ] classical severe fit: residual pitch %.3f deg, yaw %.3f deg\n",
              fit.max_pitch_error / kDeg, fit.max_yaw_error / kDeg);
  EXPECT_GT(fit.max_yaw_error, 0.0);
  EXPECT_LT(fit.max_pitch_error, 8.0 * kDeg);
  EXPECT_LT(fit.max_yaw_error, 8.0 * kDeg);
  EXPECT_NE(fit.x, x);
}

TEST(FitOpenLoopControls, RejectsAFlightWithoutHistory) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k3Dof);
  sim::FlightResult empty;
  EXPECT_THAT([&] { (void)FitOpenLoopControls(spec, Titan4(), empty, problem.Seed()); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("no history")));
  EXPECT_THAT([&] { (void)FitOpenLoopControls(spec, Titan4(), empty, Eigen::VectorXd(2)); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("2 values for 15")));
}

}  // namespace
}  // namespace titan::targeting
