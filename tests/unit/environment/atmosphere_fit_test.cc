#include "common/environment/atmosphere_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/environment/standard_atmosphere.h"

namespace titan::environment {
namespace {

using ::testing::HasSubstr;

double Relative(double value, double reference) {
  return std::fabs(value - reference) / std::fabs(reference);
}

// One fit shared by the tests (construction is deterministic and cheap, ~1 ms).
const AtmosphereFit& Fit() {
  static const AtmosphereFit fit;
  return fit;
}

// Stated accuracy bounds of the fit against the exact model below 86 km (achieved, Report():
// p 4.1e-10, rho 3.3e-10, a 8.9e-12, T 1.8e-6 relative; the T error comes from the 80-86 km band,
// where T carries the piecewise-cubic M/M0 ratio that a single polynomial cannot follow exactly).
constexpr double kPressureBound = 1e-8;
constexpr double kDensityBound = 1e-8;
constexpr double kSpeedOfSoundBound = 1e-8;
constexpr double kTemperatureBound = 5e-6;
constexpr double kLogSlopeBound = 1e-10;            // [1/m], p, rho, a
constexpr double kTemperatureLogSlopeBound = 3e-8;  // [1/m]
// From 86 km to 1000 km (achieved: p 3.1e-13; rho and T 1.1e-6, a 5.6e-7, all in the 109-110 km
// band, where T's elliptical branch steepens towards its end at 110.9 km; elsewhere every
// quantity within 5e-10; slopes rho 8.3e-9, T 8.5e-9, a 4.2e-9 per m, there too).
constexpr double kUpperPressureBound = 1e-10;
constexpr double kUpperBound = 3e-6;               // rho, T, a
constexpr double kUpperLogSlopeBound = 3e-8;       // [1/m], rho, T, a
constexpr double kUpperAwayFrom110KmBound = 1e-9;  // every quantity, 120 km to 1000 km

TEST(AtmosphereFit, ReportMeetsStatedBoundsAbove86Km) {
  const AtmosphereFitReport r = Fit().Report(StandardAtmosphere1976::kLayeredTopAltitude);
  EXPECT_LT(r.pressure.max_relative_error, kUpperPressureBound);
  EXPECT_LT(r.pressure.max_log_slope_error, kLogSlopeBound);
  for (const FitError* e : {&r.density, &r.temperature, &r.speed_of_sound}) {
    EXPECT_LT(e->max_relative_error, kUpperBound);
    EXPECT_LT(e->max_log_slope_error, kUpperLogSlopeBound);
  }
  EXPECT_GT(r.density.max_relative_error, 1e-13);  // not vacuous
  const AtmosphereFitReport high = Fit().Report(120000.0);
  for (const FitError* e :
       {&high.pressure, &high.density, &high.temperature, &high.speed_of_sound}) {
    EXPECT_LT(e->max_relative_error, kUpperAwayFrom110KmBound);
  }
}

TEST(AtmosphereFit, ReportMeetsStatedBounds) {
  const AtmosphereFitReport r = Fit().Report(StandardAtmosphere1976::kMinAltitude,
                                             StandardAtmosphere1976::kLayeredTopAltitude);
  EXPECT_LT(r.pressure.max_relative_error, kPressureBound);
  EXPECT_LT(r.density.max_relative_error, kDensityBound);
  EXPECT_LT(r.speed_of_sound.max_relative_error, kSpeedOfSoundBound);
  EXPECT_LT(r.temperature.max_relative_error, kTemperatureBound);
  EXPECT_LT(r.pressure.max_log_slope_error, kLogSlopeBound);
  EXPECT_LT(r.density.max_log_slope_error, kLogSlopeBound);
  EXPECT_LT(r.speed_of_sound.max_log_slope_error, kLogSlopeBound);
  EXPECT_LT(r.temperature.max_log_slope_error, kTemperatureLogSlopeBound);
  // The report is not vacuous: a polynomial cannot match the layer formulas to rounding.
  EXPECT_GT(r.pressure.max_relative_error, 1e-15);
  EXPECT_GT(r.temperature.max_relative_error, 1e-12);
  // Where the errors occur lies inside the checked range.
  for (const FitError* e : {&r.temperature, &r.pressure, &r.density, &r.speed_of_sound}) {
    EXPECT_GE(e->altitude, r.check_min_altitude);
    EXPECT_LE(e->altitude, r.check_max_altitude);
  }
}

TEST(AtmosphereFit, ReportGridCoversTheFittedRange) {
  const AtmosphereFitReport r = Fit().Report();
  EXPECT_DOUBLE_EQ(r.check_min_altitude, -4998.75);
  EXPECT_DOUBLE_EQ(r.check_max_altitude, 999987.5);
  EXPECT_EQ(r.check_points, 36400u + 36560u);  // 2.5 m below 86 km, 25 m above
  const AtmosphereFitReport low = Fit().Report(-6000.0, 86000.0);
  EXPECT_DOUBLE_EQ(low.check_max_altitude, 85998.75);
  EXPECT_EQ(low.check_points, 36400u);
}

// The report's maximum is an upper bound of the error at other points too: 5000 pseudo-random
// altitudes (not on the check grid) never exceed the reported maxima by more than 10 percent.
TEST(AtmosphereFit, RandomAltitudesStayWithinReportedError) {
  const StandardAtmosphere1976 exact;
  const AtmosphereFitReport r = Fit().Report();
  unsigned state = 20240601u;
  for (int i = 0; i < 5000; ++i) {
    state = state * 1664525u + 1013904223u;
    const double h = i % 2 == 0 ? -5000.0 + 91000.0 * (state / 4294967296.0)
                                : 86000.0 + 914000.0 * (state / 4294967296.0);
    const AtmosphereState f = Fit().Evaluate(h);
    const AtmosphereState e = exact.Evaluate(h);
    ASSERT_LE(Relative(f.pressure, e.pressure), 1.1 * r.pressure.max_relative_error) << h;
    ASSERT_LE(Relative(f.density, e.density), 1.1 * r.density.max_relative_error) << h;
    ASSERT_LE(Relative(f.temperature, e.temperature), 1.1 * r.temperature.max_relative_error) << h;
    ASSERT_LE(Relative(f.speed_of_sound, e.speed_of_sound),
              1.1 * r.speed_of_sound.max_relative_error)
        << h;
  }
}

// Published values carry through the fit: Table 4 / Table I rows (as in the exact-model test)
// within 1e-4 relative.
TEST(AtmosphereFit, ReproducesPublishedTableValues) {
  struct Row {
    double altitude, temperature, pressure, density;
  };
  const Row rows[] = {
      {0.0, 288.15, 101325.0, 1.2250},         {5000.0, 255.676, 5.4048e4, 7.3643e-1},
      {25000.0, 221.552, 2.5492e3, 4.0084e-2}, {40000.0, 250.350, 2.8714e2, 3.9957e-3},
      {60000.0, 247.021, 2.1958e1, 3.0968e-4}, {80000.0, 198.639, 1.0524e0, 1.8458e-5},
  };
  for (const Row& row : rows) {
    const AtmosphereState s = Fit().Evaluate(row.altitude);
    SCOPED_TRACE("h = " + std::to_string(row.altitude));
    EXPECT_LT(Relative(s.temperature, row.temperature), 1e-4);
    EXPECT_LT(Relative(s.pressure, row.pressure), 1e-4);
    EXPECT_LT(Relative(s.density, row.density), 1e-4);
  }
  EXPECT_NEAR(Fit().Evaluate(0.0).speed_of_sound, 340.294, 5e-4);
}

// Band joins: the standard's layer bases, 80 km, 86 km and the Table I altitudes above are
// joins; C0 at every join but 86 km (the report's jump; at 86 km the standard's own step), ln p
// C1 at every join, and at each join the fit's one-sided slopes of all four quantities match the
// exact model's one-sided slopes (so the exact slope breaks at layer bases are reproduced and
// there are none elsewhere): to 1e-12 relative below 86 km; above, the band-end slopes are the
// exact model's 1e-6 m inside the band, and near 110 km, where T's curvature is large, that
// offset shows at 2e-10 (1e-9 asserted).
TEST(AtmosphereFit, JoinsAreContinuousAndReproduceExactSlopeBreaks) {
  const StandardAtmosphere1976 exact;
  const std::vector<double>& edges = Fit().BandEdges();
  ASSERT_EQ(edges.size(), 20u + 86u);
  EXPECT_DOUBLE_EQ(edges.front(), StandardAtmosphere1976::kMinAltitude);
  EXPECT_DOUBLE_EQ(edges.back(), StandardAtmosphere1976::kTableTopAltitude);
  for (double h : exact.UpperTableAltitudes()) {
    EXPECT_NE(std::find(edges.begin(), edges.end(), h), edges.end()) << h;
  }
  for (int b = 1; b < StandardAtmosphere1976::kLayerCount; ++b) {
    const double base = GeometricAltitude(StandardAtmosphere1976::kLayerBaseGeopotential[b]);
    EXPECT_NE(std::find(edges.begin(), edges.end(), base), edges.end()) << base;
  }
  EXPECT_NE(std::find(edges.begin(), edges.end(), 80000.0), edges.end());
  EXPECT_LT(Fit().Report().max_join_relative_jump, 1e-13);

  const double offset = 1e-6;  // [m], slope change over it is < 1e-15 / m relative
  for (std::size_t i = 1; i + 1 < edges.size(); ++i) {
    SCOPED_TRACE("join at " + std::to_string(edges[i]));
    if (edges[i] == StandardAtmosphere1976::kLayeredTopAltitude) continue;  // the standard's step
    const double bound = edges[i] < StandardAtmosphere1976::kLayeredTopAltitude ? 1e-12 : 1e-9;
    const AtmosphereState fl = Fit().Evaluate(edges[i] - offset);
    const AtmosphereState fr = Fit().Evaluate(edges[i] + offset);
    const AtmosphereState el = exact.Evaluate(edges[i] - offset);
    const AtmosphereState er = exact.Evaluate(edges[i] + offset);
    EXPECT_LT(std::fabs(fl.dpressure_dh / fl.pressure - fr.dpressure_dh / fr.pressure), 1e-13);
    EXPECT_LT(std::fabs(fl.dtemperature_dh - el.dtemperature_dh) / el.temperature, bound);
    EXPECT_LT(std::fabs(fr.dtemperature_dh - er.dtemperature_dh) / er.temperature, bound);
    EXPECT_LT(std::fabs(fl.ddensity_dh - el.ddensity_dh) / el.density, bound);
    EXPECT_LT(std::fabs(fr.ddensity_dh - er.ddensity_dh) / er.density, bound);
    EXPECT_LT(std::fabs(fl.dspeed_of_sound_dh - el.dspeed_of_sound_dh) / el.speed_of_sound, bound);
    EXPECT_LT(std::fabs(fr.dspeed_of_sound_dh - er.dspeed_of_sound_dh) / er.speed_of_sound, bound);
  }
}

// The fit's derivatives are the analytic derivatives of its polynomials: central differences of
// the fit itself (step 0.05 m, probes at least 1 m from a join) agree to 1e-6 |d| + 1e-10 |q|/m
// (difference truncation and rounding are below 1e-13 |q| / m).
TEST(AtmosphereFit, DerivativesMatchCentralDifferencesOfTheFit) {
  std::vector<double> altitudes;
  const std::vector<double>& edges = Fit().BandEdges();
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    altitudes.push_back(edges[i] + 1.0);
    altitudes.push_back(0.5 * (edges[i] + edges[i + 1]));
    altitudes.push_back(edges[i + 1] - 1.0);
  }
  const double step = 0.05;
  const auto check = [](double analytic, double plus, double minus, double value, double step,
                        const char* name) {
    const double fd = (plus - minus) / (2.0 * step);
    EXPECT_LE(std::fabs(fd - analytic), 1e-6 * std::fabs(analytic) + 1e-10 * std::fabs(value))
        << name << ": analytic " << analytic << ", central difference " << fd;
  };
  for (double h : altitudes) {
    SCOPED_TRACE("h = " + std::to_string(h));
    const AtmosphereState s = Fit().Evaluate(h);
    const AtmosphereState up = Fit().Evaluate(h + step);
    const AtmosphereState down = Fit().Evaluate(h - step);
    check(s.dtemperature_dh, up.temperature, down.temperature, s.temperature, step, "dT/dh");
    check(s.dpressure_dh, up.pressure, down.pressure, s.pressure, step, "dp/dh");
    check(s.ddensity_dh, up.density, down.density, s.density, step, "drho/dh");
    check(s.dspeed_of_sound_dh, up.speed_of_sound, down.speed_of_sound, s.speed_of_sound, step,
          "da/dh");
  }
}

// At and above 1000 km the fit hands over to the exact model (bit-identical states).
TEST(AtmosphereFit, HandsOverToExactModelAbove1000Km) {
  const StandardAtmosphere1976 exact;
  for (double h : {1.0e6, 1.2e6, 1.5e6}) {
    const AtmosphereState f = Fit().Evaluate(h);
    const AtmosphereState e = exact.Evaluate(h);
    EXPECT_EQ(f.temperature, e.temperature) << h;
    EXPECT_EQ(f.pressure, e.pressure) << h;
    EXPECT_EQ(f.density, e.density) << h;
    EXPECT_EQ(f.speed_of_sound, e.speed_of_sound) << h;
    EXPECT_EQ(f.ddensity_dh, e.ddensity_dh) << h;
  }
  // 86 km, where the standard's two parts meet: the fit's limit from below equals its value at
  // 86 km (the upper part's) within the standard's own step there.
  const AtmosphereState below = Fit().Evaluate(std::nextafter(86000.0, 0.0));
  const AtmosphereState above = Fit().Evaluate(86000.0);
  EXPECT_LT(Relative(below.pressure, above.pressure), 1e-12);
  EXPECT_LT(Relative(below.density, above.density), 1e-12);
  EXPECT_LT(Relative(below.temperature, above.temperature), 1e-6);  // the standard's T7 step
}

TEST(AtmosphereFit, InvalidAltitudesThrowNamingTheAltitude) {
  EXPECT_THAT([] { Fit().Evaluate(-5001.0); },
              ::testing::ThrowsMessage<std::out_of_range>(HasSubstr("altitude -5001 m")));
  EXPECT_THAT([] { Fit().Evaluate(std::numeric_limits<double>::quiet_NaN()); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("altitude")));
  try {
    Fit().Evaluate(std::numeric_limits<double>::infinity());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("must be finite, got inf"));
  }
  EXPECT_NO_THROW(Fit().Evaluate(-5000.0));
}

