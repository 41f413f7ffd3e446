#include "common/gnc/autopilot_design.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace titan::gnc {
namespace {

using testing::HasSubstr;
using Complex = std::complex<double>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class F>
std::string InvalidArgumentMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}

struct NamedPlant {
  std::string name;
  AxisPlant plant;
};

// Representative conditions. Stage 0 near max q: unstable airframe (mu_alpha 0.5-1.5 1/s^2),
// control power 1-3 1/s^2, normal force 20-60 m/s^2/rad, V = 400 m/s, side force of the
// deflected thrust -25 m/s^2/rad (about 2.5 g of thrust). Low q: mu_alpha about 0. Stage II in
// vacuum: no aerodynamics at all.
std::vector<NamedPlant> MaxQPlants() {
  std::vector<NamedPlant> out;
  for (double mu_alpha : {0.5, 1.0, 1.5}) {
    for (double mu_delta : {1.0, 2.0, 3.0}) {
      for (double z_alpha : {20.0, 40.0, 60.0}) {
        out.push_back({"max q mu_alpha " + std::to_string(mu_alpha) + " mu_delta " +
                           std::to_string(mu_delta) + " z_alpha " + std::to_string(z_alpha),
                       AxisPlant{mu_alpha, mu_delta, z_alpha, -25.0, 400.0}});
      }
    }
  }
  return out;
}

std::vector<NamedPlant> OtherPlants() {
  std::vector<NamedPlant> out;
  for (double mu_alpha : {-0.05, 0.0, 0.05}) {
    for (double mu_delta : {1.0, 3.0}) {
      out.push_back(
          {"low q mu_alpha " + std::to_string(mu_alpha) + " mu_delta " + std::to_string(mu_delta),
           AxisPlant{mu_alpha, mu_delta, 2.0, -20.0, 150.0}});
    }
  }
  for (double mu_delta : {0.5, 2.0}) {
    out.push_back({"stage II vacuum mu_delta " + std::to_string(mu_delta),
                   AxisPlant{0.0, mu_delta, 0.0, -8.0, 4000.0}});
  }
  return out;
}

int RightHalfPlaneCount(const Eigen::VectorXcd& poles) {
  int n = 0;
  for (Eigen::Index i = 0; i < poles.size(); ++i) n += poles(i).real() >= 0.0 ? 1 : 0;
  return n;
}

// Pole closest to the imaginary axis, relative to its magnitude.
double RelativeDistanceToAxis(const Eigen::VectorXcd& poles) {
  double best = kInf;
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    best = std::min(best, std::abs(poles(i).real()) / std::abs(poles(i)));
  }
  return best;
}

void PrintDesign(const std::string& name, const AxisDesign& d) {
  std::printf("[ measure ] %s: k_a %.4g, k_r %.4g s, k_w %.4g s^2, k_n %.4g rad/(m/s^2); poles",
              name.c_str(), d.gains.k_attitude, d.gains.k_rate, d.gains.k_acceleration,
              d.gains.k_lateral);
  for (Eigen::Index i = 0; i < d.closed_loop_poles.size(); ++i) {
    std::printf(" %.4g%+.4gj", d.closed_loop_poles(i).real(), d.closed_loop_poles(i).imag());
  }
  std::printf(
      "; GM lower %.2f dB (at %.3g rad/s), upper %.2f dB; PM %.2f deg at %.3g rad/s; "
      "alpha/alpha_wind %.4f\n",
      d.lower_gain_margin_db, d.margins.lower_phase_crossover_rad_s, d.upper_gain_margin_db,
      d.phase_margin_deg, d.crossover_rad_s, d.wind_alpha_gain);
}

// Amplification of one step of any 3-stage 3rd-order Runge-Kutta method on y' = lambda y.
Complex Rk3Amplification(Complex z) { return 1.0 + z + z * z / 2.0 + z * z * z / 6.0; }

