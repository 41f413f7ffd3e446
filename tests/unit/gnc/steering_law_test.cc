#include "common/gnc/steering_law.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/gnc/aim_points.h"
#include "common/math/orbital_elements.h"

namespace titan::gnc {
namespace {

// The narrow pass's jets (the solve is the same code for every width).
using SteeringJet = gnc::SteeringJet<math::kTangentWidth>;
using SteeringJet3 = gnc::SteeringJet3<math::kTangentWidth>;
using TangentStageAim = gnc::TangentStageAim<math::kTangentWidth>;
using TangentSteeringSolution = gnc::TangentSteeringSolution<math::kTangentWidth>;

using testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kG0 = 9.80665;         // [m/s^2] standard gravity (Isp to exhaust velocity)
constexpr double kMu = 3.986004418e14;  // [m^3/s^2] WGS-84 GM
constexpr double kRe = 6378137.0;       // [m] WGS-84 equatorial radius
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Park orbit of the paper (Table 5): 84.5 x 118 nmi, i = 28.62 deg; node 30.29 deg.
constexpr double kInclination = 28.62 * kDeg;
constexpr double kNode = 30.29 * kDeg;
constexpr double kPerigeeRadius = kRe + 156.5e3;
constexpr double kApogeeRadius = kRe + 218.5e3;

// Stage II: 467 kN vacuum thrust, Isp 316 s, 50 t at ignition.
constexpr double kThrust2 = 467e3;
constexpr double kMassFlow2 = kThrust2 / (316.0 * kG0);
// Stage I from 131 s: 2.4 MN, Isp 302 s, 190 t burning to 35 t.
constexpr double kThrust1 = 2.4e6;
constexpr double kMassFlow1 = kThrust1 / (302.0 * kG0);
constexpr double kBurnout1 = 131.0 + (190e3 - 35e3) / kMassFlow1;

template <class F>
std::string InvalidArgumentMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}

// State at radius, speed and flight-path angle in the plane (inclination, node), at argument
// of latitude u, with the heading turned out of the plane by psi.
void InPlaneState(double radius, double speed, double gamma, double u, double psi,
                  Eigen::Vector3d& p, Eigen::Vector3d& v) {
  const Eigen::Vector3d n = OrbitNormal(kInclination, kNode);
  const Eigen::Vector3d nodal(std::cos(kNode), std::sin(kNode), 0.0);
  const Eigen::Vector3d rhat = std::cos(u) * nodal + std::sin(u) * n.cross(nodal);
  const Eigen::Vector3d dhat = n.cross(rhat);
  p = radius * rhat;
  v = speed *
      (std::cos(gamma) * (std::cos(psi) * dhat + std::sin(psi) * n) + std::sin(gamma) * rhat);
}

struct Case {
  StageAim aim;
  double t = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  VehiclePerformance performance;
  bool burn_to_depletion = false;
  double burnout_time = kInf;
};

// Stage II at 315 s: 150 km altitude, 5.7 km/s, 3 deg flight-path angle, 0.5 deg out of plane.
Case StageTwoCase() {
  Case c;
  c.aim = PerigeeInjectionAim(kPerigeeRadius, kApogeeRadius, kInclination, kNode, kMu);
  c.t = 315.0;
  InPlaneState(kRe + 150e3, 5700.0, 3.0 * kDeg, 20.0 * kDeg, 0.5 * kDeg, c.p, c.v);
  c.performance = {kThrust2, 50e3, kMassFlow2};
  c.burn_to_depletion = false;
  c.burnout_time = 315.0 + 40e3 / kMassFlow2;  // 10 t of the 50 t is not propellant
  return c;
}

// Stage I at 131 s: 60 km altitude, 2 km/s, 25 deg; aim 140 km, +200 m/s at burnout.
Case StageOneCase() {
  Case c;
  c.aim.radius = kRe + 140e3;
  c.aim.radius_rate = 200.0;
  c.aim.orbit_normal_I = OrbitNormal(kInclination, kNode);
  c.t = 131.0;
  InPlaneState(kRe + 60e3, 2000.0, 25.0 * kDeg, 10.0 * kDeg, 0.5 * kDeg, c.p, c.v);
  c.performance = {kThrust1, 190e3, kMassFlow1};
  c.burn_to_depletion = true;
  c.burnout_time = kBurnout1;
  return c;
}

SteeringSolution Solve(const Case& c, const SteeringParameters& previous = {},
                       const SteeringSolverOptions& options = {}) {
  return SolveSteering(c.aim, c.t, c.p, c.v, c.performance, kMu, previous, c.burn_to_depletion,
                       c.burnout_time, options);
}

void ExpectSameParameters(const SteeringParameters& a, const SteeringParameters& b) {
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.lambda_I, b.lambda_I);
  EXPECT_EQ(a.lambda_dot_I, b.lambda_dot_I);
  EXPECT_EQ(a.t_ref, b.t_ref);
  EXPECT_EQ(a.t_solve, b.t_solve);
  EXPECT_EQ(a.t_go, b.t_go);
}

SteeringParameters SomeValidParameters() {
  SteeringParameters p;
  p.lambda_I = Eigen::Vector3d(0.0, 1.0, 0.0);
  p.lambda_dot_I = Eigen::Vector3d(0.001, 0.0, 0.0);
  p.t_ref = 400.0;
  p.t_solve = 310.0;
  p.t_go = 170.0;
  p.valid = true;
  return p;
}

// ---------------------------------------------------------------------------------------------
// Aim points

