#include "common/targeting/finite_differences.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tests/unit/targeting/test_problems.h"

namespace titan::targeting {
namespace {

using test_problems::Hs071;
using ::testing::AllOf;
using ::testing::HasSubstr;

// Largest error of the estimate against the analytic Jacobian, relative to the largest analytic
// entry of the same block.
double JacobianError(const Problem& p, const test_problems::AnalyticProblem& truth,
                     const Eigen::VectorXd& x, const FiniteDifferenceOptions& options) {
  const Evaluation at_x = p.Evaluate(x);
  const FiniteDifferenceResult fd = FiniteDifferenceJacobian(p, x, at_x, options);
  EXPECT_TRUE(fd.ok) << fd.message;
  Eigen::VectorXd df(x.size());
  Eigen::MatrixXd dc(static_cast<Eigen::Index>(p.constraints().size()), x.size());
  truth.Gradient(x, &df, &dc);
  double error = (fd.d_objective - df).cwiseAbs().maxCoeff() / df.cwiseAbs().maxCoeff();
  if (dc.size() > 0) {
    error =
        std::max(error, (fd.d_constraints - dc).cwiseAbs().maxCoeff() / dc.cwiseAbs().maxCoeff());
  }
  return error;
}

// Smooth problem whose functions have nonzero third derivatives in every variable (HS071 is
// quadratic in each single variable, which central differences would difference exactly).
class Smooth : public test_problems::AnalyticProblem {
 public:
  Smooth()
      : AnalyticProblem({{"a", 0.5, 2, 1}, {"b", -1, 1.5, 1}, {"c", 0, 3, 2}},
                        {{"log", -test_problems::kInf, 10}, {"cubic", 0, 0}}) {}
  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* c) const override {
    *f = std::exp(x(0)) * std::sin(x(1)) + x(0) * x(0) * x(0) * x(2);
    (*c)(0) = std::log(1 + x(0) * x(0) + x(1) * x(1)) * x(2);
    (*c)(1) = x(1) * x(1) * x(1) + std::cos(x(2)) * x(0);
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df, Eigen::MatrixXd* dc) const override {
    const double q = 1 + x(0) * x(0) + x(1) * x(1);
    *df << std::exp(x(0)) * std::sin(x(1)) + 3 * x(0) * x(0) * x(2),
        std::exp(x(0)) * std::cos(x(1)), x(0) * x(0) * x(0);
    dc->row(0) << 2 * x(0) * x(2) / q, 2 * x(1) * x(2) / q, std::log(q);
    dc->row(1) << std::cos(x(2)), 3 * x(1) * x(1), -std::sin(x(2)) * x(0);
  }
};

// Step sweep (relative_step h; step = h * scale). Truncation error is c h (forward) and c h^2
// (central) until rounding (~eps / h) takes over; the measured table is printed by the test and
// quoted in docs/models.md ("The optimiser"). The ratios per decade of step are checked where
// truncation dominates: 10 (first order, h 1e-2..1e-5) and 100 (second order, h 1e-2..1e-4), within
// 20 %.
TEST(FiniteDifferenceJacobian, ForwardIsFirstOrderAndCentralSecondOrder) {
  const Smooth p;
  const Eigen::VectorXd x = Eigen::Vector3d(1.2, 0.7, 1.5);
  FiniteDifferenceOptions forward;
  FiniteDifferenceOptions central;
  central.scheme = FiniteDifferenceOptions::kCentral;
  const std::vector<double> steps{1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  std::vector<double> ef;
  std::vector<double> ec;
  std::ostringstream table;
  table << "relative_step  forward_error  central_error\n";
  for (double h : steps) {
    forward.relative_step = central.relative_step = h;
    ef.push_back(JacobianError(p, p, x, forward));
    ec.push_back(JacobianError(p, p, x, central));
    table << h << "  " << ef.back() << "  " << ec.back() << "\n";
  }
  std::cout << table.str();
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_NEAR(ef[k] / ef[k + 1], 10.0, 2.0) << table.str();
  }
  for (std::size_t k = 1; k < 3; ++k) {
    EXPECT_NEAR(ec[k] / ec[k + 1], 100.0, 20.0) << table.str();
  }
  // Default step 1e-6 (index 5): forward truncation ~ h |f''| / 2 relative ~1e-6; central
  // limited by rounding, eps |f| / h ~ 1e-10.
  EXPECT_LT(ef[5], 3e-6) << table.str();
  EXPECT_LT(ec[5], 1e-8) << table.str();
}

// Test executors: the tasks in reverse order on the calling thread; each task on its own
// std::thread; only the even tasks (the odd ones are left to FiniteDifferenceJacobian).
void Reversed(int count, const std::function<void(int)>& task) {
  for (int k = count - 1; k >= 0; --k) task(k);
}
void OnThreads(int count, const std::function<void(int)>& task) {
  std::vector<std::thread> threads;
  for (int k = 0; k < count; ++k) threads.emplace_back(task, k);
  for (std::thread& t : threads) t.join();
}
void EvenOnly(int count, const std::function<void(int)>& task) {
  for (int k = 0; k < count; k += 2) task(k);
}

TEST(FiniteDifferenceJacobian, IsBitIdenticalForAnyThreadCountAndExecutor) {
  const Hs071 p;
  const Eigen::VectorXd x = Eigen::Vector4d(1.5, 4.0, 3.5, 1.8);
  const Evaluation at_x = p.Evaluate(x);
  const std::vector<std::pair<std::string, FiniteDifferenceOptions::ParallelFor>> executors{
      {"own threads", {}},
      {"reversed", Reversed},
      {"on threads", OnThreads},
      {"even only", EvenOnly}};
  for (FiniteDifferenceOptions::Scheme scheme :
       {FiniteDifferenceOptions::kForward, FiniteDifferenceOptions::kCentral}) {
    FiniteDifferenceOptions o;
    o.scheme = scheme;
    o.threads = 1;
    const FiniteDifferenceResult one = FiniteDifferenceJacobian(p, x, at_x, o);
    for (const auto& [name, executor] : executors) {
      for (int threads : {2, 3, 8}) {
        o.threads = threads;
        // The executor is given one task per worker, min(threads, 4 controls).
        int count = 0;
        o.parallel_for = nullptr;
        if (executor) {
          o.parallel_for = [&count, &executor](int c, const std::function<void(int)>& task) {
            count = c;
            executor(c, task);
          };
        }
        const FiniteDifferenceResult many = FiniteDifferenceJacobian(p, x, at_x, o);
        if (executor) {
          EXPECT_EQ(count, std::min(threads, 4)) << name;
        }
        EXPECT_TRUE(many.ok) << many.message;
        EXPECT_EQ(many.evaluations, one.evaluations) << name << " " << threads;
        for (int j = 0; j < 4; ++j) {
          EXPECT_EQ(many.d_objective(j), one.d_objective(j)) << name << " " << threads << " " << j;
          for (int i = 0; i < 2; ++i) {
            EXPECT_EQ(many.d_constraints(i, j), one.d_constraints(i, j))
                << name << " " << threads << " " << i << " " << j;
          }
        }
      }
    }
  }
}

// One worker (threads = 1) runs on the calling thread without the executor.
TEST(FiniteDifferenceJacobian, OneWorkerDoesNotUseTheExecutor) {
  const Hs071 p;
  const Eigen::VectorXd x = Eigen::Vector4d(1.5, 4.0, 3.5, 1.8);
  FiniteDifferenceOptions o;
  int calls = 0;
  o.parallel_for = [&calls](int count, const std::function<void(int)>& task) {
    ++calls;
    for (int k = 0; k < count; ++k) task(k);
  };
  EXPECT_EQ(FiniteDifferenceJacobian(p, x, p.Evaluate(x), o).evaluations, 4);
  EXPECT_EQ(calls, 0);
  o.threads = 2;
  EXPECT_EQ(FiniteDifferenceJacobian(p, x, p.Evaluate(x), o).evaluations, 4);
  EXPECT_EQ(calls, 1);
}

// Evaluate throwing is a failed evaluation; an exception thrown elsewhere in a worker (here the
// control list read while naming a failed column) reaches the caller once every worker is done.
class ThrowsOutsideEvaluate : public Hs071 {
 public:
  Evaluation Evaluate(const Eigen::VectorXd& x) const override {
    if (x(2) > 3.5) {
      failing_ = true;
      Evaluation e;
      e.ok = false;
      e.message = "no orbit";
      return e;
    }
    return Hs071::Evaluate(x);
  }
  const std::vector<ControlInfo>& controls() const override {
    if (failing_) throw std::runtime_error("control list unavailable");
    return Hs071::controls();
  }

