#include "common/targeting/solver.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <stdexcept>
#include <vector>

#include "tests/unit/targeting/test_problems.h"

namespace titan::targeting {
namespace {

using test_problems::AnalyticProblem;
using test_problems::Hs071;
using test_problems::kInf;
using ::testing::AllOf;
using ::testing::HasSubstr;

// Distinct points among the problem's recorded evaluations (exact comparison).
std::size_t DistinctPoints(const AnalyticProblem& p) {
  std::set<std::vector<double>> seen;
  for (const Eigen::VectorXd& x : p.points()) seen.emplace(x.data(), x.data() + x.size());
  return seen.size();
}

// Checks the invariants every solve must satisfy: evaluations counted are the problem's calls,
// each at a distinct point (the cache); iterations strictly increasing from 0; the result's
// evaluation equals the problem's value at x.
void ExpectConsistent(const AnalyticProblem& p, const SolverSummary& s) {
  EXPECT_EQ(s.evaluations, p.calls());
  EXPECT_EQ(DistinctPoints(p), static_cast<std::size_t>(p.calls()));
  ASSERT_FALSE(s.history.empty());
  for (std::size_t k = 0; k < s.history.size(); ++k) {
    EXPECT_EQ(s.history[k].iteration, static_cast<int>(k));
    if (k > 0) {
      EXPECT_GT(s.history[k].step_norm, 0.0);
      EXPECT_GE(s.history[k].evaluations, s.history[k - 1].evaluations);
    }
    // The reported objective and violation are those of the reported point.
    Evaluation e = p.Evaluate(s.history[k].x);
    EXPECT_EQ(e.objective, s.history[k].objective);
    double violation = 0.0;
    for (std::size_t i = 0; i < p.constraints().size(); ++i) {
      const double c = e.constraints(static_cast<Eigen::Index>(i));
      violation = std::max({violation, c - p.constraints()[i].upper, p.constraints()[i].lower - c});
    }
    EXPECT_EQ(violation, s.history[k].max_violation);
  }
  EXPECT_EQ(s.iterations, s.history.back().iteration);
  const Evaluation at_x = p.Evaluate(s.x);
  EXPECT_EQ(at_x.objective, s.at_x.objective);
}

// HS071 with every gradient source. Tolerance on x: 1e-7 (the published x* has 8 decimals,
// +-5e-9; measured 1.3e-8 forward, 6.6e-9 central, 7.3e-9 analytic); on f: 1e-6 relative (the
// published f* has 9 digits).
TEST(Solve, Hs071WithForwardCentralAndAnalyticGradients) {
  struct Case {
    const char* name;
    FiniteDifferenceOptions::Scheme scheme;
    bool analytic;
  };
  for (const Case& c : {Case{"forward", FiniteDifferenceOptions::kForward, false},
                        Case{"central", FiniteDifferenceOptions::kCentral, false},
                        Case{"analytic", FiniteDifferenceOptions::kForward, true}}) {
    Hs071 p;
    p.set_gradients(c.analytic);
    SolverOptions o;
    o.ftol_rel = 1e-10;
    o.gradients.scheme = c.scheme;
    o.use_problem_gradients = c.analytic;
    const SolverSummary s = Solve(p, Hs071::Seed(), o);
    std::cout << "HS071 " << c.name << ": " << s.BriefReport() << " cond " << s.condition_before
              << " -> " << s.condition_after << "; |x - x*| "
              << (s.x - Hs071::Optimum()).cwiseAbs().maxCoeff() << "\n";
    EXPECT_EQ(s.termination, SolverSummary::kConverged) << c.name << " " << s.BriefReport();
    EXPECT_TRUE(s.feasible);
    EXPECT_NEAR((s.x - Hs071::Optimum()).cwiseAbs().maxCoeff(), 0.0, 1e-7) << c.name;
    EXPECT_NEAR(-s.at_x.objective, Hs071::kOptimum, 1e-6 * Hs071::kOptimum) << c.name;
    ExpectConsistent(p, s);
  }
}

// Derivatives on request (for derivatives that cost more than a value): every point by
// Evaluate, EvaluateWithGradients only at the iterates; the same iterates as with derivatives
// at every point.
TEST(Solve, Hs071WithAnalyticGradientsOnRequest) {
  Hs071 every;
  Hs071 asked;
  every.set_gradients(true);
  asked.set_gradients(true);
  SolverOptions o;
  o.ftol_rel = 1e-10;
  o.use_problem_gradients = true;
  const SolverSummary s_every = Solve(every, Hs071::Seed(), o);
  o.problem_gradients_on_request = true;
  const SolverSummary s_asked = Solve(asked, Hs071::Seed(), o);
  EXPECT_EQ(s_asked.termination, SolverSummary::kConverged) << s_asked.BriefReport();
  EXPECT_NEAR((s_asked.x - Hs071::Optimum()).cwiseAbs().maxCoeff(), 0.0, 1e-7);
  ASSERT_EQ(s_asked.history.size(), s_every.history.size());
  for (std::size_t k = 0; k < s_asked.history.size(); ++k) {
    for (int j = 0; j < 4; ++j) EXPECT_EQ(s_asked.history[k].x(j), s_every.history[k].x(j)) << k;
  }
  // One derivative evaluation per iterate (iteration 0 is the seed), counted with the values.
  EXPECT_EQ(asked.gradient_calls(), static_cast<int>(s_asked.history.size()));
  EXPECT_EQ(s_asked.evaluations, asked.calls());
  EXPECT_EQ(every.gradient_calls(), every.calls());
  std::cout << "HS071 derivatives on request: " << asked.gradient_calls() << " of " << asked.calls()
            << " evaluations with derivatives (at every point: " << every.gradient_calls() << ")\n";
}

// The whole solve is deterministic in the thread count: the same iterates bit for bit.
TEST(Solve, ParallelGradientsGiveTheSameSolveBitForBit) {
  Hs071 p1;
  Hs071 p3;
  SolverOptions o;
  o.gradients.threads = 1;
  const SolverSummary s1 = Solve(p1, Hs071::Seed(), o);
  o.gradients.threads = 3;
  const SolverSummary s3 = Solve(p3, Hs071::Seed(), o);
  EXPECT_EQ(s1.evaluations, s3.evaluations);
  ASSERT_EQ(s1.history.size(), s3.history.size());
  for (std::size_t k = 0; k < s1.history.size(); ++k) {
    for (int j = 0; j < 4; ++j) EXPECT_EQ(s1.history[k].x(j), s3.history[k].x(j)) << k << " " << j;
  }
  for (int j = 0; j < 4; ++j) EXPECT_EQ(s1.x(j), s3.x(j));
}

TEST(Solve, Hs071WithTheAugmentedLagrangian) {
  Hs071 p;
  SolverOptions o;
  o.algorithm = SolverOptions::kAuglagLbfgs;
  o.max_iterations = 20000;
  o.ftol_rel = 1e-10;
  o.gradients.scheme = FiniteDifferenceOptions::kCentral;
  const SolverSummary s = Solve(p, Hs071::Seed(), o);
  std::cout << "HS071 AUGLAG: " << s.BriefReport() << "\n";
  EXPECT_EQ(s.termination, SolverSummary::kConverged) << s.BriefReport();
  EXPECT_NEAR((s.x - Hs071::Optimum()).cwiseAbs().maxCoeff(), 0.0, 1e-4);
  EXPECT_NEAR(-s.at_x.objective, Hs071::kOptimum, 1e-5 * Hs071::kOptimum);
  ExpectConsistent(p, s);
}

TEST(Solve, BoundsOnlyProblems) {
  {
    test_problems::Hs005 p;
    const SolverSummary s = Solve(p, Eigen::Vector2d(0, 0), SolverOptions{});
    std::cout << "HS005: " << s.BriefReport() << "\n";
    EXPECT_EQ(s.termination, SolverSummary::kConverged) << s.BriefReport();
    const double pi = std::acos(-1.0);
    // FD gradient error ~1e-6 relative moves the stationary point by ~1e-6.
    EXPECT_NEAR(s.x(0), -pi / 3 + 0.5, 1e-5);
    EXPECT_NEAR(s.x(1), -pi / 3 - 0.5, 1e-5);
    EXPECT_NEAR(-s.at_x.objective, -std::sqrt(3.0) / 2 - pi / 3, 1e-9);
    EXPECT_EQ(s.condition_before, 1.0);  // no constraints
    ExpectConsistent(p, s);
  }
  {
    test_problems::Hs004 p;
    const SolverSummary s = Solve(p, Eigen::Vector2d(1.125, 0.125), SolverOptions{});
    std::cout << "HS004: " << s.BriefReport() << "\n";
    EXPECT_EQ(s.termination, SolverSummary::kConverged) << s.BriefReport();
    EXPECT_EQ(s.x(0), 1.0);  // both bounds active: exactly on them
    EXPECT_EQ(s.x(1), 0.0);
    EXPECT_NEAR(-s.at_x.objective, 8.0 / 3.0, 1e-12);
    ExpectConsistent(p, s);
  }
}

TEST(Solve, Hs035LinearInequality) {
  test_problems::Hs035 p;
  const SolverSummary s = Solve(p, Eigen::Vector3d(0.5, 0.5, 0.5), SolverOptions{});
  std::cout << "HS035: " << s.BriefReport() << "\n";
  EXPECT_EQ(s.termination, SolverSummary::kConverged) << s.BriefReport();
  EXPECT_NEAR((s.x - Eigen::Vector3d(4.0 / 3, 7.0 / 9, 4.0 / 9)).cwiseAbs().maxCoeff(), 0, 1e-6);
  EXPECT_NEAR(-s.at_x.objective, 1.0 / 9, 1e-9);
  ExpectConsistent(p, s);
}

TEST(Solve, TwoSidedConstraintOnEitherSide) {
  for (double a : {3.0, -3.0}) {
    test_problems::TwoSided p(a);
    const SolverSummary s = Solve(p, Eigen::Vector2d(0, 0), SolverOptions{});
    std::cout << "two-sided a=" << a << ": " << s.BriefReport() << "\n";
    EXPECT_EQ(s.termination, SolverSummary::kConverged) << s.BriefReport();
    const double side = a > 0 ? 1.0 : 0.5;
    EXPECT_NEAR(s.x(0), side, 1e-6);
    EXPECT_NEAR(s.x(1), side, 1e-6);
    EXPECT_NEAR(-s.at_x.objective, a > 0 ? 8.0 : 24.5, 1e-5);
    ExpectConsistent(p, s);
  }
}

TEST(Solve, MaximisesAMarginWithAnOrbitEqualityAndALoadLimit) {
  test_problems::Margin p;
  const SolverSummary s = Solve(p, Eigen::Vector3d(1, 1, 1), SolverOptions{});
  std::cout << "margin: " << s.BriefReport() << "\n";
  EXPECT_EQ(s.termination, SolverSummary::kConverged) << s.BriefReport();
  EXPECT_NEAR((s.x - Eigen::Vector3d(1.8, 2.4, 4.0)).cwiseAbs().maxCoeff(), 0.0, 1e-6);
  EXPECT_NEAR(s.at_x.objective, test_problems::Margin::kOptimum, 1e-5);
  EXPECT_GT(s.at_x.objective, s.history.front().objective);  // maximised, not minimised
  const std::string full = s.FullReport();
  std::cout << full;
  EXPECT_EQ(std::count(full.begin(), full.end(), '\n'),
            static_cast<std::ptrdiff_t>(s.history.size()) + 3);
  ExpectConsistent(p, s);
}

// HS071 in other units: x1, x2 in units of 1e-3 and x3, x4 in units of 1e4 (k), the product
// constraint in units of 1e6 (g). With the problem's scales and the row scaling the solver sees
// the same problem as HS071 and converges as there (condition number 2.7e6 -> 1.5); with scales
// 1 and no row scaling SLSQP's first subproblem fails (ROUNDOFF_LIMITED, no step taken, at the
// infeasible seed).
TEST(Solve, BadlyScaledHs071ConvergesOnlyWithScaling) {
  const Hs071 inner;
  const Eigen::Vector4d k(1e-3, 1e-3, 1e4, 1e4);
  const Eigen::Vector2d g(1e6, 1.0);
  test_problems::Rescaled scaled(inner, k, g, true, 1e-6);
  SolverOptions o;
  o.ftol_rel = 1e-10;
  const SolverSummary s = Solve(scaled, scaled.Outer(Hs071::Seed()), o);
  std::cout << "HS071 rescaled, scaled: " << s.BriefReport() << " cond " << s.condition_before
            << " -> " << s.condition_after << "\n";
  EXPECT_EQ(s.termination, SolverSummary::kConverged) << s.BriefReport();
  EXPECT_NEAR((s.x.cwiseQuotient(k) - Hs071::Optimum()).cwiseAbs().maxCoeff(), 0.0, 1e-6);
  EXPECT_GT(s.condition_before, 1e6);
  EXPECT_LT(s.condition_after, 2.0);
  ExpectConsistent(scaled, s);

  test_problems::Rescaled raw(inner, k, g, false, 1e-6);
  SolverOptions off = o;
  off.scale_constraints = false;
  off.scale_objective = false;
  const SolverSummary r = Solve(raw, raw.Outer(Hs071::Seed()), off);
  std::cout << "HS071 rescaled, unscaled: " << r.BriefReport() << " cond " << r.condition_before
            << " -> " << r.condition_after << "\n";
  EXPECT_EQ(r.condition_after, r.condition_before);
  const bool reached = r.termination == SolverSummary::kConverged &&
                       (r.x.cwiseQuotient(k) - Hs071::Optimum()).cwiseAbs().maxCoeff() < 1e-4;
  EXPECT_FALSE(reached) << r.BriefReport();
}

TEST(Solve, StopRequestedStopsWithinOneCallback) {
  Hs071 p;
  int polls = 0;
  int reports = 0;
  bool stop = false;
  SolverOptions o;
  o.stop_requested = [&] {
    ++polls;
    return stop;
  };
  int polls_when_set = -1;
  o.progress = [&](const IterationReport& r) {
    ++reports;
    if (r.iteration == 3) {
      stop = true;
      polls_when_set = polls;
    }
  };
  const SolverSummary s = Solve(p, Hs071::Seed(), o);
  EXPECT_EQ(s.termination, SolverSummary::kStopped) << s.BriefReport();
  EXPECT_THAT(s.termination_message, HasSubstr("stop requested"));
  EXPECT_EQ(polls, polls_when_set + 1);  // the next poll stopped it
  EXPECT_EQ(s.iterations, 3);
  EXPECT_EQ(reports, 4);
  ExpectConsistent(p, s);
}

TEST(Solve, MaxIterationsIsHonoured) {
  for (int limit : {0, 1, 4}) {
    Hs071 p;
    SolverOptions o;
    o.max_iterations = limit;
    const SolverSummary s = Solve(p, Hs071::Seed(), o);
    EXPECT_EQ(s.termination, SolverSummary::kMaxIterations) << s.BriefReport();
    EXPECT_EQ(s.iterations, limit);
    EXPECT_EQ(static_cast<int>(s.history.size()), limit + 1);
    ExpectConsistent(p, s);
  }
}

// A fake clock advancing 1 s per reading: the own time check stops at the first poll past 5 s.
TEST(Solve, MaxTimeWithTheCallersClock) {
  Hs071 p;
  double now = 100.0;
  SolverOptions o;
  o.clock_s = [&now] { return now += 1.0; };
  o.max_time_s = 5.0;
  const SolverSummary s = Solve(p, Hs071::Seed(), o);
  EXPECT_EQ(s.termination, SolverSummary::kMaxTime) << s.BriefReport();
  EXPECT_THAT(s.termination_message, HasSubstr("time limit 5 s"));
  EXPECT_GT(s.wall_s, 5.0);
  for (const IterationReport& r : s.history) EXPECT_LT(r.elapsed_s, 5.0 + 1.0);
}

class FailsAbove : public Hs071 {
 public:
  Evaluation Evaluate(const Eigen::VectorXd& x) const override {
    if (x(2) < 4.2) {
      Evaluation e;
      e.ok = false;
      e.message = "stage II burnout before orbit";
      return e;
    }
    return Hs071::Evaluate(x);
  }
};

TEST(Solve, AFailingRegionIsRejectedStepsAndAFailingSeedAFailure) {
  // The optimum (x3 = 3.82) lies where the evaluation fails: the trial points there are
  // rejected steps, the result is a point that was evaluated, and the solve does not converge.
  FailsAbove p;
  const SolverSummary s = Solve(p, Hs071::Seed(), SolverOptions{});
  EXPECT_NE(s.termination, SolverSummary::kConverged) << s.BriefReport();
  EXPECT_GE(s.failed_trial_points, 1);
  EXPECT_EQ(s.x.size(), 4);
  EXPECT_TRUE(s.at_x.ok);  // the best point evaluated
  EXPECT_GE(s.x(2), 4.2);
  // At the seed itself:
  const SolverSummary at_seed = Solve(p, Eigen::Vector4d(1, 5, 4, 1), SolverOptions{});
  EXPECT_EQ(at_seed.termination, SolverSummary::kFailure);
  EXPECT_THAT(at_seed.termination_message,
              AllOf(HasSubstr("at the seed"), HasSubstr("stage II burnout before orbit")));
}

// Maximise -(x - 3)^2 on [0, 10] from x = 0, where the flight fails above x = 4: with an
// objective scale of 20 the first SQP step (the quasi-Newton matrix starts as the identity, the
// scaled gradient has norm 20) lands in the failing region.
class ParabolaFailingAbove : public AnalyticProblem {
 public:
  explicit ParabolaFailingAbove(double fail_above)
      : AnalyticProblem({{"x", 0.0, 10.0, 1.0}}, {}), fail_above_(fail_above) {}
  Evaluation Evaluate(const Eigen::VectorXd& x) const override {
    if (x(0) > fail_above_) {
      Evaluation e;
      e.ok = false;
      e.message = "stage I guidance has no solution";
      return e;
    }
    return AnalyticProblem::Evaluate(x);
  }
  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* /*c*/) const override {
    *f = -(x(0) - 3.0) * (x(0) - 3.0);
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df,
                Eigen::MatrixXd* /*dc*/) const override {
    (*df)(0) = -2.0 * (x(0) - 3.0);
  }