TEST(AimPointsTest, OrbitNormalIsTheAngularMomentumDirectionOfTheOrbit) {
  // Invariant against the independent orbital-elements module: the state of an orbit with
  // elements (i, Omega) has h / |h| = OrbitNormal(i, Omega), and the angles come back.
  for (double inclination : {0.3 * kDeg, 28.62 * kDeg, 90.0 * kDeg, 151.0 * kDeg}) {
    for (double node : {0.0, 30.29 * kDeg, 200.0 * kDeg, 359.0 * kDeg}) {
      math::KeplerianElements elements;
      elements.semi_major_axis = 6.6e6;
      elements.eccentricity = 0.01;
      elements.inclination = inclination;
      elements.longitude_of_ascending_node = node;
      elements.argument_of_perigee = 1.0;
      elements.true_anomaly = 0.5;
      const math::OrbitState state = math::StateFromKeplerianElements(elements);
      const Eigen::Vector3d h = state.p_I.cross(state.v_I).normalized();
      const Eigen::Vector3d n = OrbitNormal(inclination, node);
      EXPECT_NEAR((n - h).norm(), 0.0, 1e-14) << inclination << " " << node;
      EXPECT_NEAR(n.norm(), 1.0, 1e-15);
      EXPECT_NEAR(InclinationOfNormal(n), inclination, 1e-14);
      EXPECT_NEAR(NodeOfNormal(n), node, 1e-13);
    }
  }
  EXPECT_EQ(NodeOfNormal(Eigen::Vector3d::UnitZ()), 0.0);  // equatorial: node 0
}

TEST(AimPointsTest, PerigeeInjectionAimIsThePerigeeOfTheParkOrbit) {
  // A state with the aim's radius, speed and zero radius rate in the aim plane is the perigee
  // of the 156.5 x 218.5 km orbit (vis-viva); elements from the independent module.
  const StageAim aim = PerigeeInjectionAim(kPerigeeRadius, kApogeeRadius, kInclination, kNode, kMu);
  EXPECT_EQ(aim.radius, kPerigeeRadius);
  EXPECT_EQ(aim.radius_rate, 0.0);
  EXPECT_FALSE(aim.SpeedIsFree());
  std::string why;
  EXPECT_TRUE(aim.Validate(&why)) << why;
  Eigen::Vector3d p;
  Eigen::Vector3d v;
  InPlaneState(aim.radius, aim.speed, 0.0, 1.0, 0.0, p, v);
  const math::OrbitalElements e = math::OrbitalElementsFromState(p, v);
  EXPECT_NEAR(e.perigee_altitude, 156.5e3, 1e-6);
  EXPECT_NEAR(e.apogee_altitude, 218.5e3, 1e-6);
  EXPECT_NEAR(e.inclination, kInclination, 1e-14);
  EXPECT_NEAR(e.longitude_of_ascending_node, kNode, 1e-13);
  EXPECT_NEAR(aim.speed, 7828.5, 0.1);  // sqrt(mu (2 / r_p - 1 / a)) by hand
}

TEST(AimPointsTest, OrbitInjectionAimIsTheOrbitStateAtItsTrueAnomaly) {
  // Elements -> state by the independent orbital-elements module, at 25 deg of true anomaly.
  const double nu = 25.0 * std::numbers::pi / 180.0;
  const StageAim aim =
      OrbitInjectionAim(kPerigeeRadius, kApogeeRadius, kInclination, kNode, nu, kMu);
  const double a = 0.5 * (kPerigeeRadius + kApogeeRadius);
  const double e = (kApogeeRadius - kPerigeeRadius) / (kApogeeRadius + kPerigeeRadius);
  math::CentralBody body;
  body.mu = kMu;
  const auto s = math::StateFromKeplerianElements({a, e, kInclination, kNode, 0.7, nu}, body);
  EXPECT_NEAR(aim.radius, s.p_I.norm(), 1e-6);
  EXPECT_NEAR(aim.speed, s.v_I.norm(), 1e-9);
  EXPECT_NEAR(aim.radius_rate, s.p_I.dot(s.v_I) / s.p_I.norm(), 1e-9);
  EXPECT_GT(aim.radius_rate, 0.0);  // past perigee: climbing
  const StageAim perigee =
      OrbitInjectionAim(kPerigeeRadius, kApogeeRadius, kInclination, kNode, 0.0, kMu);
  EXPECT_NEAR(perigee.radius, kPerigeeRadius, 1e-6);
  EXPECT_THROW(
      (void)OrbitInjectionAim(kPerigeeRadius, kApogeeRadius, kInclination, kNode, NAN, kMu),
      std::invalid_argument);
}

