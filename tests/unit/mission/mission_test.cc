#include "common/mission/mission.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/environment/wgs84.h"
#include "common/math/spline_fit.h"
#include "common/mission/csv_table.h"
#include "common/util/json.h"
#include "tests/unit/mission/temp_mission.h"

namespace titan::mission {
namespace {

namespace fs = std::filesystem;
using testing::AllOf;
using testing::HasSubstr;
using vehicle::Configuration;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG0 = 9.80665;
constexpr double kLb = 0.45359237;
constexpr double kNmi = 1852.0;

using testing_support::BundledDir;

// The bundled mission, loaded once for the read-only tests.
const Mission& Bundled() {
  static const Mission mission = LoadMission(BundledDir());
  return mission;
}

// The bundled mission copied to a temporary directory; LoadError loads the whole mission.
class TempMission : public testing_support::TempMissionDir {
 public:
  // The message of the std::invalid_argument LoadMission throws ("no exception" if none).
  std::string LoadError() const {
    try {
      LoadMission(dir());
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  }
};

// `object` without member `key`.
util::Json Without(const util::Json& object, const std::string& key) {
  util::Json out = util::Json::Object();
  for (std::size_t i = 0; i < object.size(); ++i) {
    if (object.key(i) != key) out[object.key(i)] = object.value(i);
  }
  return out;
}

util::Json Quantity(double value, const char* unit) {
  util::Json q = util::Json::Object();
  q["value"] = value;
  q["unit"] = unit;
  return q;
}

// Index of the event named `name` in mission.json's events array.
std::size_t EventIndex(const util::Json& mission, const std::string& name) {
  const util::Json& events = mission.at("events");
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (events.at(i).at("name").AsString() == name) return i;
  }
  ADD_FAILURE() << "no event " << name;
  return 0;
}

// ---- The bundled mission -------------------------------------------------------------------

TEST(Mission, BundledMissionLoads) {
  const Mission& m = Bundled();
  EXPECT_EQ(m.vehicle().name(), "Titan IV-A class, representative");
  EXPECT_EQ(m.vehicle().srm().count(), 2);
  EXPECT_EQ(m.vehicle().stage(0).engines.size(), 2u);
  EXPECT_EQ(m.vehicle().stage(1).engines.size(), 1u);
  for (int k = 0; k < kEventCount; ++k) {
    EXPECT_EQ(static_cast<int>(m.events()[static_cast<std::size_t>(k)].id), k);
  }
  EXPECT_EQ(m.directory(), BundledDir());
  // 2 SRM fits + 9 mass-property fits for each of the 4 configurations.
  EXPECT_EQ(m.fit_reports().size(), 2u + 4u * 9u);
}

TEST(Mission, LiftoffMassIsTheSumOfThePartsAndNearThePublicFigure) {
  const vehicle::Vehicle& v = Bundled().vehicle();
  double sum = 2.0 * (v.srm().propellant_mass() + v.srm().inert_mass());
  for (int k = 0; k < 2; ++k) sum += v.stage(k).dry_mass + v.stage(k).propellant_load;
  sum += v.fairing_mass() + v.payload().mass;
  EXPECT_DOUBLE_EQ(v.liftoff_mass(), sum);
  EXPECT_DOUBLE_EQ(v.full_mass(Configuration::kStage0), sum);
  // titan4-public-data.md: liftoff mass IV-A ~1.9 Mlb (~862 t); within 1 %.
  EXPECT_NEAR(v.liftoff_mass(), 862000.0, 8620.0);
  // The mass-properties tables start at the configurations' full masses with the payload they
  // were built with (the flown payload differs by the calibration, corrected at load).
  const double payload_correction = v.payload().table_mass - v.payload().mass;
  for (int c = 0; c < vehicle::kConfigurationCount; ++c) {
    const auto cfg = static_cast<Configuration>(c);
    EXPECT_NEAR(v.model(cfg).mass_properties.mass_max(), v.full_mass(cfg) + payload_correction,
                1e-6)
        << vehicle::ConfigurationName(cfg);
  }
  EXPECT_DOUBLE_EQ(v.srm_inert_pair_mass(), 2.0 * v.srm().inert_mass());
  EXPECT_DOUBLE_EQ(v.stage1_jettison_mass(), v.stage(0).dry_mass + v.stage(0).residual);
}

TEST(Mission, SrmImpulseOverPropellantIsIspTimesG0) {
  const vehicle::SolidRocketMotors& srm = Bundled().vehicle().srm();
  const double t_end = srm.burn_time();
  const double impulse = srm.thrust_fit().Integral(0.0, t_end);
  const double propellant = srm.flow_fit().Integral(0.0, t_end);
  // The table rows satisfy flow = thrust / (Isp g0) to their printed digits; the fits share
  // the knots, so the ratio of the integrals matches to ~1e-7 (measured 1.00000000).
  EXPECT_NEAR(impulse / propellant / (srm.isp_vac() * kG0), 1.0, 1e-6);
  // And each integral matches the file's propellant mass within 0.01 % (fit area difference
  // measured -5.2e-4 %).
  EXPECT_NEAR(propellant, srm.propellant_mass(), 1e-4 * srm.propellant_mass());
  EXPECT_NEAR(impulse, srm.propellant_mass() * srm.isp_vac() * kG0,
              1e-4 * srm.propellant_mass() * srm.isp_vac() * kG0);
}

TEST(Mission, CoreStageFlowsTimesBurnTimesArePropellants) {
  const vehicle::Vehicle& v = Bundled().vehicle();
  // Paper Table 4, six-DOF TOP: stage I 116.975 s -> 310.046 s, stage II 310.046 -> 531.005 s.
  const double burn1 = 310.046 - 116.975;
  const double burn2 = 531.005 - 310.046;
  const vehicle::Stage& s1 = v.stage(0);
  // The chamber thrust is printed to 0.1 N: flow error 1e-7 relative, 0.02 kg over the burn.
  EXPECT_NEAR(s1.total_flow() * burn1, s1.depletable_propellant(), 0.1);
  EXPECT_NEAR(s1.depletion_burn_time(), burn1, 1e-5);
  for (const vehicle::LiquidEngine& e : s1.engines) {
    EXPECT_DOUBLE_EQ(e.thrust_vac(), e.flow() * e.isp_vac() * kG0);
  }
  // Stage II burns to cutoff: load - residual - reserve - the expected margin (Table 6).
  const vehicle::Stage& s2 = v.stage(1);
  const double burnt2 =
      s2.propellant_load - s2.residual - s2.reserve - Bundled().propellant_margin().expected;
  EXPECT_NEAR(s2.total_flow() * burn2, burnt2, 0.1);
  // Vacuum thrusts near the public figures (titan4-public-data.md): stage I 2.44 MN, stage II
  // 467 kN, within 3 %.
  EXPECT_NEAR(s1.total_thrust_vac(), 2.44e6, 0.03 * 2.44e6);
  EXPECT_NEAR(s2.total_thrust_vac(), 467e3, 0.03 * 467e3);
}

TEST(Mission, SeaLevelThrustIsVacuumMinusAmbientPressureTimesExitArea) {
  const vehicle::Vehicle& v = Bundled().vehicle();
  for (int k = 0; k < 2; ++k) {
    for (const vehicle::LiquidEngine& e : v.stage(k).engines) {
      EXPECT_DOUBLE_EQ(e.Thrust(101325.0).thrust, e.thrust_vac() - 101325.0 * e.exit_area());
      EXPECT_DOUBLE_EQ(e.sea_level_thrust(), e.thrust_vac() - 101325.0 * e.exit_area());
    }
  }
  // The exit areas were derived from the public sea-level Isp (titan4-public-data.md: LR87
  // 250 s, LR91 160 s) and are printed to 1e-4 m^2: within 0.01 s.
  EXPECT_NEAR(v.stage(0).engines[0].sea_level_isp(), 250.0, 0.01);
  EXPECT_NEAR(v.stage(1).engines[0].sea_level_isp(), 160.0, 0.01);
  // SRM: at the mean vacuum thrust the sea-level Isp is the public 245 s (exit area to 1e-3).
  const vehicle::SolidRocketMotors& srm = v.srm();
  const double mean = srm.thrust_fit().Integral(0.0, srm.burn_time()) / srm.burn_time();
  EXPECT_NEAR(srm.isp_vac() * (mean - 101325.0 * srm.exit_area()) / mean, 245.0, 0.01);
  const vehicle::EngineThrust e = srm.MotorThrust(0, 50.0, 101325.0);
  EXPECT_NEAR(e.thrust, srm.Thrust(50.0).thrust_vac - 101325.0 * srm.exit_area(), 1e-6);
}

TEST(Mission, SrmFitMeetsThePaperTable2RowAndUsesTheKnotReduction) {
  const vehicle::Vehicle& v = Bundled().vehicle();
  // Paper Table 2, "Stage 0, SRM": SSE 2.861E-4, max. deviation 2.860E-1 %, area -2.274E-2 %.
  const math::FitReport& thrust = v.fit_report("stage0 srm thrust");
  EXPECT_EQ(thrust.knots_or_terms, 44u);
  EXPECT_LT(thrust.sum_squared_errors, 2.861e-4);
  EXPECT_LT(thrust.max_deviation_percent, 2.860e-1);
  EXPECT_LT(std::abs(thrust.area_difference_percent), 2.274e-2);
  // The stored knots are exactly what the knot reduction picks for the bundled table.
  const CsvTable table = CsvTable::Read(BundledDir() + "/srm_thrust.csv");
  const std::vector<double> knots =
      math::ChooseKnots(table.Column("time_s"), table.Column("thrust_vac_N"), 44);
  EXPECT_EQ(v.srm().thrust_fit().knots(), knots);
  // Ignition and burnout: zero outside the burn, within a few hundred newtons of zero at its
  // ends (8 MN peak), never negative.
  EXPECT_EQ(v.SrmThrust(-0.5).thrust_vac, 0.0);
  EXPECT_EQ(v.SrmThrust(122.5).thrust_vac, 0.0);
  for (double t = 0.0; t <= 122.0; t += 0.005) ASSERT_GE(v.SrmThrust(t).thrust_vac, 0.0) << t;
  EXPECT_LT(v.SrmThrust(0.0).thrust_vac, 1000.0);
  EXPECT_LT(v.SrmThrust(122.0).thrust_vac, 1000.0);
}

TEST(Mission, MassPropertyFitsMeetTheirStatedAccuracy) {
  const vehicle::Vehicle& v = Bundled().vehicle();
  // Stated in docs/models-vehicle.md: stage 0 columns within 0.35 % of their maximum (the
  // table has a slope break where the SRM propellant is gone and stage I starts to drain; the
  // polynomial is worst there), the core configurations within 0.02 %. Measured: stage 0 x_cg
  // 0.204 %, ixx 0.321 %, iyz 2.6e-4 %; core configurations at most 1.03e-2 %.
  for (int c = 0; c < vehicle::kConfigurationCount; ++c) {
    const auto cfg = static_cast<Configuration>(c);
    const double bound = cfg == Configuration::kStage0 ? 0.35 : 0.02;
    for (int k = 0; k < vehicle::kMassPropertyColumnCount; ++k) {
      const std::string label =
          std::string(vehicle::ConfigurationName(cfg)) + " " + vehicle::MassPropertyColumnName(k);
      const math::FitReport& r = v.fit_report(label);
      EXPECT_LT(r.max_deviation_percent, bound) << label;
      EXPECT_LT(std::abs(r.area_difference_percent), 0.05) << label;
    }
  }
  // The paper's Table 2 polynomial rows: stage 0 x_cg 1.041E-2 %, I_xx 2.370 %, I_yz 0.8391 %
  // max. deviation. Ixx and Iyz fit better here; x_cg does not (the slope break above).
  EXPECT_LT(v.fit_report("stage0 ixx").max_deviation_percent, 2.370);
  EXPECT_LT(v.fit_report("stage0 iyz").max_deviation_percent, 0.8391);
  EXPECT_EQ(v.fit_report("stage0 x_cg").knots_or_terms, 11u);  // degree 10
  EXPECT_THAT(v.fit_report("stage0 x_cg").Format("Stage 0, x_cg"),
              HasSubstr("Sum of squared errors"));
}

TEST(Mission, MassPropertyDerivativesMatchCentralDifferences) {
  const vehicle::Vehicle& v = Bundled().vehicle();
  for (int c = 0; c < vehicle::kConfigurationCount; ++c) {
    const auto cfg = static_cast<Configuration>(c);
    const auto& mp = v.model(cfg).mass_properties;
    for (double f : {0.2, 0.5, 0.8}) {
      const double m = mp.mass_min() + f * (mp.mass_max() - mp.mass_min());
      // h = 1 kg on masses of 1e4-1e6 kg: polynomial truncation (h/range)^2 ~1e-8 relative of
      // the slope; round-off 1e-16 |I| / h ~1e-9 of |I| (|dI/dm| ~ |I| / range). Tolerance
      // 1e-5 relative to the largest element.
      const double h = 1.0;
      const vehicle::MassProperties p = v.MassPropertiesAt(cfg, m);
      const vehicle::MassProperties hi = v.MassPropertiesAt(cfg, m + h);
      const vehicle::MassProperties lo = v.MassPropertiesAt(cfg, m - h);
      const Eigen::Matrix3d di = (hi.inertia_B - lo.inertia_B) / (2 * h);
      const Eigen::Vector3d dc = (hi.cg_B - lo.cg_B) / (2 * h);
      EXPECT_LT((p.d_inertia_d_mass - di).cwiseAbs().maxCoeff(), 1e-5 * di.cwiseAbs().maxCoeff())
          << vehicle::ConfigurationName(cfg) << " " << m;
      EXPECT_LT((p.d_cg_d_mass - dc).cwiseAbs().maxCoeff(), 1e-5 * dc.cwiseAbs().maxCoeff())
          << vehicle::ConfigurationName(cfg) << " " << m;
      // Physical: positive definite and symmetric.
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p.inertia_B).eigenvalues()[0], 0.0);
      EXPECT_EQ(p.inertia_B, p.inertia_B.transpose());
    }
  }
  // Burning SRM propellant moves the stage 0 cg forward (d x_cg / dm < 0): the grain's cg
  // (x = 14.5 m) lies aft of the stack's (15.7 m at liftoff).
  EXPECT_LT(v.MassPropertiesAt(Configuration::kStage0, 600000.0).d_cg_d_mass.x(), 0.0);
}

