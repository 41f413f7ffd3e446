#pragma once
// WGS-84 constants and geodetic <-> Earth-fixed conversions.
//
// Source: NIMA TR8350.2, "Department of Defense World Geodetic System 1984, its Definition and
// Relationships with Local Geodetic Systems", 3rd edition (amended 2000), chapter 3: the four
// defining parameters (a, 1/f, GM, omega_E; Table 3.1) and the constants derived from them.
//
// Geodetic coordinates: geodetic latitude (angle between the ellipsoid normal and the equatorial
// plane, positive north), longitude (positive east of Greenwich, in (-pi, pi]) and height along
// the normal above the ellipsoid. Earth-fixed position p_E in the E frame of common/math/frames.h
// (x towards latitude 0, longitude 0; z along the rotation axis towards the north pole).

#include <Eigen/Dense>

namespace titan::environment {

namespace wgs84 {

// Defining parameters (TR8350.2 Table 3.1).
inline constexpr double kSemiMajorAxis = 6378137.0;                //!< a [m]
inline constexpr double kInverseFlattening = 298.257223563;        //!< 1/f [-]
inline constexpr double kGravitationalParameter = 3.986004418e14;  //!< GM [m^3/s^2]
inline constexpr double kRotationRate = 7.292115e-5;               //!< omega_E [rad/s]

// Derived geometric constants.
inline constexpr double kFlattening = 1.0 / kInverseFlattening;                    //!< f [-]
inline constexpr double kSemiMinorAxis = kSemiMajorAxis * (1.0 - kFlattening);     //!< b [m]
inline constexpr double kEccentricitySquared = kFlattening * (2.0 - kFlattening);  //!< e^2 [-]
//! Second eccentricity squared e'^2 = e^2 / (1 - e^2) = (a^2 - b^2) / b^2 [-].
inline constexpr double kSecondEccentricitySquared =
    kEccentricitySquared / (1.0 - kEccentricitySquared);

//! Fully normalised second-degree zonal coefficient C-bar(2,0) [-] of the original WGS 84
//! (1984) definition, -484.16685e-6. (TR8350.2, 3rd ed., lists -0.484166774985e-3 among its
//! derived physical constants, which would give J2 = 1.08262982131e-3: 1.5e-7 relative less.)
inline constexpr double kNormalizedC20 = -484.16685e-6;

//! Second zonal harmonic J2 = -sqrt(5) * C-bar(2,0) = 1.08262998905e-3 [-], the "WGS-84 J2"
//! quoted with these defining parameters (also the value of the WGS-84 SGP4 constant set).
inline constexpr double kJ2 = 1.08262998905e-3;

}  // namespace wgs84

//! A point in geodetic coordinates on the WGS-84 ellipsoid.
struct Geodetic {
  double latitude = 0.0;   //!< geodetic latitude [rad], in [-pi/2, pi/2], positive north
  double longitude = 0.0;  //!< longitude [rad], positive east; output in (-pi, pi]
  double height = 0.0;     //!< height above the ellipsoid along its normal [m]
};

//! Radius of curvature in the prime vertical N(phi) = a / sqrt(1 - e^2 sin^2 phi) [m].
double PrimeVerticalRadius(double latitude);

//! Earth-fixed position p_E [m] of a geodetic point (closed form, exact). Throws
//! std::invalid_argument if a value is not finite or |latitude| > pi/2.
Eigen::Vector3d GeodeticToEarthFixed(const Geodetic& geodetic);

//! Geodetic coordinates of an Earth-fixed position p_E [m]. Bowring's (1976) formula iterated
//! to convergence on the parametric latitude, with the angles carried as sine-cosine pairs (no
//! trigonometric function inside the iteration): sub-micrometre for heights from -10 km to at
//! least 10,000 km, at the poles and the equator. On the rotation axis the longitude is 0.
//! Throws std::invalid_argument if a component is not finite or the point lies within 50 km of
//! the Earth's centre (where the geodetic latitude is not unique).
Geodetic EarthFixedToGeodetic(const Eigen::Vector3d& p_E);

//! Geodetic coordinates with the sines and cosines of their angles, which the conversion has at
//! hand (for the local north-east-down frame without evaluating them again).
struct GeodeticFrame {
  Geodetic geodetic;
  double sin_latitude = 0.0;   //!< sin(geodetic.latitude) [-], to rounding
  double cos_latitude = 1.0;   //!< cos(geodetic.latitude) [-], >= 0
  double sin_longitude = 0.0;  //!< sin(geodetic.longitude) [-] (0 on the rotation axis)
  double cos_longitude = 1.0;  //!< cos(geodetic.longitude) [-] (1 on the rotation axis)
};

//! EarthFixedToGeodetic (the same geodetic coordinates, bit for bit) with the sines and cosines.
//! Without angles, geodetic.latitude and geodetic.longitude are NaN (their two atan2 are not
//! evaluated); the height and the sines and cosines are the same bit for bit.
GeodeticFrame EarthFixedToGeodeticFrame(const Eigen::Vector3d& p_E, bool angles = true);

}  // namespace titan::environment