TEST(AimPointsTest, ValidateNamesTheBrokenRule) {
  const StageAim good =
      PerigeeInjectionAim(kPerigeeRadius, kApogeeRadius, kInclination, kNode, kMu);
  std::string why;
  StageAim a = good;
  a.radius = -1.0;
  EXPECT_FALSE(a.Validate(&why));
  EXPECT_THAT(why, HasSubstr("StageAim.radius must be positive"));
  EXPECT_THAT(why, HasSubstr("-1"));
  a = good;
  a.radius = kInf;
  EXPECT_FALSE(a.Validate(&why));
  EXPECT_THAT(why, HasSubstr("StageAim.radius"));
  a = good;
  a.radius_rate = kNaN;
  EXPECT_FALSE(a.Validate(&why));
  EXPECT_THAT(why, HasSubstr("StageAim.radius_rate must be finite"));
  a = good;
  a.radius_rate = 100.0;
  a.speed = 50.0;
  EXPECT_FALSE(a.Validate(&why));
  EXPECT_THAT(why, HasSubstr("StageAim.speed must be NaN (free) or finite and greater than "
                             "|radius_rate| = 100"));
  a = good;
  a.speed = kInf;
  EXPECT_FALSE(a.Validate(&why));
  EXPECT_THAT(why, HasSubstr("StageAim.speed"));
  a = good;
  a.orbit_normal_I = Eigen::Vector3d::Zero();
  EXPECT_FALSE(a.Validate(&why));
  EXPECT_THAT(why, HasSubstr("StageAim.orbit_normal_I must be a unit vector"));
  EXPECT_THAT(why, HasSubstr("norm 0"));
  a = good;
  a.orbit_normal_I = Eigen::Vector3d(0.0, 0.0, 2.0);
  EXPECT_FALSE(a.Validate(&why));
  EXPECT_THAT(why, HasSubstr("norm 2"));
  a = good;
  a.orbit_normal_I = Eigen::Vector3d(kNaN, 0.0, 1.0);
  EXPECT_FALSE(a.Validate(&why));
  EXPECT_THAT(why, HasSubstr("StageAim.orbit_normal_I must be finite"));
  a = good;
  a.speed = kNaN;  // free speed is a valid aim (burn to depletion)
  EXPECT_TRUE(a.Validate(&why)) << why;
  EXPECT_TRUE(a.SpeedIsFree());
  EXPECT_TRUE(good.Validate(nullptr));
}

TEST(AimPointsTest, BuildersRejectBadArguments) {
  EXPECT_THAT(InvalidArgumentMessage([] { OrbitNormal(kNaN, 0.0); }),
              HasSubstr("OrbitNormal: inclination and node must be finite"));
  EXPECT_THAT(InvalidArgumentMessage([] { OrbitNormal(0.5, kInf); }), HasSubstr("OrbitNormal"));
  EXPECT_THAT(InvalidArgumentMessage(
                  [] { PerigeeInjectionAim(-5.0, kApogeeRadius, kInclination, kNode, kMu); }),
              HasSubstr("perigee_radius must be positive"));
  EXPECT_THAT(InvalidArgumentMessage([] {
                PerigeeInjectionAim(kPerigeeRadius, kPerigeeRadius - 1.0, kInclination, kNode, kMu);
              }),
              HasSubstr("apogee_radius must be finite and >= perigee_radius"));
  EXPECT_THAT(InvalidArgumentMessage([] {
                PerigeeInjectionAim(kPerigeeRadius, kApogeeRadius, kInclination, kNode, 0.0);
              }),
              HasSubstr("mu must be positive"));
  EXPECT_THAT(InvalidArgumentMessage(
                  [] { PerigeeInjectionAim(kPerigeeRadius, kApogeeRadius, kNaN, kNode, kMu); }),
              HasSubstr("OrbitNormal"));
}

// ---------------------------------------------------------------------------------------------
// Thrust integrals

// Composite Simpson rule of f over [0, T] with n (even) intervals.
template <class F>
double Simpson(F f, double t_go, int n) {
  const double h = t_go / n;
  double sum = f(0.0) + f(t_go);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(i * h);
  return sum * h / 3.0;
}

TEST(ThrustQuadratureRuleTest, IsTheTwentyPointGaussLegendreRule) {
  const ThrustQuadratureRule& rule = GaussLegendreThrustRule();
  constexpr int n = 20;
  // Legendre P_20 and its derivative by the three-term recurrence.
  const auto legendre = [](double z, double* derivative) {
    double p0 = 1.0;
    double p1 = z;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    *derivative = n * (z * p1 - p0) / (z * z - 1.0);
    return p1;
  };
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    // Symmetric, strictly increasing, inside (-1, 1).
    EXPECT_EQ(rule.x[ui], -rule.x[static_cast<std::size_t>(n - 1 - i)]) << i;
    EXPECT_EQ(rule.w[ui], rule.w[static_cast<std::size_t>(n - 1 - i)]) << i;
    if (i > 0) {
      EXPECT_LT(rule.x[ui - 1], rule.x[ui]) << i;
    }
    EXPECT_LT(std::abs(rule.x[ui]), 1.0) << i;
    // A root of P_20 (|P_20'| < 200 here, so rounding leaves a residual of order 1e-14) with
    // the Gauss weight 2 / ((1 - z^2) P_20'(z)^2).
    double dp = 0.0;
    EXPECT_LT(std::abs(legendre(rule.x[ui], &dp)), 1e-13) << i;
    const double weight = 2.0 / ((1.0 - rule.x[ui] * rule.x[ui]) * dp * dp);
    EXPECT_NEAR(rule.w[ui], weight, 1e-14 * weight) << i;
  }
  // Exact for polynomials of degree 2n - 1 = 39, not for degree 40.
  for (int k = 0; k <= 40; ++k) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      sum += rule.w[static_cast<std::size_t>(i)] * std::pow(rule.x[static_cast<std::size_t>(i)], k);
    }
    const double exact = k % 2 == 1 ? 0.0 : 2.0 / (k + 1);
    if (k < 2 * n) {
      EXPECT_NEAR(sum, exact, 4e-16 * 20) << "degree " << k;
    } else {
      EXPECT_GT(std::abs(sum - exact), 1e-12) << "degree " << k;
    }
  }
}