TEST(Mission, CentreOfPressureIsAheadOfTheCgInStage0OverTheMachRange) {
  const vehicle::Vehicle& v = Bundled().vehicle();
  const auto& mp = v.model(Configuration::kStage0).mass_properties;
  double min_margin = 1e9;
  for (double mach = 0.0; mach <= 10.0; mach += 0.05) {
    for (double alpha : {-10.0, -4.0, -0.5, 0.0, 0.5, 4.0, 10.0}) {
      for (double beta : {-10.0, 0.0, 2.0, 10.0}) {
        const vehicle::AeroCoefficients a =
            v.Aerodynamics(Configuration::kStage0, mach, alpha * kDeg, beta * kDeg);
        for (double m = mp.mass_min(); m <= mp.mass_max(); m += 20000.0) {
          const double x_cg = v.MassPropertiesAt(Configuration::kStage0, m).cg_B.x();
          min_margin = std::min({min_margin, a.x_cp_normal.value - x_cg, a.x_cp_side.value - x_cg});
        }
      }
    }
  }
  // Unstable by several metres everywhere (measured minimum 8.28 m, at Mach 5.1 with alpha =
  // beta = -10 deg and the lightest stack).
  EXPECT_GT(min_margin, 5.0);
}

TEST(Mission, AerodynamicDerivativesMatchCentralDifferences) {
  const vehicle::Vehicle& v = Bundled().vehicle();
  // Points inside grid cells (not on knots, where the tensor PCHIP is only one-sided
  // differentiable). h = 1e-6 (Mach, rad): truncation h^2 |f'''| with |f'''| < 1e3 and
  // round-off 1e-16 * 40 m / h = 4e-9 for the cp stations; tolerance 1e-6 absolute plus 1e-6
  // relative.
  const double points[][3] = {{0.33, 0.9 * kDeg, -0.4 * kDeg},
                              {1.07, 2.1 * kDeg, 1.3 * kDeg},
                              {2.7, -4.4 * kDeg, 7.7 * kDeg}};
  for (int c = 0; c < vehicle::kConfigurationCount; ++c) {
    const auto cfg = static_cast<Configuration>(c);
    for (const auto& p : points) {
      const vehicle::AeroCoefficients a = v.Aerodynamics(cfg, p[0], p[1], p[2]);
      const double h = 1e-6;
      const auto at = [&](double dm, double da, double db) {
        return v.Aerodynamics(cfg, p[0] + dm, p[1] + da, p[2] + db);
      };
      const auto hm = at(h, 0, 0), lm = at(-h, 0, 0);
      const auto ha = at(0, h, 0), la = at(0, -h, 0);
      const auto hb = at(0, 0, h), lb = at(0, 0, -h);
      for (int id = 0; id < vehicle::kAeroCoefficientCount; ++id) {
        const vehicle::AeroValue& g = a[id];
        const double fm = (hm[id].value - lm[id].value) / (2 * h);
        const double fa = (ha[id].value - la[id].value) / (2 * h);
        const double fb = (hb[id].value - lb[id].value) / (2 * h);
        const std::string what =
            std::string(vehicle::ConfigurationName(cfg)) + " " + vehicle::AeroCoefficientName(id);
        EXPECT_NEAR(g.d_mach, fm, 1e-6 + 1e-6 * std::abs(fm)) << what;
        EXPECT_NEAR(g.d_alpha, fa, 1e-6 + 1e-6 * std::abs(fa)) << what;
        EXPECT_NEAR(g.d_beta, fb, 1e-6 + 1e-6 * std::abs(fb)) << what;
      }
    }
  }
}

