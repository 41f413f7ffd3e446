#include "common/environment/wgs84.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

namespace titan::environment {
namespace {

using testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Wgs84, DerivedConstantsMatchTr8350) {
  // NIMA TR8350.2 (3rd ed.) chapter 3 derived geometric constants; each tolerance is half a
  // unit in the last digit quoted there.
  EXPECT_NEAR(wgs84::kFlattening, 3.352810664747e-3, 5e-16);
  EXPECT_NEAR(wgs84::kSemiMinorAxis, 6356752.3142, 5e-5);             // b, quoted to 0.1 mm
  EXPECT_NEAR(wgs84::kEccentricitySquared, 6.69437999014e-3, 5e-15);  // e^2, 14 decimals
  EXPECT_NEAR(wgs84::kSecondEccentricitySquared, 6.73949674228e-3, 5e-15);
  // J2 = -sqrt(5) C-bar(2,0), with C-bar(2,0) = -484.16685e-6; kJ2 is quoted to 12 digits.
  EXPECT_NEAR(wgs84::kJ2, -std::sqrt(5.0) * wgs84::kNormalizedC20, 5e-15);
}

TEST(Wgs84, ForwardAtReferencePoints) {
  const double a = wgs84::kSemiMajorAxis;
  const double b = wgs84::kSemiMinorAxis;
  // Equator, Greenwich: (a + h, 0, 0). North pole: (0, 0, b + h). 90 deg east: (0, a, 0).
  EXPECT_LT((GeodeticToEarthFixed({0.0, 0.0, 0.0}) - Eigen::Vector3d(a, 0.0, 0.0)).norm(), 1e-9);
  EXPECT_LT((GeodeticToEarthFixed({0.0, 0.0, 1000.0}) - Eigen::Vector3d(a + 1000.0, 0, 0)).norm(),
            1e-9);
  EXPECT_LT((GeodeticToEarthFixed({std::numbers::pi / 2, 0.3, 250.0}) -
             Eigen::Vector3d(0.0, 0.0, b + 250.0))
                .norm(),
            1e-9);
  EXPECT_LT(
      (GeodeticToEarthFixed({-std::numbers::pi / 2, 0.0, 0.0}) - Eigen::Vector3d(0.0, 0.0, -b))
          .norm(),
      1e-9);
  EXPECT_LT((GeodeticToEarthFixed({0.0, std::numbers::pi / 2, 0.0}) - Eigen::Vector3d(0.0, a, 0.0))
                .norm(),
            1e-9);
}

TEST(Wgs84, SurfacePointsLieOnTheEllipsoidWithTheRightNormal) {
  // Invariant: for h = 0, (x^2 + y^2) / a^2 + z^2 / b^2 = 1, and the outward normal of that
  // surface, grad = (x / a^2, y / a^2, z / b^2), points along (cos phi cos lam, cos phi sin lam,
  // sin phi) (definition of geodetic latitude).
  const double a = wgs84::kSemiMajorAxis;
  const double b = wgs84::kSemiMinorAxis;
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 7.5) {
    for (double lon_deg : {-170.0, -45.0, 0.0, 60.0, 135.0}) {
      const double lat = lat_deg * kDeg;
      const double lon = lon_deg * kDeg;
      const Eigen::Vector3d p = GeodeticToEarthFixed({lat, lon, 0.0});
      EXPECT_NEAR((p.x() * p.x() + p.y() * p.y()) / (a * a) + p.z() * p.z() / (b * b), 1.0, 1e-15);
      const Eigen::Vector3d grad(p.x() / (a * a), p.y() / (a * a), p.z() / (b * b));
      const Eigen::Vector3d normal(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                                   std::sin(lat));
      EXPECT_LT((grad.normalized() - normal).norm(), 1e-15);
      // Adding a height moves the point along that normal.
      const Eigen::Vector3d q = GeodeticToEarthFixed({lat, lon, 12345.0});
      EXPECT_LT((q - p - 12345.0 * normal).norm(), 1e-8);
    }
  }
}

