#include "server/stoppable_problem.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <string>

#include "common/targeting/finite_differences.h"

namespace titan::server {
namespace {

using ::testing::HasSubstr;

// f = sum x_j^2, one constraint c = x_0; counts its evaluations and asks `stop` to stop at the
// `stop_after`-th.
class Counting final : public targeting::Problem {
 public:
  Counting(int n, JobStop& stop, int stop_after) : stop_(stop), stop_after_(stop_after) {
    for (int j = 0; j < n; ++j) {
      std::string name = "x";  // (not "x" + to_string: g++ 12 warns falsely, -Wrestrict)
      name += std::to_string(j);
      controls_.push_back({name, -1.0, 1.0, 1.0});
    }
    constraints_.push_back({"c", 0.0, 1.0, 0.0});
  }
  const std::vector<targeting::ControlInfo>& controls() const override { return controls_; }
  const std::vector<targeting::ConstraintInfo>& constraints() const override {
    return constraints_;
  }
  targeting::Evaluation Evaluate(const Eigen::VectorXd& x) const override {
    if (++calls_ == stop_after_) stop_.Request(StopReason::kCancel);
    targeting::Evaluation e;
    e.objective = x.squaredNorm();
    e.constraints = Eigen::VectorXd::Constant(1, x[0]);
    return e;
  }
  int calls() const { return calls_; }

 private:
  JobStop& stop_;
  int stop_after_;
  mutable std::atomic<int> calls_{0};
  std::vector<targeting::ControlInfo> controls_;
  std::vector<targeting::ConstraintInfo> constraints_;
};

TEST(StoppableProblem, PassesEvaluationsThroughUntilAStopIsRequested) {
  JobStop stop;
  const Counting inner(3, stop, 1000);
  const StoppableProblem p(inner, stop);
  EXPECT_EQ(p.controls().size(), 3u);
  EXPECT_EQ(p.constraints().size(), 1u);
  const Eigen::Vector3d x(0.5, -0.25, 0.0);
  const auto e = p.Evaluate(x);
  EXPECT_TRUE(e.ok);
  EXPECT_DOUBLE_EQ(e.objective, 0.3125);
  EXPECT_TRUE(stop.Request(StopReason::kShutdown));
  EXPECT_FALSE(stop.Request(StopReason::kCancel));  // the first reason stays
  EXPECT_EQ(stop.Get(), StopReason::kShutdown);
  const auto stopped = p.Evaluate(x);
  EXPECT_FALSE(stopped.ok);
  EXPECT_THAT(stopped.message, HasSubstr("asked to stop"));
  EXPECT_EQ(inner.calls(), 1);  // the stopped evaluation did not reach the problem
}

TEST(StoppableProblem, AStopInsideAJacobianSkipsItsRemainingColumns) {
  // 20 controls, central differences: 40 evaluations without a stop. The 3rd asks to stop.
  JobStop stop;
  const Counting inner(20, stop, 3);
  const StoppableProblem p(inner, stop);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(20, 0.1);
  const auto at_x = inner.Evaluate(x);  // call 1
  targeting::FiniteDifferenceOptions options;
  options.scheme = targeting::FiniteDifferenceOptions::kCentral;
  options.threads = 1;
  const auto fd = targeting::FiniteDifferenceJacobian(p, x, at_x, options);
  EXPECT_FALSE(fd.ok);
  EXPECT_THAT(fd.message, HasSubstr("asked to stop"));
  EXPECT_EQ(inner.calls(), 3);  // two flights of column 0, then nothing
}

}  // namespace
}  // namespace titan::server
