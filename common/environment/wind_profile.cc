#include "common/environment/wind_profile.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/math/monotone_cubic.h"
#include "common/util/messages.h"

namespace titan::environment {

namespace {

using util::Str;

[[noreturn]] void Reject(std::size_t index, double altitude, const std::string& rule) {
  throw std::invalid_argument("WindProfile: row " + std::to_string(index) + " (altitude " +
                              Str(altitude) + " m): " + rule);
}

}  // namespace

WindProfile::WindProfile(std::vector<WindRow> rows, WindInterpolation method)
    : rows_(std::move(rows)), method_(method) {
  const std::size_t n = rows_.size();
  if (n < kMinRows) {
    throw std::invalid_argument("WindProfile: " + std::to_string(n) + " row(s) given; at least " +
                                std::to_string(kMinRows) + " are required");
  }
  if (n > kMaxRows) {
    throw std::invalid_argument("WindProfile: " + std::to_string(n) + " rows given; at most " +
                                "kMaxRows = " + std::to_string(kMaxRows) + " are allowed");
  }
  if (method_ != WindInterpolation::kLinear && method_ != WindInterpolation::kMonotoneCubic) {
    throw std::invalid_argument("WindProfile: unknown interpolation method " +
                                std::to_string(static_cast<int>(method_)));
  }
  altitude_.reserve(n);
  north_.reserve(n);
  east_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const WindRow& row = rows_[i];
    if (!std::isfinite(row.altitude)) Reject(i, row.altitude, "altitude must be finite");
    if (!std::isfinite(row.speed)) {
      Reject(i, row.altitude, "speed must be finite (got " + Str(row.speed) + " m/s)");
    }
    if (!std::isfinite(row.direction_deg)) {
      Reject(i, row.altitude,
             "direction_deg must be finite (got " + Str(row.direction_deg) + " deg)");
    }
    if (i > 0 && !(row.altitude > rows_[i - 1].altitude)) {
      Reject(i, row.altitude,
             "altitude must be strictly increasing (row " + std::to_string(i - 1) + " is at " +
                 Str(rows_[i - 1].altitude) + " m)");
    }
    if (row.speed < 0.0) {
      Reject(i, row.altitude, "speed must be >= 0 (got " + Str(row.speed) + " m/s)");
    }
    if (row.direction_deg < 0.0 || row.direction_deg >= 360.0) {
      Reject(i, row.altitude,
             "direction_deg must be in [0, 360) (got " + Str(row.direction_deg) + " deg)");
    }
    const double direction = row.direction_deg * (std::numbers::pi / 180.0);
    altitude_.push_back(row.altitude);
    // Blowing FROM `direction`, so towards direction + 180 deg.
    north_.push_back(-row.speed * std::cos(direction));
    east_.push_back(-row.speed * std::sin(direction));
  }
  if (method_ == WindInterpolation::kMonotoneCubic) {
    north_slope_ = math::MonotoneSlopes(altitude_, north_);
    east_slope_ = math::MonotoneSlopes(altitude_, east_);
  }
}

WindSample WindProfile::Interpolate(double altitude) const {
  WindSample sample;
  if (altitude < altitude_.front()) {
    sample.wind_L = {north_.front(), east_.front(), 0.0};
    return sample;
  }
  if (altitude > altitude_.back()) {
    sample.wind_L = {north_.back(), east_.back(), 0.0};
    return sample;
  }
  const std::size_t i = math::FindInterval(altitude_, altitude);
  math::ValueSlope n;
  math::ValueSlope e;
  if (method_ == WindInterpolation::kLinear) {
    n = math::LinearEvaluate(altitude_, north_, i, altitude);
    e = math::LinearEvaluate(altitude_, east_, i, altitude);
  } else {
    n = math::HermiteEvaluate(altitude_, north_, north_slope_, i, altitude);
    e = math::HermiteEvaluate(altitude_, east_, east_slope_, i, altitude);
  }
  sample.wind_L = {n.value, e.value, 0.0};
  sample.dwind_dh_L = {n.slope, e.slope, 0.0};
  return sample;
}

Eigen::Vector3d WindProfile::Curvature(double altitude) const {
  if (!std::isfinite(altitude)) {
    throw std::invalid_argument("WindProfile::Curvature: altitude must be finite (got " +
                                Str(altitude) + " m)");
  }
  if (method_ == WindInterpolation::kLinear || altitude < altitude_.front() ||
      altitude > altitude_.back()) {
    return Eigen::Vector3d::Zero();
  }
  const std::size_t i = math::FindInterval(altitude_, altitude);
  const double h = altitude_[i + 1] - altitude_[i];
  const double t = (altitude - altitude_[i]) / h;
  // Second derivatives of the cubic Hermite basis in t.
  const double h00 = 12.0 * t - 6.0, h10 = 6.0 * t - 4.0, h01 = 6.0 - 12.0 * t, h11 = 6.0 * t - 2.0;
  const auto second = [&](const std::vector<double>& y, const std::vector<double>& d) {
    return (h00 * y[i] + h10 * h * d[i] + h01 * y[i + 1] + h11 * h * d[i + 1]) / (h * h);
  };
  return {second(north_, north_slope_), second(east_, east_slope_), 0.0};
}

WindSample WindProfile::Evaluate(double altitude, WindSlope slope) const {
  if (!std::isfinite(altitude)) {
    throw std::invalid_argument("WindProfile::Evaluate: altitude must be finite (got " +
                                Str(altitude) + " m)");
  }
  WindSample sample = Interpolate(altitude);
  if (slope == WindSlope::kCentralDifference) {
    const double h = kCentralDifferenceStep;
    sample.dwind_dh_L =
        (Interpolate(altitude + h).wind_L - Interpolate(altitude - h).wind_L) / (2.0 * h);
  } else if (slope != WindSlope::kInterpolant) {
    throw std::invalid_argument("WindProfile::Evaluate: unknown slope option " +
                                std::to_string(static_cast<int>(slope)));
  }
  return sample;
}

}  // namespace titan::environment
