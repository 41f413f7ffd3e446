#include "common/gnc/steering_law.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/math/jet.h"
#include "common/math/lu_solve_fixed.h"
#include "common/util/messages.h"

namespace titan::gnc {

namespace {

using util::Fail;
using util::Str;

// Gauss-Legendre points used for the exact thrust integrals of the normalised law. The
// integrand a(s) u(s) is analytic on [0, T] with its nearest singularity at s = tau > T (the
// mass going to zero), so the error falls geometrically with the number of points.
constexpr int kQuadraturePoints = 20;
static_assert(std::tuple_size_v<decltype(ThrustQuadratureRule::x)> == kQuadraturePoints);

// lambda . (downrange direction) below which the free downrange component of the position to
// be gained is not defined (the mean thrust would point across or against the direction of
// motion): no solution.
constexpr double kMinDownrangeCosine = 1e-2;

std::string Str(const Eigen::Vector3d& v) {
  return "(" + Str(v.x()) + ", " + Str(v.y()) + ", " + Str(v.z()) + ")";
}

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

using GaussLegendreRule = ThrustQuadratureRule;

// Nodes and weights of the kQuadraturePoints-point Gauss-Legendre rule on [-1, 1]: the roots
// z_i of the Legendre polynomial P_20 and w_i = 2 / ((1 - z_i^2) P_20'(z_i)^2), by Newton's
// method on the three-term recurrence from cos(pi (i + 3/4) / (n + 1/2)) until the step is at
// most 1e-16, mirrored for the negative half. Written as exact binary (hexadecimal) literals so
// that no solve recomputes them; the unit tests check them against the defining properties.
constexpr GaussLegendreRule kGaussLegendreRule = {
    {-0x1.fc7b5a0c71cep-1,  -0x1.ed8dba7bd769fp-1, -0x1.d31064173fd92p-1, -0x1.ada0bd5efd6e8p-1,
     -0x1.7e1f37346a54ep-1, -0x1.45a8d3fa710dbp-1, -0x1.05905c13f7ff7p-1, -0x1.7eaccf15652c4p-2,
     -0x1.d281636928bc1p-3, -0x1.3973df98b86bp-4,  0x1.3973df98b86bp-4,   0x1.d281636928bc1p-3,
     0x1.7eaccf15652c4p-2,  0x1.05905c13f7ff7p-1,  0x1.45a8d3fa710dbp-1,  0x1.7e1f37346a54ep-1,
     0x1.ada0bd5efd6e8p-1,  0x1.d31064173fd92p-1,  0x1.ed8dba7bd769fp-1,  0x1.fc7b5a0c71cep-1},
    {0x1.209680274e8d9p-6, 0x1.4c9b5ea53b68fp-5, 0x1.00b467df7e473p-4, 0x1.5519fe196e249p-4,
     0x1.a1817a317a824p-4, 0x1.e41ff31573b41p-4, 0x1.0db2c5db26dfap-3, 0x1.230348f34a539p-3,
     0x1.31819b52c5993p-3, 0x1.38d6c490a3375p-3, 0x1.38d6c490a3375p-3, 0x1.31819b52c5993p-3,
     0x1.230348f34a539p-3, 0x1.0db2c5db26dfap-3, 0x1.e41ff31573b41p-4, 0x1.a1817a317a824p-4,
     0x1.5519fe196e249p-4, 0x1.00b467df7e473p-4, 0x1.4c9b5ea53b68fp-5, 0x1.209680274e8d9p-6}};

template <typename S>
using Vec3 = Eigen::Matrix<S, 3, 1>;

// The value of a double or a jet, for the branch decisions of the templated solve.
inline double Val(double x) { return x; }
template <int N>
double Val(const math::Jet<N>& x) {
  return x.a;
}

template <typename S>
S Min(const S& a, const S& b) {  // std::min's choice, by value
  return Val(b) < Val(a) ? b : a;
}

template <typename S>
bool Finite3(const Vec3<S>& v) {
  return std::isfinite(Val(v.x())) && std::isfinite(Val(v.y())) && std::isfinite(Val(v.z()));
}

template <typename S>
S Norm(const Vec3<S>& v) {
  using std::sqrt;
  return sqrt(v.squaredNorm());
}

// Exact thrust integrals of the normalised law over [0, T]: velocity int a u ds and
// displacement int (T - s) a u ds.
template <typename S>
void ExactThrustIntegrals(const GaussLegendreRule& rule, double ve, const S& tau, const S& t_go,
                          const Vec3<S>& lambda, const Vec3<S>& lambda_dot, const S& k,
                          Vec3<S>& v_thrust, Vec3<S>& r_thrust) {
  v_thrust.setZero();
  r_thrust.setZero();
  const S half = 0.5 * t_go;
  for (int i = 0; i < kQuadraturePoints; ++i) {
    const S s = half * (1.0 + rule.x[static_cast<std::size_t>(i)]);
    const S weight = half * rule.w[static_cast<std::size_t>(i)];
    // The law's direction at s (t_ref is K seconds after the current time), unnormalised, and
    // the acceleration ve / (tau - s) along it: one division by the norm for the vector.
    const Vec3<S> u = lambda + lambda_dot * (s - k);
    const Vec3<S> a = ((ve / (tau - s)) / Norm(u)) * u;
    v_thrust += weight * a;
    r_thrust += (weight * (t_go - s)) * a;
  }
}

// ExactThrustIntegrals on doubles: the template's arithmetic, operation for operation (the
// squared norm summed left to right, as Eigen does), node by node in arrays so that the
// processor does two nodes per instruction, then the sums over the nodes in the template's
// order. Bit for bit the template's; this loop runs at every iteration of every solve.
void ExactThrustIntegrals(const GaussLegendreRule& rule, double ve, const double& tau,
                          const double& t_go, const Vec3<double>& lambda,
                          const Vec3<double>& lambda_dot, const double& k, Vec3<double>& v_thrust,
                          Vec3<double>& r_thrust) {
  constexpr std::size_t kNodes = kQuadraturePoints;
  const double l0 = lambda.x(), l1 = lambda.y(), l2 = lambda.z();
  const double d0 = lambda_dot.x(), d1 = lambda_dot.y(), d2 = lambda_dot.z();
  const double half = 0.5 * t_go;
  // Per node: the law's direction before normalisation u, ve / (tau - s), the weights of the
  // velocity and displacement integrals.
  std::array<double, kNodes> u0, u1, u2, c, w_v, w_r, norm;
  for (std::size_t i = 0; i < kNodes; ++i) {
    const double s = half * (1.0 + rule.x[i]);
    const double sk = s - k;
    u0[i] = l0 + d0 * sk;
    u1[i] = l1 + d1 * sk;
    u2[i] = l2 + d2 * sk;
    c[i] = ve / (tau - s);
    w_v[i] = half * rule.w[i];
    w_r[i] = w_v[i] * (t_go - s);
  }
  for (std::size_t i = 0; i < kNodes; ++i) {
    norm[i] = u0[i] * u0[i] + u1[i] * u1[i] + u2[i] * u2[i];
  }
  for (std::size_t i = 0; i < kNodes; ++i) norm[i] = std::sqrt(norm[i]);
  // The thrust acceleration a = (c / |u|) u, times each weight: the terms of the two sums.
  std::array<double, kNodes> v0, v1, v2, r0, r1, r2;
  for (std::size_t i = 0; i < kNodes; ++i) {
    const double scale = c[i] / norm[i];
    const double a0 = scale * u0[i];
    const double a1 = scale * u1[i];
    const double a2 = scale * u2[i];
    v0[i] = w_v[i] * a0;
    v1[i] = w_v[i] * a1;
    v2[i] = w_v[i] * a2;
    r0[i] = w_r[i] * a0;
    r1[i] = w_r[i] * a1;
    r2[i] = w_r[i] * a2;
  }
  double sv0 = 0.0, sv1 = 0.0, sv2 = 0.0, sr0 = 0.0, sr1 = 0.0, sr2 = 0.0;
  for (std::size_t i = 0; i < kNodes; ++i) {
    sv0 += v0[i];
    sv1 += v1[i];
    sv2 += v2[i];
    sr0 += r0[i];
    sr1 += r1[i];
    sr2 += r2[i];
  }
  v_thrust = Vec3<double>(sv0, sv1, sv2);
  r_thrust = Vec3<double>(sr0, sr1, sr2);
}

template <typename S>
Vec3<S> PointMassGravity(const Vec3<S>& r, double mu) {
  const S rn = Norm(r);
  return (-mu / (rn * rn * rn)) * r;
}

// ComputeThrustIntegrals without its checks (the solve checks 0 < t_go < tau first).
template <typename S>
struct ThrustIntegralsOf {
  S l, j, s, q;
};
template <typename S>
ThrustIntegralsOf<S> Integrals(double exhaust_velocity, const S& tau, const S& t_go) {
  using std::log1p;
  ThrustIntegralsOf<S> integrals;
  integrals.l = -exhaust_velocity * log1p(-t_go / tau);
  integrals.j = tau * integrals.l - exhaust_velocity * t_go;
  integrals.s = t_go * integrals.l - integrals.j;
  integrals.q = tau * integrals.s - 0.5 * exhaust_velocity * t_go * t_go;
  return integrals;
}

// The aim of the templated solve: radius, radius rate and (for a speed aim) speed in S.
template <typename S>
struct AimOf {
  S radius, radius_rate, speed;
  Eigen::Vector3d n;  // orbit normal
};

// The outcome of the templated solve (the parameters when converged).
template <typename S>
struct SolveOutcome {
  SolveStatus status = SolveStatus::kNoSolution;
  int iterations = 0;
  Vec3<S> lambda, lambda_dot, r_f, v_f;
  S k, t_go;  // t_ref - t [s]; time to go [s]
};

template <typename S>
SolveOutcome<S> Stop(SolveStatus status, int iterations, const Vec3<S>& r_f, const Vec3<S>& v_f) {
  SolveOutcome<S> out;
  out.status = status;
  out.iterations = iterations;
  out.r_f = r_f;
  out.v_f = v_f;
  return out;
}

// The inputs of one solve on scalar S, with what is computed from them once.
template <typename S>
struct SolveInputs {
  AimOf<S> aim;
  Vec3<S> r0, v0;
  double ve = 0.0;
  S tau, t_available;
  double mu = 0.0;
  bool speed_aim = false;
  Vec3<S> g0;
  S horizontal_speed;
};

template <typename S>
SolveInputs<S> MakeInputs(const AimOf<S>& aim, const Vec3<S>& r0, const Vec3<S>& v0, double ve,
                          const S& tau, const S& t_available, double mu, bool speed_aim) {
  using std::sqrt;
  SolveInputs<S> in{aim, r0, v0, ve, tau, t_available, mu, speed_aim, {}, {}};
  in.g0 = PointMassGravity(r0, mu);
  in.horizontal_speed =
      speed_aim ? S(sqrt(aim.speed * aim.speed - aim.radius_rate * aim.radius_rate)) : S(0.0);
  return in;
}

// What one iteration carries to the next: the predicted cutoff state, the biases of the
// linearised law and (for a speed aim) the velocity to be gained of the time to go.
template <typename S>
struct IterationState {
  Vec3<S> r_f, v_f, v_bias, r_bias, v_go;
};
inline constexpr int kIterationStateSize = 15;
static_assert(std::tuple_size_v<decltype(SteeringParameters::solver_state)> == kIterationStateSize);

// The entries of an iteration state, 0..kIterationStateSize-1 (r_f, v_f, v_bias, r_bias, v_go).
template <typename S>
S& StateEntry(IterationState<S>& z, int i) {
  Vec3<S>* parts[] = {&z.r_f, &z.v_f, &z.v_bias, &z.r_bias, &z.v_go};
  return (*parts[i / 3])[i % 3];
}
template <typename S>
const S& StateEntry(const IterationState<S>& z, int i) {
  return StateEntry(const_cast<IterationState<S>&>(z), i);
}

// One iteration from state z: the next state and the law it solves for, or a stop (status
// other than kConverged, which here means "the iteration completed"; next.r_f and next.v_f
// then hold the cutoff state the stop reports).
template <typename S>
struct IterationOutcome {
  SolveStatus status = SolveStatus::kConverged;
  IterationState<S> next;
  Vec3<S> lambda, lambda_dot;
  S k, t_go;
  bool propellant_limited = false;  // the velocity to be gained needed more burn than available
  bool converged = false;           // every change and miss within the tolerances
};

// One iteration of the solve from z. parameters_only: stop once the law's parameters (lambda,
// lambda_dot, k, t_go) are formed, before the exact thrust integrals and the predicted cutoff
// state that only the next iterate needs (out.next is then not the next iterate).
template <typename S>
IterationOutcome<S> Iterate(const SolveInputs<S>& in, const IterationState<S>& z,
                            const SteeringSolverOptions& options, bool parameters_only = false) {
  using std::expm1;
  using std::sqrt;
  const GaussLegendreRule& rule = kGaussLegendreRule;
  const Eigen::Vector3d& n = in.aim.n;
  const AimOf<S>& aim = in.aim;
  const S& tau = in.tau;
  const double ve = in.ve;
  IterationOutcome<S> out;
  out.next = z;
  const auto stop = [&out](SolveStatus status) {
    out.status = status;
    return out;
  };
  // Time to go: the burn to depletion is fixed; a speed aim burns for the ideal velocity gain
  // (here from the previous iterate, limited to the burn available; checked again below).
  S t_go = in.t_available;
  if (in.speed_aim) {
    t_go = Min(S(-tau * expm1(-Norm(z.v_go) / ve)), in.t_available);
    if (!(Val(t_go) > 0.0)) return stop(SolveStatus::kNoSolution);
    if (!(Val(t_go) < Val(tau))) return stop(SolveStatus::kInsufficientPropellant);
  }
  ThrustIntegralsOf<S> ti = Integrals(ve, tau, t_go);

  // Gravity varying linearly in time from the current to the predicted cutoff position.
  const Vec3<S> g_f = PointMassGravity(z.r_f, in.mu);
  Vec3<S> v_grav = (0.5 * t_go) * (in.g0 + g_f);
  Vec3<S> r_grav = (t_go * t_go) * (in.g0 / 3.0 + g_f / 6.0);

  // Aim geometry at the predicted cutoff point: radial and downrange directions in the plane.
  const Vec3<S> r_in_plane = z.r_f - z.r_f.dot(n.cast<S>()) * n.cast<S>();
  if (!(Val(Norm(r_in_plane)) > 0.0)) return stop(SolveStatus::kNoSolution);
  const Vec3<S> rhat = r_in_plane / Norm(r_in_plane);
  const Vec3<S> dhat = n.cast<S>().cross(rhat);

  // Velocity to be gained (with the bias of the previous iteration).
  Vec3<S> v_go;
  if (in.speed_aim) {
    v_go = in.horizontal_speed * dhat + aim.radius_rate * rhat - in.v0 - v_grav + z.v_bias;
  } else {
    // Downrange speed w free: |a + w dhat| = L.
    const Vec3<S> a = aim.radius_rate * rhat - in.v0 - v_grav + z.v_bias;
    const S ad = a.dot(dhat);
    const S discriminant = ad * ad - a.squaredNorm() + ti.l * ti.l;
    if (!(Val(discriminant) >= 0.0)) return stop(SolveStatus::kNoSolution);
    v_go = a + (-ad + sqrt(discriminant)) * dhat;
  }
  out.next.v_go = v_go;
  const S v_go_norm = Norm(v_go);
  if (!(Val(v_go_norm) > 0.0)) return stop(SolveStatus::kNoSolution);
  if (in.speed_aim) {
    // The burn the velocity to be gained asks for. The early iterates (from the cold start's
    // cutoff point above the current position) overestimate it, so a burn longer than the
    // one available is clamped to it and the iteration goes on: only a solve that still
    // needs more at its end is short of propellant (below).
    const S t_needed = -tau * expm1(-v_go_norm / ve);
    if (!(Val(t_needed) < Val(tau))) return stop(SolveStatus::kInsufficientPropellant);
    out.propellant_limited = Val(t_needed) > Val(in.t_available);
    t_go = Min(t_needed, in.t_available);
    ti = Integrals(ve, tau, t_go);
    r_grav = (t_go * t_go) * (in.g0 / 3.0 + g_f / 6.0);
    v_grav = (0.5 * t_go) * (in.g0 + g_f);
  }
  const Vec3<S> lambda = v_go / v_go_norm;
  const S k = ti.j / ti.l;

  // Position to be gained: radial and out-of-plane parts from the aim, downrange part free
  // and chosen so that lambda . r_go = S (lambda_dot perpendicular to lambda).
  Vec3<S> r_go = aim.radius * rhat - in.r0 - in.v0 * t_go - r_grav + z.r_bias;
  const S lambda_downrange = lambda.dot(dhat);
  if (!(Val(lambda_downrange) > kMinDownrangeCosine)) return stop(SolveStatus::kNoSolution);
  r_go -= r_go.dot(dhat) * dhat;
  r_go += ((ti.s - lambda.dot(r_go)) / lambda_downrange) * dhat;
  const S denominator = ti.q - ti.s * k;
  const Vec3<S> lambda_dot = (r_go - ti.s * lambda) / denominator;
  if (!Finite3(lambda_dot)) return stop(SolveStatus::kNoSolution);
  if (parameters_only) {
    out.lambda = lambda;
    out.lambda_dot = lambda_dot;
    out.k = k;
    out.t_go = t_go;
    return out;
  }

  // Exact contribution of the normalised law; the bias corrects the linearised one.
  Vec3<S> v_thrust;
  Vec3<S> r_thrust;
  ExactThrustIntegrals(rule, ve, tau, t_go, lambda, lambda_dot, k, v_thrust, r_thrust);
  out.next.v_bias = ti.l * lambda - v_thrust;
  out.next.r_bias = r_go - r_thrust;

  // Predicted cutoff state and its miss.
  const Vec3<S> r_f_new = in.r0 + in.v0 * t_go + r_grav + r_thrust;
  const Vec3<S> v_f_new = in.v0 + v_grav + v_thrust;
  const double position_change = Val(Norm(Vec3<S>(r_f_new - z.r_f)));
  const double velocity_change = Val(Norm(Vec3<S>(v_f_new - z.v_f)));
  out.next.r_f = r_f_new;
  out.next.v_f = v_f_new;
  out.lambda = lambda;
  out.lambda_dot = lambda_dot;
  out.k = k;
  out.t_go = t_go;
  if (!Finite3(r_f_new) || !Finite3(v_f_new)) return stop(SolveStatus::kNoSolution);
  const S radius_f = Norm(r_f_new);
  const double radius_miss = Val(radius_f - aim.radius);
  const double radius_rate_miss = Val(r_f_new.dot(v_f_new) / radius_f - aim.radius_rate);
  const double speed_miss = in.speed_aim ? Val(Norm(v_f_new) - aim.speed) : 0.0;
  const double plane_position_miss = Val(r_f_new.dot(n.cast<S>()));
  const double plane_velocity_miss = Val(v_f_new.dot(n.cast<S>()));
  out.converged = position_change <= options.position_tolerance &&
                  velocity_change <= options.velocity_tolerance &&
                  std::abs(radius_miss) <= options.position_tolerance &&
                  std::abs(plane_position_miss) <= options.position_tolerance &&
                  std::abs(radius_rate_miss) <= options.velocity_tolerance &&
                  std::abs(speed_miss) <= options.velocity_tolerance &&
                  std::abs(plane_velocity_miss) <= options.velocity_tolerance;
  return out;
}

// The solve of SolveSteering (see there) on scalar S: double, or jets for its derivatives. Every
// branch is decided on values, so jets iterate exactly as doubles do and their derivatives are
// those of the iteration as executed. *last_state (if not null) gets the state the converged
// iteration started from (the fixed point within the tolerances).
// start (if not null): the state to start from (a warm start) instead of the cold start.
template <typename S>
SolveOutcome<S> SolveCore(const SolveInputs<S>& in, const SteeringSolverOptions& options,
                          IterationState<S>* last_state = nullptr,
                          const IterationState<S>* start = nullptr) {
  const Eigen::Vector3d& n = in.aim.n;
  IterationState<S> z;
  if (start != nullptr) {
    z = *start;
  } else {
    // Cold start from the state alone: the cutoff position is first taken at the aim radius
    // above the current position projected into the target plane, no bias.
    const Vec3<S> r_in_plane = in.r0 - in.r0.dot(n.cast<S>()) * n.cast<S>();
    if (!(Val(Norm(r_in_plane)) > 0.0)) return Stop(SolveStatus::kNoSolution, 0, in.r0, in.v0);
    z.r_f = in.aim.radius * (r_in_plane / Norm(r_in_plane));
    z.v_f = in.v0;
    z.v_bias = Vec3<S>::Zero();
    z.r_bias = Vec3<S>::Zero();
    z.v_go = Vec3<S>::Zero();
    if (in.speed_aim) {
      const Vec3<S> rhat = z.r_f / Norm(z.r_f);
      const Vec3<S> dhat = n.cast<S>().cross(rhat);
      z.v_go = in.horizontal_speed * dhat + in.aim.radius_rate * rhat - in.v0;
    }
  }

  bool propellant_limited = false;  // the last iterate needed more burn than available
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    IterationOutcome<S> it = Iterate(in, z, options);
    if (it.status != SolveStatus::kConverged) {
      return Stop(it.status, iteration, it.next.r_f, it.next.v_f);
    }
    propellant_limited = it.propellant_limited;
    if (it.converged) {
      if (last_state != nullptr) *last_state = z;
      SolveOutcome<S> out;
      out.status = SolveStatus::kConverged;
      out.iterations = iteration;
      out.lambda = it.lambda;
      out.lambda_dot = it.lambda_dot;
      out.k = it.k;
      out.t_go = it.t_go;
      out.r_f = it.next.r_f;
      out.v_f = it.next.v_f;
      return out;
    }
    z = std::move(it.next);
  }
  return Stop(
      propellant_limited ? SolveStatus::kInsufficientPropellant : SolveStatus::kNotConverged,
      options.max_iterations, z.r_f, z.v_f);
}

// The parameters of a converged outcome at solve time t (SteeringParameters or its jets).
template <typename S, typename Parameters>
void SetParameters(const SolveOutcome<S>& r, const S& t, Parameters& p) {
  p.lambda_I = r.lambda;
  p.lambda_dot_I = r.lambda_dot;
  p.t_ref = t + r.k;
  p.t_solve = t;
  p.t_go = r.t_go;
  p.valid = true;
}

// The solution of an outcome: its parameters if converged, else `previous` unchanged.
template <typename Solution, typename S>
Solution ToSolution(const SolveOutcome<S>& r, const S& t,
                    const decltype(Solution::parameters)& previous) {
  Solution solution;
  solution.status = r.status;
  solution.iterations = r.iterations;
  if (r.status != SolveStatus::kConverged) {
    solution.parameters = previous;
  } else {
    SetParameters(r, t, solution.parameters);
  }
  return solution;
}

}  // namespace