// Checks a design that should meet the default spec.
void ExpectMeetsSpec(const std::string& name, const AxisPlant& plant, const AxisDesign& d,
                     const AxisDesignSpec& spec) {
  SCOPED_TRACE(name);
  EXPECT_TRUE(d.meets_spec) << d.why_not;
  EXPECT_EQ(d.why_not, "");
  const double limit = spec.PoleLimit();
  // The pattern is placed at the limit: the attitude pair has |lambda| = limit exactly (to
  // rounding of the 3x3 or 4x4 solve and the eigenvalues), every other pole is slower.
  EXPECT_LE(d.max_pole_magnitude, limit * (1.0 + 1e-9));
  EXPECT_GE(d.max_pole_magnitude, limit * (1.0 - 1e-9));
  EXPECT_EQ(RightHalfPlaneCount(d.closed_loop_poles), 0);
  // The pair has the spec's damping: -Re / |lambda| = zeta. This checks the characteristic
  // polynomial of the design against the eigenvalues of the state matrix.
  int pair = 0;
  for (Eigen::Index i = 0; i < d.closed_loop_poles.size(); ++i) {
    const Complex p = d.closed_loop_poles(i);
    if (std::abs(p.imag()) > 0.0 && std::abs(std::abs(p) - limit) < 1e-8 * limit) {
      EXPECT_NEAR(-p.real() / std::abs(p), spec.attitude_damping, 1e-8);
      ++pair;
    }
  }
  EXPECT_EQ(pair, 2);
  // Every pole is inside the stability region of the flight's 3rd-order Runge-Kutta method:
  // amplification |1 + z + z^2/2 + z^3/6| < 1 per step, z = lambda h.
  for (Eigen::Index i = 0; i < d.closed_loop_poles.size(); ++i) {
    EXPECT_LT(std::abs(Rk3Amplification(d.closed_loop_poles(i) * spec.step)), 1.0);
  }
  EXPECT_EQ(d.closed_loop_poles.size(), plant.AlphaDecoupled() ? 2 : 3);
  // The k_acceleration rule: the algebraic loop gain is the spec's (1: no feedthrough).
  EXPECT_NEAR(1.0 + d.gains.k_acceleration * plant.mu_delta + d.gains.k_lateral * plant.z_delta,
              spec.algebraic_loop_gain, 1e-12);
  EXPECT_NEAR(LoopTransfer(plant, d.gains, Complex(0.0, 1e9)).real(),
              spec.algebraic_loop_gain - 1.0, 1e-6);
  EXPECT_GE(d.lower_gain_margin_db, spec.min_gain_margin_db);
  EXPECT_GE(d.upper_gain_margin_db, spec.min_gain_margin_db);
  EXPECT_GE(d.phase_margin_deg, spec.min_phase_margin_deg);
  EXPECT_EQ(d.margins.nyquist_unstable_poles, 0);
  EXPECT_EQ(d.margins.open_loop_unstable_poles, plant.mu_alpha > 0.0 ? 1 : 0);
  // An unstable airframe has a lower gain margin, a stable or neutral one none.
  if (plant.mu_alpha > 0.0) {
    EXPECT_TRUE(std::isfinite(d.lower_gain_margin_db));
  } else {
    EXPECT_EQ(d.lower_gain_margin_db, kInf);
  }
}

