#pragma once
// Closed-loop steering of a vacuum stage: the linear tangent law and its per-cycle solve.
//
// Law. The thrust direction is
//   u(t) = (lambda + lambda_dot (t - t_ref)) / |lambda + lambda_dot (t - t_ref)|,
// with lambda a unit vector and lambda_dot perpendicular to it (both inertial, I frame). The
// direction turns in the fixed plane spanned by lambda and lambda_dot, with
// tan(angle from lambda) = |lambda_dot| (t - t_ref): the linear tangent law, which is the optimal
// thrust direction of a burn in a uniform gravity field (the primer vector is linear in time).
// It is defined for all t (|u| = 1 with no saturation), is smooth in its parameters and time,
// and depends on the parameters and time only, not on the state.
//
// Solve. Given the state (t, p_I, v_I), the current performance (constant thrust F and mass
// flow m', so exhaust velocity v_e = F / m' and the acceleration v_e / (tau - s), tau = m / m',
// over the burn) and the aim, SolveSteering finds lambda, lambda_dot, t_ref and the time to go
// T that bring the predicted cutoff state onto the aim. It is the Powered Explicit Guidance
// scheme (Jaggers 1977; McHenry et al. 1979) for one stage:
//  * thrust integrals of the rocket equation over the remaining burn, closed form:
//      L = int_0^T a ds = -v_e ln(1 - T / tau),   J = int_0^T a s ds = tau L - v_e T,
//      S = int_0^T (T - s) a ds = T L - J,        Q = int_0^T (T - s) a s ds = tau S - v_e T^2 / 2;
//  * t_ref = t + J / L, so the linearised law u ~ lambda + lambda_dot (s - J / L) gives the
//    velocity L lambda and the displacement S lambda + (Q - S J / L) lambda_dot;
//  * gravity varies linearly in time between its values at the current and at the predicted
//    cutoff position (point mass mu): v_grav = T (g_0 + g_f) / 2, r_grav = T^2 (g_0/3 + g_f/6);
//  * the aim radius and plane fix the radial and out-of-plane components of the position to be
//    gained; its downrange component is free and set so that lambda . r_go = S;
//  * the exact thrust integrals of the normalised law (20-point Gauss-Legendre quadrature) give
//    the bias between the linearised and the real thrust contribution, which is fed back;
//  * speed aim: T follows from the rocket equation, L(T) = |v_go|; burn to depletion: T is the
//    time to burnout and the downrange speed is whatever |v_go| = L(T) leaves.
// The iteration is repeated to convergence. Its start is the fixed point of the previous
// cycle's solve (SteeringParameters::solver_state, with SteeringSolverOptions::warm_start), or
// without one a start that depends on the state only: the converged parameters are a
// deterministic function of (t, p_I, v_I, performance, aim) and, within the convergence
// tolerances, of the previous cycle's solve. The previous parameters are returned unchanged when
// there is no solution this cycle.
// Derivation, approximations and accuracy: docs/models.md ("Ascent guidance").

#include <Eigen/Dense>
#include <array>
#include <string>
#include <string_view>

#include "common/gnc/aim_points.h"
#include "common/math/jet.h"

namespace titan::gnc {

//! The held steering state: the parameters of the law plus the solve that produced them. The
//! caller stores it between guidance cycles and passes it back (it is state of the simulation).
struct SteeringParameters {
  Eigen::Vector3d lambda_I = Eigen::Vector3d::Zero();      //!< [-] unit direction at t_ref
  Eigen::Vector3d lambda_dot_I = Eigen::Vector3d::Zero();  //!< [1/s] turn rate, perp. lambda_I
  double t_ref = 0.0;    //!< [s] time at which the direction is lambda_I
  double t_solve = 0.0;  //!< [s] time of the state the parameters were solved from
  double t_go = 0.0;     //!< [s] predicted burn time remaining at t_solve
  bool valid = false;    //!< false until a solve has converged (no direction defined)
  //! The state the converged solve's last iteration started from (its fixed point within the
  //! tolerances: predicted cutoff position and velocity, the law's velocity and position
  //! biases, the velocity to be gained; SI), from which the next solve with these parameters
  //! as previous starts (SteeringSolverOptions::warm_start). Meaningful if has_solver_state.
  std::array<double, 15> solver_state{};
  bool has_solver_state = false;  //!< solver_state holds a converged solve's fixed point