const ThrustQuadratureRule& GaussLegendreThrustRule() { return kGaussLegendreRule; }

void ValidateSteeringInputs(std::string_view caller, const StageAim& aim, double t,
                            const Eigen::Vector3d& p_I, const Eigen::Vector3d& v_I,
                            const VehiclePerformance& performance, double mu,
                            const SteeringParameters& previous, bool burn_to_depletion,
                            double burnout_time, const SteeringSolverOptions& options) {
  const std::string who = std::string(caller) + ": ";
  std::string why;
  if (!aim.Validate(&why)) throw std::invalid_argument(who + why);
  if (!performance.Validate(&why)) throw std::invalid_argument(who + why);
  if (!options.Validate(&why)) throw std::invalid_argument(who + why);
  if (!std::isfinite(t)) throw std::invalid_argument(who + "t must be finite, got " + Str(t));
  if (!p_I.allFinite() || p_I.norm() == 0.0) {
    throw std::invalid_argument(who + "p_I must be finite and non-zero, got " + Str(p_I) + " m");
  }
  if (!v_I.allFinite()) {
    throw std::invalid_argument(who + "v_I must be finite, got " + Str(v_I) + " m/s");
  }
  if (!PositiveFinite(mu)) {
    throw std::invalid_argument(who + "mu must be positive and finite, got " + Str(mu) +
                                " m^3/s^2");
  }
  if (burn_to_depletion && !aim.SpeedIsFree()) {
    throw std::invalid_argument(who +
                                "a burn to depletion leaves the speed free, so "
                                "StageAim.speed must be NaN, got " +
                                Str(aim.speed) + " m/s");
  }
  if (!burn_to_depletion && aim.SpeedIsFree()) {
    throw std::invalid_argument(who +
                                "StageAim.speed is free (NaN) but the burn is not to "
                                "depletion: the cutoff needs a speed aim");
  }
  if (std::isnan(burnout_time) || !(burnout_time > t)) {
    throw std::invalid_argument(who + "burnout_time must be after t = " + Str(t) + " s, got " +
                                Str(burnout_time) + " s");
  }
  if (burn_to_depletion) {
    if (!std::isfinite(burnout_time)) {
      throw std::invalid_argument(who +
                                  "burnout_time must be finite for a burn to depletion, "
                                  "got " +
                                  Str(burnout_time) + " s");
    }
    const double burnout_mass = performance.mass - performance.mass_flow * (burnout_time - t);
    if (!(burnout_mass > 0.0)) {
      throw std::invalid_argument(
          who + "burnout_time = " + Str(burnout_time) + " s leaves no mass: mass " +
          Str(performance.mass) + " kg at mass_flow " + Str(performance.mass_flow) +
          " kg/s is gone after " + Str(performance.mass / performance.mass_flow) + " s");
    }
  }
  if (previous.valid && !(previous.lambda_I.allFinite() && previous.lambda_dot_I.allFinite() &&
                          std::isfinite(previous.t_ref) && std::isfinite(previous.t_solve) &&
                          std::isfinite(previous.t_go) &&
                          (!previous.has_solver_state ||
                           std::all_of(previous.solver_state.begin(), previous.solver_state.end(),
                                       [](double v) { return std::isfinite(v); })))) {
    throw std::invalid_argument(who +
                                "previous parameters are marked valid but a field is not "
                                "finite");
  }
}