// --- The top (AtmosphereTop).

const AtmosphereFit& TopFit() {
  static const AtmosphereFit fit(StandardAtmosphere1976(), AtmosphereTop{120.0e3, 140.0e3});
  return fit;
}

TEST(AtmosphereTop, BelowTheFadeTheFitIsUnchangedBitForBit) {
  for (double h : {-4000.0, 0.0, 11000.0, 50000.0, 86000.0, 100000.0, 119999.0, 120000.0}) {
    const AtmosphereState a = Fit().Evaluate(h);
    const AtmosphereState b = TopFit().Evaluate(h);
    EXPECT_EQ(a.pressure, b.pressure) << h;
    EXPECT_EQ(a.density, b.density) << h;
    EXPECT_EQ(a.dpressure_dh, b.dpressure_dh) << h;
    EXPECT_EQ(a.ddensity_dh, b.ddensity_dh) << h;
    EXPECT_EQ(a.temperature, b.temperature) << h;
    EXPECT_EQ(Fit().DensityCurvature(h), TopFit().DensityCurvature(h)) << h;
  }
}

TEST(AtmosphereTop, AtAndAboveTheTopThereIsNoAirButTheTemperatureStays) {
  for (double h : {140000.0, 140000.5, 200000.0, 999000.0, 1200000.0}) {
    const AtmosphereState a = Fit().Evaluate(h);
    const AtmosphereState b = TopFit().Evaluate(h);
    EXPECT_GT(a.density, 0.0) << h;
    EXPECT_EQ(b.density, 0.0) << h;
    EXPECT_EQ(b.pressure, 0.0) << h;
    EXPECT_EQ(b.ddensity_dh, 0.0) << h;
    EXPECT_EQ(b.dpressure_dh, 0.0) << h;
    EXPECT_EQ(TopFit().DensityCurvature(h), 0.0) << h;
    EXPECT_EQ(a.temperature, b.temperature) << h;
    EXPECT_EQ(a.speed_of_sound, b.speed_of_sound) << h;
  }
}