 private:
  double fail_above_;
};

TEST(Solve, AFailedTrialPointIsARejectedStep) {
  ParabolaFailingAbove p(4.0);
  SolverOptions o;
  o.objective_scale = 20.0;  // the first step from 0 to the bound 10, into the failing region
  const SolverSummary s = Solve(p, Eigen::VectorXd::Zero(1), o);
  EXPECT_EQ(s.termination, SolverSummary::kConverged) << s.BriefReport();
  EXPECT_NEAR(s.x(0), 3.0, 1e-4);
  EXPECT_GE(s.failed_trial_points, 1);
  EXPECT_THAT(s.BriefReport(), HasSubstr("failed trial points, rejected as steps"));
  // Every point the solver kept in its history was evaluated.
  for (const IterationReport& r : s.history) EXPECT_LE(r.x(0), 4.0);
  // The same problem without the failing region takes the step the line search cut back.
  ParabolaFailingAbove whole(11.0);
  const SolverSummary w = Solve(whole, Eigen::VectorXd::Zero(1), o);
  EXPECT_EQ(w.termination, SolverSummary::kConverged);
  EXPECT_EQ(w.failed_trial_points, 0);
  EXPECT_NEAR(w.x(0), 3.0, 1e-4);
}

TEST(Solve, FailedTrialPointsInARowEndTheSolve) {
  // Everything past the seed fails: nine trial points, then the solve ends with the reason
  // (analytic derivatives: no difference point probes the failing side at the seed).
  ParabolaFailingAbove p(0.0);
  p.set_gradients(true);
  SolverOptions slsqp;
  slsqp.use_problem_gradients = true;
  const SolverSummary s = Solve(p, Eigen::VectorXd::Zero(1), slsqp);
  EXPECT_EQ(s.termination, SolverSummary::kFailure) << s.BriefReport();
  EXPECT_THAT(s.termination_message, AllOf(HasSubstr("stage I guidance has no solution"),
                                           HasSubstr("8 failed trial points in a row")));
  EXPECT_EQ(s.failed_trial_points, 8);
  EXPECT_EQ(s.x(0), 0.0);  // the seed, the only point evaluated
  EXPECT_TRUE(s.at_x.ok);
  // The augmented Lagrangian has no such line search: its first failed point ends it.
  SolverOptions auglag = slsqp;
  auglag.algorithm = SolverOptions::kAuglagLbfgs;
  const SolverSummary a = Solve(p, Eigen::VectorXd::Zero(1), auglag);
  EXPECT_EQ(a.termination, SolverSummary::kFailure) << a.BriefReport();
  EXPECT_EQ(a.failed_trial_points, 0);
}

TEST(Solve, TheObjectiveScaleSetsTheFirstStep) {
  // The first trial point is seed + objective_scale (the gradient's direction, the identity
  // as the quasi-Newton matrix) within the bounds: 1 with the default, 10 (the bound) with 20.
  for (const double scale : {1.0, 20.0}) {
    ParabolaFailingAbove p(11.0);
    p.set_gradients(true);
    SolverOptions o;
    o.use_problem_gradients = true;
    o.objective_scale = scale;
    const SolverSummary s = Solve(p, Eigen::VectorXd::Zero(1), o);
    EXPECT_EQ(s.termination, SolverSummary::kConverged) << s.BriefReport();
    ASSERT_GE(p.points().size(), 2u);
    EXPECT_NEAR(p.points()[1](0), std::min(scale, 10.0), 1e-9) << scale;
    EXPECT_NEAR(s.objective_weight, scale / 6.0, 1e-12);  // |d objective / dx| = 6 at the seed
  }
}

// Incompatible bounds 3 <= x1 + x2 and x1 + x2 <= 1 (written as two constraints).
class Incompatible : public AnalyticProblem {
 public:
  Incompatible()
      : AnalyticProblem({{"x1", -5, 5, 1}, {"x2", -5, 5, 1}},
                        {{"at_least_3", 3, kInf}, {"at_most_1", -kInf, 1}}) {}
  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* c) const override {
    *f = -x.squaredNorm();
    (*c)(0) = (*c)(1) = x(0) + x(1);
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df, Eigen::MatrixXd* dc) const override {
    *df = -2 * x;
    dc->row(0) << 1, 1;
    dc->row(1) << 1, 1;
  }
};