bool VehiclePerformance::Validate(std::string* why) const {
  if (!PositiveFinite(thrust)) {
    return Fail(why,
                "VehiclePerformance.thrust must be positive and finite, got " + Str(thrust) + " N");
  }
  if (!PositiveFinite(mass)) {
    return Fail(why,
                "VehiclePerformance.mass must be positive and finite, got " + Str(mass) + " kg");
  }
  if (!PositiveFinite(mass_flow)) {
    return Fail(why, "VehiclePerformance.mass_flow must be positive and finite, got " +
                         Str(mass_flow) + " kg/s");
  }
  return true;
}

bool SteeringSolverOptions::Validate(std::string* why) const {
  if (max_iterations < 1) {
    return Fail(why, "SteeringSolverOptions.max_iterations must be >= 1, got " +
                         std::to_string(max_iterations));
  }
  if (!PositiveFinite(position_tolerance)) {
    return Fail(why, "SteeringSolverOptions.position_tolerance must be positive and finite, got " +
                         Str(position_tolerance) + " m");
  }
  if (!PositiveFinite(velocity_tolerance)) {
    return Fail(why, "SteeringSolverOptions.velocity_tolerance must be positive and finite, got " +
                         Str(velocity_tolerance) + " m/s");
  }
  return true;
}