TEST(AutopilotDesign, DesignedPolesWithinLimitAndMarginsMeetSpecOverRepresentativePlants) {
  const AxisDesignSpec spec;
  AxisDesignSpec relief = spec;
  relief.load_relief = true;
  double worst_lower = kInf;
  double worst_phase = kInf;
  for (const NamedPlant& p : MaxQPlants()) {
    const AxisDesign d = DesignAxis(p.plant, spec);
    ExpectMeetsSpec(p.name, p.plant, d, spec);
    const AxisDesign r = DesignAxis(p.plant, relief);
    ExpectMeetsSpec(p.name + " load relief", p.plant, r, relief);
    worst_lower = std::min({worst_lower, d.lower_gain_margin_db, r.lower_gain_margin_db});
    worst_phase = std::min({worst_phase, d.phase_margin_deg, r.phase_margin_deg});
  }
  for (const NamedPlant& p : OtherPlants()) {
    const AxisDesign d = DesignAxis(p.plant, spec);
    ExpectMeetsSpec(p.name, p.plant, d, spec);
    worst_lower = std::min(worst_lower, d.lower_gain_margin_db);
    worst_phase = std::min(worst_phase, d.phase_margin_deg);
  }
  // The pattern follows the spec: a 0.25 s step doubles the limit, other damping and
  // algebraic loop gain are placed as asked.
  AxisDesignSpec other;
  other.step = 0.25;
  other.attitude_damping = 0.8;
  other.algebraic_loop_gain = 1.3;
  for (bool on : {false, true}) {
    other.load_relief = on;
    const AxisPlant mid{1.0, 2.0, 40.0, -25.0, 400.0};
    ExpectMeetsSpec(on ? "0.25 s step, load relief" : "0.25 s step", mid, DesignAxis(mid, other),
                    other);
  }
  std::printf("[ measure ] over %zu plants: worst lower gain margin %.2f dB, worst PM %.2f deg\n",
              MaxQPlants().size() + OtherPlants().size(), worst_lower, worst_phase);
  // One 0.5 s step of the attitude pair (z = lambda h on the pole limit, damping 0.7) against
  // the exact exp(z).
  const Complex z = std::polar(spec.pole_step_product, kPi - std::acos(spec.attitude_damping));
  const Complex rk3 = Rk3Amplification(z);
  std::printf(
      "[ measure ] attitude pair z = lambda h = %.4f%+.4fj: RK3 step |R| %.4f arg %.2f deg, "
      "exact |exp(z)| %.4f arg %.2f deg\n",
      z.real(), z.imag(), std::abs(rk3), std::arg(rk3) * 180.0 / kPi, std::abs(std::exp(z)),
      std::arg(std::exp(z)) * 180.0 / kPi);
  // Representative lines for docs/models.md ("Gain design of one axis").
  const AxisPlant worst{1.5, 1.0, 60.0, -25.0, 400.0};
  PrintDesign("max q mu_a 1.5 mu_d 1 z_a 60", DesignAxis(worst, spec));
  PrintDesign("max q mu_a 1.5 mu_d 1 z_a 60 load relief", DesignAxis(worst, relief));
  const AxisPlant mid{1.0, 2.0, 40.0, -25.0, 400.0};
  PrintDesign("max q mu_a 1.0 mu_d 2 z_a 40", DesignAxis(mid, spec));
  PrintDesign("max q mu_a 1.0 mu_d 2 z_a 40 load relief", DesignAxis(mid, relief));
  PrintDesign("low q mu_a 0 mu_d 2 z_a 2 V 150", DesignAxis({0.0, 2.0, 2.0, -20.0, 150.0}, spec));
  PrintDesign("vacuum mu_d 0.5", DesignAxis({0.0, 0.5, 0.0, -8.0, 4000.0}, spec));
}

// The lower gain margin is where a closed-loop pole crosses the imaginary axis: at the
// computed factor a pole lies on the axis at the phase-crossover frequency, just below it the
// loop is unstable and just above stable. The tolerance 1e-3 relative is far above the
// bisection's resolution (rounding of log10 w) and far below the change of the pole over the
// 1 % steps checked on either side.
void ExpectLowerMarginOnAxis(const std::string& name, const AxisPlant& plant,
                             const AxisGains& gains) {
  SCOPED_TRACE(name);
  const AxisMargins m = ComputeMargins(plant, gains);
  ASSERT_GT(m.lower_gain_factor, 0.0);
  ASSERT_LT(m.lower_gain_factor, 1.0);
  EXPECT_NEAR(m.lower_gain_margin_db, -20.0 * std::log10(m.lower_gain_factor), 1e-12);
  const Eigen::VectorXcd at = ClosedLoopPoles(plant, ScaleLoopGain(gains, m.lower_gain_factor));
  EXPECT_LE(RelativeDistanceToAxis(at), 1e-3);
  double closest = kInf;  // distance of a pole from +j w_crossover
  for (Eigen::Index i = 0; i < at.size(); ++i) {
    closest = std::min(closest, std::abs(at(i) - Complex(0.0, m.lower_phase_crossover_rad_s)));
  }
  EXPECT_LE(closest, 1e-3 * m.lower_phase_crossover_rad_s);
  EXPECT_GT(
      RightHalfPlaneCount(ClosedLoopPoles(plant, ScaleLoopGain(gains, 0.99 * m.lower_gain_factor))),
      0);
  EXPECT_EQ(
      RightHalfPlaneCount(ClosedLoopPoles(plant, ScaleLoopGain(gains, 1.01 * m.lower_gain_factor))),
      0);
  // The Nyquist count of ComputeMargins agrees with the eigenvalues on both sides.
  const AxisGains below = ScaleLoopGain(gains, 0.5 * m.lower_gain_factor);
  EXPECT_EQ(ComputeMargins(plant, below).nyquist_unstable_poles,
            RightHalfPlaneCount(ClosedLoopPoles(plant, below)));
  EXPECT_EQ(m.nyquist_unstable_poles, RightHalfPlaneCount(ClosedLoopPoles(plant, gains)));
}