TEST(Mission, AerodynamicsFollowTheSignConventionsAndTheSourceData) {
  const vehicle::Vehicle& v = Bundled().vehicle();
  const double a = 2.0 * kDeg;
  const vehicle::AeroCoefficients c = v.Aerodynamics(Configuration::kStage0, 1.0, a, 0.0);
  EXPECT_GT(c.normal.value, 0.0);  // C_N > 0 for alpha > 0 (force along -Z_B)
  EXPECT_GT(c.normal.d_alpha, 0.0);
  EXPECT_NEAR(c.side.value, 0.0, 1e-12);
  const vehicle::AeroCoefficients s = v.Aerodynamics(Configuration::kStage0, 1.0, 0.0, a);
  EXPECT_LT(s.side.value, 0.0);  // C_Y < 0 for beta > 0
  EXPECT_NEAR(s.normal.value, 0.0, 1e-12);
  // Atlas SLV-3D C_A (titan4-public-data.md) at its own Mach points, unchanged on the stack's
  // 36 m^2 reference area: exact at the nodes.
  const double mach[] = {0.0, 0.5, 0.9, 1.0, 1.1, 1.4, 2.0, 2.5, 3.5, 6.0};
  const double ca[] = {.373, .345, .481, .725, .773, .665, .459, .374, .303, .259};
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR(v.Aerodynamics(Configuration::kStage0, mach[k], 0.0, 0.0).axial.value, ca[k], 1e-12)
        << mach[k];
  }
  // C_N_alpha of the linear part (small alpha): 0.056/deg at M 0.5, 0.074 at M 1, 0.080 at M 5.
  // At 1 deg the crossflow term adds C_cross sin^2(1 deg) = 7 * 3.05e-4 = 2.1e-3.
  const double slopes[][2] = {{0.5, 0.056}, {1.0, 0.074}, {5.0, 0.080}};
  for (const auto& [m, cna] : slopes) {
    const double cn = v.Aerodynamics(Configuration::kStage0, m, 1.0 * kDeg, 0.0).normal.value;
    EXPECT_NEAR(cn, cna * std::sin(1.0 * kDeg) / kDeg + 7.0 * std::pow(std::sin(kDeg), 2), 1e-5)
        << m;
  }
  EXPECT_DOUBLE_EQ(v.model(Configuration::kStage0).aerodynamics.reference().area, 36.0);
  EXPECT_NEAR(v.model(Configuration::kStage2).aerodynamics.reference().area, 7.306, 1e-12);
  // Roll moment of the stack only with combined alpha and beta (D2 symmetry), zero for the core.
  EXPECT_EQ(v.Aerodynamics(Configuration::kStage0, 1.0, a, 0.0).roll.value, 0.0);
  EXPECT_GT(v.Aerodynamics(Configuration::kStage0, 1.0, a, a).roll.value, 0.0);
  EXPECT_EQ(v.Aerodynamics(Configuration::kStage1, 1.0, a, a).roll.value, 0.0);
  EXPECT_TRUE(
      v.model(Configuration::kStage1).aerodynamics.table(vehicle::kRollMoment).axes().empty());
  EXPECT_EQ(v.model(Configuration::kStage0).aerodynamics.table(vehicle::kAxialForce).axes(),
            std::vector<int>{vehicle::kMach});
}