std::string_view ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kNotConverged:
      return "not converged";
    case SolveStatus::kInsufficientPropellant:
      return "insufficient propellant";
    case SolveStatus::kNoSolution:
      return "no solution";
  }
  return "unknown";
}

ThrustIntegrals ComputeThrustIntegrals(double exhaust_velocity, double tau, double t_go) {
  if (!PositiveFinite(exhaust_velocity) || !PositiveFinite(tau) || !PositiveFinite(t_go) ||
      !(t_go < tau)) {
    throw std::invalid_argument(
        "ComputeThrustIntegrals: need exhaust_velocity > 0, tau > 0 and 0 < t_go < tau (all "
        "finite), got exhaust_velocity = " +
        Str(exhaust_velocity) + " m/s, tau = " + Str(tau) + " s, t_go = " + Str(t_go) + " s");
  }
  ThrustIntegrals integrals;
  integrals.l = -exhaust_velocity * std::log1p(-t_go / tau);
  integrals.j = tau * integrals.l - exhaust_velocity * t_go;
  integrals.s = t_go * integrals.l - integrals.j;
  integrals.q = tau * integrals.s - 0.5 * exhaust_velocity * t_go * t_go;
  return integrals;
}

namespace {

std::array<double, 16> InputKey(const SolveInputs<double>& in) {
  return {in.aim.radius, in.aim.radius_rate, in.aim.speed, in.aim.n.x(), in.aim.n.y(),
          in.aim.n.z(),  in.r0.x(),          in.r0.y(),    in.r0.z(),    in.v0.x(),
          in.v0.y(),     in.v0.z(),          in.ve,        in.tau,       in.t_available,
          in.mu};
}

void Keep(const SolveInputs<double>& in, const IterationState<double>& z,
          const SolveOutcome<double>& d, SteeringSolveRecord* record) {
  record->valid = d.status == SolveStatus::kConverged;
  if (!record->valid) return;
  record->inputs = InputKey(in);
  record->speed_aim = in.speed_aim;
  for (int i = 0; i < kIterationStateSize; ++i) {
    record->fixed_point[static_cast<std::size_t>(i)] = StateEntry(z, i);
  }
  const Eigen::Vector3d* parts[] = {&d.lambda, &d.lambda_dot, &d.r_f, &d.v_f};
  for (int i = 0; i < 12; ++i) {
    record->outcome[static_cast<std::size_t>(i)] = (*parts[i / 3])[i % 3];
  }
  record->outcome[12] = d.k;
  record->outcome[13] = d.t_go;
  record->iterations = d.iterations;
}

// The kept solve if its inputs are in's bit for bit (NaN speeds included).
bool Recall(const SteeringSolveRecord& record, const SolveInputs<double>& in,
            IterationState<double>* z, SolveOutcome<double>* d) {
  const std::array<double, 16> key = InputKey(in);
  if (!record.valid || record.speed_aim != in.speed_aim ||
      std::memcmp(key.data(), record.inputs.data(), sizeof(double) * key.size()) != 0) {
    return false;
  }
  for (int i = 0; i < kIterationStateSize; ++i) {
    StateEntry(*z, i) = record.fixed_point[static_cast<std::size_t>(i)];
  }
  Eigen::Vector3d* parts[] = {&d->lambda, &d->lambda_dot, &d->r_f, &d->v_f};
  for (int i = 0; i < 12; ++i) {
    (*parts[i / 3])[i % 3] = record.outcome[static_cast<std::size_t>(i)];
  }
  d->k = record.outcome[12];
  d->t_go = record.outcome[13];
  d->iterations = record.iterations;
  d->status = SolveStatus::kConverged;
  return true;
}

}  // namespace

