#pragma once
// Fast piecewise-polynomial curve fits of the U.S. Standard Atmosphere 1976 (the "several
// polynomial curve fits as functions of altitude" a trajectory code uses in place of the exact
// layer equations).
//
// Built at construction from a StandardAtmosphere1976: -5 km to 86 km is split into bands whose
// joins are the standard's layer bases (geometric altitude of H_b = 11, 20, 32, 47, 51, 71 km')
// and 80 km (start of the M/M0 correction), with layers wider than 6 km cut into equal
// sub-bands (19 bands in all, 4.06 km to 6 km wide).
// In each band ln(p), ln(rho), T and a are each a polynomial of degree kDegree in
// x = (h - h_mid) / half_width in [-1, 1]. Each polynomial is a cubic Hermite part that takes
// the exact value and one-sided exact slope at both band ends, plus a least-squares correction
// (1 - x^2)^2 * sum_k c_k x^k fitted to a dense Chebyshev sample of the exact model (Vandermonde
// matrix, Eigen ColPivHouseholderQR). Consequences: the fit is C0 at every join (both sides take
// the exact value), C1 where the exact model is C1 (ln p everywhere; all quantities at sub-band
// joins), and reproduces the exact model's own slope breaks at layer bases.
//
// From 86 km to 1000 km the bands are the intervals of the standard's Table I (1 to 25 km wide),
// on each of which the exact upper part is one cubic piece of ln p and of M and one branch of the
// closed-form T, fitted the same way (86 bands; at 86 km, where the standard's two parts meet,
// each side takes its own part's value). At and above 1000 km the fit hands over to the exact
// model's exponential tail, so it covers the same -5 km .. 1000 km+ range.

#include <Eigen/Dense>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "common/environment/standard_atmosphere.h"

namespace titan::environment {

//! Largest error of one fitted quantity over the check grid.
struct FitError {
  double max_relative_error = 0.0;   //!< max |q_fit - q_exact| / |q_exact| [-]
  double altitude = 0.0;             //!< geometric altitude where it occurs [m]
  double max_log_slope_error = 0.0;  //!< max |dq_fit/dh - dq_exact/dh| / |q_exact| [1/m]
  double slope_altitude = 0.0;       //!< geometric altitude where that occurs [m]
};

//! Accuracy of an AtmosphereFit against its exact model.
struct AtmosphereFitReport {
  FitError temperature;     //!< kinetic temperature T
  FitError pressure;        //!< p
  FitError density;         //!< rho
  FitError speed_of_sound;  //!< a
  //! max relative value jump of T, p, rho, a at the joins (but 86 km) [-]
  double max_join_relative_jump = 0.0;
  double check_min_altitude = 0.0;  //!< first check point [m]
  double check_max_altitude = 0.0;  //!< last check point [m]
  std::size_t check_points = 0;     //!< number of check points [-]
};

//! Where an atmosphere ends for the flights that use it. Above fade_start the density and the
//! pressure (with their altitude derivatives) are multiplied by f(h) = 1 - S(u),
//! u = (h - fade_start) / (top - fade_start), S(u) = 10 u^3 - 15 u^4 + 6 u^5 the quintic
//! smoothstep: f is 1 at fade_start and 0 at top with its first and second derivatives 0 at both
//! ends, so density and pressure stay twice continuously differentiable in altitude; at and above
//! top they are 0. Temperature and speed of sound are not faded. The default (both +inf) is no
//! top: the standard's values everywhere.
struct AtmosphereTop {
  double fade_start = std::numeric_limits<double>::infinity();  //!< [m] geometric altitude
  double top = std::numeric_limits<double>::infinity();         //!< [m], > fade_start if finite
};

//! Piecewise-polynomial fit of StandardAtmosphere1976. Immutable after construction; Evaluate is
//! thread-safe.
class AtmosphereFit {
 public:
  static constexpr int kDegree = 6;  //!< polynomial degree in every band [-]

  //! Fits a copy of `exact` (kept for the hand-over above 86 km and for Report()), ending at
  //! `top` (AtmosphereTop). Throws std::invalid_argument naming the field for a top that is NaN,
  //! -inf, finite with fade_start >= top or fade_start below the model's -5000 m, or finite in
  //! one field only.
  explicit AtmosphereFit(const StandardAtmosphere1976& exact = StandardAtmosphere1976(),
                         AtmosphereTop top = {});

  //! State at geometric altitude [m], with analytic derivatives of the polynomials, faded by
  //! the top. Same input rules as StandardAtmosphere1976::Evaluate: std::invalid_argument for a
  //! non-finite altitude, std::out_of_range below -5000 m; both messages name the altitude.
  AtmosphereState Evaluate(double altitude) const;

  //! d^2(rho)/dh^2 [kg/m^5] of the fit at geometric altitude [m] (the altitude derivative of
  //! Evaluate's ddensity_dh, for the variational equations): from the polynomials below
  //! 1000 km; above, rho'^2 / rho of the exponential tail; with the top's fade
  //! (f rho'' + 2 f' rho' + f'' rho). Same input rules as Evaluate.
  double DensityCurvature(double altitude) const;

  //! The top this fit ends at.
  const AtmosphereTop& top() const { return top_; }

  //! Errors of the fit without its top against the exact model on a uniform 2.5 m grid from
  //! -4998.75 m to 85998.75 m and a 25 m grid from 86012.5 m to 999987.5 m (none of it on a fitting
  //! point), the points within [min_altitude, max_altitude] [m], and the value jumps at every band
  //! join but 86 km (where the standard's two parts meet with a step of their own). Costs about
  //! 73,000 evaluations of both models over the whole range.
  AtmosphereFitReport Report(double min_altitude = StandardAtmosphere1976::kMinAltitude,
                             double max_altitude = StandardAtmosphere1976::kTableTopAltitude) const;

  //! Band joins, from -5000 m to 1000 km [m].
  const std::vector<double>& BandEdges() const { return edges_; }

 private:
  // Coefficients of x^k for the four fitted quantities side by side, {ln p, ln rho, T, a}: the
  // polynomials (value) and their x-derivatives (slope, (k + 1) c[k + 1]).
  struct Band {
    double top = 0.0;       // upper join [m]
    double mid = 0.0;       // [m]
    double inv_half = 0.0;  // [1/m]
    std::array<Eigen::Array4d, kDegree + 1> value;
    std::array<Eigen::Array4d, kDegree> slope;
  };

  AtmosphereState EvaluateBand(const Band& band, double altitude) const;
  AtmosphereState EvaluateUnfaded(double altitude) const;  // checked altitude
  double DensityCurvatureUnfaded(double altitude) const;   // checked altitude
  const Band& BandOf(double altitude) const;  // the band holding a checked altitude < 86 km
  void CheckAltitude(double altitude) const;

  StandardAtmosphere1976 exact_;
  AtmosphereTop top_;
  std::vector<double> edges_;  // size bands_.size() + 1
  std::vector<Band> bands_;
  std::vector<unsigned char> band_index_;  // first band touching each kLookupStep bucket
};

}  // namespace titan::environment