TEST(AutopilotDesign, LowerGainMarginPutsAClosedLoopPoleOnTheImaginaryAxis) {
  AxisDesignSpec relief;
  relief.load_relief = true;
  for (const NamedPlant& p : MaxQPlants()) {
    ExpectLowerMarginOnAxis(p.name, p.plant, DesignAxis(p.plant, AxisDesignSpec{}).gains);
    AxisGains g = DesignAxis(p.plant, relief).gains;
    ExpectLowerMarginOnAxis(p.name + " load relief", p.plant, g);
    // With a leaky pseudo integral on top (4 states).
    g.k_integral = 0.3;
    g.integral_leak = 0.1;
    ExpectLowerMarginOnAxis(p.name + " load relief + pseudo integral", p.plant, g);
  }
  ExpectLowerMarginOnAxis("low q mu_alpha 0.05", {0.05, 1.0, 2.0, -20.0, 150.0},
                          DesignAxis({0.05, 1.0, 2.0, -20.0, 150.0}, AxisDesignSpec{}).gains);
}

// In this rigid-body model (no actuator lag, no bending) the phase of L(jw) does not return to
// -180 deg above the crossover, so the upper gain margin is infinite unless the algebraic loop
// gain D = 1 + k_w mu_delta + k_n z_delta is below 1: L(inf) = D - 1 < 0, and the loop gain
// factor 1 / (1 - D) makes the algebraic loop singular, a closed-loop pole passing through
// infinity from the left half plane to the right.
TEST(AutopilotDesign, UpperGainMarginAtTheAlgebraicLoopAgreesWithEigenvalues) {
  AxisDesignSpec spec;
  spec.algebraic_loop_gain = 0.5;
  const AxisPlant plant{1.0, 2.0, 40.0, -25.0, 400.0};
  for (bool relief : {false, true}) {
    SCOPED_TRACE(relief ? "load relief" : "attitude only");
    spec.load_relief = relief;
    const AxisDesign d = DesignAxis(plant, spec);
    PrintDesign(std::string("algebraic loop gain 0.5, ") + (relief ? "load relief" : "attitude"),
                d);
    EXPECT_NEAR(d.margins.upper_gain_factor, 2.0, 1e-12);
    EXPECT_NEAR(d.upper_gain_margin_db, 20.0 * std::log10(2.0), 1e-10);
    EXPECT_EQ(d.margins.upper_phase_crossover_rad_s, kInf);
    const Eigen::VectorXcd below = ClosedLoopPoles(plant, ScaleLoopGain(d.gains, 0.999 * 2.0));
    const Eigen::VectorXcd above = ClosedLoopPoles(plant, ScaleLoopGain(d.gains, 1.001 * 2.0));
    EXPECT_EQ(RightHalfPlaneCount(below), 0);
    EXPECT_EQ(RightHalfPlaneCount(above), 1);
    double fastest = 0.0;
    for (Eigen::Index i = 0; i < below.size(); ++i) fastest = std::max(fastest, std::abs(below(i)));
    EXPECT_GT(fastest, 100.0 * spec.PoleLimit());
    EXPECT_THAT(
        InvalidArgumentMessage([&] { ClosedLoopPoles(plant, ScaleLoopGain(d.gains, 2.0)); }),
        HasSubstr("algebraic loop is singular"));
  }
  // The default D = 1 has no upper limit.
  EXPECT_EQ(DesignAxis(plant, AxisDesignSpec{}).upper_gain_margin_db, kInf);
}