TEST(AtmosphereTop, TheFadeIsTheQuinticSmoothstepOfTheFit) {
  // Halfway the factor is exactly 1/2; at a quarter 1 - S(1/4) = 1 - 0.103515625.
  for (const auto& [h, factor] : {std::pair{130000.0, 0.5}, std::pair{125000.0, 0.896484375}}) {
    const AtmosphereState a = Fit().Evaluate(h);
    const AtmosphereState b = TopFit().Evaluate(h);
    EXPECT_NEAR(b.density / a.density, factor, 1e-15) << h;
    EXPECT_NEAR(b.pressure / a.pressure, factor, 1e-15) << h;
  }
}

TEST(AtmosphereTop, DensityAndPressureAreTwiceContinuouslyDifferentiableThroughTheFade) {
  // The slopes against central differences of the values inside the fade and astride both of
  // its ends; the curvature against central differences of the slopes away from the fit's own
  // band joins (every 5 km here), where the fit itself is only C1.
  const AtmosphereFit& fit = TopFit();
  const double d = 0.5;    // [m]
  const double dv = 0.01;  // [m], small enough for the fit's curvature steps at its joins
  for (double h : {120000.0, 120000.25, 123456.0, 130000.0, 137000.0, 139999.75, 140000.0}) {
    const AtmosphereState up = fit.Evaluate(h + dv);
    const AtmosphereState down = fit.Evaluate(h - dv);
    const AtmosphereState at = fit.Evaluate(h);
    EXPECT_NEAR((up.density - down.density) / (2.0 * dv), at.ddensity_dh,
                1e-9 * Fit().Evaluate(h).density)
        << h;
    EXPECT_NEAR((up.pressure - down.pressure) / (2.0 * dv), at.dpressure_dh,
                1e-9 * Fit().Evaluate(h).pressure)
        << h;
  }
  for (double h : {121234.5, 123456.0, 127777.0, 132222.0, 137000.0, 139000.0}) {
    const double slope_up = fit.Evaluate(h + d).ddensity_dh;
    const double slope_down = fit.Evaluate(h - d).ddensity_dh;
    EXPECT_NEAR((slope_up - slope_down) / (2.0 * d), fit.DensityCurvature(h),
                1e-12 * Fit().Evaluate(h).density)
        << h;
  }
  // The ends are met with zero slope and curvature of the factor: just inside them the values
  // are within the fit's own to second order.
  const double h0 = 120000.0 + 1.0;
  EXPECT_NEAR(TopFit().Evaluate(h0).density / Fit().Evaluate(h0).density, 1.0, 1e-11);
  const double h1 = 140000.0 - 1.0;
  EXPECT_LT(TopFit().Evaluate(h1).density / Fit().Evaluate(h1).density, 1e-11);
}

