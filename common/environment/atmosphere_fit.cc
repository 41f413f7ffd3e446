#include "common/environment/atmosphere_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace titan::environment {
namespace {

constexpr int kCoefficientCount = AtmosphereFit::kDegree + 1;
constexpr int kCorrectionCount = AtmosphereFit::kDegree - 3;  // terms of (1 - x^2)^2 x^k
constexpr int kSamplesPerBand = 160;      // Chebyshev points per band for the least squares
constexpr double kMaxBandWidth = 6000.0;  // longer layers are cut into equal sub-bands [m]
constexpr double kSlopeOffset = 1.0e-6;   // one-sided slope probe inside a band [m]
constexpr double kCheckStep = 2.5;        // Report() grid spacing below 86 km [m]
constexpr double kUpperCheckStep = 25.0;  // Report() grid spacing from 86 km to 1000 km [m]

static_assert(kCorrectionCount >= 1, "degree must be at least 4");

constexpr double kLookupStep = 500.0;  // band lookup bucket [m], below the narrowest band
using Polynomial = std::array<double, kCoefficientCount>;

// Value and slope along x in [-1, 1] at both ends of a band.
struct EndConditions {
  double value_left;
  double value_right;
  double slope_left;   // d/dx
  double slope_right;  // d/dx
};

// Monomial coefficients (in x) of the cubic Hermite interpolant of the end conditions plus the
// least-squares correction (1 - x^2)^2 sum_k c_k x^k fitted to samples (x_j, y_j).
Polynomial FitBand(const EndConditions& end, const std::vector<double>& x,
                   const std::vector<double>& y) {
  const double c2 = 0.25 * (end.slope_right - end.slope_left);
  const double c3 = 0.25 * (end.slope_right + end.slope_left - end.value_right + end.value_left);
  const double c1 = 0.5 * (end.value_right - end.value_left) - c3;
  const double c0 = 0.5 * (end.value_right + end.value_left) - c2;
  const auto hermite = [&](double t) { return c0 + t * (c1 + t * (c2 + t * c3)); };

  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd vandermonde(n, kCorrectionCount);
  Eigen::VectorXd residual(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double t = x[static_cast<std::size_t>(j)];
    const double bubble = (1.0 - t * t) * (1.0 - t * t);
    double power = 1.0;
    for (int k = 0; k < kCorrectionCount; ++k) {
      vandermonde(j, k) = bubble * power;
      power *= t;
    }
    residual(j) = y[static_cast<std::size_t>(j)] - hermite(t);
  }
  const Eigen::VectorXd c = vandermonde.colPivHouseholderQr().solve(residual);

  Polynomial mono{};
  mono[0] = c0;
  mono[1] = c1;
  mono[2] = c2;
  mono[3] = c3;
  for (int k = 0; k < kCorrectionCount; ++k) {  // (1 - 2 x^2 + x^4) x^k
    mono[static_cast<std::size_t>(k)] += c(k);
    mono[static_cast<std::size_t>(k + 2)] -= 2.0 * c(k);
    mono[static_cast<std::size_t>(k + 4)] += c(k);
  }
  return mono;
}

// Four polynomials sum_k c[k] x^k at once: Horner in x^2 over the pairs c[2j] + c[2j+1] x, which
// halves the dependency chain of plain Horner.
template <std::size_t N>
Eigen::Array4d EvaluatePolynomials(const std::array<Eigen::Array4d, N>& c, double x) {
  static_assert(N >= 2, "at least a linear polynomial");
  const double x2 = x * x;
  Eigen::Array4d acc = N % 2 == 1 ? c[N - 1] : Eigen::Array4d(c[N - 2] + c[N - 1] * x);
  for (std::size_t j = (N - 1) / 2; j-- > 0;) acc = acc * x2 + (c[2 * j] + c[2 * j + 1] * x);
  return acc;
}

// The top's fade factor f(h) = 1 - S(u) and its first two altitude derivatives, for
// fade_start < h < top (atmosphere_fit.h).
struct Fade {
  double value = 1.0;
  double slope = 0.0;      // [1/m]
  double curvature = 0.0;  // [1/m^2]
};
Fade FadeAt(const AtmosphereTop& top, double altitude) {
  const double inv_width = 1.0 / (top.top - top.fade_start);
  const double u = (altitude - top.fade_start) * inv_width;
  const double u2 = u * u;
  Fade f;
  f.value = 1.0 - u2 * u * (10.0 + u * (-15.0 + 6.0 * u));
  f.slope = -30.0 * u2 * (1.0 + u * (-2.0 + u)) * inv_width;  // -30 u^2 (1 - u)^2
  f.curvature = -60.0 * u * (1.0 + u * (-3.0 + 2.0 * u)) * inv_width * inv_width;
  return f;
}

std::string FormatAltitude(double altitude) {
  std::ostringstream out;
  out.precision(10);
  out << altitude;
  return out.str();
}

// Track the largest error of one quantity.
void Accumulate(FitError& error, double altitude, double fit, double exact, double fit_slope,
                double exact_slope) {
  const double scale = std::fabs(exact);
  const double relative = std::fabs(fit - exact) / scale;
  const double slope = std::fabs(fit_slope - exact_slope) / scale;
  if (relative > error.max_relative_error) {
    error.max_relative_error = relative;
    error.altitude = altitude;
  }
  if (slope > error.max_log_slope_error) {
    error.max_log_slope_error = slope;
    error.slope_altitude = altitude;
  }
}

double RelativeJump(double left, double right) {
  return std::fabs(left - right) / std::max(std::fabs(left), std::fabs(right));
}

}  // namespace

