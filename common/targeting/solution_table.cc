#include "common/targeting/solution_table.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/util/json.h"

namespace titan::targeting {

namespace {

std::string Number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

std::vector<NamedControlValue> ReadNamedControlsFile(const std::string& path) {
  const util::Json doc = util::Json::ReadFile(path);
  const util::Json* controls = doc.is_object() ? doc.Find("controls") : nullptr;
  if (controls == nullptr || !controls->is_object()) {
    throw std::invalid_argument(path + ": expected {\"controls\": {name: value}}");
  }
  std::vector<NamedControlValue> values;
  for (std::size_t k = 0; k < controls->size(); ++k) {
    const std::string& name = controls->key(k);
    const util::Json& v = controls->value(k);
    if (!v.is_number()) {
      throw std::invalid_argument(path + ": controls." + name + ": must be a number");
    }
    values.push_back({name, v.AsNumber()});
  }
  return values;
}

Eigen::VectorXd ApplyNamedControls(const TargetingSpec& spec,
                                   const std::vector<NamedControlValue>& values, Eigen::VectorXd x,
                                   const std::string& where) {
  if (x.size() != static_cast<Eigen::Index>(spec.controls.size())) {
    throw std::invalid_argument(where + ": the control vector has " + std::to_string(x.size()) +
                                " entries, the problem " + std::to_string(spec.controls.size()));
  }
  std::vector<bool> named(spec.controls.size(), false);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "] (" + values[i].name + ")";
    std::size_t index = spec.controls.size();
    for (std::size_t k = 0; k < spec.controls.size(); ++k) {
      if (spec.controls[k].name == values[i].name) index = k;
    }
    if (index == spec.controls.size()) {
      std::string known;
      for (const auto& c : spec.controls) known += (known.empty() ? "" : ", ") + c.name;
      throw std::invalid_argument(at + ": unknown control '" + values[i].name +
                                  "' (the problem's controls: " + known + ")");
    }
    if (named[index]) throw std::invalid_argument(at + ": the control is named twice");
    named[index] = true;
    const double v = values[i].value;
    const auto& d = spec.controls[index];
    if (!std::isfinite(v)) {
      throw std::invalid_argument(at + ": value " + Number(v) + " is not finite");
    }
    const double si = v * d.unit_factor;
    if (si < d.lower || si > d.upper) {
      throw std::invalid_argument(at + ": " + Number(v) + " " + d.unit +
                                  " is outside the bounds [" + Number(d.lower / d.unit_factor) +
                                  ", " + Number(d.upper / d.unit_factor) + "] " + d.unit);
    }
    x[static_cast<Eigen::Index>(index)] = si;
  }
  return x;
}

std::vector<ControlRow> ControlRows(const TargetingSpec& spec, const Eigen::VectorXd& seed,
                                    const Eigen::VectorXd& x) {
  std::vector<ControlRow> rows;
  rows.reserve(spec.controls.size());
  for (std::size_t k = 0; k < spec.controls.size(); ++k) {
    const auto& d = spec.controls[k];
    const auto i = static_cast<Eigen::Index>(k);
    rows.push_back({d.name, d.unit, x[i] / d.unit_factor, seed[i] / d.unit_factor,
                    d.lower / d.unit_factor, d.upper / d.unit_factor});
  }
  return rows;
}

std::vector<ConstraintRow> ConstraintRows(const TargetingSpec& spec, const Eigen::VectorXd& g) {
  std::vector<ConstraintRow> rows;
  rows.reserve(spec.constraints.size());
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    const auto& d = spec.constraints[k];
    const double v = g[static_cast<Eigen::Index>(k)];
    rows.push_back({d.name, d.unit, v / d.unit_factor, d.lower / d.unit_factor,
                    d.upper / d.unit_factor, d.tolerance / d.unit_factor,
                    v >= d.lower - d.tolerance && v <= d.upper + d.tolerance});
  }
  return rows;
}

}  // namespace titan::targeting