TEST(ThrustIntegralsTest, MatchNumericalQuadratureAndTheRocketEquation) {
  // Stage II and stage I burns; Simpson with 20000 intervals has a relative error below 1e-12
  // here (h^4 f'''' / 180 with f analytic and tau - T >= 43 s).
  struct Burn {
    double ve, mass, mass_flow, t_go;
  };
  for (const Burn& b : {Burn{316.0 * kG0, 50e3, kMassFlow2, 166.0},
                        Burn{302.0 * kG0, 190e3, kMassFlow1, kBurnout1 - 131.0},
                        Burn{316.0 * kG0, 50e3, kMassFlow2, 3.0}}) {
    const double tau = b.mass / b.mass_flow;
    const ThrustIntegrals ti = ComputeThrustIntegrals(b.ve, tau, b.t_go);
    const auto a = [&](double s) { return b.ve / (tau - s); };
    const double l = Simpson(a, b.t_go, 20000);
    const double j = Simpson([&](double s) { return a(s) * s; }, b.t_go, 20000);
    const double s = Simpson([&](double s) { return a(s) * (b.t_go - s); }, b.t_go, 20000);
    const double q = Simpson([&](double s) { return a(s) * (b.t_go - s) * s; }, b.t_go, 20000);
    EXPECT_NEAR(ti.l, l, 1e-11 * l);
    EXPECT_NEAR(ti.j, j, 1e-10 * j);
    EXPECT_NEAR(ti.s, s, 1e-10 * s);
    EXPECT_NEAR(ti.q, q, 1e-10 * q);
    // Tsiolkovsky: L = v_e ln(m0 / m_f).
    const double m_f = b.mass - b.mass_flow * b.t_go;
    EXPECT_NEAR(ti.l, b.ve * std::log(b.mass / m_f), 1e-12 * ti.l);
  }
}

TEST(ThrustIntegralsTest, SolveDenominatorVanishesAsTheCubeOfTimeToGo) {
  // Q - S J / L -> -a0 T^3 / 12 (1 + O(T / tau)) as T -> 0: the gain from a position miss to
  // lambda_dot grows as 1 / T^3, which is why the parameters are frozen near cutoff.
  const double ve = 316.0 * kG0;
  const double tau = 50e3 / kMassFlow2;
  const double a0 = ve / tau;
  for (double t_go : {8.0, 2.0, 0.5}) {
    const ThrustIntegrals ti = ComputeThrustIntegrals(ve, tau, t_go);
    const double denominator = ti.q - ti.s * ti.j / ti.l;
    const double leading = -a0 * t_go * t_go * t_go / 12.0;
    EXPECT_NEAR(denominator / leading, 1.0, 2.0 * t_go / tau) << t_go;
  }
}

TEST(ThrustIntegralsTest, RejectsBurnsOutsideTheMass) {
  EXPECT_THAT(InvalidArgumentMessage([] { ComputeThrustIntegrals(3000.0, 100.0, 100.0); }),
              HasSubstr("0 < t_go < tau"));
  EXPECT_THAT(InvalidArgumentMessage([] { ComputeThrustIntegrals(3000.0, 100.0, 0.0); }),
              HasSubstr("t_go = 0"));
  EXPECT_THAT(InvalidArgumentMessage([] { ComputeThrustIntegrals(-1.0, 100.0, 10.0); }),
              HasSubstr("exhaust_velocity = -1"));
  EXPECT_THAT(InvalidArgumentMessage([] { ComputeThrustIntegrals(3000.0, kNaN, 10.0); }),
              HasSubstr("tau = nan"));
}

// ---------------------------------------------------------------------------------------------
// The law

TEST(ThrustDirectionTest, IsTheLinearTangentLaw) {
  // Invariant of the law: unit direction in the plane of lambda and lambda_dot, equal to lambda
  // at t_ref, with tan(angle from lambda) = |lambda_dot| (t - t_ref).
  SteeringParameters p;
  p.lambda_I = Eigen::Vector3d(1.0, 2.0, 2.0) / 3.0;
  p.lambda_dot_I = 0.004 * Eigen::Vector3d(2.0, -1.0, 0.0) / std::sqrt(5.0);
  p.t_ref = 400.0;
  p.valid = true;
  EXPECT_NEAR((ThrustDirection(p, p.t_ref) - p.lambda_I).norm(), 0.0, 1e-16);
  const Eigen::Vector3d plane_normal = p.lambda_I.cross(p.lambda_dot_I).normalized();
  for (double t : {0.0, 300.0, 399.0, 401.0, 550.0, 2000.0}) {
    const Eigen::Vector3d u = ThrustDirection(p, t);
    EXPECT_NEAR(u.norm(), 1.0, 1e-15);
    EXPECT_NEAR(u.dot(plane_normal), 0.0, 1e-15);
    const double along_rate = u.dot(p.lambda_dot_I.normalized());
    const double along_lambda = u.dot(p.lambda_I);
    EXPECT_GT(along_lambda, 0.0);  // never saturates or turns back
    EXPECT_NEAR(along_rate / along_lambda, p.lambda_dot_I.norm() * (t - p.t_ref), 1e-13);
  }
}

TEST(ThrustDirectionTest, RejectsInvalidParameters) {
  EXPECT_THAT(InvalidArgumentMessage([] { ThrustDirection(SteeringParameters{}, 0.0); }),
              HasSubstr("SteeringParameters.valid is false"));
  EXPECT_THAT(InvalidArgumentMessage([] { ThrustDirection(SomeValidParameters(), kNaN); }),
              HasSubstr("t must be finite"));
}

// ---------------------------------------------------------------------------------------------
// The solve