AtmosphereFit::AtmosphereFit(const StandardAtmosphere1976& exact, AtmosphereTop top)
    : exact_(exact), top_(top) {
  const bool start_finite = std::isfinite(top.fade_start);
  const bool top_finite = std::isfinite(top.top);
  if (std::isnan(top.fade_start) || top.fade_start == -std::numeric_limits<double>::infinity()) {
    throw std::invalid_argument("AtmosphereTop.fade_start must be finite or +inf, got " +
                                FormatAltitude(top.fade_start));
  }
  if (std::isnan(top.top) || top.top == -std::numeric_limits<double>::infinity()) {
    throw std::invalid_argument("AtmosphereTop.top must be finite or +inf, got " +
                                FormatAltitude(top.top));
  }
  if (start_finite != top_finite) {
    throw std::invalid_argument(
        "AtmosphereTop: fade_start and top must be both finite or both +inf, got " +
        FormatAltitude(top.fade_start) + " m and " + FormatAltitude(top.top) + " m");
  }
  if (start_finite && !(top.fade_start < top.top)) {
    throw std::invalid_argument("AtmosphereTop.fade_start must be below top, got " +
                                FormatAltitude(top.fade_start) + " m and " +
                                FormatAltitude(top.top) + " m");
  }
  if (start_finite && top.fade_start < StandardAtmosphere1976::kMinAltitude) {
    throw std::invalid_argument("AtmosphereTop.fade_start must be at least -5000 m, got " +
                                FormatAltitude(top.fade_start) + " m");
  }
  // Natural joins: the layer bases, 80 km (M/M0 correction starts) and 86 km.
  std::vector<double> joins{StandardAtmosphere1976::kMinAltitude};
  for (int b = 1; b < StandardAtmosphere1976::kLayerCount; ++b) {
    joins.push_back(GeometricAltitude(
        StandardAtmosphere1976::kLayerBaseGeopotential[static_cast<std::size_t>(b)]));
  }
  joins.push_back(StandardAtmosphere1976::kRatioStartAltitude);
  joins.push_back(StandardAtmosphere1976::kLayeredTopAltitude);
  edges_.push_back(joins.front());
  for (std::size_t i = 0; i + 1 < joins.size(); ++i) {
    const double width = joins[i + 1] - joins[i];
    const int parts = static_cast<int>(std::ceil(width / kMaxBandWidth));
    for (int k = 1; k < parts; ++k) edges_.push_back(joins[i] + width * k / parts);
    edges_.push_back(joins[i + 1]);
  }
  // Above 86 km the bands are the intervals of the standard's Table I (1 to 25 km), on each of
  // which the upper part's ln p and M are single cubic pieces and T one closed-form branch.
  for (double h : exact_.UpperTableAltitudes()) {
    if (h > edges_.back()) edges_.push_back(h);
  }

  // Chebyshev points of the first kind on [-1, 1] (never the band ends).
  std::vector<double> x(kSamplesPerBand);
  for (int j = 0; j < kSamplesPerBand; ++j) {
    x[static_cast<std::size_t>(j)] =
        -std::cos(std::numbers::pi * (2.0 * j + 1.0) / (2.0 * kSamplesPerBand));
  }

  const std::size_t band_count = edges_.size() - 1;
  for (std::size_t i = 0; i < band_count; ++i) {
    const double lo = edges_[i];
    const double hi = edges_[i + 1];
    Band band;
    band.top = hi;
    band.mid = 0.5 * (lo + hi);
    const double half = 0.5 * (hi - lo);
    band.inv_half = 1.0 / half;

    // Exact end values (shared by both neighbours of an interior join; at 86 km, where the
    // standard's two parts meet, the band below takes the limit from below) and one-sided exact
    // slopes from inside the band.
    const AtmosphereState in_lo = exact_.Evaluate(lo + kSlopeOffset);
    const AtmosphereState in_hi = exact_.Evaluate(hi - kSlopeOffset);
    const AtmosphereState at_lo = exact_.Evaluate(lo);
    AtmosphereState at_hi = exact_.Evaluate(hi);
    if (hi == StandardAtmosphere1976::kLayeredTopAltitude) {
      at_hi = in_hi;
      at_hi.temperature += kSlopeOffset * in_hi.dtemperature_dh;
      at_hi.pressure += kSlopeOffset * in_hi.dpressure_dh;
      at_hi.density += kSlopeOffset * in_hi.ddensity_dh;
      at_hi.speed_of_sound += kSlopeOffset * in_hi.dspeed_of_sound_dh;
    }

    std::vector<double> lnp(x.size()), lnrho(x.size()), t(x.size()), a(x.size());
    for (std::size_t j = 0; j < x.size(); ++j) {
      const AtmosphereState s = exact_.Evaluate(band.mid + half * x[j]);
      lnp[j] = std::log(s.pressure);
      lnrho[j] = std::log(s.density);
      t[j] = s.temperature;
      a[j] = s.speed_of_sound;
    }
    const std::array<Polynomial, 4> fits = {
        FitBand({std::log(at_lo.pressure), std::log(at_hi.pressure),
                 half * in_lo.dpressure_dh / in_lo.pressure,
                 half * in_hi.dpressure_dh / in_hi.pressure},
                x, lnp),
        FitBand(
            {std::log(at_lo.density), std::log(at_hi.density),
             half * in_lo.ddensity_dh / in_lo.density, half * in_hi.ddensity_dh / in_hi.density},
            x, lnrho),
        FitBand({at_lo.temperature, at_hi.temperature, half * in_lo.dtemperature_dh,
                 half * in_hi.dtemperature_dh},
                x, t),
        FitBand({at_lo.speed_of_sound, at_hi.speed_of_sound, half * in_lo.dspeed_of_sound_dh,
                 half * in_hi.dspeed_of_sound_dh},
                x, a)};
    for (std::size_t k = 0; k < kCoefficientCount; ++k) {
      for (std::size_t q = 0; q < 4; ++q) {
        const auto iq = static_cast<Eigen::Index>(q);
        band.value[k][iq] = fits[q][k];
        if (k > 0) band.slope[k - 1][iq] = static_cast<double>(k) * fits[q][k];
      }
    }
    bands_.push_back(band);
  }

  if (bands_.size() > std::numeric_limits<unsigned char>::max()) {
    throw std::logic_error("AtmosphereFit: more bands than the band index holds");
  }
  const auto buckets = static_cast<std::size_t>(
      std::ceil((edges_.back() - StandardAtmosphere1976::kMinAltitude) / kLookupStep));
  for (std::size_t k = 0; k < buckets; ++k) {
    const double bucket_lo = StandardAtmosphere1976::kMinAltitude + kLookupStep * k;
    std::size_t i = 0;
    while (bands_[i].top <= bucket_lo) ++i;
    band_index_.push_back(static_cast<unsigned char>(i));
  }
}