SteeringSolution SolveSteering(const StageAim& aim, double t, const Eigen::Vector3d& p_I,
                               const Eigen::Vector3d& v_I, const VehiclePerformance& performance,
                               double mu, const SteeringParameters& previous,
                               bool burn_to_depletion, double burnout_time,
                               const SteeringSolverOptions& options, SteeringSolveRecord* record) {
  ValidateSteeringInputs("SolveSteering", aim, t, p_I, v_I, performance, mu, previous,
                         burn_to_depletion, burnout_time, options);
  const double tau = performance.mass / performance.mass_flow;
  const AimOf<double> core_aim{aim.radius, aim.radius_rate, aim.speed, aim.orbit_normal_I};
  // t_available may be +infinity for a speed aim.
  const SolveInputs<double> in = MakeInputs(core_aim, p_I, v_I, performance.ExhaustVelocity(), tau,
                                            burnout_time - t, mu, !burn_to_depletion);
  IterationState<double> fixed_point;
  IterationState<double> start;
  const bool warm = options.warm_start && previous.valid && previous.has_solver_state;
  if (warm) {
    for (int i = 0; i < kIterationStateSize; ++i) {
      StateEntry(start, i) = previous.solver_state[static_cast<std::size_t>(i)];
    }
  }
  SolveOutcome<double> r = SolveCore(in, options, &fixed_point, warm ? &start : nullptr);
  // A warm start that does not converge is tried again cold: every cycle that converges from
  // the state alone still does.
  if (warm && r.status != SolveStatus::kConverged) r = SolveCore(in, options, &fixed_point);
  if (record != nullptr) Keep(in, fixed_point, r, record);
  SteeringSolution solution = ToSolution<SteeringSolution>(r, t, previous);
  if (r.status == SolveStatus::kConverged) {
    for (int i = 0; i < kIterationStateSize; ++i) {
      solution.parameters.solver_state[static_cast<std::size_t>(i)] = StateEntry(fixed_point, i);
    }
    solution.parameters.has_solver_state = true;
  }
  solution.predicted_p_I = r.r_f;
  solution.predicted_v_I = r.v_f;
  return solution;
}