TEST(SolveSteeringTest, StageTwoColdStartConvergesInAFewIterations) {
  const Case c = StageTwoCase();
  const SteeringSolution s = Solve(c);
  ASSERT_EQ(s.status, SolveStatus::kConverged);
  // Measured: 9 iterations to the default 1 mm / 1 um/s; the miss falls about tenfold per
  // iteration (see docs), 12 leaves margin for a state-dependent extra iteration.
  EXPECT_LE(s.iterations, 12);
  const SteeringParameters& p = s.parameters;
  EXPECT_TRUE(p.valid);
  EXPECT_NEAR(p.lambda_I.norm(), 1.0, 1e-15);
  EXPECT_NEAR(p.lambda_I.dot(p.lambda_dot_I), 0.0, 1e-17);
  EXPECT_EQ(p.t_solve, c.t);
  // Burn time of the ideal velocity gain: between the Delta-v (2.1 km/s) without losses and
  // the propellant available.
  EXPECT_GT(p.t_go, 150.0);
  EXPECT_LT(p.t_go, c.burnout_time - c.t);
  // The solve's own predicted cutoff state meets the aim to the convergence tolerance.
  const Eigen::Vector3d& rf = s.predicted_p_I;
  const Eigen::Vector3d& vf = s.predicted_v_I;
  const SteeringSolverOptions o;
  EXPECT_NEAR(rf.norm(), c.aim.radius, o.position_tolerance);
  EXPECT_NEAR(vf.norm(), c.aim.speed, o.velocity_tolerance);
  EXPECT_NEAR(rf.dot(vf) / rf.norm(), c.aim.radius_rate, o.velocity_tolerance);
  EXPECT_NEAR(rf.dot(c.aim.orbit_normal_I), 0.0, o.position_tolerance);
  EXPECT_NEAR(vf.dot(c.aim.orbit_normal_I), 0.0, o.velocity_tolerance);
  // Five iterations already put the prediction within 1 m and 0.05 m/s of the converged one
  // (measured 0.06 m, 0.004 m/s).
  SteeringSolverOptions five;
  five.max_iterations = 5;
  const SteeringSolution s5 = Solve(c, {}, five);
  EXPECT_EQ(s5.status, SolveStatus::kNotConverged);
  EXPECT_LT((s5.predicted_p_I - rf).norm(), 1.0);
  EXPECT_LT((s5.predicted_v_I - vf).norm(), 0.05);
}

TEST(SolveSteeringTest, StageOneBurnToDepletionConverges) {
  const Case c = StageOneCase();
  const SteeringSolution s = Solve(c);
  ASSERT_EQ(s.status, SolveStatus::kConverged);
  EXPECT_LE(s.iterations, 12);  // measured 8
  EXPECT_DOUBLE_EQ(s.parameters.t_go, kBurnout1 - c.t);
  EXPECT_NEAR(s.parameters.lambda_I.dot(s.parameters.lambda_dot_I), 0.0, 1e-17);
  const Eigen::Vector3d& rf = s.predicted_p_I;
  const Eigen::Vector3d& vf = s.predicted_v_I;
  EXPECT_NEAR(rf.norm(), c.aim.radius, 1e-3);
  EXPECT_NEAR(rf.dot(vf) / rf.norm(), c.aim.radius_rate, 1e-6);
  EXPECT_NEAR(vf.dot(c.aim.orbit_normal_I), 0.0, 1e-6);
  // The free speed is what the burn leaves: below the ideal gain v0 + L, above it minus the
  // gravity loss bound g0 T.
  const double l = 302.0 * kG0 * std::log(190.0 / 35.0);
  EXPECT_LT(vf.norm(), c.v.norm() + l);
  EXPECT_GT(vf.norm(), c.v.norm() + l - kG0 * s.parameters.t_go);
}

TEST(SolveSteeringTest, WithoutASolverStateIsAFunctionOfTheStateAlone) {
  // Previous parameters without a solver state (or warm starts off): the iteration starts from
  // the state alone, so a different (valid) previous solution gives bit-identical parameters.
  SteeringSolverOptions cold_only;
  cold_only.warm_start = false;
  for (const Case& c : {StageTwoCase(), StageOneCase()}) {
    const SteeringSolution cold = Solve(c);
    ASSERT_EQ(cold.status, SolveStatus::kConverged);
    ASSERT_TRUE(cold.parameters.has_solver_state);
    const SteeringSolution other = Solve(c, SomeValidParameters());
    ExpectSameParameters(cold.parameters, other.parameters);
    EXPECT_EQ(cold.iterations, other.iterations);
    const SteeringSolution off = Solve(c, cold.parameters, cold_only);
    ExpectSameParameters(cold.parameters, off.parameters);
    EXPECT_EQ(cold.iterations, off.iterations);
  }
}

// The next guidance cycle, one second on (the state flown on the law of this cycle's solve,
// Euler steps of 10 ms with point-mass gravity): started from this cycle's fixed point, the
// solve converges to the cold start's answer within the convergence tolerances, in fewer
// iterations.
TEST(SolveSteeringTest, WarmStartFromThePreviousCycleMeetsTheColdStartInFewerIterations) {
  for (const Case& first : {StageTwoCase(), StageOneCase()}) {
    const SteeringSolution s0 = Solve(first);
    ASSERT_EQ(s0.status, SolveStatus::kConverged);
    Case next = first;
    for (int k = 0; k < 100; ++k) {
      const double dt = 0.01;
      const Eigen::Vector3d u = ThrustDirection(s0.parameters, next.t);
      const Eigen::Vector3d a = (next.performance.thrust / next.performance.mass) * u -
                                (kMu / std::pow(next.p.norm(), 3)) * next.p;
      next.p += next.v * dt;
      next.v += a * dt;
      next.performance.mass -= next.performance.mass_flow * dt;
      next.t += dt;
    }
    const SteeringSolution cold = Solve(next);
    const SteeringSolution warm = Solve(next, s0.parameters);
    ASSERT_EQ(cold.status, SolveStatus::kConverged);
    ASSERT_EQ(warm.status, SolveStatus::kConverged);
    EXPECT_LT(warm.iterations, cold.iterations);
    EXPECT_LT((warm.parameters.lambda_I - cold.parameters.lambda_I).norm(), 1e-7);
    EXPECT_LT((warm.parameters.lambda_dot_I - cold.parameters.lambda_dot_I).norm(), 1e-9);
    EXPECT_NEAR(warm.parameters.t_go, cold.parameters.t_go, 1e-5);
    EXPECT_LT((warm.predicted_p_I - cold.predicted_p_I).norm(), 1e-2);
    EXPECT_LT((warm.predicted_v_I - cold.predicted_v_I).norm(), 1e-5);
    std::printf("[ measure ] %s: %d iterations from a cold start, %d from the previous cycle\n",
                first.burn_to_depletion ? "stage I" : "stage II", cold.iterations, warm.iterations);
  }
}

