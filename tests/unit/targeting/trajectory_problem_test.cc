#include "common/targeting/trajectory_problem.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>

#include "common/environment/wgs84.h"
#include "common/mission/mission.h"
#include "common/mission/wind_file.h"
#include "common/sim/flight6dof.h"
#include "common/targeting/solver.h"
#include "tests/unit/mission/temp_mission.h"
#include "tests/unit/sim/bundled_mission.h"

namespace titan::targeting {
namespace {

using sim::testing_support::Autopilot;
using sim::testing_support::Titan4;
using sim::testing_support::Wind;

using mission::testing_support::TempMissionDir;
using testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(TargetingSpec, BundledMissionDefinesTheTable1Problem) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  ASSERT_EQ(spec.controls.size(), 15u);
  ASSERT_EQ(spec.constraints.size(), 9u);
  EXPECT_EQ(spec.controls[0].name, "roll_rate");
  EXPECT_EQ(spec.controls[0].quantity, ControlQuantity::kRollRate);
  EXPECT_NEAR(spec.controls[0].scale, 0.1 * kDeg, 1e-15);
  EXPECT_EQ(spec.controls[1].segment, 1);
  // The POI windows are centred on the park orbit's own values.
  const auto& a = spec.constraints[4];
  EXPECT_EQ(a.quantity, ConstraintQuantity::kSemiMajorAxis);
  const auto& park = Titan4().park_orbit();
  EXPECT_NEAR(
      0.5 * (a.lower + a.upper),
      environment::wgs84::kSemiMajorAxis + 0.5 * (park.perigee_altitude + park.apogee_altitude),
      1e-6);
  EXPECT_NEAR(a.upper - a.lower, 200.0, 1e-6);
  EXPECT_NEAR(a.tolerance, 10.0, 1e-9);
  // The mission's controls are the seed and lie in their bounds.
  const auto x = MissionControlValues(Titan4(), spec);
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_GE(x[k], spec.controls[k].lower) << spec.controls[k].name;
    EXPECT_LE(x[k], spec.controls[k].upper) << spec.controls[k].name;
  }
  EXPECT_DOUBLE_EQ(x[0], Titan4().stage0_steering().roll_rate);
}

// Every rule of the loader gives one error naming the field and the reason.
std::string SpecError(const std::function<void(util::Json&)>& edit) {
  TempMissionDir t;
  util::Json j = t.Read("mission.json");
  edit(j["targeting"]);
  t.Write("mission.json", j);
  const auto m = mission::LoadMission(t.dir());
  try {
    (void)LoadTargetingSpec(m);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(TargetingSpec, RejectsBadDefinitionsNamingThem) {
  EXPECT_THAT(SpecError([](util::Json& t) { t["controls"].at(1)["quantity"] = "pitch"; }),
              HasSubstr("targeting.controls[1].quantity: unknown control quantity 'pitch'"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["controls"].at(1)["segment"] = 7; }),
              HasSubstr("segment: the mission has stage 0 segments 1 to 4, got 7"));
  EXPECT_THAT(SpecError([](util::Json& t) {
                t["controls"].at(0)["lower"] = 6.0;
                t["controls"].at(0)["upper"] = 3.0;
              }),
              HasSubstr("bounds reversed"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["controls"].at(0)["upper"] = 4.0; }),
              HasSubstr("control 'roll_rate': the mission's value"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["controls"].at(2)["name"] = "roll_rate"; }),
              HasSubstr("duplicate name 'roll_rate'"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["controls"].at(0)["scale"] = 0.0; }),
              HasSubstr("scale: must be > 0"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["controls"].at(0)["unit"] = "m"; }),
              HasSubstr("unit 'm' is a length, expected an angular rate"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["constraints"].at(0)["quantity"] = "heat"; }),
              HasSubstr("unknown constraint quantity 'heat'"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["constraints"].at(0)["equals"] = "park_orbit"; }),
              HasSubstr("give either equals or lower/upper"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["constraints"].at(3)["tolerance"] = -1.0; }),
              HasSubstr("tolerance: must be > 0"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["bogus"] = 1; }), HasSubstr("bogus"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["constraints"].at(4)["window"] = 0.0; }),
              HasSubstr("targeting.constraints[4].window: must be > 0"));
  EXPECT_THAT(SpecError([](util::Json& t) { t["constraints"].at(0)["window"] = 1.0; }),
              HasSubstr("window: a window goes with equals"));
}