TEST(Solve, IncompatibleConstraintsAreInfeasible) {
  Incompatible p;
  const SolverSummary s = Solve(p, Eigen::Vector2d(0, 0), SolverOptions{});
  std::cout << "incompatible: " << s.BriefReport() << "\n";
  EXPECT_EQ(s.termination, SolverSummary::kInfeasible) << s.BriefReport();
  EXPECT_FALSE(s.feasible);
  EXPECT_THAT(s.termination_message, HasSubstr("infeasible"));
  EXPECT_TRUE(std::isinf(s.condition_before));  // two identical rows
}

TEST(Solve, RejectsBadOptions) {
  const Hs071 p;
  auto expect = [&p](const SolverOptions& o, const std::string& field) {
    EXPECT_THAT([&] { Solve(p, Hs071::Seed(), o); },
                ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr(field)));
  };
  SolverOptions o;
  o.max_iterations = -1;
  expect(o, "SolverOptions.max_iterations");
  o = SolverOptions{};
  o.max_time_s = -1;
  expect(o, "SolverOptions.max_time_s");
  o = SolverOptions{};
  o.ftol_rel = std::nan("");
  expect(o, "SolverOptions.ftol_rel");
  o = SolverOptions{};
  o.xtol_rel = -1;
  expect(o, "SolverOptions.xtol_rel");
  o = SolverOptions{};
  o.constraint_tolerance = 0;
  expect(o, "SolverOptions.constraint_tolerance");
  o = SolverOptions{};
  o.objective_scale = 0;
  expect(o, "SolverOptions.objective_scale");
  o.objective_scale = std::nan("");
  expect(o, "SolverOptions.objective_scale");
  o.objective_scale = HUGE_VAL;
  expect(o, "SolverOptions.objective_scale");
  o = SolverOptions{};
  o.gradients.threads = 0;
  expect(o, "SolverOptions.gradients: FiniteDifferenceOptions.threads");
  o = SolverOptions{};
  o.use_problem_gradients = true;
  expect(o, "use_problem_gradients");
  o = SolverOptions{};
  EXPECT_THAT([&] { Solve(p, Eigen::Vector4d(1, 6, 5, 1), o); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("seed of control 1")));
}

}  // namespace
}  // namespace titan::targeting
