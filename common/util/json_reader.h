#pragma once
// Checked access to a parsed JSON document for loading mission, controls and result files:
// every error names the file, the field path (with array indices) and the reason, e.g.
//   "missions/titan4/vehicle.json: stages[1].engines[0].isp_vac_s: expected a number, got a
//   string".
// Also the unit table for quantities written with an explicit unit ({"value": 3.5,
// "unit": "ft"}) and for CSV column headers with unit suffixes.

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "common/util/json.h"

namespace titan::util {

//! The physical kind of a quantity; each has one SI unit that a plain number is taken to be in.
enum class UnitKind {
  kLength,               //!< m; also km, ft, nmi
  kMass,                 //!< kg; also lb (pound-mass)
  kForce,                //!< N; also kN, lbf
  kSpeed,                //!< m/s; also ft/s, kt, km/h
  kAngle,                //!< rad; also deg
  kAngularRate,          //!< rad/s; also deg/s
  kTime,                 //!< s
  kPressure,             //!< Pa; also psf, psi
  kArea,                 //!< m^2; also ft^2
  kDensity,              //!< kg/m^3; also slug/ft^3
  kAngularAcceleration,  //!< rad/s^2; also deg/s^2
  kPressureAngle,        //!< Pa rad (q alpha); also psf deg
};

//! "a length", "a mass", "a force", "a speed", "an angle", "an angular rate", "a time",
//! "a pressure", "an area", "a density", "an angular acceleration", "a pressure times an angle".
const char* UnitKindName(UnitKind kind);

//! `value` given in `unit` converted to the SI unit of `kind` (value * factor, factors exact by
//! definition: 1 ft = 0.3048 m, 1 lb = 0.45359237 kg, 1 lbf = 0.45359237 kg * 9.80665 m/s^2,
//! 1 nmi = 1852 m; see docs/models-json.md for the table). Unit names are case-sensitive.
//! Throws std::invalid_argument "unit 'lbf' is a force, expected a length" for a unit of another
//! kind and "unknown unit 'yd' (known for a length: m, km, ft, nmi)" for an unknown one, and if
//! the converted value overflows.
double ToSi(double value, std::string_view unit, UnitKind kind);

//! A view of one JSON value at `path` inside the file `source`. It refers to `value`, which must
//! outlive the reader and every reader made from it. Key accessors require the value to be an
//! object. A field that is present must have the right type: a fallback is used only when the
//! field is absent (null is not absent). All errors are std::invalid_argument:
//!   "<source>: <path>.<key>: <reason>"  (type or range of a field), and
//!   "<source>: <path>: missing field 'k'" / "...: unknown field 'k' (known: a, b)".
class JsonReader {
 public:
  JsonReader(const Json& value, std::string source, std::string path = "");

  const Json& value() const { return *value_; }
  const std::string& source() const { return source_; }
  //! Path of this value from the document root ("" for the root), e.g. "stages[1].engines[0]".
  const std::string& path() const { return path_; }
  //! Path of member `key` ("stages[1].engines[0].isp_vac_s"); `path()` if `key` is empty.
  std::string FieldPath(std::string_view key) const;

  bool Has(std::string_view key) const;

  double Number(std::string_view key) const;
  double Number(std::string_view key, double fallback) const;
  double PositiveNumber(std::string_view key) const;                  //!< > 0
  double NonNegativeNumber(std::string_view key) const;               //!< >= 0
  double NumberIn(std::string_view key, double lo, double hi) const;  //!< in [lo, hi]
  //! A number with no fractional part within the range of int.
  int Integer(std::string_view key) const;
  int Integer(std::string_view key, int fallback) const;
  std::string String(std::string_view key) const;
  std::string String(std::string_view key, std::string_view fallback) const;
  bool Bool(std::string_view key) const;
  bool Bool(std::string_view key, bool fallback) const;

  //! Member `key`, which must be an object.
  JsonReader Object(std::string_view key) const;
  //! Elements of array `key`, with paths "key[0]", "key[1]", ...
  std::vector<JsonReader> Array(std::string_view key) const;
  //! Array `key` whose elements must all be numbers / strings.
  std::vector<double> Numbers(std::string_view key) const;
  std::vector<std::string> Strings(std::string_view key) const;

  //! A quantity of `kind` in SI: either a plain number (already SI) or an object
  //! {"value": <number>, "unit": "<unit>"} (no other members) converted with ToSi.
  double Quantity(std::string_view key, UnitKind kind) const;
  double Quantity(std::string_view key, UnitKind kind, double fallback) const;

  //! Throws naming the first member (in file order) whose key is not in `known`.
  void RejectUnknownFields(std::initializer_list<std::string_view> known) const;

  //! Throws std::invalid_argument "<source>: <FieldPath(key)>: <reason>" (for the reader's own
  //! value when `key` is empty).
  [[noreturn]] void Fail(std::string_view key, std::string_view reason) const;

 private:
  const Json& Members() const;                      // the object; fails if not one
  const Json& Require(std::string_view key) const;  // member `key`; fails if absent
  double CheckedNumber(std::string_view key, const Json& v) const;
  double ToQuantity(std::string_view key, const Json& v, UnitKind kind) const;

  const Json* value_;
  std::string source_;
  std::string path_;
};

}  // namespace titan::util