TEST(Mission, EventsCarryTheirTriggerParameters) {
  const Mission& m = Bundled();
  // Paper Table 4 times.
  EXPECT_EQ(m.event(EventId::kGoInertial).time, -4.0);
  EXPECT_EQ(m.event(EventId::kSrmIgnition).time, 0.0);
  EXPECT_EQ(m.event(EventId::kRollStart).time, 6.0);
  EXPECT_EQ(m.event(EventId::kRollEnd).time, 9.0);
  EXPECT_EQ(m.event(EventId::kPitchYawStart).time, 10.0);
  EXPECT_EQ(m.event(EventId::kLoadReliefStart).time, 25.0);
  EXPECT_EQ(m.event(EventId::kLoadReliefEnd).time, 85.0);
  EXPECT_EQ(m.event(EventId::kStage1GuidanceStart).time, 131.0);
  EXPECT_EQ(m.event(EventId::kStage2GuidanceStart).time, 315.0);
  EXPECT_EQ(m.event(EventId::kMaxQ).trigger, EventTrigger::kMaxDynamicPressure);
  const EventSpec& staging = m.event(EventId::kStage0Staging);
  EXPECT_EQ(staging.trigger, EventTrigger::kAxialAccelerationBelow);
  EXPECT_DOUBLE_EQ(staging.threshold, 1.3 * kG0);
  EXPECT_EQ(staging.armed_after_time, 100.0);
  // Delays from Table 4 (TOP column): 116.975 - 116.895, 125.081 - 116.895, 310.735 - 310.046,
  // 540.095 - 531.005, rounded.
  const EventSpec& ign = m.event(EventId::kStage1Ignition);
  EXPECT_EQ(ign.reference, EventId::kStage0Staging);
  EXPECT_NEAR(ign.delay, 116.975 - 116.895, 1e-9);
  EXPECT_NEAR(m.event(EventId::kSrmSeparation).delay, 125.081 - 116.895, 0.01);
  EXPECT_NEAR(m.event(EventId::kStage12Separation).delay, 310.735 - 310.046, 0.01);
  EXPECT_NEAR(m.event(EventId::kUpperStageSeparation).delay, 540.095 - 531.005, 0.01);
  const EventSpec& fairing = m.event(EventId::kFairingSeparation);
  EXPECT_EQ(fairing.threshold, 1135.0);
  ASSERT_TRUE(fairing.armed_after_event.has_value());
  EXPECT_EQ(*fairing.armed_after_event, EventId::kStage1Ignition);
  EXPECT_EQ(m.event(EventId::kStage1Shutdown).stage, 0);
  EXPECT_EQ(m.event(EventId::kStage2Shutdown).stage, 1);
  for (int k = 0; k < kEventCount; ++k) {
    const auto id = static_cast<EventId>(k);
    EXPECT_EQ(EventFromName(EventName(id)), id);
    EXPECT_EQ(m.event(id).trigger, RequiredTrigger(id));
  }
  EXPECT_FALSE(EventFromName("liftoff").has_value());
}

