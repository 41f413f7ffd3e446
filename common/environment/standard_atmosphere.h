#pragma once
// U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562, Washington 1976).
//
// Below 86 km geometric altitude: the standard's exact defining formulas. Geometric altitude h
// is converted to geopotential altitude H = r0 h / (r0 + h) (r0 = 6356766 m); the molecular-scale
// temperature T_M is linear in H in seven layers (Table 4); pressure follows from the hydrostatic
// equation integrated in closed form (eqs. 33a, 33b); density rho = p M0 / (R* T_M) (eq. 42);
// speed of sound a = sqrt(gamma R* T_M / M0) (eq. 50). Kinetic temperature T = T_M (M / M0),
// with M / M0 = 1 below 80 km and the standard's Table 8 ratio (80..86 km, every 0.5 km)
// interpolated by a monotone cubic above 80 km. Pressure, density and speed of sound depend on
// T_M only, so the correction changes T alone (by at most 4.2e-4 relative, at 86 km).
//
// 86 km to 1000 km: kinetic temperature from the standard's closed-form profile (Part 1:
// isothermal to 91 km, elliptical to 110 km, linear to 120 km, exponential approach to
// T_inf = 1000 K above); ln(p) and the mean molar mass M by monotone cubics through 87 rows of
// the standard's tables (p: Table I, M: Table II), whose first node is the exact 86 km state;
// rho = M p / (R* T). All four values are continuous at 86 km; p and M are C1 there,
// while T (and with it rho and a) keeps the standard's own slope break at 86 km. Speed of sound
// above 86 km is the nominal sqrt(gamma R* T / M) with gamma = 1.4 (the standard tabulates none
// there).
//
// Above 1000 km (outside the standard): temperature and speed of sound are held at their
// 1000 km values and p, rho decay exponentially with the density scale height at 1000 km
// (rho is C1 there; the pressure, temperature and sound-speed slopes step to this tail).
//
// All derivatives are with respect to GEOMETRIC altitude and analytic (chain rule through
// dH/dh = (r0 / (r0 + h))^2 below 86 km; Hermite-cubic slopes above).

#include <array>
#include <vector>

namespace titan::environment {

//! Atmospheric state at one geometric altitude, with derivatives along geometric altitude.
struct AtmosphereState {
  double temperature = 0.0;         //!< kinetic temperature T [K]
  double pressure = 0.0;            //!< p [Pa]
  double density = 0.0;             //!< rho [kg/m^3]
  double speed_of_sound = 0.0;      //!< a [m/s]
  double dtemperature_dh = 0.0;     //!< dT/dh [K/m]
  double dpressure_dh = 0.0;        //!< dp/dh [Pa/m]
  double ddensity_dh = 0.0;         //!< drho/dh [kg/m^4]
  double dspeed_of_sound_dh = 0.0;  //!< da/dh [1/s]
};

//! Geopotential altitude H [m'] of geometric altitude h [m]: H = r0 h / (r0 + h), r0 = 6356766 m
//! (1976 standard, eq. 18). Requires h > -r0.
double GeopotentialAltitude(double altitude);

//! Geometric altitude h [m] of geopotential altitude H [m']: h = r0 H / (r0 - H). Requires H < r0.
double GeometricAltitude(double geopotential_altitude);

//! The U.S. Standard Atmosphere 1976 from -5 km to 1000 km geometric altitude (and the documented
//! exponential tail above). Immutable after construction; Evaluate is thread-safe.
class StandardAtmosphere1976 {
 public:
  static constexpr double kMinAltitude = -5000.0;         //!< lower limit of the standard [m]
  static constexpr double kLayeredTopAltitude = 86000.0;  //!< top of the layered model [m]
  static constexpr double kTableTopAltitude = 1.0e6;      //!< top of the standard [m]
  static constexpr double kRatioStartAltitude = 80000.0;  //!< M/M0 < 1 above this [m]
  static constexpr int kLayerCount = 7;                   //!< layers below 86 km

  //! Base geopotential altitudes of the seven layers and the top, H_b [m'] (Table 4).
  static constexpr std::array<double, kLayerCount + 1> kLayerBaseGeopotential = {
      0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0};
  //! Molecular-scale temperature gradients L_M,b [K/m'] (Table 4).
  static constexpr std::array<double, kLayerCount> kLapseRate = {-6.5e-3, 0.0,     1.0e-3, 2.8e-3,
                                                                 0.0,     -2.8e-3, -2.0e-3};

  StandardAtmosphere1976();

  //! State at geometric altitude [m]. Throws std::invalid_argument if altitude is not finite and
  //! std::out_of_range if it is below kMinAltitude (-5000 m); both messages name the altitude.
  AtmosphereState Evaluate(double altitude) const;

  //! Molecular-scale temperature T_M,b [K] and pressure p_b [Pa] at the base of layer b
  //! (0 <= b <= kLayerCount; b = kLayerCount is the 84.852 km' top), chained from the sea-level
  //! values with the closed-form layer equations.
  double BaseTemperature(int layer) const;
  double BasePressure(int layer) const;
  //! The Table I altitudes from 86 km to 1000 km [m]: between two of them the upper part's ln p
  //! and M are single cubic pieces.
  const std::vector<double>& UpperTableAltitudes() const { return upper_altitude_; }

 private:
  AtmosphereState EvaluateLayered(double altitude) const;
  AtmosphereState EvaluateUpper(double altitude) const;

  std::array<double, kLayerCount + 1> base_temperature_{};  // T_M,b [K]
  std::array<double, kLayerCount + 1> base_pressure_{};     // p_b [Pa]
  std::vector<double> ratio_altitude_;                      // Table 8 nodes [m]
  std::vector<double> ratio_value_;                         // M / M0 [-]
  std::vector<double> ratio_slope_;                         // d(M/M0)/dh [1/m]
  std::vector<double> upper_altitude_;                      // Table I nodes [m]
  std::vector<double> upper_log_pressure_;                  // ln(p / 1 Pa)
  std::vector<double> upper_log_pressure_slope_;            // d ln p / dh [1/m]
  std::vector<double> upper_molar_mass_;                    // M [kg/kmol]
  std::vector<double> upper_molar_mass_slope_;              // dM/dh [kg/(kmol m)]
  AtmosphereState top_state_{};                             // state at kTableTopAltitude
};

}  // namespace titan::environment
