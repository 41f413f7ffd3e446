// Smoothness of the 6-DOF flight in its controls, which the optimiser's finite differences and
// the NAVE partials need: for each control type, forward, step-halved forward and central
// differences of the margin and of max q-alpha agree to 4 significant digits (a kink, a
// discrete decision flipping with the control or a step count changing with it would show
// as a disagreement far beyond that).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>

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

struct Outputs {
  double margin;  // [lb]
  double qalpha;  // [psf deg]
};

using Perturb = std::function<void(FlightOptions&, double)>;

Outputs FlyWith(const environment::WindProfile& wind, const Perturb& perturb, double dx) {
  FlightOptions options;
  options.steering = Titan4().stage0_steering();
  options.stage1_aim = Titan4().stage1_burnout_aim();
  perturb(options, dx);
  const auto r = Fly6Dof(Titan4(), &wind, options, false, &Autopilot());
  EXPECT_TRUE(r.completed) << r.message;
  return {r.margin / 0.45359237, r.max_q_alpha / 47.880258980335843 / kDeg};
}

void ExpectSmooth(const char* name, const Perturb& perturb, double h, bool check_qalpha) {
  const auto wind = mission::ReadWindProfile(std::string(TITAN_DATA_DIR) + "/winds/severe.csv");
  const Outputs f0 = FlyWith(wind, perturb, 0.0);
  const Outputs fp = FlyWith(wind, perturb, h);
  const Outputs fh = FlyWith(wind, perturb, 0.5 * h);
  const Outputs fm = FlyWith(wind, perturb, -h);
  auto check = [&](const char* what, double v0, double vp, double vh, double vm) {
    const double forward = (vp - v0) / h;
    const double halved = (vh - v0) / (0.5 * h);
    const double central = (vp - vm) / (2.0 * h);
    std::printf("[ measure  ] %-22s %-7s forward %.7g, halved %.7g, central %.7g\n", name, what,
                forward, halved, central);
    const double scale = std::abs(central);
    EXPECT_LT(std::abs(forward - central), 5e-4 * scale) << name << " " << what;
    EXPECT_LT(std::abs(halved - central), 5e-4 * scale) << name << " " << what;
  };
  check("margin", f0.margin, fp.margin, fh.margin, fm.margin);
  if (check_qalpha) check("q-alpha", f0.qalpha, fp.qalpha, fh.qalpha, fm.qalpha);
}

// Steps: small enough that the differences' truncation error (curvature times h) stays below
// 1e-4 of the derivative, large enough that rounding does not show (measured).
TEST(Flight6DofSmoothness, PitchRateOfASegment) {
  ExpectSmooth(
      "pitch rate 25-55 s",
      [](FlightOptions& o, double dx) { o.steering->segments[1].pitch_rate += dx * kDeg; }, 1e-5,
      true);
}

TEST(Flight6DofSmoothness, PitchAccelerationOfASegment) {
  ExpectSmooth(
      "pitch accel 55-85 s",
      [](FlightOptions& o, double dx) { o.steering->segments[2].pitch_acceleration += dx * kDeg; },
      1e-7, true);
}

TEST(Flight6DofSmoothness, YawRateOfASegment) {
  ExpectSmooth(
      "yaw rate 25-55 s",
      [](FlightOptions& o, double dx) { o.steering->segments[1].yaw_rate += dx * kDeg; }, 2e-6,
      true);
}

TEST(Flight6DofSmoothness, RollRate) {
  ExpectSmooth(
      "roll rate", [](FlightOptions& o, double dx) { o.steering->roll_rate += dx * kDeg; }, 1e-5,
      true);
}

TEST(Flight6DofSmoothness, StageOneAim) {
  ExpectSmooth(
      "stage I aim radius", [](FlightOptions& o, double dx) { o.stage1_aim->radius += dx; }, 1.0,
      false);
  ExpectSmooth(
      "stage I aim radius rate",
      [](FlightOptions& o, double dx) { o.stage1_aim->radius_rate += dx; }, 1e-2, false);
}

}  // namespace
}  // namespace titan::sim