TEST(Wgs84, RoundTripOverLatitudeLongitudeHeightGrid) {
  // Geodetic -> E -> geodetic -> E over latitudes -90..90 deg (every 2.5 deg plus points
  // within 1e-7 deg of the poles and the equator), 8 longitudes and heights -10 km..10,000 km.
  // Requirement: sub-millimetre; tolerance 1e-6 m (the measured worst case is printed).
  std::vector<double> lats;
  for (double d = -90.0; d <= 90.0; d += 2.5) lats.push_back(d);
  for (double d : {-90.0 + 1e-7, -1e-7, 1e-7, 90.0 - 1e-7}) lats.push_back(d);
  const std::vector<double> heights{-10e3, -1.0, 0.0, 1.0, 10e3, 100e3, 1e6, 3e6, 1e7};
  double max_position = 0.0;
  double max_height = 0.0;
  double max_latitude = 0.0;
  for (double lat_deg : lats) {
    for (double lon_deg = -180.0; lon_deg < 180.0; lon_deg += 45.0) {
      for (double h : heights) {
        const Geodetic g{lat_deg * kDeg, lon_deg * kDeg, h};
        const Eigen::Vector3d p = GeodeticToEarthFixed(g);
        const Geodetic back = EarthFixedToGeodetic(p);
        max_position = std::max(max_position, (GeodeticToEarthFixed(back) - p).norm());
        max_height = std::max(max_height, std::abs(back.height - h));
        max_latitude = std::max(max_latitude, std::abs(back.latitude - g.latitude));
        if (std::abs(lat_deg) < 90.0 - 1e-3) {
          // Longitude is defined off the axis; compare on the circle.
          EXPECT_NEAR(std::remainder(back.longitude - g.longitude, 2.0 * std::numbers::pi), 0.0,
                      1e-12)
              << "lat " << lat_deg << " lon " << lon_deg << " h " << h;
        }
      }
    }
  }
  std::printf(
      "[ measure  ] geodetic round trip: max |dp| %.3g m, max |dh| %.3g m, "
      "max |dlat| %.3g rad\n",
      max_position, max_height, max_latitude);
  EXPECT_LT(max_position, 1e-6);
  EXPECT_LT(max_height, 1e-6);
  EXPECT_LT(max_latitude, 1e-6 / wgs84::kSemiMajorAxis);  // 1e-6 m on the surface
}

TEST(Wgs84, InverseOfArbitraryCartesianPoints) {
  // Earth-fixed points spread over directions and radii 6,350 km .. 16,400 km (heights about
  // -10 km .. 10,000 km): E -> geodetic -> E must reproduce p_E to 1e-6 m.
  double max_error = 0.0;
  for (int i = 0; i < 400; ++i) {
    const double u = std::fmod(0.61803398875 * i, 1.0);  // deterministic spread
    const double v = std::fmod(0.41421356237 * i, 1.0);
    const double w = std::fmod(0.73205080757 * i, 1.0);
    const double z_unit = 2.0 * u - 1.0;
    const double lon = 2.0 * std::numbers::pi * v;
    const double radius = 6.35e6 + w * 10.05e6;
    const double s = std::sqrt(1.0 - z_unit * z_unit);
    const Eigen::Vector3d p =
        radius * Eigen::Vector3d(s * std::cos(lon), s * std::sin(lon), z_unit);
    const Geodetic g = EarthFixedToGeodetic(p);
    EXPECT_GE(g.longitude, -std::numbers::pi);
    EXPECT_LE(g.longitude, std::numbers::pi);
    max_error = std::max(max_error, (GeodeticToEarthFixed(g) - p).norm());
  }
  std::printf("[ measure  ] Cartesian -> geodetic -> Cartesian: max |dp| %.3g m\n", max_error);
  EXPECT_LT(max_error, 1e-6);
}

