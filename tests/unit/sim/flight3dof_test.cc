#include "common/sim/flight3dof.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/environment/wgs84.h"
#include "common/math/orbital_elements.h"
#include "common/mission/mission.h"
#include "common/mission/wind_file.h"
#include "common/sim/flight6dof.h"
#include "tests/unit/sim/bundled_mission.h"

namespace titan::sim {
namespace {

using testing_support::Autopilot;
using testing_support::Titan4;
using testing_support::Wind;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNmi = 1852.0;

TEST(Flight3Dof, CalmFlightReachesTheParkOrbitWithEveryEventInOrder) {
  const auto wind = Wind("calm");
  const auto r = Fly3Dof(Titan4(), &wind);
  ASSERT_TRUE(r.completed) << r.message;
  // Every mission event fired once, in the nominal order of the paper's Table 4, with the
  // (added) liftoff between SRM ignition and the roll.
  const std::vector<std::string> order{"go_inertial",
                                       "srm_ignition",
                                       "liftoff",
                                       "roll_start",
                                       "roll_end",
                                       "pitch_yaw_start",
                                       "load_relief_start",
                                       "max_q",
                                       "load_relief_end",
                                       "stage0_staging",
                                       "stage1_ignition",
                                       "srm_separation",
                                       "stage1_guidance_start",
                                       "fairing_separation",
                                       "stage1_shutdown",
                                       "stage12_separation",
                                       "stage2_guidance_start",
                                       "stage2_shutdown",
                                       "upper_stage_separation"};
  std::vector<std::string> fired;
  for (const auto& e : r.events) {
    if (e.name != "fairing_separation") fired.push_back(e.name);
  }
  std::vector<std::string> expected = order;
  std::erase(expected, std::string("fairing_separation"));  // its time depends on the ascent
  EXPECT_EQ(fired, expected);
  // Events timed from the state-dependent staging sense inherit its time.
  double staging = 0.0, ignition = 0.0, sep = 0.0, cutoff = 0.0, poi = 0.0;
  for (const auto& e : r.events) {
    if (e.name == "stage0_staging") staging = e.t;
    if (e.name == "stage1_ignition") ignition = e.t;
    if (e.name == "srm_separation") sep = e.t;
    if (e.name == "stage2_shutdown") cutoff = e.t;
    if (e.name == "upper_stage_separation") poi = e.t;
  }
  EXPECT_NEAR(ignition - staging, 0.08, 1e-9);
  EXPECT_NEAR(sep - staging, 8.19, 1e-9);
  EXPECT_NEAR(poi - cutoff, 9.09, 1e-9);
  // The staging sense falls in the SRM tail-off.
  EXPECT_GT(staging, 105.0);
  EXPECT_LT(staging, 122.0);
  // Closed-loop guidance delivers its aim: the park orbit of the mission file.
  const auto& target = Titan4().park_orbit();
  const auto el = math::OrbitalElementsFromState(r.poi.p_I, r.poi.v_I);
  EXPECT_NEAR(el.perigee_altitude / kNmi, target.perigee_altitude / kNmi, 1.0);
  EXPECT_NEAR(el.apogee_altitude / kNmi, target.apogee_altitude / kNmi, 1.0);
  EXPECT_NEAR(el.inclination / kDeg, target.inclination / kDeg, 0.02);
  EXPECT_NEAR(el.longitude_of_ascending_node / kDeg, target.longitude_of_ascending_node / kDeg,
              0.5);
  EXPECT_GT(r.margin, 0.0);
  EXPECT_GT(r.max_dynamic_pressure, 10000.0);
}

// CALIBRATION, not validation: the payload, the cutoff true anomaly and the aim points were
// tuned so that this flight reproduces these numbers of the paper (Tables 4, 5 and 6); the test
// guards the calibration against unintended changes of the models or the data.
TEST(Flight3Dof, CalmFlightKeepsItsCalibrationToThePapersTables) {
  const auto wind = Wind("calm");
  const auto r = Fly3Dof(Titan4(), &wind);
  ASSERT_TRUE(r.completed) << r.message;
  auto time_of = [&](const std::string& name) {
    for (const auto& e : r.events) {
      if (e.name == name) return e.t;
    }
    return std::nan("");
  };
  EXPECT_NEAR(time_of("stage0_staging"), 116.909, 1.0);   // Table 4
  EXPECT_NEAR(time_of("stage1_shutdown"), 310.066, 1.0);  // Table 4
  EXPECT_NEAR(time_of("stage2_shutdown"), 531.005, 1.0);  // Table 4
  const auto el = math::OrbitalElementsFromState(r.poi.p_I, r.poi.v_I);
  EXPECT_NEAR(el.perigee_altitude / kNmi, 84.55, 1.0);             // Table 5
  EXPECT_NEAR(el.apogee_altitude / kNmi, 118.328, 1.0);            // Table 5
  EXPECT_NEAR(el.inclination / kDeg, 28.62, 0.02);                 // Table 5
  EXPECT_NEAR(el.longitude_of_ascending_node / kDeg, 30.29, 0.5);  // Table 5
  EXPECT_NEAR(el.argument_of_perigee / kDeg, 84.20, 0.5);          // Table 5
  EXPECT_NEAR(r.margin / 0.45359237, 2100.0, 100.0);               // Table 6: "about 2,100 lb"
}

// The paper's claim: with the tables replaced by curve fits and the steps landing on their break
// points, a 0.5 s step is as accurate as a tight reference. Measured against CVODES (rtol 1e-10):
// stage II margin within 1 lb, every event within 0.01 s. Without the SRM spline's knots as
// break times this failed by 7 lb and 0.36 s.
TEST(Flight3Dof, HalfSecondRkl3AgreesWithTheCvodesReference) {
  const auto wind = Wind("calm");
  FlightOptions reference;
  reference.use_cvodes = true;
  const auto a = Fly3Dof(Titan4(), &wind);
  const auto b = Fly3Dof(Titan4(), &wind, reference);
  ASSERT_TRUE(a.completed && b.completed);
  EXPECT_NEAR(a.margin / 0.45359237, b.margin / 0.45359237, 1.0);  // [lb]
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    EXPECT_NEAR(a.events[k].t, b.events[k].t, 0.01) << a.events[k].name;
  }
}

TEST(Flight3Dof, DeterministicAndTheWindChangesTheLoads) {
  const auto calm = Wind("calm");
  const auto severe = Wind("severe");
  const auto a = Fly3Dof(Titan4(), &calm);
  const auto b = Fly3Dof(Titan4(), &calm);
  ASSERT_TRUE(a.completed);
  EXPECT_EQ(a.margin, b.margin);
  EXPECT_EQ(a.poi.p_I, b.poi.p_I);
  const auto w = Fly3Dof(Titan4(), &severe);
  ASSERT_TRUE(w.completed) << w.message;
  // The same attitude program flown into a 250 ft/s jet: the angle of attack and sideslip, and
  // so q-alpha and q-beta, grow.
  EXPECT_GT(w.max_q_alpha + w.max_q_beta, 1.5 * (a.max_q_alpha + a.max_q_beta));
  EXPECT_NE(w.margin, a.margin);
}

// The classical form's ideal load relief: alpha = beta = 0 once the ramp is full (30-85 s), the
// attitude the command's before load relief, and no jump after it: the program goes on from the
// relieved attitude at 85 s.
TEST(Flight3Dof, IdealLoadReliefFliesZeroAlphaAndBetaOverLoadRelief) {
  const auto severe = Wind("severe");
  FlightOptions ideal;
  ideal.ideal_load_relief = true;
  const auto plain = Fly3Dof(Titan4(), &severe, {}, true);
  const auto relieved = Fly3Dof(Titan4(), &severe, ideal, true);
  // (With the mission's rates after 85 s, the program continued from the wind-relieved attitude
  // lofts the flight and stage II runs short: the classical optimisation reshapes it.)
  ASSERT_TRUE(plain.completed) << plain.message;
  ASSERT_FALSE(relieved.history.empty());
  ASSERT_GT(relieved.history.back().t, 300.0) << relieved.message;
  double max_full = 0.0;  // |alpha| + |beta| while r = 1
  double max_plain = 0.0;
  double max_ramp = 0.0;  // inside the ramp
  double just_after = 1.0;
  int before = 0;
  for (const auto& s : relieved.history) {
    const double a = std::abs(s.alpha) + std::abs(s.beta);
    if (s.t >= 30.0 && s.t <= 85.0) max_full = std::max(max_full, a);
    if (s.t > 25.0 && s.t < 30.0) max_ramp = std::max(max_ramp, a);
    if (s.t > 85.0 && just_after == 1.0) just_after = a;
  }
  for (const auto& s : plain.history) {
    if (s.t >= 30.0 && s.t <= 80.0) {
      max_plain = std::max(max_plain, std::abs(s.alpha) + std::abs(s.beta));
    }
  }
  for (std::size_t k = 0; k < plain.history.size() && plain.history[k].t < 25.0; ++k) {
    ASSERT_LT(k, relieved.history.size());
    EXPECT_EQ(plain.history[k].alpha, relieved.history[k].alpha) << plain.history[k].t;
    ++before;
  }
  EXPECT_GT(before, 40);
  EXPECT_LT(max_full, 1e-9);
  EXPECT_GT(max_plain, 3.0 * kDeg);  // the severe wind's angles without relief
  EXPECT_GT(max_ramp, 0.1 * kDeg);   // the ramp blends, it does not jump
  // One step after 85 s the program's rate against the turn of the flight path has moved the
  // angles by under 0.1 deg (measured 0.03 deg); a swing back to the command would be degrees.
  EXPECT_LT(just_after, 0.1 * kDeg);
  // No relief in 6-DOF: its autopilot does it.
  EXPECT_THAT([&] { (void)Fly6Dof(Titan4(), &severe, ideal, false, &Autopilot()); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("FlightOptions::ideal_load_relief")));
}

// Third-order convergence. The closed-loop guidance steers every flight to the same orbit, so the
// integration error hardly reaches the margin: from 1 s to 0.125 s it moves by under 0.01 lb,
// at the level where second-order effects (the guidance's re-solves, the kinks of the C1
// interpolants) are as large as the method's own error, and no order can be read from it. The
// order shows on the open-loop stage 0 flight: the state at 131 s (hand-over to guidance) from
// halved steps converges as h^3. The three flights share one quaternion gain (0.5 /s).
struct Halvings {
  double margin[3];      // [lb]
  Eigen::Vector3d p[3];  // [m] at 131 s
  double order = 0.0;    // from the positions
};

Halvings FlyHalvings(const char* wind_name, double h0) {
  const auto wind = Wind(wind_name);
  Halvings out;
  for (int k = 0; k < 3; ++k) {
    FlightOptions options;
    options.integrator.nominal_step = h0 / std::pow(2.0, k);
    options.quaternion_gain = 0.5;
    const auto r = Fly3Dof(Titan4(), &wind, options, true);
    EXPECT_TRUE(r.completed) << r.message;
    out.margin[k] = r.margin / 0.45359237;
    bool found = false;
    for (const auto& s : r.history) {
      if (s.t == 131.0) {
        out.p[k] = s.p_I;
        found = true;
      }
    }
    EXPECT_TRUE(found) << "no step ends at 131 s";
  }
  const double d1 = (out.p[1] - out.p[0]).norm();
  const double d2 = (out.p[2] - out.p[1]).norm();
  out.order = std::log2(d1 / d2);
  std::printf(
      "[ measure  ] %s at %g, %g, %g s: position at 131 s differences %.3e, %.3e m (order %.2f); "
      "margin %.6f %.6f %.6f lb\n",
      wind_name, h0, h0 / 2, h0 / 4, d1, d2, out.order, out.margin[0], out.margin[1],
      out.margin[2]);
  return out;
}

TEST(Flight3Dof, Rkl3ConvergesAtThirdOrder) {
  for (const char* wind : {"calm", "severe"}) {
    const Halvings h = FlyHalvings(wind, 1.0);
    EXPECT_NEAR(h.order, 3.0, 0.4) << wind;
    // The margin: 1 s against 0.25 s [lb].
    EXPECT_LT(std::abs(h.margin[0] - h.margin[2]), 0.05) << wind;
  }
}

// The norm stabilisation of the commanded quaternion has the pole -2k: with k = 1 /s fixed, a
// 1.5 s step put it outside the RKL3 stability region, the norm grew and the margin came out
// 222 lb high (at 2 s the flight ended in NaN). The default gain now follows the step.
TEST(Flight3Dof, LongStepsStayStable) {
  const auto wind = Wind("calm");
  const auto base = Fly3Dof(Titan4(), &wind);
  for (const double h : {1.5, 2.0}) {
    FlightOptions options;
    options.integrator.nominal_step = h;
    EXPECT_DOUBLE_EQ(EffectiveQuaternionGain(options), 0.5 / h);
    const auto r = Fly3Dof(Titan4(), &wind, options);
    ASSERT_TRUE(r.completed) << h << ": " << r.message;
    // Third-order error at 1 s is 0.15 lb; at 2 s about eight times that.
    EXPECT_NEAR(r.margin / 0.45359237, base.margin / 0.45359237, 3.0) << h;
  }
}

TEST(Flight3Dof, RejectsAQuaternionGainOutsideTheStepsStabilityRegion) {
  const auto calm = Wind("calm");
  FlightOptions options;
  options.integrator.nominal_step = 0.5;
  options.quaternion_gain = 2.5;
  EXPECT_THAT([&] { (void)Fly3Dof(Titan4(), &calm, options); },
              testing::ThrowsMessage<std::invalid_argument>(testing::AllOf(
                  testing::HasSubstr("FlightOptions.quaternion_gain times integrator.nominal_step"),
                  testing::HasSubstr("2.5"))));
  options.quaternion_gain = -1.0;
  EXPECT_THAT([&] { (void)Fly3Dof(Titan4(), &calm, options); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("FlightOptions.quaternion_gain must be finite and >= 0")));
  options.quaternion_gain = 2.0;  // k h = 1: allowed
  EXPECT_DOUBLE_EQ(EffectiveQuaternionGain(options), 2.0);
  options.use_cvodes = true;
  options.quaternion_gain.reset();
  EXPECT_DOUBLE_EQ(EffectiveQuaternionGain(options), 1.0);
}

// Controls far from any sensible trajectory: a pitch-over of 5 deg/s turns the vehicle past the
// horizontal within 20 s and it falls back. The flight ends at the ground with that message
// (and not in the atmosphere's or a table's range error further down).
TEST(Flight3Dof, AFlightThatFallsBackEndsAtTheGroundWithAClearMessage) {
  const auto wind = Wind("calm");
  for (auto* fly : {&Fly3Dof}) {
    FlightOptions options;
    options.steering = Titan4().stage0_steering();
    for (auto& s : options.steering->segments) s.pitch_rate = -5.0 * kDeg;
    const auto r = (*fly)(Titan4(), &wind, options, false);
    EXPECT_FALSE(r.completed);
    EXPECT_THAT(r.message, testing::HasSubstr("fell back to the ground at t ="));
  }
}

TEST(Flight3Dof, RejectsInvalidIntegratorOptions) {
  const auto calm = Wind("calm");
  FlightOptions options;
  options.integrator.nominal_step = -0.5;
  EXPECT_THROW((void)Fly3Dof(Titan4(), &calm, options), std::invalid_argument);
}

}  // namespace
}  // namespace titan::sim
