#include "common/targeting/targeting_spec.h"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "common/environment/wgs84.h"
#include "common/util/json.h"
#include "common/util/json_reader.h"
#include "common/util/messages.h"

namespace titan::targeting {

namespace {

using util::JsonReader;
using util::UnitKind;

constexpr int kMaxControls = 50;
constexpr int kMaxConstraints = 22;

struct ControlKind {
  const char* name;
  ControlQuantity quantity;
  bool per_segment;
  UnitKind unit;
};

constexpr ControlKind kControlKinds[] = {
    {"roll_rate", ControlQuantity::kRollRate, false, UnitKind::kAngularRate},
    {"pitch_rate", ControlQuantity::kPitchRate, true, UnitKind::kAngularRate},
    {"pitch_acceleration", ControlQuantity::kPitchAcceleration, true,
     UnitKind::kAngularAcceleration},
    {"yaw_rate", ControlQuantity::kYawRate, true, UnitKind::kAngularRate},
    {"yaw_acceleration", ControlQuantity::kYawAcceleration, true, UnitKind::kAngularAcceleration},
    {"stage1_aim_radius", ControlQuantity::kStage1AimRadius, false, UnitKind::kLength},
    {"stage1_aim_radius_rate", ControlQuantity::kStage1AimRadiusRate, false, UnitKind::kSpeed},
    {"stage2_cutoff_true_anomaly", ControlQuantity::kStage2CutoffTrueAnomaly, false,
     UnitKind::kAngle},
};

struct ConstraintKind {
  const char* name;
  ConstraintQuantity quantity;
  bool dimensionless;
  UnitKind unit;
  bool park_orbit;  // "equals": "park_orbit" allowed
};

constexpr ConstraintKind kConstraintKinds[] = {
    {"max_dynamic_pressure", ConstraintQuantity::kMaxDynamicPressure, false, UnitKind::kPressure,
     false},
    {"q_alpha", ConstraintQuantity::kQAlpha, false, UnitKind::kPressureAngle, false},
    {"q_beta", ConstraintQuantity::kQBeta, false, UnitKind::kPressureAngle, false},
    {"alpha_at_srm_separation", ConstraintQuantity::kAlphaAtSeparation, false, UnitKind::kAngle,
     false},
    {"semi_major_axis", ConstraintQuantity::kSemiMajorAxis, false, UnitKind::kLength, true},
    {"e_cos_arg_perigee", ConstraintQuantity::kECosArgPerigee, true, UnitKind::kLength, true},
    {"e_sin_arg_perigee", ConstraintQuantity::kESinArgPerigee, true, UnitKind::kLength, true},
    {"inclination", ConstraintQuantity::kInclination, false, UnitKind::kAngle, true},
    {"node", ConstraintQuantity::kNode, false, UnitKind::kAngle, true},
};

std::string KnownNames(bool controls) {
  std::string out;
  if (controls) {
    for (const auto& k : kControlKinds) out += std::string(out.empty() ? "" : ", ") + k.name;
  } else {
    for (const auto& k : kConstraintKinds) out += std::string(out.empty() ? "" : ", ") + k.name;
  }
  return out;
}

// The park orbit's value of a POI quantity.
double ParkOrbitValue(const mission::Mission& mission, ConstraintQuantity q) {
  const auto& park = mission.park_orbit();
  const double a_e = environment::wgs84::kSemiMajorAxis;
  const double rp = a_e + park.perigee_altitude;
  const double ra = a_e + park.apogee_altitude;
  const double e = (ra - rp) / (ra + rp);
  switch (q) {
    case ConstraintQuantity::kSemiMajorAxis:
      return 0.5 * (rp + ra);
    case ConstraintQuantity::kECosArgPerigee:
      return e * std::cos(park.argument_of_perigee);
    case ConstraintQuantity::kESinArgPerigee:
      return e * std::sin(park.argument_of_perigee);
    case ConstraintQuantity::kInclination:
      return park.inclination;
    case ConstraintQuantity::kNode:
      return park.longitude_of_ascending_node;
    default:
      return 0.0;
  }
}

double InUnit(const JsonReader& r, std::string_view key, const std::string& unit, UnitKind kind,
              bool dimensionless) {
  const double v = r.Number(key);
  if (!std::isfinite(v)) r.Fail(key, "must be finite");
  if (dimensionless) return v;
  try {
    return util::ToSi(v, unit, kind);
  } catch (const std::invalid_argument& e) {
    r.Fail("unit", e.what());
  }
}

}  // namespace

const char* ControlQuantityName(ControlQuantity quantity) {
  for (const auto& k : kControlKinds) {
    if (k.quantity == quantity) return k.name;
  }
  return "unknown";
}

const char* ConstraintQuantityName(ConstraintQuantity quantity) {
  for (const auto& k : kConstraintKinds) {
    if (k.quantity == quantity) return k.name;
  }
  return "unknown";
}

const char* TargetingFormName(TargetingForm form) {
  return form == TargetingForm::kLoads ? "loads" : "classical";
}

TargetingSpec LoadTargetingSpec(const mission::Mission& mission, TargetingForm form) {
  const std::string path = mission.directory().empty() ? std::string("mission.json")
                                                       : mission.directory() + "/mission.json";
  const util::Json document = util::Json::ReadFile(path);
  const JsonReader root(document, path);
  if (!root.Has("targeting")) {
    root.Fail("targeting",
              "missing: the mission defines no targeting problem (controls and "
              "constraints)");
  }
  const JsonReader t = root.Object("targeting");
  t.RejectUnknownFields({"controls", "constraints", "ks_rho"});
  TargetingSpec spec;
  spec.form = form;
  spec.ks_rho = t.Has("ks_rho") ? t.PositiveNumber("ks_rho") : spec.ks_rho;
  std::set<std::string> names;
  const auto controls = t.Array("controls");
  if (controls.empty() || static_cast<int>(controls.size()) > kMaxControls) {
    t.Fail("controls", "must list 1 to " + std::to_string(kMaxControls) + " controls, got " +
                           std::to_string(controls.size()));
  }
  const int segments = static_cast<int>(mission.stage0_steering().segments.size());
  for (const auto& c : controls) {
    c.RejectUnknownFields({"name", "quantity", "segment", "unit", "scale", "lower", "upper"});
    ControlDefinition d;
    d.name = c.String("name");
    if (d.name.empty()) c.Fail("name", "must not be empty");
    if (!names.insert(d.name).second) c.Fail("name", "duplicate name '" + d.name + "'");
    const std::string quantity = c.String("quantity");
    const ControlKind* kind = nullptr;
    for (const auto& k : kControlKinds) {
      if (quantity == k.name) kind = &k;
    }
    if (kind == nullptr) {
      c.Fail("quantity",
             "unknown control quantity '" + quantity + "' (known: " + KnownNames(true) + ")");
    }
    d.quantity = kind->quantity;
    if (kind->per_segment) {
      d.segment = c.Integer("segment");
      if (d.segment < 1 || d.segment > segments) {
        c.Fail("segment", "the mission has stage 0 segments 1 to " + std::to_string(segments) +
                              ", got " + std::to_string(d.segment));
      }
    } else if (c.Has("segment")) {
      c.Fail("segment", std::string("'") + kind->name + "' is not a per-segment quantity");
    }
    d.unit = c.String("unit");
    try {
      d.unit_factor = util::ToSi(1.0, d.unit, kind->unit);
    } catch (const std::invalid_argument& e) {
      c.Fail("unit", e.what());
    }
    d.scale = InUnit(c, "scale", d.unit, kind->unit, false);
    d.lower = InUnit(c, "lower", d.unit, kind->unit, false);
    d.upper = InUnit(c, "upper", d.unit, kind->unit, false);
    if (!(d.scale > 0.0)) c.Fail("scale", "must be > 0, got " + util::Str(c.Number("scale")));
    if (!(d.lower <= d.upper)) {
      c.Fail("upper", "bounds reversed: lower " + util::Str(c.Number("lower")) + " > upper " +
                          util::Str(c.Number("upper")) + " " + d.unit);
    }
    spec.controls.push_back(d);
  }
  const auto constraints = t.Array("constraints");
  if (static_cast<int>(constraints.size()) > kMaxConstraints) {
    t.Fail("constraints", "at most " + std::to_string(kMaxConstraints) + " constraints, got " +
                              std::to_string(constraints.size()));
  }
  for (const auto& c : constraints) {
    c.RejectUnknownFields(
        {"name", "quantity", "unit", "lower", "upper", "equals", "window", "tolerance"});
    ConstraintDefinition d;
    d.name = c.String("name");
    if (d.name.empty()) c.Fail("name", "must not be empty");
    if (!names.insert(d.name).second) c.Fail("name", "duplicate name '" + d.name + "'");
    const std::string quantity = c.String("quantity");
    const ConstraintKind* kind = nullptr;
    for (const auto& k : kConstraintKinds) {
      if (quantity == k.name) kind = &k;
    }
    if (kind == nullptr) {
      c.Fail("quantity",
             "unknown constraint quantity '" + quantity + "' (known: " + KnownNames(false) + ")");
    }
    d.quantity = kind->quantity;
    d.unit = kind->dimensionless ? std::string("-") : c.String("unit");
    if (!kind->dimensionless) {
      try {
        d.unit_factor = util::ToSi(1.0, d.unit, kind->unit);
      } catch (const std::invalid_argument& e) {
        c.Fail("unit", e.what());
      }
    }
    const double inf = std::numeric_limits<double>::infinity();
    if (c.Has("equals")) {
      if (c.Has("lower") || c.Has("upper")) {
        c.Fail("equals", "give either equals or lower/upper, not both");
      }
      if (c.value().at("equals").is_string()) {
        const std::string what = c.String("equals");
        if (what != "park_orbit" || !kind->park_orbit) {
          c.Fail("equals", "'" + what +
                               "' is not a value of this quantity (a number, or "
                               "\"park_orbit\" for the POI quantities)");
        }
        d.lower = d.upper = ParkOrbitValue(mission, d.quantity);
      } else {
        d.lower = d.upper = InUnit(c, "equals", d.unit, kind->unit, kind->dimensionless);
      }
      if (c.Has("window")) {
        // equals +- window: the accuracy the mission accepts instead of an equality.
        const double w = InUnit(c, "window", d.unit, kind->unit, kind->dimensionless);
        if (!(w > 0.0)) c.Fail("window", "must be > 0, got " + util::Str(c.Number("window")));
        const double centre = d.lower;
        d.lower = centre - w;
        d.upper = centre + w;
      }
    } else {
      if (c.Has("window")) c.Fail("window", "a window goes with equals (equals +- window)");
      d.lower = c.Has("lower") ? InUnit(c, "lower", d.unit, kind->unit, kind->dimensionless) : -inf;
      d.upper = c.Has("upper") ? InUnit(c, "upper", d.unit, kind->unit, kind->dimensionless) : inf;
      if (!c.Has("lower") && !c.Has("upper")) {
        c.Fail("upper", "a constraint needs equals, lower or upper");
      }
      if (!(d.lower <= d.upper)) {
        c.Fail("upper", "bounds reversed: lower > upper");
      }
    }
    d.tolerance = InUnit(c, "tolerance", d.unit, kind->unit, kind->dimensionless);
    if (!(d.tolerance > 0.0)) c.Fail("tolerance", "must be > 0");
    const bool load =
        d.quantity == ConstraintQuantity::kQAlpha || d.quantity == ConstraintQuantity::kQBeta;
    if (form == TargetingForm::kLoads || !load) spec.constraints.push_back(d);
  }
  // The mission's own controls must lie inside their bounds (they are the default seed).
  const auto x = MissionControlValues(mission, spec);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const auto& d = spec.controls[k];
    if (x[k] < d.lower - 1e-12 * std::abs(d.lower) || x[k] > d.upper + 1e-12 * std::abs(d.upper)) {
      t.Fail("controls", "control '" + d.name + "': the mission's value " +
                             util::Str(x[k] / d.unit_factor) + " " + d.unit +
                             " lies outside its bounds [" + util::Str(d.lower / d.unit_factor) +
                             ", " + util::Str(d.upper / d.unit_factor) + "]");
    }
  }
  return spec;
}