  //! Predicted cutoff time t_solve + t_go [s].
  double CutoffTime() const { return t_solve + t_go; }
  //! Predicted time to go [s] at time t: CutoffTime() - t.
  double TimeToGo(double t) const { return CutoffTime() - t; }
};

//! Current propulsive performance of the stage, assumed constant for the rest of the burn.
struct VehiclePerformance {
  double thrust = 0.0;     //!< [N] vacuum thrust, > 0
  double mass = 0.0;       //!< [kg] current mass, > 0
  double mass_flow = 0.0;  //!< [kg/s] propellant flow, > 0

  //! Effective exhaust velocity thrust / mass_flow [m/s].
  double ExhaustVelocity() const { return thrust / mass_flow; }
  //! True if thrust, mass and mass_flow are positive and finite; otherwise false with *why
  //! (if not null) naming the field and the value.
  bool Validate(std::string* why) const;
};

//! Controls of the iteration of SolveSteering.
struct SteeringSolverOptions {
  int max_iterations = 50;  //!< iterations allowed, >= 1
  //! [m] convergence: predicted radius and out-of-plane miss, and the change of the predicted
  //! cutoff position between iterations, at most this; > 0 and finite.
  double position_tolerance = 1e-3;
  //! [m/s] convergence: predicted radius-rate, speed and out-of-plane velocity miss, and the
  //! change of the predicted cutoff velocity between iterations, at most this; > 0 and finite.
  double velocity_tolerance = 1e-6;
  //! Start from the previous parameters' solver_state when they have one (the previous cycle's
  //! fixed point, a few iterations from this cycle's) instead of from the state alone; a warm
  //! start that does not converge is tried again from the state alone.
  bool warm_start = true;