AtmosphereState AtmosphereFit::EvaluateBand(const Band& band, double altitude) const {
  const double x = (altitude - band.mid) * band.inv_half;
  const Eigen::Array4d value = EvaluatePolynomials(band.value, x);
  const Eigen::Array4d slope = EvaluatePolynomials(band.slope, x);
  AtmosphereState s;
  s.pressure = std::exp(value[0]);
  s.density = std::exp(value[1]);
  s.temperature = value[2];
  s.speed_of_sound = value[3];
  s.dpressure_dh = s.pressure * slope[0] * band.inv_half;
  s.ddensity_dh = s.density * slope[1] * band.inv_half;
  s.dtemperature_dh = slope[2] * band.inv_half;
  s.dspeed_of_sound_dh = slope[3] * band.inv_half;
  return s;
}

void AtmosphereFit::CheckAltitude(double altitude) const {
  if (!std::isfinite(altitude)) {
    throw std::invalid_argument("AtmosphereFit: altitude must be finite, got " +
                                FormatAltitude(altitude) + " m");
  }
  if (altitude < StandardAtmosphere1976::kMinAltitude) {
    throw std::out_of_range("AtmosphereFit: altitude " + FormatAltitude(altitude) +
                            " m is below the model's lower limit of -5000 m");
  }
}