TEST(Mission, Stage0SteeringScheduleAndRollToTheFlightAzimuth) {
  const Mission& m = Bundled();
  const Stage0Steering& s = m.stage0_steering();
  ASSERT_EQ(s.segments.size(), 4u);
  const double bounds[] = {10.0, 25.0, 55.0, 85.0, 131.0};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(s.segments[k].start, bounds[k]);
    EXPECT_EQ(s.segments[k].end, bounds[k + 1]);
    // Gravity-turn-like pitch-over: a negative pitch rate with +Z_B downrange (the kick over
    // 10-25 s is the fastest, 0.686 deg/s).
    EXPECT_LT(s.segments[k].pitch_rate, -0.1 * kDeg);
    EXPECT_GT(s.segments[k].pitch_rate, -1.0 * kDeg);
  }
  // The roll turns +Z_B from the pad heading to the flight azimuth: heading change =
  // -rate * duration (the rate is printed to 1e-4 deg/s).
  const double turned = -s.roll_rate * (s.roll_end - s.roll_start);
  EXPECT_NEAR(m.launch_site().pad_heading + turned, m.flight_azimuth(), 1e-3 * kDeg);
  const gnc::OpenLoopSchedule schedule = s.Schedule();
  EXPECT_EQ(schedule.CommandedRate(7.0), Eigen::Vector3d(s.roll_rate, 0.0, 0.0));
  EXPECT_EQ(schedule.CommandedRate(9.5), Eigen::Vector3d::Zero());
  const SteeringSegment& seg = s.segments[1];
  const Eigen::Vector3d w = schedule.CommandedRate(40.0);
  EXPECT_DOUBLE_EQ(w.y(), seg.pitch_rate + seg.pitch_acceleration * 15.0);
  EXPECT_DOUBLE_EQ(w.z(), seg.yaw_rate + seg.yaw_acceleration * 15.0);
  EXPECT_EQ(schedule.CommandedRate(131.0), Eigen::Vector3d::Zero());
}

