#include "common/targeting/problem.h"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace titan::targeting {
namespace {

std::string Control(std::size_t j, const ControlInfo& c) {
  std::ostringstream s;
  s << "control " << j << " '" << c.name << "'";
  return s.str();
}

std::string Constraint(std::size_t i, const ConstraintInfo& c) {
  std::ostringstream s;
  s << "constraint " << i << " '" << c.name << "'";
  return s.str();
}

[[noreturn]] void Fail(const std::string& what, const std::string& rule, double value) {
  std::ostringstream s;
  s.precision(17);
  s << what << ": " << rule << " (value " << value << ")";
  throw std::invalid_argument(s.str());
}

}  // namespace

void ValidateProblem(const Problem& problem, const Eigen::VectorXd& seed) {
  const std::vector<ControlInfo>& controls = problem.controls();
  const std::vector<ConstraintInfo>& constraints = problem.constraints();
  if (controls.empty()) throw std::invalid_argument("problem: has no controls (needs at least 1)");
  std::set<std::string> names;
  for (std::size_t j = 0; j < controls.size(); ++j) {
    const ControlInfo& c = controls[j];
    if (c.name.empty()) {
      throw std::invalid_argument("control " + std::to_string(j) + ": name is empty");
    }
    if (!names.insert(c.name).second) {
      throw std::invalid_argument(Control(j, c) + ": name is not unique among the controls");
    }
    if (!std::isfinite(c.lower)) Fail(Control(j, c), "lower bound is not finite", c.lower);
    if (!std::isfinite(c.upper)) Fail(Control(j, c), "upper bound is not finite", c.upper);
    if (!(c.lower <= c.upper)) {
      Fail(Control(j, c), "lower bound exceeds upper bound " + std::to_string(c.upper), c.lower);
    }
    if (!std::isfinite(c.scale) || !(c.scale > 0.0)) {
      Fail(Control(j, c), "scale must be finite and > 0", c.scale);
    }
  }
  names.clear();
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const ConstraintInfo& c = constraints[i];
    if (c.name.empty()) {
      throw std::invalid_argument("constraint " + std::to_string(i) + ": name is empty");
    }
    if (!names.insert(c.name).second) {
      throw std::invalid_argument(Constraint(i, c) + ": name is not unique among the constraints");
    }
    if (std::isnan(c.lower)) Fail(Constraint(i, c), "lower bound is NaN", c.lower);
    if (std::isnan(c.upper)) Fail(Constraint(i, c), "upper bound is NaN", c.upper);
    if (c.lower == HUGE_VAL) Fail(Constraint(i, c), "lower bound is +inf", c.lower);
    if (c.upper == -HUGE_VAL) Fail(Constraint(i, c), "upper bound is -inf", c.upper);
    if (!std::isfinite(c.lower) && !std::isfinite(c.upper)) {
      throw std::invalid_argument(Constraint(i, c) +
                                  ": both bounds are infinite (needs at least one finite bound)");
    }
    if (!(c.lower <= c.upper)) {
      Fail(Constraint(i, c), "lower bound exceeds upper bound " + std::to_string(c.upper), c.lower);
    }
    if (!std::isfinite(c.tolerance) || c.tolerance < 0.0) {
      Fail(Constraint(i, c), "tolerance must be finite and >= 0", c.tolerance);
    }
  }
  if (seed.size() != static_cast<Eigen::Index>(controls.size())) {
    throw std::invalid_argument("seed: has " + std::to_string(seed.size()) +
                                " values but the problem has " + std::to_string(controls.size()) +
                                " controls");
  }
  for (std::size_t j = 0; j < controls.size(); ++j) {
    const ControlInfo& c = controls[j];
    const double v = seed(static_cast<Eigen::Index>(j));
    if (!std::isfinite(v)) Fail("seed of " + Control(j, c), "is not finite", v);
    if (v < c.lower || v > c.upper) {
      Fail("seed of " + Control(j, c),
           "is outside the bounds [" + std::to_string(c.lower) + ", " + std::to_string(c.upper) +
               "]",
           v);
    }
  }
}

bool CheckEvaluation(const Evaluation& value, int constraints, std::string* why) {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (!value.ok) return fail("evaluation failed: " + value.message);
  if (!std::isfinite(value.objective)) return fail("objective is not finite");
  if (value.constraints.size() != constraints) {
    return fail("returned " + std::to_string(value.constraints.size()) + " constraints, expected " +
                std::to_string(constraints));
  }
  for (int i = 0; i < constraints; ++i) {
    if (!std::isfinite(value.constraints(i))) {
      return fail("constraint " + std::to_string(i) + " is not finite");
    }
  }
  return true;
}

}  // namespace titan::targeting
