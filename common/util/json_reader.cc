#include "common/util/json_reader.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace titan::util {
namespace {

struct Unit {
  std::string_view name;
  UnitKind kind;
  double factor;  // SI value of one unit
};

// Factors exact by definition (NIST SP 811, 2008 edition, Appendix B): international foot
// 0.3048 m and pound 0.45359237 kg (1959), nautical mile 1852 m, standard gravity 9.80665 m/s^2
// (so lbf = 4.4482216152605 N exactly), inch 0.0254 m. Derived factors are the exact decimal
// quotients written to more digits than a double holds, so each is the correctly rounded double.
constexpr Unit kUnits[] = {
    {"m", UnitKind::kLength, 1.0},
    {"km", UnitKind::kLength, 1000.0},
    {"ft", UnitKind::kLength, 0.3048},
    {"nmi", UnitKind::kLength, 1852.0},
    {"kg", UnitKind::kMass, 1.0},
    {"lb", UnitKind::kMass, 0.45359237},
    {"N", UnitKind::kForce, 1.0},
    {"kN", UnitKind::kForce, 1000.0},
    {"lbf", UnitKind::kForce, 4.4482216152605},
    {"m/s", UnitKind::kSpeed, 1.0},
    {"ft/s", UnitKind::kSpeed, 0.3048},
    {"kt", UnitKind::kSpeed, 0.51444444444444444444},    // 1852/3600
    {"km/h", UnitKind::kSpeed, 0.27777777777777777778},  // 1000/3600
    {"rad", UnitKind::kAngle, 1.0},
    {"deg", UnitKind::kAngle, 0.017453292519943295769},  // pi/180
    {"rad/s", UnitKind::kAngularRate, 1.0},
    {"deg/s", UnitKind::kAngularRate, 0.017453292519943295769},
    {"s", UnitKind::kTime, 1.0},
    {"Pa", UnitKind::kPressure, 1.0},
    {"psf", UnitKind::kPressure, 47.880258980335842616},  // lbf/ft^2
    {"psi", UnitKind::kPressure, 6894.7572931683613367},  // lbf/in^2
    {"m^2", UnitKind::kArea, 1.0},
    {"ft^2", UnitKind::kArea, 0.09290304},
    {"kg/m^3", UnitKind::kDensity, 1.0},
    {"slug/ft^3", UnitKind::kDensity, 515.37881839319620344},  // (lbf s^2/ft)/ft^3
    {"rad/s^2", UnitKind::kAngularAcceleration, 1.0},
    {"deg/s^2", UnitKind::kAngularAcceleration, 0.017453292519943295769},
    {"Pa rad", UnitKind::kPressureAngle, 1.0},
    {"psf deg", UnitKind::kPressureAngle, 47.880258980335842616 * 0.017453292519943295769},
};

std::string KnownUnits(UnitKind kind) {
  std::string out;
  for (const Unit& u : kUnits) {
    if (u.kind != kind) continue;
    if (!out.empty()) out += ", ";
    out += u.name;
  }
  return out;
}

}  // namespace

const char* UnitKindName(UnitKind kind) {
  switch (kind) {
    case UnitKind::kLength:
      return "a length";
    case UnitKind::kMass:
      return "a mass";
    case UnitKind::kForce:
      return "a force";
    case UnitKind::kSpeed:
      return "a speed";
    case UnitKind::kAngle:
      return "an angle";
    case UnitKind::kAngularRate:
      return "an angular rate";
    case UnitKind::kTime:
      return "a time";
    case UnitKind::kPressure:
      return "a pressure";
    case UnitKind::kArea:
      return "an area";
    case UnitKind::kDensity:
      return "a density";
    case UnitKind::kAngularAcceleration:
      return "an angular acceleration";
    case UnitKind::kPressureAngle:
      return "a pressure times an angle";
  }
  return "?";
}

double ToSi(double value, std::string_view unit, UnitKind kind) {
  for (const Unit& u : kUnits) {
    if (u.name != unit) continue;
    if (u.kind != kind) {
      throw std::invalid_argument("unit '" + std::string(unit) + "' is " + UnitKindName(u.kind) +
                                  ", expected " + UnitKindName(kind));
    }
    const double si = value * u.factor;
    if (!std::isfinite(si)) {
      throw std::invalid_argument(Json::FormatNumber(value) + " " + std::string(unit) +
                                  " is not a finite value in SI");
    }
    return si;
  }
  throw std::invalid_argument("unknown unit '" + std::string(unit) + "' (known for " +
                              UnitKindName(kind) + ": " + KnownUnits(kind) + ")");
}