TEST(Mission, SiteAzimuthEpochAndTargetsAreConsistent) {
  const Mission& m = Bundled();
  const LaunchSite& site = m.launch_site();
  EXPECT_NEAR(site.geodetic.latitude, 28.562 * kDeg, 1e-12);
  EXPECT_NEAR(site.geodetic.longitude, -80.577 * kDeg, 1e-12);
  const ParkOrbitTarget& po = m.park_orbit();
  // Paper Table 5 (six-DOF POST column).
  EXPECT_NEAR(po.perigee_altitude, 84.550 * kNmi, 1e-6);
  EXPECT_NEAR(po.apogee_altitude, 118.328 * kNmi, 1e-6);
  EXPECT_NEAR(po.inclination, 28.62 * kDeg, 1e-12);
  EXPECT_NEAR(po.longitude_of_ascending_node, 30.29 * kDeg, 1e-12);
  EXPECT_NEAR(po.argument_of_perigee, 84.20 * kDeg, 1e-12);
  // Derived flight azimuth (README): the plane through the site (geocentric latitude) with the
  // target inclination, seen from the rotating Earth at the insertion speed 7830 m/s; printed
  // to 0.01 deg.
  const double latc = std::atan((1.0 - environment::wgs84::kEccentricitySquared) *
                                std::tan(site.geodetic.latitude));
  const double az_i = std::asin(std::cos(po.inclination) / std::cos(latc));
  const double n = environment::PrimeVerticalRadius(site.geodetic.latitude);
  const double v_rot = environment::wgs84::kRotationRate * (n + site.geodetic.height) *
                       std::cos(site.geodetic.latitude);
  const double az = std::atan2(7830.0 * std::sin(az_i) - v_rot, 7830.0 * std::cos(az_i));
  EXPECT_NEAR(m.flight_azimuth(), az, 0.006 * kDeg);
  // Epoch rotation angle: node + (node-to-site inertial longitude) - site longitude, printed
  // to 0.01 deg.
  const double u = std::asin(std::sin(latc) / std::sin(po.inclination));
  const double dlam = std::atan2(std::cos(po.inclination) * std::sin(u), std::cos(u));
  const double theta0 = std::fmod(po.longitude_of_ascending_node + dlam - site.geodetic.longitude,
                                  2 * std::numbers::pi);
  EXPECT_NEAR(m.epoch_earth_rotation_angle(), theta0, 0.006 * kDeg);
  EXPECT_GT(m.stage1_burnout_aim().radius, environment::wgs84::kSemiMajorAxis);
}