// Hand-derived transfer function, independent of the state-space form of LoopTransfer:
// L(s) = [(k_a + k_r s + k_w s^2)(mu_d s + e) / s + k_n (1 + k_i / (s + leak)) (z_d s^2 + V e)]
//        / (s^2 + (z_alpha / V) s - mu_alpha),  e = (mu_d z_alpha - mu_alpha z_delta) / V.
TEST(AutopilotDesign, LoopTransferMatchesTheHandDerivedTransferFunction) {
  const AxisPlant p{1.2, 2.5, 45.0, -22.0, 380.0};
  const AxisGains g{3.0, 1.5, 0.4, 0.02, 0.7, 0.15};
  const double e = (p.mu_delta * p.z_alpha - p.mu_alpha * p.z_delta) / p.speed;
  for (const Complex s :
       {Complex(0.0, 0.3), Complex(0.0, 2.0), Complex(0.5, -1.0), Complex(-0.2, 7.0)}) {
    const Complex attitude =
        (g.k_attitude + g.k_rate * s + g.k_acceleration * s * s) * (p.mu_delta * s + e) / s;
    const Complex lateral = g.k_lateral * (1.0 + g.k_integral / (s + g.integral_leak)) *
                            (p.z_delta * s * s + p.speed * e);
    const Complex expected = (attitude + lateral) / (s * s + p.z_alpha / p.speed * s - p.mu_alpha);
    const Complex got = LoopTransfer(p, g, s);
    EXPECT_NEAR(std::abs(got - expected), 0.0, 1e-12 * std::abs(expected)) << s;
    // ScaleLoopGain scales L exactly.
    EXPECT_NEAR(std::abs(LoopTransfer(p, ScaleLoopGain(g, 3.0), s) - 3.0 * got), 0.0,
                1e-12 * std::abs(got));
  }
  // State counts: alpha and xi states as documented.
  EXPECT_EQ(ClosedLoopPoles(p, g).size(), 4);
  EXPECT_EQ(ClosedLoopPoles(p, AxisGains{3.0, 1.5, 0.4, 0.02, 0.0, 0.0}).size(), 3);
  EXPECT_EQ(ClosedLoopPoles({0.0, 1.0, 0.0, -8.0, 4000.0}, AxisGains{1.0, 1.0}).size(), 2);
}

// A pure pseudo integral (no leak) duplicates the path angle: the closed loop has an
// eigenvalue at 0, as documented.
TEST(AutopilotDesign, PurePseudoIntegralHasAnEigenvalueAtZero) {
  const AxisPlant p{1.0, 2.0, 40.0, -25.0, 400.0};
  AxisDesignSpec relief;
  relief.load_relief = true;
  AxisGains g = DesignAxis(p, relief).gains;
  g.k_integral = 0.3;
  const Eigen::VectorXcd poles = ClosedLoopPoles(p, g);
  double smallest = kInf;
  for (Eigen::Index i = 0; i < poles.size(); ++i) smallest = std::min(smallest, std::abs(poles(i)));
  EXPECT_LT(smallest, 1e-9);
  g.integral_leak = 0.1;
  EXPECT_EQ(RightHalfPlaneCount(ClosedLoopPoles(p, g)), 0);
}

// Roll: phi'' = mu delta with k_a = w^2 / mu, k_r = 2 zeta w / mu is the standard second-order
// loop L = (2 zeta w s + w^2) / s^2, whose phase margin is
// atan(2 zeta / sqrt(sqrt(1 + 4 zeta^4) - 2 zeta^2)) at w_c = w sqrt(sqrt(1 + 4 zeta^4) +
// 2 zeta^2) (e.g. Ogata, Modern Control Engineering, 2nd-order system frequency response).
TEST(AutopilotDesign, RollDesignMatchesTheSecondOrderPhaseMarginFormula) {
  const AxisDesignSpec spec;
  for (double mu : {0.3, 2.0, 8.0}) {
    const AxisDesign d = DesignRollAxis(mu, spec);
    EXPECT_TRUE(d.meets_spec) << d.why_not;
    const double w = spec.PoleLimit();
    const double z = spec.attitude_damping;
    EXPECT_NEAR(d.gains.k_attitude, w * w / mu, 1e-14 * w * w / mu);
    EXPECT_NEAR(d.gains.k_rate, 2.0 * z * w / mu, 1e-14 * w / mu);
    EXPECT_EQ(d.gains.k_acceleration, 0.0);
    EXPECT_EQ(d.gains.k_lateral, 0.0);
    const double root = std::sqrt(1.0 + 4.0 * z * z * z * z);
    const double pm = std::atan(2.0 * z / std::sqrt(root - 2.0 * z * z)) * 180.0 / kPi;
    EXPECT_NEAR(d.phase_margin_deg, pm, 1e-9);
    EXPECT_NEAR(d.crossover_rad_s, w * std::sqrt(root + 2.0 * z * z), 1e-9);
    EXPECT_EQ(d.lower_gain_margin_db, kInf);
    EXPECT_EQ(d.upper_gain_margin_db, kInf);
    ASSERT_EQ(d.closed_loop_poles.size(), 2);
    for (Eigen::Index i = 0; i < 2; ++i) {
      EXPECT_NEAR(std::abs(d.closed_loop_poles(i)), w, 1e-12);
      EXPECT_NEAR(-d.closed_loop_poles(i).real() / w, z, 1e-12);
    }
  }
  PrintDesign("roll mu_d 2", DesignRollAxis(2.0, spec));
}