const AtmosphereFit::Band& AtmosphereFit::BandOf(double altitude) const {
  // Band i holds [edges_[i], edges_[i + 1]); a bucket holds at most one join.
  const auto bucket =
      std::min(static_cast<std::size_t>((altitude - StandardAtmosphere1976::kMinAltitude) *
                                        (1.0 / kLookupStep)),
               band_index_.size() - 1);
  std::size_t i = band_index_[bucket];
  if (altitude >= bands_[i].top) ++i;
  return bands_[i];
}

AtmosphereState AtmosphereFit::EvaluateUnfaded(double altitude) const {
  if (altitude >= StandardAtmosphere1976::kTableTopAltitude) return exact_.Evaluate(altitude);
  return EvaluateBand(BandOf(altitude), altitude);
}

AtmosphereState AtmosphereFit::Evaluate(double altitude) const {
  CheckAltitude(altitude);
  AtmosphereState s = EvaluateUnfaded(altitude);
  if (altitude >= top_.top) {
    // Above the top: temperature and speed of sound of the standard, no air.
    s.pressure = s.density = s.dpressure_dh = s.ddensity_dh = 0.0;
  } else if (altitude > top_.fade_start) {
    const Fade f = FadeAt(top_, altitude);
    s.dpressure_dh = f.value * s.dpressure_dh + f.slope * s.pressure;
    s.pressure *= f.value;
    s.ddensity_dh = f.value * s.ddensity_dh + f.slope * s.density;
    s.density *= f.value;
  }
  return s;
}

double AtmosphereFit::DensityCurvature(double altitude) const {
  CheckAltitude(altitude);
  if (altitude >= top_.top) return 0.0;
  const double curvature = DensityCurvatureUnfaded(altitude);
  if (!(altitude > top_.fade_start)) return curvature;
  const AtmosphereState s = EvaluateUnfaded(altitude);
  const Fade f = FadeAt(top_, altitude);
  return f.value * curvature + 2.0 * f.slope * s.ddensity_dh + f.curvature * s.density;
}