TEST(Wgs84, PolesAndAxis) {
  const double b = wgs84::kSemiMinorAxis;
  const Geodetic north = EarthFixedToGeodetic({0.0, 0.0, b + 500.0});
  EXPECT_DOUBLE_EQ(north.latitude, std::numbers::pi / 2);
  EXPECT_EQ(north.longitude, 0.0);
  EXPECT_NEAR(north.height, 500.0, 1e-9);
  const Geodetic south = EarthFixedToGeodetic({0.0, 0.0, -b + 10e3});  // 10 km below
  EXPECT_DOUBLE_EQ(south.latitude, -std::numbers::pi / 2);
  EXPECT_NEAR(south.height, -10e3, 1e-9);
  // Longitude range (-pi, pi]: the antimeridian seen from y = -0 is +pi.
  const Geodetic anti = EarthFixedToGeodetic({-wgs84::kSemiMajorAxis, -0.0, 0.0});
  EXPECT_DOUBLE_EQ(anti.longitude, std::numbers::pi);
}

// The inverse as it was first written (Bowring iterated on atan2, sin and cos until the
// latitude changes by at most 1e-15 rad): the reference the trigonometry-free iteration must
// reproduce to rounding.
Geodetic TrigonometricBowring(const Eigen::Vector3d& p_E) {
  const double a = wgs84::kSemiMajorAxis;
  const double b = wgs84::kSemiMinorAxis;
  const double e2 = wgs84::kEccentricitySquared;
  const double p = std::hypot(p_E.x(), p_E.y());
  const double z = p_E.z();
  double u = std::atan2(a * z, b * p);
  double latitude = 0.0;
  for (int k = 0; k < 10; ++k) {
    const double su = std::sin(u);
    const double cu = std::cos(u);
    const double next = std::atan2(z + wgs84::kSecondEccentricitySquared * b * su * su * su,
                                   p - e2 * a * cu * cu * cu);
    const bool converged = k > 0 && std::abs(next - latitude) <= 1e-15;
    latitude = next;
    if (converged) break;
    u = std::atan2((1.0 - wgs84::kFlattening) * std::sin(latitude), std::cos(latitude));
  }
  const double sl = std::sin(latitude);
  const double height = p * std::cos(latitude) + z * sl - a * std::sqrt(1.0 - e2 * sl * sl);
  double longitude = p > 0.0 ? std::atan2(p_E.y(), p_E.x()) : 0.0;
  if (longitude <= -std::numbers::pi) longitude = std::numbers::pi;
  return {latitude, longitude, height};
}

TEST(Wgs84, InverseAgreesWithTheTrigonometricIterationAndGivesItsSinesAndCosines) {
  // Points from 10 km below the ellipsoid to 10,000 km above it over all latitudes (poles and
  // equator included) and longitudes: the latitude to a few ulp of pi/2, the height to 1e-8 m
  // (rounding of the 6.4e6 m terms is 1e-9 m), the longitude exactly (the same atan2), and the
  // sines and cosines to 4e-16 of the angles returned.
  double max_latitude = 0.0;
  double max_height = 0.0;
  double max_trig = 0.0;
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 1.25) {
    for (double lon_deg = -180.0; lon_deg <= 180.0; lon_deg += 22.5) {
      for (double h : {-10e3, 0.0, 1.0, 30e3, 100e3, 185e3, 1e6, 1e7}) {
        const Eigen::Vector3d p = GeodeticToEarthFixed({lat_deg * kDeg, lon_deg * kDeg, h});
        const Geodetic reference = TrigonometricBowring(p);
        const GeodeticFrame f = EarthFixedToGeodeticFrame(p);
        const Geodetic g = EarthFixedToGeodetic(p);
        EXPECT_EQ(g.latitude, f.geodetic.latitude);
        EXPECT_EQ(g.longitude, f.geodetic.longitude);
        EXPECT_EQ(g.height, f.geodetic.height);
        EXPECT_EQ(g.longitude, reference.longitude) << lat_deg << " " << lon_deg << " " << h;
        max_latitude = std::max(max_latitude, std::abs(g.latitude - reference.latitude));
        max_height = std::max(max_height, std::abs(g.height - reference.height));
        max_trig = std::max({max_trig, std::abs(f.sin_latitude - std::sin(g.latitude)),
                             std::abs(f.cos_latitude - std::cos(g.latitude)),
                             std::abs(f.sin_longitude - std::sin(g.longitude)),
                             std::abs(f.cos_longitude - std::cos(g.longitude))});
        EXPECT_GE(f.cos_latitude, 0.0);
      }
    }
  }
  std::printf(
      "[ measure  ] geodetic vs trigonometric Bowring: max |dlat| %.3g rad, max |dh| %.3g m, "
      "max trig error %.3g\n",
      max_latitude, max_height, max_trig);
  EXPECT_LT(max_latitude, 1e-15);
  EXPECT_LT(max_height, 1e-8);
  EXPECT_LT(max_trig, 4e-16);
  // On the axis: longitude 0 with its sine and cosine.
  const GeodeticFrame north = EarthFixedToGeodeticFrame({0.0, 0.0, wgs84::kSemiMinorAxis + 1.0});
  EXPECT_EQ(north.sin_latitude, 1.0);
  EXPECT_EQ(north.cos_latitude, 0.0);
  EXPECT_EQ(north.sin_longitude, 0.0);
  EXPECT_EQ(north.cos_longitude, 1.0);
  // The antimeridian from y = -0 is +pi, sine +0, cosine -1.
  const GeodeticFrame anti = EarthFixedToGeodeticFrame({-wgs84::kSemiMajorAxis, -0.0, 0.0});
  EXPECT_EQ(anti.geodetic.longitude, std::numbers::pi);
  EXPECT_EQ(anti.sin_longitude, 0.0);
  EXPECT_EQ(anti.cos_longitude, -1.0);
}

