#pragma once
// Gain design of the analog (continuous-time) attitude autopilot, one axis at one flight
// condition, from the linearised rigid-body plant.
//
// Plant (pitch; yaw is the same with its own numbers, beta for alpha):
//   theta'' = mu_alpha alpha + mu_delta delta
//   alpha'  = theta' - (z_alpha alpha + z_delta delta) / V
//   n       = z_alpha alpha + z_delta delta          (sensed lateral acceleration)
// Law (delta is the deflection command, xi the pseudo integral):
//   delta = -(k_attitude e_theta + k_rate theta' + k_acceleration theta''
//             + k_lateral (n + k_integral xi)),     xi' = n,
// with e_theta the attitude error. theta'' and n depend on delta: the algebraic loop is solved
// exactly, delta (1 + k_acceleration mu_delta + k_lateral z_delta) = -(...).
//
// Signs: delta > 0 is the deflection that turns the nose up (mu_delta > 0). alpha > 0 is nose
// up relative to the flow and n is positive along -Z_B (the direction of the normal force of a
// positive alpha). The deflection acts behind the cg, so its side force points along +Z_B:
// z_delta = -(deflected thrust) / mass < 0 for a tail-mounted gimbal or injection system. Any
// finite z_delta is accepted. mu_alpha > 0 is the statically unstable airframe (centre of
// pressure ahead of the cg).
//
// The flight integrates the closed loop with a 3rd-order Runge-Kutta method at step h, so every
// closed-loop pole must satisfy |lambda| h <= pole_step_product. The design places the attitude
// pair at |lambda| = pole_step_product / h with the stated damping; design rule, margins and
// measured figures in docs/models.md ("Gain design of one axis").

#include <Eigen/Dense>
#include <complex>
#include <string>

namespace titan::gnc {

//! Linearised single-axis rigid-body plant at one flight condition.
struct AxisPlant {
  double mu_alpha =
      0.0;  //!< [1/s^2] aerodynamic moment per rad of alpha over inertia (> 0 unstable)
  double mu_delta = 0.0;  //!< [1/s^2] control moment per rad of deflection over inertia, > 0
  double z_alpha = 0.0;   //!< [m/s^2/rad] normal force per rad of alpha over mass, >= 0
  double z_delta = 0.0;   //!< [m/s^2/rad] side force per rad of deflection over mass (< 0 usual)
  double speed = 0.0;     //!< [m/s] air-relative speed V, > 0

  //! True if all fields are finite, mu_delta > 0, z_alpha >= 0 and speed > 0; otherwise false
  //! with *why (if not null) naming the field and the value.
  bool Validate(std::string* why) const;
  //! True when alpha feeds nothing back (mu_alpha = 0 and z_alpha = 0: vacuum or q = 0); the
  //! alpha state is then left out of the loop (its pole at 0 is the path angle, not the loop).
  bool AlphaDecoupled() const { return mu_alpha == 0.0 && z_alpha == 0.0; }
  //! [1/s] the airframe's own divergence rate: the positive root of s^2 + (z_alpha/V) s -
  //! mu_alpha for mu_alpha > 0 (about sqrt(mu_alpha)); 0 when the airframe is not unstable.
  double UnstablePole() const;
};

//! Gains of one axis. The law is in the file comment; all gains act on the deflection command.
struct AxisGains {
  double k_attitude = 0.0;      //!< [rad/rad] on the attitude error
  double k_rate = 0.0;          //!< [s] on the body rate
  double k_acceleration = 0.0;  //!< [s^2] on the angular acceleration
  double k_lateral = 0.0;       //!< [rad per m/s^2] on the sensed lateral acceleration n
  double k_integral = 0.0;      //!< [1/s] on the pseudo integral xi, inside k_lateral
  //! [1/s] >= 0, leak of the pseudo integral: xi' = n - integral_leak xi [m/s]. With 0 (a pure
  //! integral) xi is V times the change of the path angle theta - alpha, already a combination
  //! of the states: the closed loop then has an eigenvalue at 0 (xi's free constant).
  double integral_leak = 0.0;

  //! True if all gains are finite and integral_leak >= 0; otherwise false with *why naming the
  //! field and the value.
  bool Validate(std::string* why) const;
};

//! The same law with the loop gain multiplied by `factor`: k_attitude, k_rate, k_acceleration
//! and k_lateral scaled, k_integral (a corner frequency inside the lateral term) unchanged, so
//! that the loop transfer function L(s) of ComputeMargins scales by exactly `factor`.
AxisGains ScaleLoopGain(const AxisGains& gains, double factor);

//! What DesignAxis must achieve.
struct AxisDesignSpec {
  double step = 0.5;                   //!< [s] integration step h of the flight, > 0
  double pole_step_product = 1.0;      //!< [-] max |lambda| h allowed, > 0
  double min_gain_margin_db = 6.0;     //!< [dB] lower and upper gain margin required, >= 0
  double min_phase_margin_deg = 30.0;  //!< [deg] phase margin required, in [0, 90)
  double attitude_damping = 0.7;       //!< [-] damping ratio of the attitude pole pair, (0, 1]
  //! [-] 1 + k_acceleration mu_delta + k_lateral z_delta, the gain of the algebraic loop that
  //! k_acceleration sets; 1 (default) cancels the loop's direct feedthrough L(inf) = 0. > 0.
  double algebraic_loop_gain = 1.0;
  bool load_relief = false;  //!< include the lateral-acceleration feedback k_lateral
  //! [-] in [0, 1): with load relief, the quasi-steady alpha caused by a constant wind is this
  //! fraction smaller than with the attitude-only design of the same plant and spec.
  double load_relief_fraction = 0.5;