TEST(Mission, PropellantMarginIsGrossMassAtCutoffMinusBurnoutMass) {
  const Mission& m = Bundled();
  const PropellantMargin& pm = m.propellant_margin();
  const vehicle::Vehicle& v = m.vehicle();
  EXPECT_EQ(pm.stage, 1);
  EXPECT_DOUBLE_EQ(pm.burnout_mass, v.stage(1).dry_mass + v.payload().mass + v.stage(1).residual +
                                        v.stage(1).reserve);
  EXPECT_DOUBLE_EQ(pm.burnout_mass, v.stage2_burnout_mass());
  EXPECT_NEAR(pm.Margin(pm.burnout_mass + 961.2), 961.2, 1e-9);
  // Paper Table 6: three-DOF optimum, no winds, 2119.0 lb.
  EXPECT_NEAR(pm.expected, 2119.0 * kLb, 0.05);
}

TEST(Mission, IsSharableAcrossThreads) {
  // Invariant: concurrent queries of one loaded mission give the serial results bit for bit.
  const Mission& m = Bundled();
  const auto work = [&m](int seed, std::vector<double>* out) {
    for (int i = 0; i < 200; ++i) {
      const double x = 0.001 * ((seed * 7919 + i * 104729) % 1000);
      out->push_back(m.vehicle().SrmThrust(122.0 * x).thrust_vac);
      out->push_back(m.vehicle()
                         .Aerodynamics(Configuration::kStage0, 8.0 * x, 0.1 * x, -0.05 * x)
                         .pitch.d_alpha);
      out->push_back(
          m.vehicle().MassPropertiesAt(Configuration::kStage0, 4e5 + 4e5 * x).inertia_B(1, 2));
    }
  };
  std::vector<std::vector<double>> serial(4), parallel(4);
  for (int t = 0; t < 4; ++t) work(t, &serial[static_cast<std::size_t>(t)]);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back(work, t, &parallel[static_cast<std::size_t>(t)]);
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(serial, parallel);
}

// ---- mission.json validation: one std::invalid_argument naming file, field and reason -------

TEST(MissionValidation, MissingFieldNamesFileAndField) {
  TempMission t;
  t.Write("mission.json", Without(t.Read("mission.json"), "flight_azimuth"));
  EXPECT_THAT(t.LoadError(), AllOf(HasSubstr(t.path("mission.json")),
                                   HasSubstr("missing field 'flight_azimuth'")));
}

TEST(MissionValidation, UnknownFieldIsRejected) {
  TempMission t;
  util::Json j = t.Read("mission.json");
  j["launch_site"]["elevation"] = 3.0;
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(), AllOf(HasSubstr("mission.json: launch_site: unknown field "
                                             "'elevation'")));
}

TEST(MissionValidation, UnitOfTheWrongKind) {
  TempMission t;
  util::Json j = t.Read("mission.json");
  j["flight_azimuth"] = Quantity(86.1, "m");
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(), HasSubstr("mission.json: flight_azimuth: unit 'm' is a length, "
                                       "expected an angle"));
}

TEST(MissionValidation, UnknownEventName) {
  TempMission t;
  util::Json j = t.Read("mission.json");
  j["events"].at(3)["name"] = "rol_end";
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(),
              AllOf(HasSubstr("mission.json: events[3].name: unknown event 'rol_end' (known: "
                              "go_inertial, srm_ignition"),
                    HasSubstr("upper_stage_separation)")));
}

TEST(MissionValidation, MissingAndDuplicateEvents) {
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    util::Json events = util::Json::Array();
    for (std::size_t i = 0; i < j.at("events").size(); ++i) {
      if (j.at("events").at(i).at("name").AsString() != "max_q")
        events.push_back(j.at("events").at(i));
    }
    j["events"] = events;
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(), HasSubstr("mission.json: events: missing event 'max_q'"));
  }
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    j["events"].at(5)["name"] = "roll_start";
    j["events"].at(5)["time"] = Quantity(25.0, "s");
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(), HasSubstr("mission.json: events[5].name: duplicate event "
                                         "'roll_start' (also events[2])"));
  }
}

TEST(MissionValidation, WrongTriggerForAnEvent) {
  TempMission t;
  util::Json j = t.Read("mission.json");
  const std::size_t k = EventIndex(j, "max_q");
  j["events"].at(k)["trigger"] = "time";
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(), HasSubstr("events[" + std::to_string(k) +
                                       "].trigger: event 'max_q' must be "
                                       "triggered by 'max_dynamic_pressure', got 'time'"));
}