 private:
  mutable std::atomic<bool> failing_{false};
};

TEST(FiniteDifferenceJacobian, AnExceptionOutsideEvaluateReachesTheCaller) {
  const Eigen::VectorXd x = Eigen::Vector4d(1.5, 4.0, 3.5, 1.8);
  for (const FiniteDifferenceOptions::ParallelFor& executor :
       {FiniteDifferenceOptions::ParallelFor{}, FiniteDifferenceOptions::ParallelFor{OnThreads}}) {
    const ThrowsOutsideEvaluate p;
    const Evaluation at_x = p.Evaluate(x);
    FiniteDifferenceOptions o;
    o.threads = 4;
    o.parallel_for = executor;
    EXPECT_THAT(
        [&] { FiniteDifferenceJacobian(p, x, at_x, o); },
        ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("control list unavailable")));
    EXPECT_EQ(p.calls(), 1 + 3);  // at_x and the other columns (the failing one is not counted)
  }
}

TEST(FiniteDifferenceJacobian, CountsOneOrTwoEvaluationsPerColumn) {
  Hs071 p;
  const Eigen::VectorXd x = Eigen::Vector4d(1.5, 4.0, 3.5, 1.8);
  const Evaluation at_x = p.Evaluate(x);
  FiniteDifferenceOptions o;
  const int before = p.calls();
  EXPECT_EQ(FiniteDifferenceJacobian(p, x, at_x, o).evaluations, 4);
  o.scheme = FiniteDifferenceOptions::kCentral;
  EXPECT_EQ(FiniteDifferenceJacobian(p, x, at_x, o).evaluations, 8);
  EXPECT_EQ(p.calls() - before, 12);
}