double AtmosphereFit::DensityCurvatureUnfaded(double altitude) const {
  if (altitude >= StandardAtmosphere1976::kTableTopAltitude) {
    // The exponential tail: rho'' = rho'^2 / rho exactly.
    const AtmosphereState s = exact_.Evaluate(altitude);
    return s.ddensity_dh * s.ddensity_dh / s.density;
  }
  const Band& band = BandOf(altitude);
  const double x = (altitude - band.mid) * band.inv_half;
  // ln(rho) = P(x): rho'' = rho (P'' + P'^2) (per m^2 through inv_half).
  double value = 0.0, slope = 0.0, curvature = 0.0;
  for (int k = kDegree; k >= 0; --k) {
    curvature = curvature * x + 2.0 * slope;
    slope = slope * x + value;
    value = value * x + band.value[static_cast<std::size_t>(k)][1];
  }
  const double d1 = slope * band.inv_half;
  const double d2 = curvature * band.inv_half * band.inv_half;
  return std::exp(value) * (d2 + d1 * d1);
}

AtmosphereFitReport AtmosphereFit::Report(double min_altitude, double max_altitude) const {
  AtmosphereFitReport report;
  report.check_min_altitude = std::numeric_limits<double>::infinity();
  report.check_max_altitude = -report.check_min_altitude;
  // Two grids, 2.5 m below 86 km and 25 m above, each offset by half a step from its ends.
  const std::array<std::array<double, 3>, 2> grids = {
      {{StandardAtmosphere1976::kMinAltitude, StandardAtmosphere1976::kLayeredTopAltitude,
        kCheckStep},
       {StandardAtmosphere1976::kLayeredTopAltitude, StandardAtmosphere1976::kTableTopAltitude,
        kUpperCheckStep}}};
  for (const auto& [lo, hi, step] : grids) {
    const double start = lo + 0.5 * step;
    const double stop = hi - 0.5 * step;
    const auto count = static_cast<std::size_t>(std::floor((stop - start) / step)) + 1;
    for (std::size_t k = 0; k < count; ++k) {
      const double h = start + step * static_cast<double>(k);
      if (h < min_altitude || h > max_altitude) continue;
      CheckAltitude(h);
      const AtmosphereState f = EvaluateUnfaded(h);
      const AtmosphereState e = exact_.Evaluate(h);
      Accumulate(report.temperature, h, f.temperature, e.temperature, f.dtemperature_dh,
                 e.dtemperature_dh);
      Accumulate(report.pressure, h, f.pressure, e.pressure, f.dpressure_dh, e.dpressure_dh);
      Accumulate(report.density, h, f.density, e.density, f.ddensity_dh, e.ddensity_dh);
      Accumulate(report.speed_of_sound, h, f.speed_of_sound, e.speed_of_sound, f.dspeed_of_sound_dh,
                 e.dspeed_of_sound_dh);
      report.check_min_altitude = std::min(report.check_min_altitude, h);
      report.check_max_altitude = std::max(report.check_max_altitude, h);
      ++report.check_points;
    }
  }

  for (std::size_t i = 1; i < bands_.size(); ++i) {
    // At 86 km the standard's two parts meet with a step of their own (T 5e-7 relative), which
    // each side reproduces.
    if (edges_[i] == StandardAtmosphere1976::kLayeredTopAltitude) continue;
    const AtmosphereState left = EvaluateBand(bands_[i - 1], edges_[i]);
    const AtmosphereState right = EvaluateBand(bands_[i], edges_[i]);
    report.max_join_relative_jump = std::max(
        {report.max_join_relative_jump, RelativeJump(left.temperature, right.temperature),
         RelativeJump(left.pressure, right.pressure), RelativeJump(left.density, right.density),
         RelativeJump(left.speed_of_sound, right.speed_of_sound)});
  }
  return report;
}

}  // namespace titan::environment
