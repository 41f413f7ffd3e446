#include "common/targeting/problem.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "tests/unit/targeting/test_problems.h"

namespace titan::targeting {
namespace {

using test_problems::kInf;
using test_problems::TwoSided;
using ::testing::AllOf;
using ::testing::HasSubstr;

// Applies edit to a valid two-control, one-constraint problem and expects ValidateProblem to
// throw with every piece of expected in the message.
void ExpectRejected(const std::function<void(TwoSided*, Eigen::VectorXd*)>& edit,
                    const std::vector<std::string>& expected) {
  TwoSided p(3.0);
  Eigen::VectorXd seed = Eigen::Vector2d(0.0, 0.0);
  ASSERT_NO_THROW(ValidateProblem(p, seed));
  edit(&p, &seed);
  try {
    ValidateProblem(p, seed);
    ADD_FAILURE() << "not rejected; expected " << expected.front();
  } catch (const std::invalid_argument& e) {
    for (const std::string& s : expected) EXPECT_THAT(e.what(), HasSubstr(s));
  }
}

TEST(ValidateProblem, AcceptsTheTestProblems) {
  EXPECT_NO_THROW(ValidateProblem(test_problems::Hs071(), test_problems::Hs071::Seed()));
  EXPECT_NO_THROW(ValidateProblem(test_problems::Margin(), Eigen::Vector3d(1, 1, 1)));
}

TEST(ValidateProblem, RejectsEveryControlRule) {
  ExpectRejected([](TwoSided* p, Eigen::VectorXd*) { p->mutable_controls().clear(); },
                 {"no controls"});
  ExpectRejected([](TwoSided* p, Eigen::VectorXd*) { p->mutable_controls()[1].name = ""; },
                 {"control 1", "name is empty"});
  ExpectRejected([](TwoSided* p, Eigen::VectorXd*) { p->mutable_controls()[1].name = "x1"; },
                 {"control 1 'x1'", "not unique"});
  ExpectRejected([](TwoSided* p, Eigen::VectorXd*) { p->mutable_controls()[0].lower = -kInf; },
                 {"control 0 'x1'", "lower bound is not finite", "-inf"});
  ExpectRejected(
      [](TwoSided* p, Eigen::VectorXd*) {
        p->mutable_controls()[1].upper = std::numeric_limits<double>::quiet_NaN();
      },
      {"control 1 'x2'", "upper bound is not finite"});
  ExpectRejected([](TwoSided* p, Eigen::VectorXd*) { p->mutable_controls()[1].lower = 6.0; },
                 {"control 1 'x2'", "lower bound exceeds upper bound", "6"});
  ExpectRejected([](TwoSided* p, Eigen::VectorXd*) { p->mutable_controls()[0].scale = 0.0; },
                 {"control 0 'x1'", "scale must be finite and > 0", "value 0"});
  ExpectRejected([](TwoSided* p, Eigen::VectorXd*) { p->mutable_controls()[0].scale = kInf; },
                 {"control 0 'x1'", "scale must be finite and > 0", "inf"});
}

TEST(ValidateProblem, RejectsEveryConstraintRule) {
  auto add = [](TwoSided* p, ConstraintInfo c) { p->mutable_constraints().push_back(c); };
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"", 0, 1});
      },
      {"constraint 1", "name is empty"});
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"sum", 0, 1});
      },
      {"constraint 1 'sum'", "not unique"});
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"q", std::numeric_limits<double>::quiet_NaN(), 1});
      },
      {"constraint 1 'q'", "lower bound is NaN"});
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"q", 0, std::numeric_limits<double>::quiet_NaN()});
      },
      {"constraint 1 'q'", "upper bound is NaN"});
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"q", kInf, kInf});
      },
      {"constraint 1 'q'", "lower bound is +inf"});
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"q", -kInf, -kInf});
      },
      {"constraint 1 'q'", "upper bound is -inf"});
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"q", -kInf, kInf});
      },
      {"constraint 1 'q'", "both bounds are infinite"});
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"q", 2, 1});
      },
      {"constraint 1 'q'", "lower bound exceeds upper bound", "value 2"});
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"q", 0, 1, -1e-3});
      },
      {"constraint 1 'q'", "tolerance must be finite and >= 0", "-0.001"});
  ExpectRejected(
      [&](TwoSided* p, Eigen::VectorXd*) {
        add(p, {"q", 0, 1, kInf});
      },
      {"constraint 1 'q'", "tolerance must be finite and >= 0", "inf"});
}

TEST(ValidateProblem, RejectsEverySeedRule) {
  ExpectRejected([](TwoSided*, Eigen::VectorXd* s) { *s = Eigen::Vector3d(0, 0, 0); },
                 {"seed", "has 3 values", "2 controls"});
  ExpectRejected(
      [](TwoSided*, Eigen::VectorXd* s) { (*s)(1) = std::numeric_limits<double>::quiet_NaN(); },
      {"seed of control 1 'x2'", "is not finite"});
  ExpectRejected([](TwoSided*, Eigen::VectorXd* s) { (*s)(0) = 5.5; },
                 {"seed of control 0 'x1'", "outside the bounds", "5.5"});
}

TEST(CheckEvaluation, NamesTheDefect) {
  Evaluation e;
  e.objective = 1.0;
  e.constraints = Eigen::Vector2d(1, 2);
  std::string why;
  EXPECT_TRUE(CheckEvaluation(e, 2, &why));
  EXPECT_FALSE(CheckEvaluation(e, 3, &why));
  EXPECT_THAT(why, AllOf(HasSubstr("returned 2 constraints"), HasSubstr("expected 3")));
  e.constraints(1) = std::nan("");
  EXPECT_FALSE(CheckEvaluation(e, 2, &why));
  EXPECT_THAT(why, HasSubstr("constraint 1 is not finite"));
  e.objective = kInf;
  EXPECT_FALSE(CheckEvaluation(e, 2, &why));
  EXPECT_THAT(why, HasSubstr("objective is not finite"));
  e.ok = false;
  e.message = "impact before orbit";
  EXPECT_FALSE(CheckEvaluation(e, 2, &why));
  EXPECT_THAT(why, HasSubstr("impact before orbit"));
}

}  // namespace
}  // namespace titan::targeting