// A solver state that leads nowhere (the predicted cutoff at the Earth's centre) does not stop
// a solve that converges from the state alone: the warm start that fails is tried cold.
TEST(SolveSteeringTest, AFailingWarmStartIsTriedCold) {
  for (const Case& c : {StageTwoCase(), StageOneCase()}) {
    const SteeringSolution cold = Solve(c);
    ASSERT_EQ(cold.status, SolveStatus::kConverged);
    SteeringParameters broken = cold.parameters;
    broken.solver_state.fill(0.0);
    const SteeringSolution s = Solve(c, broken);
    ASSERT_EQ(s.status, SolveStatus::kConverged);
    ExpectSameParameters(s.parameters, cold.parameters);
  }
}

TEST(SolveSteeringTest, InsufficientPropellantKeepsThePreviousParameters) {
  Case c = StageTwoCase();
  c.burnout_time = c.t + 100.0;  // the aim needs about 166 s
  const SteeringParameters previous = SomeValidParameters();
  const SteeringSolution s = Solve(c, previous);
  EXPECT_EQ(s.status, SolveStatus::kInsufficientPropellant);
  EXPECT_EQ(ToString(s.status), "insufficient propellant");
  ExpectSameParameters(s.parameters, previous);
}

// The cold start's first iterate (cutoff point above the current position, gravity along the
// current vertical at both ends) overestimates the burn. A stage whose propellant suffices
// only for the converged burn must still be solved: the iterates are clamped to the burn
// available and only a solve that needs more at its end is short of propellant. (In the
// bundled flight the first stage II solve at 315 s asked 230 s of 224 s available and the
// guidance held the attitude for 126 s before this rule.)
TEST(SolveSteeringTest, AnOverestimatingFirstIterateDoesNotStopAFeasibleSolve) {
  Case c = StageTwoCase();
  const SteeringSolution full = Solve(c);
  ASSERT_EQ(full.status, SolveStatus::kConverged);
  // Half a second of spare burn: less than the first iterate's overestimate.
  SteeringSolverOptions probe;
  probe.max_iterations = 1;
  c.burnout_time = c.t + full.parameters.t_go + 0.5;
  const SteeringSolution tight_first = Solve(c, {}, probe);
  EXPECT_EQ(tight_first.status, SolveStatus::kInsufficientPropellant)
      << "the first iterate should need more than the converged burn plus 0.5 s";
  const SteeringSolution tight = Solve(c);
  ASSERT_EQ(tight.status, SolveStatus::kConverged);
  EXPECT_NEAR(tight.parameters.t_go, full.parameters.t_go, 1e-9);
  // One second short of the converged burn: insufficient at the end, previous kept.
  c.burnout_time = c.t + full.parameters.t_go - 1.0;
  const SteeringParameters previous = SomeValidParameters();
  const SteeringSolution short_burn = Solve(c, previous);
  EXPECT_EQ(short_burn.status, SolveStatus::kInsufficientPropellant);
  ExpectSameParameters(short_burn.parameters, previous);
}

TEST(SolveSteeringTest, UnreachableAimKeepsThePreviousParameters) {
  // Stage I cannot reach a radius rate of 5 km/s with L = 5.0 km/s against gravity.
  Case c = StageOneCase();
  c.aim.radius_rate = 5000.0;
  const SteeringParameters previous = SomeValidParameters();
  const SteeringSolution s = Solve(c, previous);
  EXPECT_EQ(s.status, SolveStatus::kNoSolution);
  EXPECT_EQ(ToString(s.status), "no solution");
  ExpectSameParameters(s.parameters, previous);
  // No previous solution either: still invalid, reported.
  const SteeringSolution cold = Solve(c);
  EXPECT_EQ(cold.status, SolveStatus::kNoSolution);
  EXPECT_FALSE(cold.parameters.valid);
}

TEST(SolveSteeringTest, IterationLimitKeepsThePreviousParameters) {
  SteeringSolverOptions options;
  options.max_iterations = 2;
  const SteeringParameters previous = SomeValidParameters();
  const SteeringSolution s = Solve(StageTwoCase(), previous, options);
  EXPECT_EQ(s.status, SolveStatus::kNotConverged);
  EXPECT_EQ(ToString(s.status), "not converged");
  EXPECT_EQ(s.iterations, 2);
  ExpectSameParameters(s.parameters, previous);
  EXPECT_EQ(ToString(SolveStatus::kConverged), "converged");
}