  //! True if every field is valid; otherwise false with *why (if not null) naming the field.
  bool Validate(std::string* why) const;
};

//! Outcome of one solve.
enum class SolveStatus {
  kConverged,               //!< new parameters
  kNotConverged,            //!< max_iterations reached; previous parameters kept
  kInsufficientPropellant,  //!< the aim needs a longer burn than is left; previous kept
  kNoSolution,              //!< the aim cannot be met from this state (geometry); previous kept
};

//! "converged", "not converged", "insufficient propellant" or "no solution".
std::string_view ToString(SolveStatus status);

//! Result of SolveSteering.
struct SteeringSolution {
  //! The new parameters if status is kConverged, otherwise the previous ones unchanged.
  SteeringParameters parameters;
  SolveStatus status = SolveStatus::kNoSolution;  //!< what happened
  int iterations = 0;                             //!< iterations performed
  //! [m] cutoff position predicted by the solve's model at the last iteration.
  Eigen::Vector3d predicted_p_I = Eigen::Vector3d::Zero();
  //! [m/s] cutoff velocity predicted by the solve's model at the last iteration.
  Eigen::Vector3d predicted_v_I = Eigen::Vector3d::Zero();
};

//! The closed-form thrust integrals of constant thrust and mass flow over [0, t_go].
struct ThrustIntegrals {
  double l = 0.0;  //!< [m/s]   L = int a ds (ideal velocity gain)
  double j = 0.0;  //!< [m]     J = int a s ds
  double s = 0.0;  //!< [m]     S = int (T - s) a ds
  double q = 0.0;  //!< [m s]   Q = int (T - s) a s ds
};

//! A Gauss-Legendre quadrature rule on [-1, 1]: nodes x (increasing) and weights w [-].
struct ThrustQuadratureRule {
  std::array<double, 20> x;
  std::array<double, 20> w;
};

//! The 20-point Gauss-Legendre rule of the exact thrust integrals (see the file comment).
const ThrustQuadratureRule& GaussLegendreThrustRule();

//! Thrust integrals (see the file comment) for exhaust velocity [m/s] and tau = m / m' [s]
//! over t_go [s]. Throws std::invalid_argument unless exhaust_velocity > 0, tau > 0 and
//! 0 < t_go < tau (all finite).
ThrustIntegrals ComputeThrustIntegrals(double exhaust_velocity, double tau, double t_go);

//! Solves the steering for the stage aim from the state at t [s]: p_I [m], v_I [m/s] in I,
//! performance at t, point-mass gravitational parameter mu [m^3/s^2]. previous is returned
//! unchanged when no solution is found (status says why). burn_to_depletion: the stage burns
//! until burnout_time [s] (then aim.speed must be NaN); otherwise the burn ends on the speed aim
//! (aim.speed finite) and burnout_time (> t, may be +infinity) bounds it. Throws
//! std::invalid_argument naming the input for: an invalid aim, performance or options;
//! non-finite t, p_I or v_I; p_I = 0; mu not positive and finite; a speed aim with
//! burn_to_depletion or a free speed without it; burnout_time NaN or not after t; a
//! burn_to_depletion burnout_time that is infinite or leaves no mass; a previous marked valid
//! with non-finite fields.
//! A converged double solve, kept so that SolveSteeringTangent at the same inputs (the
//! variational pass's solve of the same guidance cycle) takes it instead of solving again: the
//! solve's inputs bit for bit, the state its last iteration started from, and its outcome.
struct SteeringSolveRecord {
  bool valid = false;  //!< a converged solve is kept
  std::array<double, 16> inputs{};
  bool speed_aim = false;
  std::array<double, 15> fixed_point{};
  std::array<double, 14> outcome{};
  int iterations = 0;
};

//! record (if not null) keeps a converged solve (valid false otherwise).
SteeringSolution SolveSteering(const StageAim& aim, double t, const Eigen::Vector3d& p_I,
                               const Eigen::Vector3d& v_I, const VehiclePerformance& performance,
                               double mu, const SteeringParameters& previous,
                               bool burn_to_depletion, double burnout_time,
                               const SteeringSolverOptions& options = {},
                               SteeringSolveRecord* record = nullptr);

//! The input checks of SolveSteering (see there), with messages prefixed by caller.
void ValidateSteeringInputs(std::string_view caller, const StageAim& aim, double t,
                            const Eigen::Vector3d& p_I, const Eigen::Vector3d& v_I,
                            const VehiclePerformance& performance, double mu,
                            const SteeringParameters& previous, bool burn_to_depletion,
                            double burnout_time, const SteeringSolverOptions& options);

//! Unit thrust direction [-] of the law at time t [s] (any t; no clamping needed). Throws
//! std::invalid_argument if parameters.valid is false or t is not finite.
Eigen::Vector3d ThrustDirection(const SteeringParameters& parameters, double t);

// ---- The solve in jets (the variational pass of the flights, sim/tangent.h) ---------------

template <int W>
using SteeringJet = math::Jet<W>;
template <int W>
using SteeringJet3 = Eigen::Matrix<SteeringJet<W>, 3, 1>;

//! SteeringParameters in jets.
template <int W>
struct TangentSteeringParameters {
  SteeringJet3<W> lambda_I;      //!< [-]
  SteeringJet3<W> lambda_dot_I;  //!< [1/s]
  SteeringJet<W> t_ref;          //!< [s]
  SteeringJet<W> t_solve;        //!< [s]
  SteeringJet<W> t_go;           //!< [s]
  bool valid = false;
};

//! StageAim with its radius, radius rate and speed in jets (speed's value NaN when free).
template <int W>
struct TangentStageAim {
  SteeringJet<W> radius;       //!< [m]
  SteeringJet<W> radius_rate;  //!< [m/s]
  SteeringJet<W> speed;        //!< [m/s]
  Eigen::Vector3d orbit_normal_I = Eigen::Vector3d::UnitZ();
};

template <int W>
struct TangentSteeringSolution {
  TangentSteeringParameters<W> parameters;  //!< previous unchanged unless converged
  SolveStatus status = SolveStatus::kNoSolution;
  int iterations = 0;
};

//! SolveSteering in jets: the values are SolveSteering's (its double solve), the derivatives of
//! a converged solve the implicit-function derivative at its fixed point (the state its last
//! iteration started from; four iterations in jets), those of a solve that did not converge the
//! derivatives of the iteration as executed (every branch taken on the values). The
//! performance's mass is a jet (thrust and flow constants). Throws as SolveSteering (checked on
//! the values).
//! record (if not null and kept from a solve at the same input values): that double solve,
//! instead of solving again.
template <int W>
TangentSteeringSolution<W> SolveSteeringTangent(
    const TangentStageAim<W>& aim, const SteeringJet<W>& t, const SteeringJet3<W>& p_I,
    const SteeringJet3<W>& v_I, double thrust, const SteeringJet<W>& mass, double mass_flow,
    double mu, const TangentSteeringParameters<W>& previous, bool burn_to_depletion,
    const SteeringJet<W>& burnout_time, const SteeringSolverOptions& options = {},
    const SteeringSolveRecord* record = nullptr);

//! ThrustDirection in jets.
template <int W>
SteeringJet3<W> TangentThrustDirection(const TangentSteeringParameters<W>& parameters,
                                       const SteeringJet<W>& t);

}  // namespace titan::gnc