Eigen::Vector3d ThrustDirection(const SteeringParameters& parameters, double t) {
  if (!parameters.valid) {
    throw std::invalid_argument(
        "ThrustDirection: SteeringParameters.valid is false (no converged solve yet)");
  }
  if (!std::isfinite(t)) {
    throw std::invalid_argument("ThrustDirection: t must be finite, got " + Str(t));
  }
  const Eigen::Vector3d u = parameters.lambda_I + parameters.lambda_dot_I * (t - parameters.t_ref);
  return u / u.norm();
}

namespace {

template <int W>
Eigen::Vector3d Values(const SteeringJet3<W>& v) {
  return {v.x().a, v.y().a, v.z().a};
}

template <int W>
SteeringParameters Values(const TangentSteeringParameters<W>& p) {
  SteeringParameters out;
  out.lambda_I = Values(p.lambda_I);
  out.lambda_dot_I = Values(p.lambda_dot_I);
  out.t_ref = p.t_ref.a;
  out.t_solve = p.t_solve.a;
  out.t_go = p.t_go.a;
  out.valid = p.valid;
  return out;
}

}  // namespace

template <int W>
IterationState<SteeringJet<W>> ConstantState(const IterationState<double>& z) {
  IterationState<SteeringJet<W>> out;
  for (int i = 0; i < kIterationStateSize; ++i) StateEntry(out, i) = StateEntry(z, i);
  return out;
}