TEST(MissionValidation, FixedTimesMustIncreaseAndIgnitionIsTheEpoch) {
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    j["events"].at(EventIndex(j, "roll_end"))["time"] = Quantity(5.0, "s");
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(), HasSubstr("events[3].time: roll_end at 5 s must come after "
                                         "roll_start at 6 s"));
  }
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    j["events"].at(EventIndex(j, "srm_ignition"))["time"] = Quantity(0.5, "s");
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(), HasSubstr("events[1].time: srm_ignition defines the epoch and must "
                                         "be at 0 s, got 0.5 s"));
  }
}

TEST(MissionValidation, AfterMustReferToAnEarlierEventWithANonNegativeDelay) {
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    const std::size_t k = EventIndex(j, "stage1_ignition");
    j["events"].at(k)["event"] = "stage1_shutdown";
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(),
                HasSubstr("events[" + std::to_string(k) +
                          "].event: must be an event before "
                          "'stage1_ignition' in the sequence, got 'stage1_shutdown'"));
  }
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    const std::size_t k = EventIndex(j, "stage12_separation");
    j["events"].at(k)["delay"] = Quantity(-0.1, "s");
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(), HasSubstr("events[" + std::to_string(k) +
                                         "].delay: must not be negative, got -0.1"));
  }
}

TEST(MissionValidation, ShutdownStageMustMatchTheVehicle) {
  TempMission t;
  util::Json j = t.Read("mission.json");
  const std::size_t k = EventIndex(j, "stage1_shutdown");
  j["events"].at(k)["stage"] = "stage2";
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(), HasSubstr("events[" + std::to_string(k) +
                                       "].stage: stage 'stage2' shuts down by 'guidance_cutoff' "
                                       "in the vehicle file, not 'depletion'"));
}

TEST(MissionValidation, SteeringSegmentsAreContiguousFromPitchYawStartToGuidance) {
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    j["stage0_steering"]["pitch_yaw_segments"].at(2)["start"] = Quantity(56.0, "s");
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(),
                HasSubstr("stage0_steering.pitch_yaw_segments[2].start: 56 s must be 55 s (the "
                          "previous segment's end; segments are contiguous)"));
  }
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    j["stage0_steering"]["pitch_yaw_segments"].at(3)["end"] = Quantity(130.0, "s");
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(), HasSubstr("stage0_steering.pitch_yaw_segments[3].end: 130 s must "
                                         "be 131 s (the stage1_guidance_start event)"));
  }
}

TEST(MissionValidation, AnglesOutOfRange) {
  TempMission t;
  util::Json j = t.Read("mission.json");
  j["launch_site"]["latitude"] = Quantity(95.0, "deg");
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(),
              HasSubstr("mission.json: launch_site.latitude: must be in [-90, 90] deg, got 95"));
}

TEST(MissionValidation, ApogeeBelowPerigee) {
  TempMission t;
  util::Json j = t.Read("mission.json");
  j["targets"]["park_orbit"]["apogee_altitude"] = Quantity(80.0, "nmi");
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(), HasSubstr("targets.park_orbit.apogee_altitude: 148160 m is below "
                                       "the perigee altitude"));
}

TEST(MissionValidation, MarginItemsMustBeKnownAndUnique) {
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    j["propellant_margin"]["burnout_mass_items"].push_back("fairing_mass");
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(),
                HasSubstr("propellant_margin.burnout_mass_items: unknown item 'fairing_mass' at "
                          "index 4 (known: stage2_dry_mass, payload_mass"));
  }
  {
    TempMission t;
    util::Json j = t.Read("mission.json");
    j["propellant_margin"]["burnout_mass_items"].push_back("payload_mass");
    t.Write("mission.json", j);
    EXPECT_THAT(t.LoadError(), HasSubstr("item 'payload_mass' is listed twice"));
  }
}

TEST(MissionValidation, Stage0TableMustCoverTheStageIBurnBeforeSrmSeparation) {
  TempMission t;
  util::Json j = t.Read("mission.json");
  j["events"].at(EventIndex(j, "srm_separation"))["delay"] = Quantity(20.0, "s");
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(), HasSubstr("mission.json: events: srm_separation 19.92 s after "
                                       "stage1_ignition burns"));
}

TEST(MissionValidation, VehicleFileErrorsNameTheVehicleFile) {
  TempMission t;
  util::Json j = t.Read("mission.json");
  j["vehicle"] = "no_such_vehicle.json";
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(), HasSubstr("no_such_vehicle.json"));
  j["vehicle"] = "/etc/vehicle.json";
  t.Write("mission.json", j);
  EXPECT_THAT(t.LoadError(), HasSubstr("mission.json: vehicle: '/etc/vehicle.json' must be "
                                       "relative to the mission directory"));
}

TEST(MissionValidation, MissingDirectory) {
  try {
    LoadMission("/nonexistent/titan4");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/titan4/mission.json"));
  }
}

}  // namespace
}  // namespace titan::mission