std::vector<double> MissionControlValues(const mission::Mission& mission,
                                         const TargetingSpec& spec) {
  const auto& steering = mission.stage0_steering();
  const auto& aim = mission.stage1_burnout_aim();
  std::vector<double> x;
  for (const auto& d : spec.controls) {
    const auto seg = [&]() -> const mission::SteeringSegment& {
      return steering.segments.at(static_cast<std::size_t>(d.segment - 1));
    };
    switch (d.quantity) {
      case ControlQuantity::kRollRate:
        x.push_back(steering.roll_rate);
        break;
      case ControlQuantity::kPitchRate:
        x.push_back(seg().pitch_rate);
        break;
      case ControlQuantity::kPitchAcceleration:
        x.push_back(seg().pitch_acceleration);
        break;
      case ControlQuantity::kYawRate:
        x.push_back(seg().yaw_rate);
        break;
      case ControlQuantity::kYawAcceleration:
        x.push_back(seg().yaw_acceleration);
        break;
      case ControlQuantity::kStage1AimRadius:
        x.push_back(aim.radius);
        break;
      case ControlQuantity::kStage1AimRadiusRate:
        x.push_back(aim.radius_rate);
        break;
      case ControlQuantity::kStage2CutoffTrueAnomaly:
        x.push_back(mission.park_orbit().cutoff_true_anomaly);
        break;
    }
  }
  return x;
}