// The inputs' values alone (no derivatives).
template <int W>
SolveInputs<SteeringJet<W>> ValuesOnly(const SolveInputs<SteeringJet<W>>& in) {
  SolveInputs<SteeringJet<W>> out = in;
  for (SteeringJet<W>* j : {&out.aim.radius, &out.aim.radius_rate, &out.aim.speed, &out.tau,
                            &out.t_available, &out.horizontal_speed}) {
    *j = SteeringJet<W>(j->a);
  }
  for (Vec3<SteeringJet<W>>* v : {&out.r0, &out.v0, &out.g0}) {
    for (int i = 0; i < 3; ++i) (*v)[i] = SteeringJet<W>((*v)[i].a);
  }
  return out;
}

// The implicit-function derivative of the solve at its fixed point z* (the state its converged
// iteration started from): with the iteration z' = F(z, x), dz = (I - F_z)^-1 F_x dx, F_z from
// passes of one iteration with the state seeded (W entries each), F_x dx from one with the
// inputs' jets, and the law's parameters from one more iteration at (z*, dz). Four iterations in
// jets at width 8, three at 16, instead of iterating the derivatives to convergence. False if an
// iteration at z* stops (it did not in the double solve, so only at a degenerate point).
template <int W>
bool FixedPointDerivative(const SolveInputs<SteeringJet<W>>& in,
                          const IterationState<double>& fixed_point,
                          const SteeringSolverOptions& options, SolveOutcome<SteeringJet<W>>* out) {
  constexpr int n = kIterationStateSize;
  constexpr int w = W;
  const SolveInputs<SteeringJet<W>> values = ValuesOnly(in);
  Eigen::Matrix<double, n, n> F_z;
  for (int block = 0; block < n; block += w) {
    IterationState<SteeringJet<W>> z = ConstantState<W>(fixed_point);
    for (int k = 0; k < w && block + k < n; ++k) StateEntry(z, block + k).v[k] = 1.0;
    IterationOutcome<SteeringJet<W>> it = Iterate(values, z, options);
    if (it.status != SolveStatus::kConverged) return false;
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < w && block + k < n; ++k) F_z(i, block + k) = StateEntry(it.next, i).v[k];
    }
  }
  IterationOutcome<SteeringJet<W>> it = Iterate(in, ConstantState<W>(fixed_point), options);
  if (it.status != SolveStatus::kConverged) return false;
  Eigen::Matrix<double, n, w> F_x;
  for (int i = 0; i < n; ++i) F_x.row(i) = StateEntry(it.next, i).v.transpose();
  const Eigen::Matrix<double, n, w> dz =
      math::PartialPivLuSolveFixed<n, w>(Eigen::Matrix<double, n, n>::Identity() - F_z, F_x);
  IterationState<SteeringJet<W>> z = ConstantState<W>(fixed_point);
  for (int i = 0; i < n; ++i) StateEntry(z, i).v = dz.row(i).transpose();
  // The law's parameters from (z*, dz); the predicted cutoff state is z* itself (a fixed point
  // of the iteration), with the derivatives dz.
  it = Iterate(in, z, options, /*parameters_only=*/true);
  if (it.status != SolveStatus::kConverged) return false;
  out->status = SolveStatus::kConverged;
  out->lambda = it.lambda;
  out->lambda_dot = it.lambda_dot;
  out->k = it.k;
  out->t_go = it.t_go;
  out->r_f = z.r_f;
  out->v_f = z.v_f;
  return true;
}

