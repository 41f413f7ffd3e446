#include "common/targeting/solution_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace titan::targeting {
namespace {

using testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

TargetingSpec TwoControls() {
  TargetingSpec spec;
  spec.controls.push_back({"roll_rate", ControlQuantity::kRollRate, 0, -1.0 * kDeg, 2.0 * kDeg,
                           0.1 * kDeg, "deg/s", kDeg});
  spec.controls.push_back({"pitch_rate_1", ControlQuantity::kPitchRate, 1, -0.5 * kDeg, 0.5 * kDeg,
                           0.1 * kDeg, "deg/s", kDeg});
  const double inf = std::numeric_limits<double>::infinity();
  spec.constraints.push_back(
      {"max_q", ConstraintQuantity::kMaxDynamicPressure, -inf, 30000.0, 10.0, "kPa", 1000.0});
  spec.constraints.push_back(
      {"inclination", ConstraintQuantity::kInclination, 0.5, 0.5, 1e-4, "rad", 1.0});
  return spec;
}

std::string ErrorOf(const std::vector<NamedControlValue>& values) {
  try {
    ApplyNamedControls(TwoControls(), values, Eigen::VectorXd::Zero(2), "seeds");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ApplyNamedControls, SetsTheNamedControlsInTheirOwnUnitAndKeepsTheOthers) {
  Eigen::VectorXd x(2);
  x << 0.25, -0.125;
  const Eigen::VectorXd y = ApplyNamedControls(TwoControls(), {{"pitch_rate_1", 0.3}}, x, "seeds");
  EXPECT_EQ(y[0], 0.25);
  EXPECT_DOUBLE_EQ(y[1], 0.3 * kDeg);
  // The bounds themselves are inside.
  EXPECT_DOUBLE_EQ(ApplyNamedControls(TwoControls(), {{"roll_rate", 2.0}}, x, "seeds")[0],
                   2.0 * kDeg);
}

TEST(ApplyNamedControls, NamesTheSeedAndTheRuleOfEveryError) {
  EXPECT_THAT(ErrorOf({{"roll_rate", 0.0}, {"pitch", 1.0}}),
              HasSubstr("seeds[1] (pitch): unknown control 'pitch' (the problem's controls: "
                        "roll_rate, pitch_rate_1)"));
  EXPECT_THAT(ErrorOf({{"roll_rate", std::nan("")}}),
              HasSubstr("seeds[0] (roll_rate): value nan is not finite"));
  EXPECT_THAT(ErrorOf({{"pitch_rate_1", 0.6}}),
              HasSubstr("seeds[0] (pitch_rate_1): 0.6 deg/s is outside the bounds [-0.5, 0.5] "
                        "deg/s"));
  EXPECT_THAT(ErrorOf({{"roll_rate", 0.0}, {"roll_rate", 1.0}}),
              HasSubstr("seeds[1] (roll_rate): the control is named twice"));
  EXPECT_EQ(ErrorOf({{"roll_rate", -1.0}}), "(no error)");
}

TEST(ReadNamedControlsFile, ReadsTheControlsInOrderAndNamesTheFileInEveryError) {
  const std::string dir = ::testing::TempDir();
  const auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
  };
  const auto values =
      ReadNamedControlsFile(write("seeds.json", R"({"controls": {"b": 2.5, "a": -1}})"));
  ASSERT_EQ(values.size(), 2u);
  EXPECT_EQ(values[0].name, "b");
  EXPECT_EQ(values[0].value, 2.5);
  EXPECT_EQ(values[1].name, "a");
  const auto error = [](const std::string& path) {
    try {
      (void)ReadNamedControlsFile(path);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string text = write("text.json", R"({"controls": {"a": "fast"}})");
  EXPECT_THAT(error(text), HasSubstr(text + ": controls.a: must be a number"));
  const std::string flat = write("flat.json", R"({"a": 1})");
  EXPECT_THAT(error(flat), HasSubstr(flat + ": expected {\"controls\": {name: value}}"));
  EXPECT_THAT(error(dir + "/none.json"), HasSubstr("none.json"));
}

TEST(SolutionRows, AreInTheUnitsOfTheFileAndJudgeTheTolerance) {
  const TargetingSpec spec = TwoControls();
  Eigen::VectorXd seed(2), x(2);
  seed << 1.0 * kDeg, 0.0;
  x << 1.5 * kDeg, -0.25 * kDeg;
  const auto controls = ControlRows(spec, seed, x);
  ASSERT_EQ(controls.size(), 2u);
  EXPECT_EQ(controls[0].name, "roll_rate");
  EXPECT_DOUBLE_EQ(controls[0].value, 1.5);
  EXPECT_DOUBLE_EQ(controls[0].seed, 1.0);
  EXPECT_DOUBLE_EQ(controls[1].lower, -0.5);
  EXPECT_DOUBLE_EQ(controls[1].upper, 0.5);

  Eigen::VectorXd g(2);
  g << 30009.0, 0.5 + 2e-4;  // q within its tolerance of 10 Pa; inclination 2e-4 out of 1e-4
  auto constraints = ConstraintRows(spec, g);
  EXPECT_DOUBLE_EQ(constraints[0].value, 30.009);
  EXPECT_EQ(constraints[0].unit, "kPa");
  EXPECT_TRUE(std::isinf(constraints[0].lower));
  EXPECT_TRUE(constraints[0].satisfied);
  EXPECT_FALSE(constraints[1].satisfied);
  g << 30011.0, 0.5 - 5e-5;
  constraints = ConstraintRows(spec, g);
  EXPECT_FALSE(constraints[0].satisfied);
  EXPECT_TRUE(constraints[1].satisfied);
  g[0] = std::nan("");
  EXPECT_FALSE(ConstraintRows(spec, g)[0].satisfied);
}

}  // namespace
}  // namespace titan::targeting