TEST(AtmosphereTop, InvalidTopsAreRejectedNamingTheField) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto message = [](AtmosphereTop top) {
    try {
      AtmosphereFit fit(StandardAtmosphere1976(), top);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message({140000.0, 120000.0}), HasSubstr("fade_start must be below top"));
  EXPECT_THAT(message({130000.0, 130000.0}), HasSubstr("fade_start must be below top"));
  EXPECT_THAT(message({120000.0, inf}), HasSubstr("both finite or both +inf"));
  EXPECT_THAT(message({inf, 140000.0}), HasSubstr("both finite or both +inf"));
  EXPECT_THAT(message({nan, 140000.0}), HasSubstr("AtmosphereTop.fade_start"));
  EXPECT_THAT(message({120000.0, nan}), HasSubstr("AtmosphereTop.top"));
  EXPECT_THAT(message({-inf, 140000.0}), HasSubstr("AtmosphereTop.fade_start"));
  EXPECT_THAT(message({-6000.0, 140000.0}), HasSubstr("at least -5000 m"));
  EXPECT_EQ(message({inf, inf}), "no exception");
  EXPECT_EQ(message({120000.0, 140000.0}), "no exception");
}

TEST(AtmosphereTop, TheReportIsOfTheFitWithoutItsTop) {
  const AtmosphereFitReport a = Fit().Report(100000.0, 200000.0);
  const AtmosphereFitReport b = TopFit().Report(100000.0, 200000.0);
  EXPECT_EQ(a.density.max_relative_error, b.density.max_relative_error);
  EXPECT_EQ(a.pressure.max_relative_error, b.pressure.max_relative_error);
  EXPECT_LT(b.density.max_relative_error, 1e-5);
}

}  // namespace
}  // namespace titan::environment