TEST(SolveSteeringTest, RejectsInvalidInputsNamingThem) {
  const Case good = StageTwoCase();
  const auto message = [](Case c, SteeringParameters previous = {},
                          SteeringSolverOptions options = {}, double mu = kMu) {
    return InvalidArgumentMessage([&] {
      SolveSteering(c.aim, c.t, c.p, c.v, c.performance, mu, previous, c.burn_to_depletion,
                    c.burnout_time, options);
    });
  };
  Case c = good;
  c.aim.radius = -6.5e6;
  EXPECT_THAT(message(c), HasSubstr("SolveSteering: StageAim.radius must be positive"));
  c = good;
  c.aim.orbit_normal_I.setZero();
  EXPECT_THAT(message(c), HasSubstr("StageAim.orbit_normal_I must be a unit vector"));
  c = good;
  c.performance.thrust = 0.0;
  EXPECT_THAT(message(c), HasSubstr("VehiclePerformance.thrust must be positive"));
  c = good;
  c.performance.mass = kNaN;
  EXPECT_THAT(message(c), HasSubstr("VehiclePerformance.mass must be positive"));
  c = good;
  c.performance.mass_flow = -1.0;
  EXPECT_THAT(message(c), HasSubstr("VehiclePerformance.mass_flow must be positive"));
  c = good;
  c.t = kInf;
  EXPECT_THAT(message(c), HasSubstr("t must be finite"));
  c = good;
  c.p.setZero();
  EXPECT_THAT(message(c), HasSubstr("p_I must be finite and non-zero"));
  c = good;
  c.p.x() = kNaN;
  EXPECT_THAT(message(c), HasSubstr("p_I must be finite"));
  c = good;
  c.v.y() = kInf;
  EXPECT_THAT(message(c), HasSubstr("v_I must be finite"));
  EXPECT_THAT(message(good, {}, {}, -1.0), HasSubstr("mu must be positive and finite, got -1"));
  c = good;
  c.burn_to_depletion = true;
  EXPECT_THAT(message(c), HasSubstr("StageAim.speed must be NaN"));
  c = good;
  c.aim.speed = kNaN;
  EXPECT_THAT(message(c), HasSubstr("the cutoff needs a speed aim"));
  c = good;
  c.burnout_time = c.t;
  EXPECT_THAT(message(c), HasSubstr("burnout_time must be after t = 315"));
  c = good;
  c.burnout_time = kNaN;
  EXPECT_THAT(message(c), HasSubstr("burnout_time must be after t"));
  c = StageOneCase();
  c.burnout_time = kInf;
  EXPECT_THAT(message(c), HasSubstr("burnout_time must be finite for a burn to depletion"));
  c = StageOneCase();
  c.burnout_time = c.t + 300.0;  // 190 t at 810 kg/s lasts 234 s
  EXPECT_THAT(message(c), HasSubstr("leaves no mass"));
  SteeringParameters broken = SomeValidParameters();
  broken.t_go = kNaN;
  EXPECT_THAT(message(good, broken), HasSubstr("previous parameters are marked valid"));
  broken = SomeValidParameters();
  broken.has_solver_state = true;
  broken.solver_state[4] = kNaN;
  EXPECT_THAT(message(good, broken), HasSubstr("previous parameters are marked valid"));
  SteeringSolverOptions options;
  options.max_iterations = 0;
  EXPECT_THAT(message(good, {}, options),
              HasSubstr("SteeringSolverOptions.max_iterations must be >= 1, got 0"));
}