JsonReader::JsonReader(const Json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

std::string JsonReader::FieldPath(std::string_view key) const {
  if (key.empty()) return path_;
  if (path_.empty()) return std::string(key);
  return path_ + "." + std::string(key);
}

void JsonReader::Fail(std::string_view key, std::string_view reason) const {
  const std::string where = FieldPath(key);
  throw std::invalid_argument(source_ + ": " + (where.empty() ? "" : where + ": ") +
                              std::string(reason));
}

const Json& JsonReader::Members() const {
  if (!value_->is_object()) {
    Fail("", std::string("expected an object, got ") + Json::TypeName(value_->type()));
  }
  return *value_;
}

const Json& JsonReader::Require(std::string_view key) const {
  const Json* found = Members().Find(key);
  if (found == nullptr) Fail("", "missing field '" + std::string(key) + "'");
  return *found;
}

bool JsonReader::Has(std::string_view key) const { return Members().Contains(key); }

double JsonReader::CheckedNumber(std::string_view key, const Json& v) const {
  if (!v.is_number()) Fail(key, std::string("expected a number, got ") + Json::TypeName(v.type()));
  return v.AsNumber();
}

double JsonReader::Number(std::string_view key) const { return CheckedNumber(key, Require(key)); }

double JsonReader::Number(std::string_view key, double fallback) const {
  const Json* v = Members().Find(key);
  return v == nullptr ? fallback : CheckedNumber(key, *v);
}

double JsonReader::PositiveNumber(std::string_view key) const {
  const double x = Number(key);
  if (!(x > 0.0)) Fail(key, "must be positive, got " + Json::FormatNumber(x));
  return x;
}

double JsonReader::NonNegativeNumber(std::string_view key) const {
  const double x = Number(key);
  if (!(x >= 0.0)) Fail(key, "must not be negative, got " + Json::FormatNumber(x));
  return x;
}

double JsonReader::NumberIn(std::string_view key, double lo, double hi) const {
  const double x = Number(key);
  if (!(x >= lo && x <= hi)) {
    Fail(key, "must be in [" + Json::FormatNumber(lo) + ", " + Json::FormatNumber(hi) + "], got " +
                  Json::FormatNumber(x));
  }
  return x;
}

int JsonReader::Integer(std::string_view key) const {
  const double x = Number(key);
  if (std::trunc(x) != x) Fail(key, "expected a whole number, got " + Json::FormatNumber(x));
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) {
    Fail(key, "whole number " + Json::FormatNumber(x) + " is outside the range of int");
  }
  return static_cast<int>(x);
}

int JsonReader::Integer(std::string_view key, int fallback) const {
  return Has(key) ? Integer(key) : fallback;
}

std::string JsonReader::String(std::string_view key) const {
  const Json& v = Require(key);
  if (!v.is_string()) Fail(key, std::string("expected a string, got ") + Json::TypeName(v.type()));
  return v.AsString();
}

std::string JsonReader::String(std::string_view key, std::string_view fallback) const {
  return Has(key) ? String(key) : std::string(fallback);
}

bool JsonReader::Bool(std::string_view key) const {
  const Json& v = Require(key);
  if (!v.is_bool()) Fail(key, std::string("expected a boolean, got ") + Json::TypeName(v.type()));
  return v.AsBool();
}

bool JsonReader::Bool(std::string_view key, bool fallback) const {
  return Has(key) ? Bool(key) : fallback;
}

JsonReader JsonReader::Object(std::string_view key) const {
  const Json& v = Require(key);
  if (!v.is_object()) {
    Fail(key, std::string("expected an object, got ") + Json::TypeName(v.type()));
  }
  return JsonReader(v, source_, FieldPath(key));
}

std::vector<JsonReader> JsonReader::Array(std::string_view key) const {
  const Json& v = Require(key);
  if (!v.is_array()) Fail(key, std::string("expected an array, got ") + Json::TypeName(v.type()));
  const std::string base = FieldPath(key);
  std::vector<JsonReader> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.emplace_back(v.at(i), source_, base + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<double> JsonReader::Numbers(std::string_view key) const {
  std::vector<double> out;
  for (const JsonReader& element : Array(key)) {
    if (!element.value().is_number()) {
      element.Fail("",
                   std::string("expected a number, got ") + Json::TypeName(element.value().type()));
    }
    out.push_back(element.value().AsNumber());
  }
  return out;
}

std::vector<std::string> JsonReader::Strings(std::string_view key) const {
  std::vector<std::string> out;
  for (const JsonReader& element : Array(key)) {
    if (!element.value().is_string()) {
      element.Fail("",
                   std::string("expected a string, got ") + Json::TypeName(element.value().type()));
    }
    out.push_back(element.value().AsString());
  }
  return out;
}

double JsonReader::ToQuantity(std::string_view key, const Json& v, UnitKind kind) const {
  if (v.is_number()) return v.AsNumber();
  if (!v.is_object()) {
    Fail(key, std::string("expected ") + UnitKindName(kind) +
                  " (a number in SI or {\"value\": <number>, \"unit\": \"<unit>\"}), got " +
                  Json::TypeName(v.type()));
  }
  const JsonReader q(v, source_, FieldPath(key));
  q.RejectUnknownFields({"value", "unit"});
  const double number = q.Number("value");
  const std::string unit = q.String("unit");
  try {
    return ToSi(number, unit, kind);
  } catch (const std::invalid_argument& e) {
    Fail(key, e.what());
  }
}

double JsonReader::Quantity(std::string_view key, UnitKind kind) const {
  return ToQuantity(key, Require(key), kind);
}

double JsonReader::Quantity(std::string_view key, UnitKind kind, double fallback) const {
  const Json* v = Members().Find(key);
  return v == nullptr ? fallback : ToQuantity(key, *v, kind);
}

void JsonReader::RejectUnknownFields(std::initializer_list<std::string_view> known) const {
  const Json& object = Members();
  for (std::size_t i = 0; i < object.size(); ++i) {
    bool found = false;
    for (std::string_view k : known) found = found || k == object.key(i);
    if (found) continue;
    std::string list;
    for (std::string_view k : known) {
      if (!list.empty()) list += ", ";
      list += k;
    }
    Fail("", "unknown field '" + object.key(i) + "' (known: " + list + ")");
  }
}

}  // namespace titan::util