TEST(TargetingSpec, TheClassicalFormLeavesOutTheQAlphaAndQBetaLimits) {
  const TargetingSpec loads = LoadTargetingSpec(Titan4(), TargetingForm::kLoads);
  const TargetingSpec classical = LoadTargetingSpec(Titan4(), TargetingForm::kClassical);
  EXPECT_EQ(classical.form, TargetingForm::kClassical);
  ASSERT_EQ(classical.constraints.size(), loads.constraints.size() - 2);
  std::size_t k = 0;
  for (const auto& c : loads.constraints) {
    if (c.quantity == ConstraintQuantity::kQAlpha || c.quantity == ConstraintQuantity::kQBeta) {
      continue;
    }
    EXPECT_EQ(classical.constraints[k++].name, c.name);
  }
  EXPECT_EQ(classical.controls.size(), loads.controls.size());
  EXPECT_STREQ(TargetingFormName(TargetingForm::kClassical), "classical");
}

TEST(TrajectoryProblem, EvaluatesTheMissionsControlsAsTheFlight) {
  const auto wind = mission::ReadWindProfile(std::string(TITAN_DATA_DIR) + "/winds/severe.csv");
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, &wind, FlightModel::k6Dof, {}, &Autopilot());
  const Eigen::VectorXd x = problem.Seed();
  const Evaluation e = problem.Evaluate(x);
  ASSERT_TRUE(e.ok) << e.message;
  // The same flight as Fly6Dof with the mission's own controls.
  const auto flight = sim::Fly6Dof(Titan4(), &wind, {}, true, &Autopilot());
  EXPECT_DOUBLE_EQ(e.objective, flight.margin);
  ASSERT_EQ(e.constraints.size(), 9);
  EXPECT_DOUBLE_EQ(e.constraints[0], flight.max_dynamic_pressure);
  // The KS aggregate bounds the maximum from above, by at most ln(N) / rho in s = (q alpha /
  // limit)^2 (N the samples in load relief, about 125).
  const double limit = spec.constraints[1].upper;
  const double s_max = std::pow(flight.max_q_alpha / limit, 2.0);
  EXPECT_GE(e.constraints[1], flight.max_q_alpha);
  EXPECT_LE(e.constraints[1], limit * std::sqrt(s_max + std::log(200.0) / spec.ks_rho));
  // The severe wind pushes q-alpha above its limit (the limits are active in the wind).
  EXPECT_GT(e.constraints[1], limit);
  // The guidance puts the POI on the park orbit well inside the windows (within a third of
  // each half-width: the windows are at least three times the residual, targeting_spec.h).
  for (int k = 4; k < 9; ++k) {
    const auto& c = spec.constraints[static_cast<std::size_t>(k)];
    EXPECT_NEAR(e.constraints[k], 0.5 * (c.lower + c.upper), 0.5 * (c.upper - c.lower) / 3.0)
        << c.name;
  }
}

TEST(TrajectoryProblem, TheClassicalThreeDofProblemFliesIdealLoadRelief) {
  const auto wind = mission::ReadWindProfile(std::string(TITAN_DATA_DIR) + "/winds/severe.csv");
  const TargetingSpec classical = LoadTargetingSpec(Titan4(), TargetingForm::kClassical);
  const TrajectoryProblem problem(Titan4(), classical, &wind, FlightModel::k3Dof);
  const Evaluation e = problem.Evaluate(problem.Seed());
  ASSERT_TRUE(e.ok) << e.message;
  sim::FlightOptions ideal;
  ideal.ideal_load_relief = true;
  EXPECT_DOUBLE_EQ(e.objective, sim::Fly3Dof(Titan4(), &wind, ideal).margin);
  EXPECT_NE(e.objective, sim::Fly3Dof(Titan4(), &wind).margin);
  // The 6-DOF flight of the classical spec keeps its autopilot (no ideal relief there).
  const TrajectoryProblem six(Titan4(), classical, &wind, FlightModel::k6Dof, {}, &Autopilot());
  EXPECT_DOUBLE_EQ(six.Evaluate(six.Seed()).objective,
                   sim::Fly6Dof(Titan4(), &wind, {}, false, &Autopilot()).margin);
}