TEST(SolveSteeringTest, OptionsValidateNamesTheField) {
  std::string why;
  EXPECT_TRUE(SteeringSolverOptions{}.Validate(&why)) << why;
  SteeringSolverOptions o;
  o.position_tolerance = 0.0;
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_THAT(why, HasSubstr("SteeringSolverOptions.position_tolerance must be positive"));
  o = {};
  o.velocity_tolerance = kNaN;
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_THAT(why, HasSubstr("SteeringSolverOptions.velocity_tolerance must be positive"));
  VehiclePerformance performance{kThrust2, 50e3, kMassFlow2};
  EXPECT_TRUE(performance.Validate(&why)) << why;
  EXPECT_NEAR(performance.ExhaustVelocity(), 316.0 * kG0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// The solve in jets

// The parameters of a solve as one vector: lambda, lambda_dot, t_ref, t_go.
Eigen::Matrix<double, 8, 1> Flat(const SteeringParameters& p) {
  Eigen::Matrix<double, 8, 1> f;
  f << p.lambda_I, p.lambda_dot_I, p.t_ref, p.t_go;
  return f;
}

// A case's inputs in jets: the position along directions 0-2, the velocity 3-5, the mass 6
// and the aim radius 7.
struct SeededCase {
  TangentStageAim aim;
  SteeringJet3 p, v;
  SteeringJet mass;
};
SeededCase SeededInputs(const Case& c) {
  SeededCase s;
  s.aim.radius = SteeringJet::Seed(c.aim.radius, 7);
  s.aim.radius_rate = SteeringJet(c.aim.radius_rate);
  s.aim.speed = SteeringJet(c.aim.speed);
  s.aim.orbit_normal_I = c.aim.orbit_normal_I;
  for (int i = 0; i < 3; ++i) {
    s.p[i] = SteeringJet::Seed(c.p[i], i);
    s.v[i] = SteeringJet::Seed(c.v[i], 3 + i);
  }
  s.mass = SteeringJet::Seed(c.performance.mass, 6);
  return s;
}

// The jets of the solve along the position (3), the velocity (3), the mass and the aim radius
// against central differences of SolveSteering (steps 30 m, 0.03 m/s, 3 kg, 30 m: the solve stops
// within 1 mm and 1 um/s of its fixed point, so smaller steps see that, larger ones curvature).
void CheckJetsAgainstCentralDifferences(const Case& c, const char* name) {
  const SteeringSolution s = Solve(c);
  ASSERT_EQ(s.status, SolveStatus::kConverged);
  const auto [aim, p, v, mass] = SeededInputs(c);
  // The stage I burnout time moves with the mass only through its own definition (fixed here).
  const TangentSteeringSolution j = SolveSteeringTangent(
      aim, SteeringJet(c.t), p, v, c.performance.thrust, mass, c.performance.mass_flow, kMu, {},
      c.burn_to_depletion, SteeringJet(c.burnout_time));
  ASSERT_EQ(j.status, SolveStatus::kConverged);
  EXPECT_EQ(j.iterations, s.iterations);
  // Values to rounding (Eigen may sum a double vector's squares in another order).
  EXPECT_NEAR(j.parameters.t_go.a, s.parameters.t_go, 1e-12 * s.parameters.t_go);
  EXPECT_NEAR(j.parameters.lambda_I.x().a, s.parameters.lambda_I.x(), 1e-14);
  const double steps[8] = {30.0, 30.0, 30.0, 0.03, 0.03, 0.03, 3.0, 30.0};
  const SteeringJet* flat[8] = {&j.parameters.lambda_I[0],     &j.parameters.lambda_I[1],
                                &j.parameters.lambda_I[2],     &j.parameters.lambda_dot_I[0],
                                &j.parameters.lambda_dot_I[1], &j.parameters.lambda_dot_I[2],
                                &j.parameters.t_ref,           &j.parameters.t_go};
  double worst = 0.0;
  for (int d = 0; d < 8; ++d) {
    Case up = c, down = c;
    if (d < 3) up.p[d] += steps[d], down.p[d] -= steps[d];
    if (d >= 3 && d < 6) up.v[d - 3] += steps[d], down.v[d - 3] -= steps[d];
    if (d == 6) up.performance.mass += steps[d], down.performance.mass -= steps[d];
    if (d == 7) up.aim.radius += steps[d], down.aim.radius -= steps[d];
    const SteeringSolution su = Solve(up), sd = Solve(down);
    ASSERT_EQ(su.status, SolveStatus::kConverged);
    ASSERT_EQ(sd.status, SolveStatus::kConverged);
    const Eigen::Matrix<double, 8, 1> cd =
        (Flat(su.parameters) - Flat(sd.parameters)) / (2.0 * steps[d]);
    for (int k = 0; k < 8; ++k) {
      // The scale of each output's partials: the largest over the directions' steps.
      const double jet = flat[k]->v[d];
      const double scale = std::max(std::abs(cd[k]), 1e-3 * std::abs(flat[k]->v.maxCoeff()));
      const double err = std::abs(jet - cd[k]) / std::max(scale, 1e-300);
      worst = std::max(worst, err);
      EXPECT_LT(err, 2e-3) << name << ": output " << k << " along " << d << ": jet " << jet
                           << ", central " << cd[k];
    }
  }
  std::printf("[ measure ] %s solve jets against central differences: worst relative %.1e\n", name,
              worst);
}

TEST(SolveSteeringTangentTest, StageTwoJetsAreThePartialsOfTheSolve) {
  CheckJetsAgainstCentralDifferences(StageTwoCase(), "stage II");
}

TEST(SolveSteeringTangentTest, StageOneJetsAreThePartialsOfTheSolve) {
  CheckJetsAgainstCentralDifferences(StageOneCase(), "stage I");
}

// A solve's record (the flight's double solve of a guidance cycle) is what the variational
// pass's solve at the same inputs takes: the same jets bit for bit as solving again; a record
// altered shows in the result (so it is the one taken); one from other inputs is not taken.
TEST(SolveSteeringTangentTest, TakesTheRecordOfTheSameSolve) {
  const Case c = StageTwoCase();
  SteeringSolveRecord record;
  const SteeringSolution s = SolveSteering(c.aim, c.t, c.p, c.v, c.performance, kMu, {},
                                           c.burn_to_depletion, c.burnout_time, {}, &record);
  ASSERT_EQ(s.status, SolveStatus::kConverged);
  ASSERT_TRUE(record.valid);
  const auto [aim, p, v, mass] = SeededInputs(c);
  const auto solve = [&](const SteeringSolveRecord* r) {
    return SolveSteeringTangent(aim, SteeringJet(c.t), p, v, c.performance.thrust, mass,
                                c.performance.mass_flow, kMu, {}, c.burn_to_depletion,
                                SteeringJet(c.burnout_time), {}, r);
  };
  const TangentSteeringSolution fresh = solve(nullptr);
  const TangentSteeringSolution taken = solve(&record);
  ASSERT_EQ(taken.status, SolveStatus::kConverged);
  EXPECT_EQ(taken.iterations, fresh.iterations);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(taken.parameters.lambda_I[i].a, fresh.parameters.lambda_I[i].a);
    EXPECT_EQ(taken.parameters.lambda_I[i].v, fresh.parameters.lambda_I[i].v);
    EXPECT_EQ(taken.parameters.lambda_dot_I[i].v, fresh.parameters.lambda_dot_I[i].v);
  }
  EXPECT_EQ(taken.parameters.t_go.v, fresh.parameters.t_go.v);
  EXPECT_EQ(taken.parameters.t_ref.v, fresh.parameters.t_ref.v);

  SteeringSolveRecord altered = record;
  altered.outcome[13] += 1.0;  // t_go
  EXPECT_EQ(solve(&altered).parameters.t_go.a, fresh.parameters.t_go.a + 1.0);

  SteeringSolveRecord other;
  Case moved = c;
  moved.p[0] += 100.0;
  SolveSteering(moved.aim, moved.t, moved.p, moved.v, moved.performance, kMu, {},
                moved.burn_to_depletion, moved.burnout_time, {}, &other);
  ASSERT_TRUE(other.valid);
  other.outcome[13] += 1.0;  // would show if taken
  EXPECT_EQ(solve(&other).parameters.t_go.a, fresh.parameters.t_go.a);
}

}  // namespace
}  // namespace titan::gnc
