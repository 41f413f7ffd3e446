#pragma once
// Controls and constraints of a targeting problem as their users read them: in the unit each
// was written in (the mission file's), by name. Control seeds given by name (a seeds file, a
// service request) are checked and applied here, so every front end rejects the same things
// with the same messages; the rows of a solution (control values with their seed and bounds,
// constraint values with their bounds and whether each is met) are built here for every
// report (terminal, JSON, the service's result).

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "common/targeting/targeting_spec.h"

namespace titan::targeting {

//! A control value by name, in the control's own unit.
struct NamedControlValue {
  std::string name;
  double value = 0.0;  //!< [the control's unit]
};

//! The control values of a seeds file {"controls": {name: value, ...}} (each value in its
//! control's own unit), in the file's order. Throws std::invalid_argument naming the file: it
//! cannot be read or parsed, has no "controls" object, or a value is not a number.
std::vector<NamedControlValue> ReadNamedControlsFile(const std::string& path);

//! x (SI, spec order) with each named control set to its value. Throws std::invalid_argument
//! naming `where`[i] (the seed's position), the control and the rule: an unknown control (with
//! the names the problem has), a value that is not finite, a value outside the control's
//! bounds (with the bounds in its unit), a control named twice.
Eigen::VectorXd ApplyNamedControls(const TargetingSpec& spec,
                                   const std::vector<NamedControlValue>& values, Eigen::VectorXd x,
                                   const std::string& where);

//! One control of a solution, in its own unit.
struct ControlRow {
  std::string name;
  std::string unit;
  double value = 0.0;
  double seed = 0.0;
  double lower = 0.0;
  double upper = 0.0;
};

//! One constraint of a solution, in its own unit; bounds may be infinite (one-sided).
struct ConstraintRow {
  std::string name;
  std::string unit;
  double value = 0.0;
  double lower = 0.0;
  double upper = 0.0;
  double tolerance = 0.0;
  bool satisfied = false;  //!< lower - tolerance <= value <= upper + tolerance
};

//! The controls x with their seeds (both SI, spec order).
std::vector<ControlRow> ControlRows(const TargetingSpec& spec, const Eigen::VectorXd& seed,
                                    const Eigen::VectorXd& x);

//! The constraint values g (SI, spec order).
std::vector<ConstraintRow> ConstraintRows(const TargetingSpec& spec, const Eigen::VectorXd& g);

}  // namespace titan::targeting