  //! Largest |lambda| allowed [rad/s]: pole_step_product / step.
  double PoleLimit() const { return pole_step_product / step; }
  //! True if every field is finite and within its range; otherwise false with *why (if not
  //! null) naming the field, the rule and the value.
  bool Validate(std::string* why) const;
};

//! Frequency-domain margins of the loop broken at the deflection command.
struct AxisMargins {
  //! [-] largest loop-gain factor k < 1 at which a closed-loop pole lies on the imaginary axis
  //! (the gain may be reduced by this factor before instability); 0 if none (no lower limit).
  double lower_gain_factor = 0.0;
  //! [-] smallest factor k > 1 with a closed-loop pole on the imaginary axis (or the algebraic
  //! loop singular); +inf if none.
  double upper_gain_factor = 0.0;
  double lower_gain_margin_db = 0.0;         //!< [dB] -20 log10(lower_gain_factor); +inf if none
  double upper_gain_margin_db = 0.0;         //!< [dB] 20 log10(upper_gain_factor); +inf if none
  double lower_phase_crossover_rad_s = 0.0;  //!< [rad/s] where k = lower_gain_factor; 0 if none
  //! [rad/s] where k = upper_gain_factor; 0 if none, +inf if the limit is the algebraic loop
  double upper_phase_crossover_rad_s = 0.0;
  //! [deg] smallest angular distance of L(jw) from -1 over all gain crossovers |L| = 1 (the
  //! phase lag or lead that puts a closed-loop pole on the imaginary axis); +inf if none.
  double phase_margin_deg = 0.0;
  double crossover_rad_s = 0.0;      //!< [rad/s] the gain crossover of phase_margin_deg; 0 if none
  int open_loop_unstable_poles = 0;  //!< poles of L(s) in the open right half plane (analytic)
  //! Closed-loop poles in the right half plane from the Nyquist count of 1 + L along the
  //! D contour (indented at the origin); -1 if not counted (open-loop poles on the imaginary
  //! axis away from the origin, or 1 + L vanishing on the contour).
  int nyquist_unstable_poles = -1;
};

//! Result of a design. Expected failures are reported here, never thrown.
struct AxisDesign {
  AxisGains gains;
  Eigen::VectorXcd closed_loop_poles;  //!< [rad/s] eigenvalues of the closed loop
  double max_pole_magnitude = 0.0;     //!< [rad/s] max |lambda|
  double lower_gain_margin_db = 0.0;   //!< [dB] (+inf if the loop has no lower limit)
  double upper_gain_margin_db = 0.0;   //!< [dB] (+inf if none)
  double phase_margin_deg = 0.0;       //!< [deg]
  double crossover_rad_s = 0.0;        //!< [rad/s] gain crossover of the phase margin
  //! [-] quasi-steady alpha per unit wind alpha (QuasiSteadyWindAlphaGain of the gains)
  double wind_alpha_gain = 0.0;
  AxisMargins margins;      //!< the full frequency-domain check
  bool meets_spec = false;  //!< every requirement of the spec holds
  std::string why_not;      //!< empty if meets_spec; else every requirement missed, with numbers
};

//! Eigenvalues [rad/s] of the closed-loop state matrix; states (theta, theta', alpha) plus xi
//! when k_integral != 0, alpha left out when plant.AlphaDecoupled(). Throws
//! std::invalid_argument for an invalid plant or gains, or a singular algebraic loop
//! (1 + k_acceleration mu_delta + k_lateral z_delta = 0).
Eigen::VectorXcd ClosedLoopPoles(const AxisPlant& plant, const AxisGains& gains);

//! Loop transfer function L(s) at complex s, loop broken at the deflection command: the
//! feedback signal (the bracket of the law) per unit deflection; the closed loop is 1 + L = 0.
std::complex<double> LoopTransfer(const AxisPlant& plant, const AxisGains& gains,
                                  std::complex<double> s);

//! Margins from a frequency sweep of L(jw) (log grid 1e-5..1e5 rad/s, 100 points a decade,
//! crossings refined by bisection) and the Nyquist count. Throws std::invalid_argument for an
//! invalid plant or gains.
AxisMargins ComputeMargins(const AxisPlant& plant, const AxisGains& gains);

//! Quasi-steady alpha per unit wind alpha (wind as an alpha offset, alpha = theta - gamma -
//! alpha_wind, path angle gamma frozen, theta' = theta'' = 0):
//! -k_attitude mu_delta / (k_attitude mu_delta + k_lateral (z_alpha mu_delta - z_delta mu_alpha)
//! - mu_alpha), with k_lateral (1 + k_integral / integral_leak) for k_lateral when the pseudo
//! integral is on (xi = n / integral_leak there). A pure integral (integral_leak = 0,
//! k_integral != 0) drives n to 0 and the result is 0 (when z_alpha mu_delta - z_delta mu_alpha
//! != 0). Throws std::invalid_argument for invalid inputs or a zero denominator.
double QuasiSteadyWindAlphaGain(const AxisPlant& plant, const AxisGains& gains);

//! Designs the pitch (or yaw) gains for `plant` (rule in docs/models.md ("Gain design of one
//! axis")) and checks them with ClosedLoopPoles and ComputeMargins. Throws std::invalid_argument
//! for an invalid plant or spec; an unreachable spec gives meets_spec = false with why_not.
AxisDesign DesignAxis(const AxisPlant& plant, const AxisDesignSpec& spec);

//! Roll: phi'' = mu_delta_roll delta, attitude and rate feedback only, the pole pair at the
//! pole limit with the spec's damping. Throws std::invalid_argument for mu_delta_roll not
//! finite and > 0 or an invalid spec.
AxisDesign DesignRollAxis(double mu_delta_roll, const AxisDesignSpec& spec);

}  // namespace titan::gnc
