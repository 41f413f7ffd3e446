#include "common/sim/flight6dof.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "common/math/orbital_elements.h"
#include "common/mission/mission.h"
#include "common/mission/wind_file.h"
#include "tests/unit/sim/bundled_mission.h"

namespace titan::sim {
namespace {

using testing_support::Autopilot;
using testing_support::Titan4;
using testing_support::Wind;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNmi = 1852.0;
constexpr double kLb = 0.45359237;

FlightResult Fly(const char* wind_name, const FlightOptions& options = {}, bool history = false) {
  const auto wind = Wind(wind_name);
  return Fly6Dof(Titan4(), &wind, options, history, &Autopilot());
}

// Linear interpolation of a history quantity at time t (histories are sorted by time; a step
// end shared by an event appears twice, either value serves).
template <typename Get>
double At(const std::vector<FlightSample>& h, double t, Get get) {
  const auto it = std::lower_bound(h.begin(), h.end(), t,
                                   [](const FlightSample& s, double v) { return s.t < v; });
  if (it == h.begin()) return get(*it);
  if (it == h.end()) return get(h.back());
  const FlightSample& b = *it;
  const FlightSample& a = *(it - 1);
  if (b.t == a.t) return get(b);
  const double u = (t - a.t) / (b.t - a.t);
  return get(a) + u * (get(b) - get(a));
}

TEST(Flight6Dof, CalmFlightReachesTheParkOrbitOnTheCalibration) {
  const auto r = Fly("calm");
  ASSERT_TRUE(r.completed) << r.message;
  const auto el = math::OrbitalElementsFromState(r.poi.p_I, r.poi.v_I);
  // The paper's Tables 4 and 5 with the tolerances of the calibration (now in 6-DOF).
  double s2 = 0.0;
  for (const auto& e : r.events) {
    if (e.name == "stage2_shutdown") s2 = e.t;
  }
  EXPECT_NEAR(s2, 531.005, 1.0);
  EXPECT_NEAR(el.perigee_altitude / kNmi, 84.55, 1.0);
  EXPECT_NEAR(el.apogee_altitude / kNmi, 118.0, 1.0);
  EXPECT_NEAR(el.inclination / kDeg, 28.62, 0.02);
  EXPECT_NEAR(el.longitude_of_ascending_node / kDeg, 30.29, 0.5);
  EXPECT_NEAR(el.argument_of_perigee / kDeg, 84.20, 0.5);
  EXPECT_NEAR(r.margin / kLb, 2100.0, 100.0);
  // Quaternion norm held by the stabilising term (no projection): measured 4.6e-6 at 0.5 s.
  EXPECT_LT(r.max_quaternion_norm_error, 1e-4);
  // The TVC never sat on a limit long enough to lose control: deflections within the 6 deg of
  // the SRMs and stage I engines.
  EXPECT_LE(r.max_deflection, 6.0 * kDeg + 1e-12);
}

// The 6-DOF flight differs from the 3-DOF one for real (autopilot lag, trim deflections, the
// rotation at the guidance hand-overs) but only by a little on the calibrated nominal.
TEST(Flight6Dof, DiffersFromThe3DofFlightByLittle) {
  const auto calm = Wind("calm");
  const auto six = Fly("calm");
  const auto three = Fly3Dof(Titan4(), &calm);
  ASSERT_TRUE(six.completed && three.completed);
  const double d_margin = (six.margin - three.margin) / kLb;
  std::printf("[ measure  ] 6-DOF minus 3-DOF: margin %.2f lb, max q %.2f psf, max q-alpha %.1f\n",
              d_margin, (six.max_dynamic_pressure - three.max_dynamic_pressure) / 47.880259,
              (six.max_q_alpha - three.max_q_alpha) / 47.880259 / kDeg);
  EXPECT_NE(six.margin, three.margin);
  EXPECT_LT(std::abs(d_margin), 50.0);
  EXPECT_NEAR(six.max_dynamic_pressure, three.max_dynamic_pressure,
              0.01 * three.max_dynamic_pressure);
}

TEST(Flight6Dof, SevereWindFliesToOrbitWithTheAutopilotStable) {
  const auto r = Fly("severe");
  ASSERT_TRUE(r.completed) << r.message;
  // Bounded: the angle of attack stays below 20 deg (measured 16.2 deg, in stage II where q is
  // zero) and the deflections inside their limits. With load relief the 6-DOF q-alpha and
  // q-beta stay below those of the 3-DOF flight, whose attitude is the command itself
  // (measured 3349 and 1514 against 4618 and 1940 psf deg).
  EXPECT_LT(r.max_alpha, 20.0 * kDeg);
  EXPECT_LE(r.max_deflection, 6.0 * kDeg + 1e-12);
  const auto severe = Wind("severe");
  const auto three = Fly3Dof(Titan4(), &severe);
  EXPECT_LT(r.max_q_alpha, three.max_q_alpha);
  EXPECT_LT(r.max_q_beta, three.max_q_beta);
}

// Load relief against the same autopilot without it (the relief gains replaced by the
// attitude-only ones): the lateral-acceleration feedback turns the vehicle into the wind.
TEST(Flight6Dof, LoadReliefLowersQAlphaAndQBetaInTheSevereWind) {
  std::array<gnc::GainTable, gnc::kAutopilotPhaseCount> tables;
  for (int p = 0; p < gnc::kAutopilotPhaseCount; ++p) {
    const auto& table = Autopilot().table(static_cast<gnc::AutopilotPhase>(p));
    if (table.empty()) continue;
    auto gains = table.gains();
    for (auto& g : gains) g.relief = g.channel;
    tables[static_cast<std::size_t>(p)] = gnc::GainTable(table.times(), gains);
  }
  const gnc::AutopilotSchedule without(tables);
  const auto severe = Wind("severe");
  const auto with_relief = Fly("severe");
  const auto no_relief = Fly6Dof(Titan4(), &severe, {}, false, &without);
  ASSERT_TRUE(with_relief.completed && no_relief.completed);
  std::printf(
      "[ measure  ] severe wind q-alpha, q-beta [psf deg]: with relief %.0f, %.0f; without "
      "%.0f, %.0f\n",
      with_relief.max_q_alpha / 47.880259 / kDeg, with_relief.max_q_beta / 47.880259 / kDeg,
      no_relief.max_q_alpha / 47.880259 / kDeg, no_relief.max_q_beta / 47.880259 / kDeg);
  EXPECT_LT(with_relief.max_q_alpha, 0.9 * no_relief.max_q_alpha);
  EXPECT_LT(with_relief.max_q_beta, 0.9 * no_relief.max_q_beta);
}

// The paper's claim in 6-DOF: a 0.5 s step is as accurate as the tight reference (CVODES,
// rtol 1e-10): margin within 1 lb, events within 0.01 s, peak q-alpha within 0.5 %.
TEST(Flight6Dof, HalfSecondRkl3AgreesWithTheCvodesReference) {
  FlightOptions reference;
  reference.use_cvodes = true;
  const auto a = Fly("calm");
  const auto b = Fly("calm", reference);
  ASSERT_TRUE(a.completed && b.completed);
  EXPECT_NEAR(a.margin / kLb, b.margin / kLb, 1.0);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    EXPECT_NEAR(a.events[k].t, b.events[k].t, 0.01) << a.events[k].name;
  }
  EXPECT_NEAR(a.max_q_alpha, b.max_q_alpha, 0.005 * b.max_q_alpha);
}

// The paper's POST comparison: 0.5 s against 0.04 s, angle of attack and body pitch rate
// histories over stage 0 (liftoff to stage I guidance) within 1 % of their peaks (measured
// 0.11 % and 0.33 %; the paper reports under 0.1 %).
TEST(Flight6Dof, AlphaAndPitchRateHistoriesMatchTheFourHundredthsStep) {
  FlightOptions fine;
  fine.integrator.nominal_step = 0.04;
  const auto a = Fly("calm", {}, true);
  const auto b = Fly("calm", fine, true);
  ASSERT_TRUE(a.completed && b.completed);
  auto alpha = [](const FlightSample& s) { return s.alpha; };
  auto pitch_rate = [](const FlightSample& s) { return s.w_B.y(); };
  double peak_alpha = 0.0, peak_rate = 0.0, d_alpha = 0.0, d_rate = 0.0;
  for (const auto& s : a.history) {
    if (s.t < 1.0 || s.t > 131.0) continue;
    peak_alpha = std::max(peak_alpha, std::abs(s.alpha));
    peak_rate = std::max(peak_rate, std::abs(s.w_B.y()));
    d_alpha = std::max(d_alpha, std::abs(s.alpha - At(b.history, s.t, alpha)));
    d_rate = std::max(d_rate, std::abs(s.w_B.y() - At(b.history, s.t, pitch_rate)));
  }
  std::printf(
      "[ measure  ] stage 0, 0.5 s vs 0.04 s: alpha %.4f %% of its peak %.3f deg, pitch rate "
      "%.4f %% of its peak %.3f deg/s\n",
      100.0 * d_alpha / peak_alpha, peak_alpha / kDeg, 100.0 * d_rate / peak_rate,
      peak_rate / kDeg);
  EXPECT_LT(d_alpha, 0.01 * peak_alpha);
  EXPECT_LT(d_rate, 0.01 * peak_rate);
}

// Third-order convergence of the 6-DOF flight on its open-loop part (as for the 3-DOF flight,
// the closed-loop guidance nulls the integration error in the margin): the state at 131 s from
// steps of 1, 0.5 and 0.25 s (one quaternion gain, 0.5 /s, for all three).
TEST(Flight6Dof, Rkl3ConvergesAtThirdOrder) {
  Eigen::Vector3d p[3];
  Eigen::Vector4d q[3];
  for (int k = 0; k < 3; ++k) {
    FlightOptions options;
    options.integrator.nominal_step = 1.0 / std::pow(2.0, k);
    options.quaternion_gain = 0.5;
    const auto r = Fly("calm", options, true);
    ASSERT_TRUE(r.completed) << r.message;
    for (const auto& s : r.history) {
      if (s.t == 131.0) {
        p[k] = s.p_I;
        q[k] = s.q_IB;
      }
    }
  }
  const double order = std::log2((p[1] - p[0]).norm() / (p[2] - p[1]).norm());
  const double q_order = std::log2((q[1] - q[0]).norm() / (q[2] - q[1]).norm());
  std::printf(
      "[ measure  ] 6-DOF position at 131 s: differences %.3e, %.3e m, order %.2f; "
      "attitude order %.2f\n",
      (p[1] - p[0]).norm(), (p[2] - p[1]).norm(), order, q_order);
  EXPECT_NEAR(order, 3.0, 0.4);
  EXPECT_NEAR(q_order, 3.0, 0.5);
}

TEST(Flight6Dof, DeterministicAndTheDesignedScheduleIsReused) {
  const auto a = Fly("calm");
  const auto calm = Wind("calm");
  const auto b = Fly6Dof(Titan4(), &calm);  // designs its own schedule: the same one
  ASSERT_TRUE(a.completed && b.completed);
  EXPECT_EQ(a.margin, b.margin);
  EXPECT_EQ(a.poi.p_I, b.poi.p_I);
}

// Every design point along the flight meets the stated spec: closed-loop poles within
// |lambda| h <= 1 at the 0.5 s step (1 rad/s unless the airframe's divergence needs more),
// lower and upper gain margins of 6 dB and a phase margin of 30 deg, with and without load
// relief; every powered phase has a table and the coast none.
TEST(Flight6Dof, EveryDesignPointMeetsTheSpec) {
  const auto design = DesignAutopilotSchedule(Titan4());
  EXPECT_TRUE(design.misses.empty()) << design.misses.front();
  ASSERT_GT(design.points.size(), 50u);
  double worst_gm = 1e9, worst_pm = 1e9, fastest = 0.0;
  for (const auto& p : design.points) {
    EXPECT_LE(p.pole_limit * 0.5, 1.0 + 1e-12) << p.t;
    for (int c = 0; c < 3; ++c) {
      const auto k = static_cast<std::size_t>(c);
      if (!(p.plant[k].mu_delta > 0.0)) continue;
      for (const auto* d : {&p.design[k], &p.relief[k]}) {
        EXPECT_TRUE(d->meets_spec) << p.t << " " << c << ": " << d->why_not;
        EXPECT_LE(d->max_pole_magnitude, p.pole_limit * (1.0 + 1e-6)) << p.t << " " << c;
        worst_gm = std::min({worst_gm, d->lower_gain_margin_db, d->upper_gain_margin_db});
        worst_pm = std::min(worst_pm, d->phase_margin_deg);
        fastest = std::max(fastest, d->max_pole_magnitude);
      }
    }
  }
  std::printf(
      "[ measure  ] %zu design points: worst gain margin %.1f dB, worst phase margin %.1f "
      "deg, fastest pole %.2f rad/s\n",
      design.points.size(), worst_gm, worst_pm, fastest);
  EXPECT_GE(worst_gm, 6.0);
  EXPECT_GE(worst_pm, 30.0);
  for (int p = 0; p < 4; ++p) {
    EXPECT_FALSE(design.schedule.table(static_cast<gnc::AutopilotPhase>(p)).empty()) << p;
  }
  EXPECT_TRUE(design.schedule.table(gnc::AutopilotPhase::kCoast).empty());
}

TEST(Flight6Dof, AFlightThatFallsBackEndsAtTheGroundWithAClearMessage) {
  FlightOptions options;
  options.steering = Titan4().stage0_steering();
  for (auto& s : options.steering->segments) s.pitch_rate = -5.0 * kDeg;
  const auto r = Fly("calm", options);
  EXPECT_FALSE(r.completed);
  EXPECT_THAT(r.message, testing::HasSubstr("fell back to the ground at t ="));
}

TEST(Flight6Dof, RejectsInvalidOptionsAndAnEmptySchedule) {
  const auto calm = Wind("calm");
  FlightOptions options;
  options.integrator.nominal_step = -0.5;
  EXPECT_THROW((void)Fly6Dof(Titan4(), &calm, options, false, &Autopilot()), std::invalid_argument);
  const gnc::AutopilotSchedule empty;
  EXPECT_THAT([&] { (void)Fly6Dof(Titan4(), &calm, {}, false, &empty); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("the autopilot schedule is empty")));
}

}  // namespace
}  // namespace titan::sim
