#include "common/environment/wgs84.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/util/messages.h"

namespace titan::environment {

namespace {

using util::Str;

using wgs84::kEccentricitySquared;
using wgs84::kSecondEccentricitySquared;
using wgs84::kSemiMajorAxis;
using wgs84::kSemiMinorAxis;

// Points closer than this to the centre lie near the evolute of the meridian ellipse (which
// reaches e^2 a = 42.7 km from the centre), where the geodetic latitude is not unique.
constexpr double kMinimumRadius = 50.0e3;  // [m]

// Bowring iterations: each one reduces the latitude error by a factor of order e^4 near the
// surface and faster far from it; 2 suffice near the surface, the rest is headroom. The loop
// ends when the latitude changes by at most kLatitudeTolerance (at least two evaluations).
constexpr int kMaxIterations = 10;
constexpr double kLatitudeTolerance = 1e-15;  // [rad], about 6 nm on the surface

}  // namespace

double PrimeVerticalRadius(double latitude) {
  const double s = std::sin(latitude);
  return kSemiMajorAxis / std::sqrt(1.0 - kEccentricitySquared * s * s);
}

Eigen::Vector3d GeodeticToEarthFixed(const Geodetic& geodetic) {
  if (!std::isfinite(geodetic.latitude) || !std::isfinite(geodetic.longitude) ||
      !std::isfinite(geodetic.height)) {
    throw std::invalid_argument(
        "GeodeticToEarthFixed: latitude, longitude and height must be "
        "finite (got latitude " +
        Str(geodetic.latitude) + " rad, longitude " + Str(geodetic.longitude) + " rad, height " +
        Str(geodetic.height) + " m)");
  }
  if (std::abs(geodetic.latitude) > std::numbers::pi / 2.0) {
    throw std::invalid_argument("GeodeticToEarthFixed: latitude must be in [-pi/2, pi/2] (got " +
                                Str(geodetic.latitude) + " rad)");
  }
  const double sin_lat = std::sin(geodetic.latitude);
  const double cos_lat = std::cos(geodetic.latitude);
  const double n = PrimeVerticalRadius(geodetic.latitude);
  const double r_xy = (n + geodetic.height) * cos_lat;
  return {r_xy * std::cos(geodetic.longitude), r_xy * std::sin(geodetic.longitude),
          (n * (1.0 - kEccentricitySquared) + geodetic.height) * sin_lat};
}

GeodeticFrame EarthFixedToGeodeticFrame(const Eigen::Vector3d& p_E, bool angles) {
  if (!p_E.allFinite()) {
    throw std::invalid_argument("EarthFixedToGeodetic: position p_E must be finite (got " +
                                Str(p_E.x()) + ", " + Str(p_E.y()) + ", " + Str(p_E.z()) + ") m");
  }
  if (!(p_E.squaredNorm() >= kMinimumRadius * kMinimumRadius)) {
    throw std::invalid_argument(
        "EarthFixedToGeodetic: position p_E is " + Str(p_E.norm()) +
        " m from the Earth's centre; geodetic latitude is defined only beyond " +
        Str(kMinimumRadius) + " m");
  }
  const double x = p_E.x();
  const double y = p_E.y();
  const double z = p_E.z();
  const double p = std::sqrt(x * x + y * y);  // distance from the rotation axis

  // Bowring (1976): with the parametric (reduced) latitude u, tan(u) = (1 - f) tan(phi),
  //   tan(phi) = (z + e'^2 b sin^3 u) / (p - e^2 a cos^3 u),
  // started from tan(u) = (a z) / (b p) and iterated on u. Both angles are carried as
  // (cosine, sine) pairs, (den, num) for phi, so an iteration costs two square roots, two
  // divisions and no trigonometric function.
  double cu = kSemiMinorAxis * p;
  double su = kSemiMajorAxis * z;
  double inv = 1.0 / std::sqrt(cu * cu + su * su);
  cu *= inv;
  su *= inv;
  double num = 0.0;
  double den = 0.0;
  double sin_lat = 0.0;
  double cos_lat = 0.0;
  for (int k = 0; k < kMaxIterations; ++k) {
    num = z + kSecondEccentricitySquared * kSemiMinorAxis * su * su * su;
    den = p - kEccentricitySquared * kSemiMajorAxis * cu * cu * cu;
    inv = 1.0 / std::sqrt(num * num + den * den);
    const double s_next = num * inv;
    const double c_next = den * inv;
    // sin(phi_next - phi): the change of the latitude to first order.
    const bool converged =
        k > 0 && std::abs(s_next * cos_lat - c_next * sin_lat) <= kLatitudeTolerance;
    sin_lat = s_next;
    cos_lat = c_next;
    if (converged) break;
    // tan(u) = (1 - f) tan(phi); (cos u, sin u) is (den, (1 - f) num) normalised.
    inv = 1.0 / std::sqrt(den * den +
                          (1.0 - wgs84::kFlattening) * (1.0 - wgs84::kFlattening) * num * num);
    cu = den * inv;
    su = (1.0 - wgs84::kFlattening) * num * inv;
  }
  GeodeticFrame out;
  out.geodetic.latitude = angles ? std::atan2(num, den) : std::numeric_limits<double>::quiet_NaN();
  out.sin_latitude = sin_lat;
  out.cos_latitude = cos_lat;
  // h = p cos(phi) + z sin(phi) - a sqrt(1 - e^2 sin^2 phi): well conditioned at the poles and
  // stationary in phi, so a latitude error enters the height only to second order.
  out.geodetic.height = p * cos_lat + z * sin_lat -
                        kSemiMajorAxis * std::sqrt(1.0 - kEccentricitySquared * sin_lat * sin_lat);
  if (p > 0.0) {
    out.sin_longitude = y / p;
    out.cos_longitude = x / p;
    // atan2(y, x) rounds to -pi only just below the negative x axis (|y| below an ulp of pi
    // against |x|): without angles, it is evaluated there alone, for the same sine.
    const bool near_minus_pi = x < 0.0 && std::signbit(y) && -y < 1e-15 * -x;
    if (angles || near_minus_pi) {
      out.geodetic.longitude = std::atan2(y, x);
      if (out.geodetic.longitude <= -std::numbers::pi) {  // keep (-pi, pi]
        out.geodetic.longitude = std::numbers::pi;
        out.sin_longitude = 0.0;
      }
    }
  }
  if (!angles) out.geodetic.longitude = std::numeric_limits<double>::quiet_NaN();
  return out;
}

Geodetic EarthFixedToGeodetic(const Eigen::Vector3d& p_E) {
  return EarthFixedToGeodeticFrame(p_E).geodetic;
}

}  // namespace titan::environment
