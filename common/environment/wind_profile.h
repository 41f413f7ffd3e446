#pragma once
// Horizontal wind as a function of geometric altitude, from a table of (altitude, speed,
// direction) rows.
//
// Direction is meteorological: the direction the wind blows FROM, in degrees clockwise from true
// north. The wind velocity (air relative to the ground) in the launch-site frame L
// (north-east-down) is
//   w_L = -speed (cos(direction), sin(direction), 0),
// so a wind from the north (0 deg) is (-speed, 0, 0) and one from the west (270 deg) is
// (0, +speed, 0). The north and east components, not speed and direction, are interpolated in
// altitude, so a profile veering through north (350 -> 10 deg) passes through north.
//
// Outside the table the end rows are held: below the first altitude the wind is the first
// row's, above the last it is the last row's, and the altitude derivative there is zero (at the
// first and last altitude themselves the interpolant's one-sided slope is returned).

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

namespace titan::environment {

//! One row of a wind table.
struct WindRow {
  double altitude = 0.0;       //!< geometric altitude [m]
  double speed = 0.0;          //!< wind speed [m/s], >= 0
  double direction_deg = 0.0;  //!< direction the wind blows FROM [deg], clockwise from north,
                               //!< in [0, 360)
};

//! Interpolation of the north and east components between rows.
enum class WindInterpolation {
  kLinear,         //!< piecewise linear (C0)
  kMonotoneCubic,  //!< monotone piecewise-cubic Hermite, PCHIP (C1, no overshoot)
};

//! How Evaluate computes the altitude derivative.
enum class WindSlope {
  kInterpolant,        //!< the interpolant's own derivative (exact for the interpolant)
  kCentralDifference,  //!< (w(h + dh) - w(h - dh)) / (2 dh), dh = kCentralDifferenceStep
};

//! Wind at one altitude.
struct WindSample {
  Eigen::Vector3d wind_L = Eigen::Vector3d::Zero();      //!< wind velocity in L (NED) [m/s]; down 0
  Eigen::Vector3d dwind_dh_L = Eigen::Vector3d::Zero();  //!< d(wind_L)/d(altitude) [1/s]
};

//! Wind profile over altitude. Immutable after construction.
class WindProfile {
 public:
  static constexpr std::size_t kMinRows = 2;      //!< fewest rows accepted
  static constexpr std::size_t kMaxRows = 10000;  //!< most rows accepted
  //! Step dh [m] of WindSlope::kCentralDifference.
  static constexpr double kCentralDifferenceStep = 1.0;

  //! Validates the rows, throwing std::invalid_argument naming the row index, its altitude and
  //! the rule broken: between kMinRows and kMaxRows rows; every value finite; altitude strictly
  //! increasing; speed >= 0; direction_deg in [0, 360).
  explicit WindProfile(std::vector<WindRow> rows,
                       WindInterpolation method = WindInterpolation::kMonotoneCubic);

  //! Wind in L and its altitude derivative at geometric altitude [m]. Throws
  //! std::invalid_argument if altitude is not finite.
  WindSample Evaluate(double altitude, WindSlope slope = WindSlope::kInterpolant) const;

  //! d^2(wind_L)/d(altitude)^2 [1/(m s)] of the interpolant at geometric altitude [m] (the
  //! altitude derivative of Evaluate's kInterpolant slope, for the variational equations): zero
  //! for linear interpolation and outside the rows. Throws std::invalid_argument if altitude is
  //! not finite.
  Eigen::Vector3d Curvature(double altitude) const;

  const std::vector<WindRow>& rows() const { return rows_; }  //!< the rows as given
  WindInterpolation method() const { return method_; }        //!< the interpolation method

 private:
  // Interpolated wind and the interpolant's own slope, end rows held outside the table.
  WindSample Interpolate(double altitude) const;

  std::vector<WindRow> rows_;
  WindInterpolation method_;
  std::vector<double> altitude_;     // [m]
  std::vector<double> north_;        // [m/s]
  std::vector<double> east_;         // [m/s]
  std::vector<double> north_slope_;  // PCHIP node slopes [1/s] (monotone cubic only)
  std::vector<double> east_slope_;   // [1/s]
};

}  // namespace titan::environment