TEST(AutopilotDesign, AirframeFasterThanThePoleLimitDoesNotMeetTheSpec) {
  // mu_alpha 6 1/s^2: divergence 2.40 rad/s against the limit 1 / 0.5 s = 2 rad/s.
  const AxisPlant plant{6.0, 2.0, 40.0, -25.0, 400.0};
  EXPECT_GT(plant.UnstablePole(), 2.0);
  const AxisDesign d = DesignAxis(plant, AxisDesignSpec{});
  EXPECT_FALSE(d.meets_spec);
  EXPECT_THAT(d.why_not, HasSubstr("the airframe's unstable pole 2.4"));
  EXPECT_THAT(d.why_not, HasSubstr("exceeds the pole limit 2 rad/s"));
  // A tighter step product fails a plant the default accepts: limit 0.8 rad/s, divergence
  // 0.95 rad/s for mu_alpha 1.
  AxisDesignSpec tight;
  tight.pole_step_product = 0.4;
  const AxisPlant mid{1.0, 2.0, 40.0, -25.0, 400.0};
  EXPECT_TRUE(DesignAxis(mid, AxisDesignSpec{}).meets_spec);
  const AxisDesign t = DesignAxis(mid, tight);
  EXPECT_FALSE(t.meets_spec);
  EXPECT_THAT(t.why_not, HasSubstr("exceeds the pole limit 0.8 rad/s"));
  // The divergence rate is the positive root of s^2 + (z_alpha / V) s - mu_alpha.
  const double s = mid.UnstablePole();
  EXPECT_NEAR(s * s + 40.0 / 400.0 * s - 1.0, 0.0, 1e-15);
}

// Quasi-steady response to a constant wind alpha, derived here from the equations directly:
// alpha = theta - alpha_wind (path frozen, gamma = 0, attitude command 0), theta' = theta'' = 0:
//   0 = mu_alpha alpha + mu_delta delta,  delta = -(k_a theta + k_n n),
//   n = z_alpha alpha + z_delta delta,
// two linear equations in (theta, delta).
double IndependentWindAlphaGain(const AxisPlant& p, const AxisGains& g) {
  Eigen::Matrix2d m;
  Eigen::Vector2d rhs;
  // mu_alpha (theta - 1) + mu_delta delta = 0
  m << p.mu_alpha, p.mu_delta,
      // delta + k_a theta + k_n (z_alpha (theta - 1) + z_delta delta) = 0
      g.k_attitude + g.k_lateral * p.z_alpha, 1.0 + g.k_lateral * p.z_delta;
  rhs << p.mu_alpha, g.k_lateral * p.z_alpha;
  const Eigen::Vector2d x = m.partialPivLu().solve(rhs);
  return x(0) - 1.0;  // alpha per unit alpha_wind
}