// At the bounds no point leaves the box: forward steps backward at the upper bound; central
// uses the one-sided three-point formula (still second order: error 100x smaller per decade).
TEST(FiniteDifferenceJacobian, StaysInsideTheBoundsAndKeepsItsOrder) {
  Smooth p;
  const Eigen::VectorXd x = Eigen::Vector3d(0.5, 1.5, 1.5);  // a at lower, b at upper
  for (FiniteDifferenceOptions::Scheme scheme :
       {FiniteDifferenceOptions::kForward, FiniteDifferenceOptions::kCentral}) {
    FiniteDifferenceOptions o;
    o.scheme = scheme;
    o.relative_step = 1e-3;
    const double e3 = JacobianError(p, p, x, o);
    o.relative_step = 1e-4;
    const double e4 = JacobianError(p, p, x, o);
    if (scheme == FiniteDifferenceOptions::kForward) {
      EXPECT_NEAR(e3 / e4, 10.0, 2.0);
    } else {
      EXPECT_NEAR(e3 / e4, 100.0, 20.0);
    }
  }
  for (const Eigen::VectorXd& q : p.points()) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_GE(q(j), p.controls()[static_cast<std::size_t>(j)].lower);
      EXPECT_LE(q(j), p.controls()[static_cast<std::size_t>(j)].upper);
    }
  }
}

TEST(FiniteDifferenceJacobian, FixedControlHasAZeroColumnAndNoEvaluation) {
  Hs071 p;
  p.mutable_controls()[2].lower = p.mutable_controls()[2].upper = 3.5;
  const Eigen::VectorXd x = Eigen::Vector4d(1.5, 4.0, 3.5, 1.8);
  const FiniteDifferenceResult fd =
      FiniteDifferenceJacobian(p, x, p.Evaluate(x), FiniteDifferenceOptions{});
  EXPECT_EQ(fd.evaluations, 3);
  EXPECT_EQ(fd.d_objective(2), 0.0);
  EXPECT_EQ(fd.d_constraints.col(2).norm(), 0.0);
}

// A problem whose evaluation fails for x2 > 4.5 (like a trajectory that does not reach orbit).
class FailsAbove : public Hs071 {
 public:
  Evaluation Evaluate(const Eigen::VectorXd& x) const override {
    if (x(1) > 4.5) {
      Evaluation e;
      e.ok = false;
      e.message = "vehicle crashed";
      return e;
    }
    return Hs071::Evaluate(x);
  }
};

TEST(FiniteDifferenceJacobian, FailureNamesTheControl) {
  const FailsAbove p;
  const Eigen::VectorXd x = Eigen::Vector4d(1.5, 4.5, 3.5, 1.8);
  for (int threads : {1, 3}) {
    FiniteDifferenceOptions o;
    o.threads = threads;
    const FiniteDifferenceResult fd = FiniteDifferenceJacobian(p, x, p.Evaluate(x), o);
    EXPECT_FALSE(fd.ok);
    EXPECT_THAT(fd.message, AllOf(HasSubstr("control 1 'x2'"), HasSubstr("vehicle crashed")));
    EXPECT_EQ(fd.evaluations, 4);
  }
}

TEST(FiniteDifferenceJacobian, RejectsBadOptionsAndInputs) {
  const Hs071 p;
  const Eigen::VectorXd x = Hs071::Seed();
  const Evaluation at_x = p.Evaluate(x);
  FiniteDifferenceOptions o;
  o.threads = 0;
  EXPECT_THAT([&] { FiniteDifferenceJacobian(p, x, at_x, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("FiniteDifferenceOptions.threads"), HasSubstr(">= 1"))));
  o = FiniteDifferenceOptions{};
  o.relative_step = 0.0;
  EXPECT_THAT([&] { FiniteDifferenceJacobian(p, x, at_x, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("FiniteDifferenceOptions.relative_step")));
  o = FiniteDifferenceOptions{};
  EXPECT_THAT([&] { FiniteDifferenceJacobian(p, Eigen::Vector4d(0, 5, 5, 1), at_x, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("control 0 'x1'"), HasSubstr("outside"))));
  Evaluation bad = at_x;
  bad.ok = false;
  bad.message = "no orbit";
  EXPECT_THAT([&] { FiniteDifferenceJacobian(p, x, bad, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("no orbit")));
}

}  // namespace
}  // namespace titan::targeting