TEST(TrajectoryProblem, ControlsReachTheFlight) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k6Dof, {}, &Autopilot());
  Eigen::VectorXd x = problem.Seed();
  const Evaluation a = problem.Evaluate(x);
  x[2] += 0.01 * kDeg;  // pitch rate of segment 2
  const Evaluation b = problem.Evaluate(x);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_NE(a.objective, b.objective);
  EXPECT_NE(a.constraints[0], b.constraints[0]);
  x = problem.Seed();
  x[12] += 5000.0;  // stage I aim radius
  const Evaluation c = problem.Evaluate(x);
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_NE(c.objective, a.objective);
  EXPECT_EQ(c.constraints[0], a.constraints[0]);  // stage 0 untouched
  x = problem.Seed();
  x[14] += 2.0 * kDeg;  // stage II cutoff true anomaly
  const Evaluation d = problem.Evaluate(x);
  ASSERT_TRUE(d.ok) << d.message;
  EXPECT_NE(d.objective, a.objective);
  EXPECT_EQ(d.constraints[0], a.constraints[0]);
  // Cutting off 2 deg further along the same orbit turns its perigee by about 2 deg back:
  // e sin(omega) and e cos(omega) move by about e * 2 deg (e = 0.0048).
  EXPECT_GT(
      std::abs(d.constraints[5] - a.constraints[5]) + std::abs(d.constraints[6] - a.constraints[6]),
      0.5 * 0.0048 * 2.0 * kDeg);
}

// The calm 6-DOF optimisation from the mission's own controls converges to a feasible point
// with the load limits binding. Measured: 76 iterations, 2,387 trajectories, 5,677 lb against
// 2,156 lb at the seed: the mission's stage I burnout aim is a sizing estimate, and the optimum
// lowers it (docs/validation.md); the margins are calibration-dependent, the test checks the
// gain (half of the measured one), the convergence and which constraints bind.
TEST(TrajectoryOptimisation, CalmSixDofConvergesToAFeasiblePointOnItsLoadLimits) {
  const TargetingSpec spec = LoadTargetingSpec(Titan4());
  const TrajectoryProblem problem(Titan4(), spec, nullptr, FlightModel::k6Dof, {}, &Autopilot());
  const Eigen::VectorXd seed = problem.Seed();
  const Evaluation at_seed = problem.Evaluate(seed);
  ASSERT_TRUE(at_seed.ok);
  EXPECT_GT(at_seed.constraints[0], spec.constraints[0].upper);  // max q above its limit
  SolverOptions options;
  options.max_iterations = 120;
  options.gradients.scheme = FiniteDifferenceOptions::kCentral;
  options.gradients.threads = 2;
  const SolverSummary summary = Solve(problem, seed, options);
  std::printf(
      "[ measure  ] calm 6-DOF optimisation: %s, %d iterations, %d trajectories, margin "
      "%.2f lb (seed %.2f lb, infeasible)\n",
      TerminationName(summary.termination), summary.iterations, summary.evaluations,
      summary.at_x.objective / 0.45359237, at_seed.objective / 0.45359237);
  EXPECT_EQ(summary.termination, SolverSummary::kConverged) << summary.termination_message;
  EXPECT_TRUE(summary.feasible) << summary.termination_message;
  ASSERT_TRUE(summary.at_x.ok);
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    const auto& c = spec.constraints[k];
    const double v = summary.at_x.constraints[static_cast<Eigen::Index>(k)];
    EXPECT_GE(v, c.lower - c.tolerance) << c.name;
    EXPECT_LE(v, c.upper + c.tolerance) << c.name;
  }
  EXPECT_GT(summary.at_x.objective - at_seed.objective, 0.5 * (5677.0 - 2156.0) * 0.45359237);
  // Max q and q-alpha bind at the optimum (within two tolerances of their limits).
  for (int k : {0, 1}) {
    const auto& c = spec.constraints[static_cast<std::size_t>(k)];
    EXPECT_NEAR(summary.at_x.constraints[k], c.upper, 2.0 * c.tolerance) << c.name;
  }
}

}  // namespace
}  // namespace titan::targeting