template <int W>
TangentSteeringSolution<W> SolveSteeringTangent(
    const TangentStageAim<W>& aim, const SteeringJet<W>& t, const SteeringJet3<W>& p_I,
    const SteeringJet3<W>& v_I, double thrust, const SteeringJet<W>& mass, double mass_flow,
    double mu, const TangentSteeringParameters<W>& previous, bool burn_to_depletion,
    const SteeringJet<W>& burnout_time, const SteeringSolverOptions& options,
    const SteeringSolveRecord* record) {
  StageAim aim_values;
  aim_values.radius = aim.radius.a;
  aim_values.radius_rate = aim.radius_rate.a;
  aim_values.speed = aim.speed.a;
  aim_values.orbit_normal_I = aim.orbit_normal_I;
  const VehiclePerformance performance{thrust, mass.a, mass_flow};
  ValidateSteeringInputs("SolveSteeringTangent", aim_values, t.a, Values(p_I), Values(v_I),
                         performance, mu, Values(previous), burn_to_depletion, burnout_time.a,
                         options);
  const SteeringJet<W> tau = mass / mass_flow;
  const AimOf<SteeringJet<W>> core_aim{aim.radius, aim.radius_rate, aim.speed, aim.orbit_normal_I};
  const SolveInputs<SteeringJet<W>> in =
      MakeInputs(core_aim, p_I, v_I, performance.ExhaustVelocity(), tau, burnout_time - t, mu,
                 !burn_to_depletion);
  // The double solve: the flight's own of this cycle when kept at the same inputs.
  const SolveInputs<double> in_values =
      MakeInputs(AimOf<double>{aim.radius.a, aim.radius_rate.a, aim.speed.a, aim.orbit_normal_I},
                 Values(p_I), Values(v_I), performance.ExhaustVelocity(), tau.a,
                 burnout_time.a - t.a, mu, !burn_to_depletion);
  IterationState<double> fixed_point;
  SolveOutcome<double> d;
  if (record == nullptr || !Recall(*record, in_values, &fixed_point, &d)) {
    d = SolveCore(in_values, options, &fixed_point);
  }
  // A converged solve: the implicit-function derivative at its fixed point (what the flight's
  // partials see: the iteration count itself is a step function of the state). Otherwise the
  // derivatives of the iteration as executed.
  SolveOutcome<SteeringJet<W>> r;
  if (d.status != SolveStatus::kConverged || !FixedPointDerivative(in, fixed_point, options, &r)) {
    r = SolveCore(in, options);
  }
  if (d.status == SolveStatus::kConverged && r.status == SolveStatus::kConverged) {
    r.iterations = d.iterations;
    // The values are the double solve's, which the flight flies.
    for (int i = 0; i < 3; ++i) {
      r.lambda[i].a = d.lambda[i];
      r.lambda_dot[i].a = d.lambda_dot[i];
      r.r_f[i].a = d.r_f[i];
      r.v_f[i].a = d.v_f[i];
    }
    r.k.a = d.k;
    r.t_go.a = d.t_go;
  }
  return ToSolution<TangentSteeringSolution<W>>(r, t, previous);
}

template <int W>
SteeringJet3<W> TangentThrustDirection(const TangentSteeringParameters<W>& parameters,
                                       const SteeringJet<W>& t) {
  (void)ThrustDirection(Values(parameters), t.a);  // the checks
  const SteeringJet3<W> u = parameters.lambda_I + parameters.lambda_dot_I * (t - parameters.t_ref);
  return u / Norm(u);
}

// The code above for each width the pass is built for (sim/tangent.h).
#define TITAN_INSTANTIATE_STEERING_TANGENT(W)                                                     \
  template TangentSteeringSolution<W> SolveSteeringTangent(                                       \
      const TangentStageAim<W>& aim, const SteeringJet<W>& t, const SteeringJet3<W>& p_I,         \
      const SteeringJet3<W>& v_I, double thrust, const SteeringJet<W>& mass, double mass_flow,    \
      double mu, const TangentSteeringParameters<W>& previous, bool burn_to_depletion,            \
      const SteeringJet<W>& burnout_time, const SteeringSolverOptions& options,                   \
      const SteeringSolveRecord* record);                                                         \
  template SteeringJet3<W> TangentThrustDirection(const TangentSteeringParameters<W>& parameters, \
                                                  const SteeringJet<W>& t);
TITAN_FOR_EACH_TANGENT_WIDTH(TITAN_INSTANTIATE_STEERING_TANGENT)
#undef TITAN_INSTANTIATE_STEERING_TANGENT

}  // namespace titan::gnc