TEST(AutopilotDesign, LoadReliefReducesTheWindAlphaByTheStatedFraction) {
  for (double fraction : {0.3, 0.5, 0.8}) {
    double worst_lower = kInf;
    double worst_phase = kInf;
    int failed = 0;
    AxisDesignSpec relief;
    relief.load_relief = true;
    relief.load_relief_fraction = fraction;
    for (const NamedPlant& p : MaxQPlants()) {
      SCOPED_TRACE(p.name + " fraction " + std::to_string(fraction));
      const AxisDesign off = DesignAxis(p.plant, AxisDesignSpec{});
      const AxisDesign on = DesignAxis(p.plant, relief);
      const double g_off = IndependentWindAlphaGain(p.plant, off.gains);
      const double g_on = IndependentWindAlphaGain(p.plant, on.gains);
      EXPECT_NEAR(off.wind_alpha_gain, g_off, 1e-12);
      EXPECT_NEAR(on.wind_alpha_gain, g_on, 1e-12);
      // Attitude control alone holds the attitude against the wind's moment on the unstable
      // airframe with a finite stiffness: the airframe turns further out of the wind and alpha
      // is larger than the wind's own, k_a mu_d / (k_a mu_d - mu_alpha) > 1 times -alpha_w.
      EXPECT_LT(g_off, -1.0);
      EXPECT_NEAR(g_on / g_off, 1.0 - fraction, 1e-10);
      EXPECT_GT(on.gains.k_lateral, 0.0);
      if (fraction <= 0.5) {
        EXPECT_TRUE(on.meets_spec) << on.why_not;
      }
      worst_lower = std::min(worst_lower, on.lower_gain_margin_db);
      worst_phase = std::min(worst_phase, on.phase_margin_deg);
      failed += on.meets_spec ? 0 : 1;
    }
    std::printf(
        "[ measure ] load relief fraction %.1f over %zu max q plants: worst lower GM %.2f dB, "
        "worst PM %.2f deg, %d not meeting the spec\n",
        fraction, MaxQPlants().size(), worst_lower, worst_phase, failed);
  }
  // The leaky pseudo integral raises the low-frequency lateral gain by 1 + k_i / leak.
  const AxisPlant plant{1.0, 2.0, 40.0, -25.0, 400.0};
  AxisDesignSpec relief;
  relief.load_relief = true;
  AxisGains g = DesignAxis(plant, relief).gains;
  AxisGains equivalent = g;
  equivalent.k_lateral *= 1.0 + 0.3 / 0.1;
  g.k_integral = 0.3;
  g.integral_leak = 0.1;
  EXPECT_NEAR(QuasiSteadyWindAlphaGain(plant, g), IndependentWindAlphaGain(plant, equivalent),
              1e-12);
  g.integral_leak = 0.0;
  EXPECT_EQ(QuasiSteadyWindAlphaGain(plant, g), 0.0);
}

TEST(AutopilotDesign, LoadReliefWithoutAlphaSensingDoesNotMeetTheSpec) {
  AxisDesignSpec relief;
  relief.load_relief = true;
  const AxisDesign d = DesignAxis({0.0, 1.0, 0.0, -8.0, 4000.0}, relief);
  EXPECT_FALSE(d.meets_spec);
  EXPECT_THAT(d.why_not, HasSubstr("load relief needs a lateral acceleration that senses alpha"));
  EXPECT_EQ(d.gains.k_lateral, 0.0);
}