TEST(Wgs84, WithoutAnglesTheHeightSinesAndCosinesAreTheSameBitForBit) {
  // Over the grid above, and just below the negative x axis, where atan2 rounds to -pi and the
  // longitude is kept at +pi with sine +0 (so that case must still be found without angles).
  std::vector<Eigen::Vector3d> points;
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 2.5) {
    for (double lon_deg = -180.0; lon_deg <= 180.0; lon_deg += 15.0) {
      for (double h : {-10e3, 0.0, 30e3, 185e3, 1e7}) {
        points.push_back(GeodeticToEarthFixed({lat_deg * kDeg, lon_deg * kDeg, h}));
      }
    }
  }
  const double a = wgs84::kSemiMajorAxis;
  for (double y : {-0.0, -1e-300, -1e-9, -2e-9, -1e-6, -1e-3, 0.0, 1e-9}) {
    points.emplace_back(-a, y, 1000.0);
  }
  int kept_at_pi = 0;
  for (const Eigen::Vector3d& p : points) {
    const GeodeticFrame with = EarthFixedToGeodeticFrame(p);
    const GeodeticFrame without = EarthFixedToGeodeticFrame(p, false);
    EXPECT_TRUE(std::isnan(without.geodetic.latitude));
    EXPECT_TRUE(std::isnan(without.geodetic.longitude));
    EXPECT_EQ(without.geodetic.height, with.geodetic.height);
    for (const auto& [got, want] : {std::pair{without.sin_latitude, with.sin_latitude},
                                    {without.cos_latitude, with.cos_latitude},
                                    {without.sin_longitude, with.sin_longitude},
                                    {without.cos_longitude, with.cos_longitude}}) {
      EXPECT_EQ(got, want) << p.transpose();
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << p.transpose();
    }
    if (with.geodetic.longitude == std::numbers::pi && p.y() < 0.0) ++kept_at_pi;
  }
  EXPECT_GE(kept_at_pi, 1);  // the -pi case was exercised with y != 0
}

TEST(Wgs84, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    GeodeticToEarthFixed({nan, 0.0, 0.0});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("must be finite"));
    EXPECT_THAT(e.what(), HasSubstr("latitude nan"));
  }
  try {
    GeodeticToEarthFixed({2.0, 0.0, 0.0});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("latitude must be in [-pi/2, pi/2] (got 2 rad)"));
  }
  try {
    EarthFixedToGeodetic({1.0, std::numeric_limits<double>::infinity(), 0.0});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("p_E must be finite"));
  }
  try {
    EarthFixedToGeodetic({1000.0, 0.0, 0.0});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("1000 m from the Earth's centre"));
  }
}

}  // namespace
}  // namespace titan::environment