void ApplyControls(const TargetingSpec& spec, const std::vector<double>& x,
                   mission::Stage0Steering* steering, mission::BurnoutAim* stage1_aim,
                   double* stage2_cutoff_true_anomaly) {
  if (x.size() != spec.controls.size()) {
    throw std::invalid_argument("ApplyControls: " + std::to_string(x.size()) + " values for " +
                                std::to_string(spec.controls.size()) + " controls");
  }
  for (std::size_t k = 0; k < x.size(); ++k) {
    const auto& d = spec.controls[k];
    auto& seg = d.segment > 0 ? steering->segments.at(static_cast<std::size_t>(d.segment - 1))
                              : steering->segments.front();
    switch (d.quantity) {
      case ControlQuantity::kRollRate:
        steering->roll_rate = x[k];
        break;
      case ControlQuantity::kPitchRate:
        seg.pitch_rate = x[k];
        break;
      case ControlQuantity::kPitchAcceleration:
        seg.pitch_acceleration = x[k];
        break;
      case ControlQuantity::kYawRate:
        seg.yaw_rate = x[k];
        break;
      case ControlQuantity::kYawAcceleration:
        seg.yaw_acceleration = x[k];
        break;
      case ControlQuantity::kStage1AimRadius:
        stage1_aim->radius = x[k];
        break;
      case ControlQuantity::kStage1AimRadiusRate:
        stage1_aim->radius_rate = x[k];
        break;
      case ControlQuantity::kStage2CutoffTrueAnomaly:
        if (stage2_cutoff_true_anomaly == nullptr) {
          throw std::invalid_argument("ApplyControls: control '" + d.name +
                                      "' sets the stage II cutoff, which this caller cannot fly");
        }
        *stage2_cutoff_true_anomaly = x[k];
        break;
    }
  }
}

}  // namespace titan::targeting