TEST(AutopilotDesign, ValidationNamesTheField) {
  const AxisDesignSpec spec;
  const AxisPlant good{1.0, 2.0, 40.0, -25.0, 400.0};
  const auto plant_message = [&](AxisPlant p) {
    return InvalidArgumentMessage([&] { DesignAxis(p, spec); });
  };
  AxisPlant p = good;
  p.mu_alpha = kNaN;
  EXPECT_THAT(plant_message(p), HasSubstr("mu_alpha must be finite"));
  p = good;
  p.mu_delta = 0.0;
  EXPECT_THAT(plant_message(p), HasSubstr("mu_delta must be finite and > 0, got 0"));
  p.mu_delta = -1.0;
  EXPECT_THAT(plant_message(p), HasSubstr("mu_delta must be finite and > 0, got -1"));
  p = good;
  p.z_alpha = -1.0;
  EXPECT_THAT(plant_message(p), HasSubstr("z_alpha must be finite and >= 0, got -1"));
  p = good;
  p.z_delta = kInf;
  EXPECT_THAT(plant_message(p), HasSubstr("z_delta must be finite, got inf"));
  p = good;
  p.speed = 0.0;
  EXPECT_THAT(plant_message(p), HasSubstr("speed must be finite and > 0, got 0"));
  EXPECT_THAT(plant_message(p), HasSubstr("AxisPlant"));

  const auto spec_message = [&](AxisDesignSpec s) {
    return InvalidArgumentMessage([&] { DesignAxis(good, s); });
  };
  AxisDesignSpec s;
  s.step = 0.0;
  EXPECT_THAT(spec_message(s), HasSubstr("step must be finite and > 0, got 0"));
  s = AxisDesignSpec{};
  s.pole_step_product = kNaN;
  EXPECT_THAT(spec_message(s), HasSubstr("pole_step_product must be finite and > 0"));
  s = AxisDesignSpec{};
  s.min_gain_margin_db = -1.0;
  EXPECT_THAT(spec_message(s), HasSubstr("min_gain_margin_db must be finite and >= 0, got -1"));
  s = AxisDesignSpec{};
  s.min_phase_margin_deg = 90.0;
  EXPECT_THAT(spec_message(s), HasSubstr("min_phase_margin_deg must be in [0, 90), got 90"));
  s = AxisDesignSpec{};
  s.attitude_damping = 0.0;
  EXPECT_THAT(spec_message(s), HasSubstr("attitude_damping must be in (0, 1], got 0"));
  s.attitude_damping = 1.5;
  EXPECT_THAT(spec_message(s), HasSubstr("attitude_damping must be in (0, 1], got 1.5"));
  s = AxisDesignSpec{};
  s.algebraic_loop_gain = 0.0;
  EXPECT_THAT(spec_message(s), HasSubstr("algebraic_loop_gain must be finite and > 0, got 0"));
  s = AxisDesignSpec{};
  s.load_relief_fraction = 1.0;
  EXPECT_THAT(spec_message(s), HasSubstr("load_relief_fraction must be in [0, 1), got 1"));
  s.load_relief_fraction = -0.1;
  EXPECT_THAT(spec_message(s), HasSubstr("load_relief_fraction must be in [0, 1)"));
  EXPECT_THAT(spec_message(s), HasSubstr("AxisDesignSpec"));
  EXPECT_THAT(InvalidArgumentMessage([&] { DesignRollAxis(1.0, s); }),
              HasSubstr("load_relief_fraction"));

  const auto gains_message = [&](AxisGains g) {
    return InvalidArgumentMessage([&] { ComputeMargins(good, g); });
  };
  const AxisGains gg{1.0, 1.0, 0.0, 0.0, 0.0, 0.0};
  AxisGains g = gg;
  g.k_attitude = kNaN;
  EXPECT_THAT(gains_message(g), HasSubstr("k_attitude must be finite"));
  g = gg;
  g.k_rate = kInf;
  EXPECT_THAT(gains_message(g), HasSubstr("k_rate must be finite"));
  g = gg;
  g.k_acceleration = kNaN;
  EXPECT_THAT(gains_message(g), HasSubstr("k_acceleration must be finite"));
  g = gg;
  g.k_lateral = kNaN;
  EXPECT_THAT(gains_message(g), HasSubstr("k_lateral must be finite"));
  g = gg;
  g.k_integral = kNaN;
  EXPECT_THAT(gains_message(g), HasSubstr("k_integral must be finite"));
  g = gg;
  g.integral_leak = -0.1;
  EXPECT_THAT(gains_message(g), HasSubstr("integral_leak must be finite and >= 0, got -0.1"));
  EXPECT_THAT(InvalidArgumentMessage([&] { ClosedLoopPoles(good, g); }),
              HasSubstr("AxisGains: integral_leak"));

  EXPECT_THAT(InvalidArgumentMessage([&] { DesignRollAxis(0.0, spec); }),
              HasSubstr("mu_delta_roll must be finite and > 0, got 0"));
  EXPECT_THAT(InvalidArgumentMessage([&] { DesignRollAxis(kNaN, spec); }),
              HasSubstr("mu_delta_roll must be finite and > 0"));
  // 1 + k_w mu_delta + k_n z_delta = 0: no solution of the algebraic loop.
  EXPECT_THAT(InvalidArgumentMessage([&] {
                ClosedLoopPoles(good, AxisGains{1.0, 1.0, -0.5, 0.0, 0.0, 0.0});
              }),
              HasSubstr("algebraic loop is singular"));
  // No quasi-steady state: k_a mu_delta - mu_alpha = 0.
  EXPECT_THAT(InvalidArgumentMessage([&] {
                QuasiSteadyWindAlphaGain(good, AxisGains{0.5, 1.0, 0.0, 0.0, 0.0, 0.0});
              }),
              HasSubstr("no quasi-steady state"));
}

}  // namespace
}  // namespace titan::gnc
