#include "common/gnc/autopilot_design.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/util/messages.h"

namespace titan::gnc {

namespace {

using util::Fail;
using util::Str;
using Complex = std::complex<double>;

constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Frequency sweep of ComputeMargins: 10^kLogMinFrequency .. 10^kLogMaxFrequency rad/s with
// kPointsPerDecade points a decade. The loop's features (airframe pole, attitude pair, path
// pole) lie within 1e-3..1e2 rad/s for any launch-vehicle axis; the wide range catches the
// asymptotes.
constexpr double kLogMinFrequency = -5.0;
constexpr double kLogMaxFrequency = 5.0;
constexpr int kPointsPerDecade = 100;
// Bisection steps on log10(w) refining a crossing: 60 halvings of a grid cell reach the
// rounding of log10(w).
constexpr int kBisectionSteps = 60;
// Largest change of arg(1 + L) [rad] between two samples of the Nyquist contour before the
// interval is split, and the deepest split.
constexpr double kMaxArgStep = 0.3;
constexpr int kMaxSplitDepth = 40;
// Radius [rad/s] of the large arc of the Nyquist contour (L there is its feedthrough).
constexpr double kContourRadius = 1e7;
// Relative tolerance of the pole limit check (the pattern is placed exactly at the limit).
constexpr double kPoleLimitTolerance = 1e-9;

// Short number for why_not messages (4 significant digits).
std::string Num(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}

bool Finite(double v) { return std::isfinite(v); }

void ThrowIfInvalid(const AxisPlant& plant) {
  std::string why;
  if (!plant.Validate(&why)) throw std::invalid_argument("AxisPlant: " + why);
}
void ThrowIfInvalid(const AxisGains& gains) {
  std::string why;
  if (!gains.Validate(&why)) throw std::invalid_argument("AxisGains: " + why);
}
void ThrowIfInvalid(const AxisDesignSpec& spec) {
  std::string why;
  if (!spec.Validate(&why)) throw std::invalid_argument("AxisDesignSpec: " + why);
}

// The open loop from the deflection to the feedback signal u (the bracket of the law):
// x' = A x + B delta, u = C x + D delta; the closed loop is delta = -u. States (theta, theta',
// alpha, xi) with alpha left out when it is decoupled and xi when k_integral = 0.
struct LoopModel {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  Eigen::RowVectorXd c;
  double d = 0.0;
};

LoopModel MakeLoopModel(const AxisPlant& p, const AxisGains& g) {
  const bool with_alpha = !p.AlphaDecoupled();
  const bool with_xi = g.k_integral != 0.0;
  const int n = 2 + (with_alpha ? 1 : 0) + (with_xi ? 1 : 0);
  const int ia = 2;                   // alpha index when present
  const int ix = with_alpha ? 3 : 2;  // xi index when present
  LoopModel m;
  m.a = Eigen::MatrixXd::Zero(n, n);
  m.b = Eigen::VectorXd::Zero(n);
  m.c = Eigen::RowVectorXd::Zero(n);
  m.a(0, 1) = 1.0;  // theta' = q
  m.b(1) = p.mu_delta;
  m.c(0) = g.k_attitude;
  m.c(1) = g.k_rate;
  if (with_alpha) {
    m.a(1, ia) = p.mu_alpha;  // q' = mu_alpha alpha + mu_delta delta
    m.a(ia, 1) = 1.0;         // alpha' = q - (z_alpha alpha + z_delta delta) / V
    m.a(ia, ia) = -p.z_alpha / p.speed;
    m.b(ia) = -p.z_delta / p.speed;
    m.c(ia) = g.k_acceleration * p.mu_alpha + g.k_lateral * p.z_alpha;
  }
  if (with_xi) {
    if (with_alpha) m.a(ix, ia) = p.z_alpha;  // xi' = z_alpha alpha + z_delta delta - leak xi
    m.a(ix, ix) = -g.integral_leak;
    m.b(ix) = p.z_delta;
    m.c(ix) = g.k_lateral * g.k_integral;
  }
  m.d = g.k_acceleration * p.mu_delta + g.k_lateral * p.z_delta;
  return m;
}

Complex EvaluateLoop(const LoopModel& m, Complex s) {
  const int n = static_cast<int>(m.a.rows());
  const Eigen::MatrixXcd sia = s * Eigen::MatrixXcd::Identity(n, n) - m.a.cast<Complex>();
  const Eigen::VectorXcd x = sia.partialPivLu().solve(m.b.cast<Complex>());
  return (m.c.cast<Complex>() * x)(0) + m.d;
}

// Roots of s^2 + a s + c (a >= 0), computed without cancellation.
void QuadraticRoots(double a, double c, Complex& r1, Complex& r2) {
  const double disc = a * a - 4.0 * c;
  if (disc >= 0.0) {
    const double q = -0.5 * (a + std::sqrt(disc));
    r1 = q;
    r2 = (q != 0.0) ? Complex(c / q) : Complex(0.0);
  } else {
    const double im = 0.5 * std::sqrt(-disc);
    r1 = Complex(-0.5 * a, im);
    r2 = Complex(-0.5 * a, -im);
  }
}

// Adds the change of arg(1 + L(s(t))) over [t0, t1] to *total, splitting the interval where
// the argument moves too fast. Returns false if 1 + L vanishes (to rounding) on the path.
bool TraceArgument(const LoopModel& m, const std::function<Complex(double)>& path, double t0,
                   double t1, Complex f0, Complex f1, int depth, double* total) {
  const double step = std::arg(f1 / f0);
  if (std::abs(step) <= kMaxArgStep) {
    *total += step;
    return true;
  }
  if (depth >= kMaxSplitDepth) return false;
  const double tm = 0.5 * (t0 + t1);
  const Complex fm = 1.0 + EvaluateLoop(m, path(tm));
  if (std::abs(fm) == 0.0) return false;
  return TraceArgument(m, path, t0, tm, f0, fm, depth + 1, total) &&
         TraceArgument(m, path, tm, t1, fm, f1, depth + 1, total);
}

bool TracePath(const LoopModel& m, const std::function<Complex(double)>& path, double t0, double t1,
               int samples, double* total) {
  Complex prev = 1.0 + EvaluateLoop(m, path(t0));
  if (std::abs(prev) == 0.0) return false;
  for (int i = 1; i <= samples; ++i) {
    const double t = t0 + (t1 - t0) * i / samples;
    const Complex next = 1.0 + EvaluateLoop(m, path(t));
    if (std::abs(next) == 0.0) return false;
    if (!TraceArgument(m, path, t - (t1 - t0) / samples, t, prev, next, 0, total)) return false;
    prev = next;
  }
  return true;
}

// Bisection on log10(w) in [u0, u1] for the zero of f(L(j 10^u)), f(u0) and f(u1) of opposite
// signs. Returns the frequency.
double Bisect(const LoopModel& m, const std::function<double(Complex)>& f, double u0, double u1) {
  double f0 = f(EvaluateLoop(m, Complex(0.0, std::pow(10.0, u0))));
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double um = 0.5 * (u0 + u1);
    const double fm = f(EvaluateLoop(m, Complex(0.0, std::pow(10.0, um))));
    if ((fm < 0.0) == (f0 < 0.0)) {
      u0 = um;
      f0 = fm;
    } else {
      u1 = um;
    }
  }
  return std::pow(10.0, 0.5 * (u0 + u1));
}

double MaxMagnitude(const Eigen::VectorXcd& v) {
  double r = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) r = std::max(r, std::abs(v(i)));
  return r;
}

// Solves the pole-placement equations of DesignAxis (docs/models.md ("Gain design of one axis")):
// the closed-loop characteristic polynomial D (s^2 + 2 zeta w s + w^2)(s + r) with D =
// algebraic_loop_gain, unknowns (k_attitude, k_rate, r) or, with load relief, (k_attitude, k_rate,
// k_lateral, r) plus the quasi-steady wind condition k_a mu_d = g (k_a mu_d + k_n V e - mu_alpha).
// Returns false if the equations are singular.
bool SolvePlacement(const AxisPlant& p, const AxisDesignSpec& spec, bool load_relief,
                    double target_wind_gain, AxisGains* gains, double* path_pole) {
  const double w = spec.PoleLimit();
  const double zeta = spec.attitude_damping;
  const double dl = spec.algebraic_loop_gain;
  const double a = p.z_alpha / p.speed;
  const double e = (p.mu_delta * p.z_alpha - p.mu_alpha * p.z_delta) / p.speed;
  const double ve = p.mu_delta * p.z_alpha - p.mu_alpha * p.z_delta;
  const double md = p.mu_delta;
  const int n = load_relief ? 4 : 3;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  // Columns: 0 k_attitude, 1 k_rate, 2 r, 3 k_lateral.
  // s^2: a + k_w e + k_r mu_d = D (2 zeta w + r), k_w = (D - 1 - k_n z_d) / mu_d.
  m(0, 1) = md;
  m(0, 2) = -dl;
  rhs(0) = dl * 2.0 * zeta * w - a - e * (dl - 1.0) / md;
  // s^1: -mu_alpha + k_r e + k_a mu_d + k_n V e = D (w^2 + 2 zeta w r).
  m(1, 0) = md;
  m(1, 1) = e;
  m(1, 2) = -dl * 2.0 * zeta * w;
  rhs(1) = dl * w * w + p.mu_alpha;
  // s^0: k_a e = D w^2 r.
  m(2, 0) = e;
  m(2, 2) = -dl * w * w;
  if (load_relief) {
    m(0, 3) = -e * p.z_delta / md;
    m(1, 3) = ve;
    // Quasi-steady wind: k_a mu_d (1 - g) - g V e k_n = -g mu_alpha.
    m(3, 0) = md * (1.0 - target_wind_gain);
    m(3, 3) = -target_wind_gain * ve;
    rhs(3) = -target_wind_gain * p.mu_alpha;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  if (!lu.isInvertible()) return false;
  const Eigen::VectorXd x = lu.solve(rhs);
  if (!x.allFinite()) return false;
  gains->k_attitude = x(0);
  gains->k_rate = x(1);
  gains->k_lateral = load_relief ? x(3) : 0.0;
  gains->k_integral = 0.0;
  gains->k_acceleration = (dl - 1.0 - gains->k_lateral * p.z_delta) / md;
  *path_pole = -x(2);
  return true;
}

// Fills poles, margins and the spec check of a design with given gains. `reasons` holds
// failures found before (they are kept).
void Verify(const AxisPlant& plant, const AxisDesignSpec& spec, std::vector<std::string> reasons,
            AxisDesign* design) {
  design->closed_loop_poles = ClosedLoopPoles(plant, design->gains);
  design->max_pole_magnitude = MaxMagnitude(design->closed_loop_poles);
  design->margins = ComputeMargins(plant, design->gains);
  const AxisMargins& mg = design->margins;
  design->lower_gain_margin_db = mg.lower_gain_margin_db;
  design->upper_gain_margin_db = mg.upper_gain_margin_db;
  design->phase_margin_deg = mg.phase_margin_deg;
  design->crossover_rad_s = mg.crossover_rad_s;
  try {
    design->wind_alpha_gain = QuasiSteadyWindAlphaGain(plant, design->gains);
  } catch (const std::invalid_argument&) {
    design->wind_alpha_gain = std::numeric_limits<double>::quiet_NaN();
  }
  const double limit = spec.PoleLimit();
  int unstable = 0;
  for (Eigen::Index i = 0; i < design->closed_loop_poles.size(); ++i) {
    const Complex pole = design->closed_loop_poles(i);
    if (pole.real() >= 0.0) {
      ++unstable;
      reasons.push_back("closed-loop pole " + Num(pole.real()) + (pole.imag() < 0 ? " - " : " + ") +
                        Num(std::abs(pole.imag())) + "j rad/s is not in the left half plane");
    }
  }
  if (design->max_pole_magnitude > limit * (1.0 + kPoleLimitTolerance)) {
    reasons.push_back("closed-loop pole magnitude " + Num(design->max_pole_magnitude) +
                      " rad/s exceeds the pole limit " + Num(limit) +
                      " rad/s (pole_step_product / step)");
  }
  if (mg.nyquist_unstable_poles >= 0 && mg.nyquist_unstable_poles != unstable) {
    reasons.push_back("Nyquist count " + std::to_string(mg.nyquist_unstable_poles) +
                      " of unstable closed-loop poles disagrees with the eigenvalues (" +
                      std::to_string(unstable) + ")");
  }
  if (unstable == 0) {  // margins are only meaningful about a stable loop
    if (mg.lower_gain_margin_db < spec.min_gain_margin_db) {
      reasons.push_back("lower gain margin " + Num(mg.lower_gain_margin_db) +
                        " dB is below min_gain_margin_db " + Num(spec.min_gain_margin_db));
    }
    if (mg.upper_gain_margin_db < spec.min_gain_margin_db) {
      reasons.push_back("upper gain margin " + Num(mg.upper_gain_margin_db) +
                        " dB is below min_gain_margin_db " + Num(spec.min_gain_margin_db));
    }
    if (mg.phase_margin_deg < spec.min_phase_margin_deg) {
      reasons.push_back("phase margin " + Num(mg.phase_margin_deg) +
                        " deg is below min_phase_margin_deg " + Num(spec.min_phase_margin_deg));
    }
  }
  design->why_not.clear();
  for (std::size_t i = 0; i < reasons.size(); ++i) {
    if (i > 0) design->why_not += "; ";
    design->why_not += reasons[i];
  }
  design->meets_spec = reasons.empty();
}

}  // namespace

bool AxisPlant::Validate(std::string* why) const {
  if (!Finite(mu_alpha)) return Fail(why, "mu_alpha must be finite, got " + Str(mu_alpha));
  if (!Finite(mu_delta) || mu_delta <= 0.0) {
    return Fail(why, "mu_delta must be finite and > 0, got " + Str(mu_delta));
  }
  if (!Finite(z_alpha) || z_alpha < 0.0) {
    return Fail(why, "z_alpha must be finite and >= 0, got " + Str(z_alpha));
  }
  if (!Finite(z_delta)) return Fail(why, "z_delta must be finite, got " + Str(z_delta));
  if (!Finite(speed) || speed <= 0.0) {
    return Fail(why, "speed must be finite and > 0, got " + Str(speed));
  }
  return true;
}

double AxisPlant::UnstablePole() const {
  if (!(mu_alpha > 0.0)) return 0.0;
  const double a = z_alpha / speed;
  return 2.0 * mu_alpha / (a + std::sqrt(a * a + 4.0 * mu_alpha));
}

bool AxisGains::Validate(std::string* why) const {
  if (!Finite(k_attitude)) return Fail(why, "k_attitude must be finite, got " + Str(k_attitude));
  if (!Finite(k_rate)) return Fail(why, "k_rate must be finite, got " + Str(k_rate));
  if (!Finite(k_acceleration)) {
    return Fail(why, "k_acceleration must be finite, got " + Str(k_acceleration));
  }
  if (!Finite(k_lateral)) return Fail(why, "k_lateral must be finite, got " + Str(k_lateral));
  if (!Finite(k_integral)) return Fail(why, "k_integral must be finite, got " + Str(k_integral));
  if (!Finite(integral_leak) || integral_leak < 0.0) {
    return Fail(why, "integral_leak must be finite and >= 0, got " + Str(integral_leak));
  }
  return true;
}

AxisGains ScaleLoopGain(const AxisGains& gains, double factor) {
  AxisGains g = gains;
  g.k_attitude *= factor;
  g.k_rate *= factor;
  g.k_acceleration *= factor;
  g.k_lateral *= factor;
  return g;
}

bool AxisDesignSpec::Validate(std::string* why) const {
  if (!Finite(step) || step <= 0.0)
    return Fail(why, "step must be finite and > 0, got " + Str(step));
  if (!Finite(pole_step_product) || pole_step_product <= 0.0) {
    return Fail(why, "pole_step_product must be finite and > 0, got " + Str(pole_step_product));
  }
  if (!Finite(min_gain_margin_db) || min_gain_margin_db < 0.0) {
    return Fail(why, "min_gain_margin_db must be finite and >= 0, got " + Str(min_gain_margin_db));
  }
  if (!Finite(min_phase_margin_deg) || min_phase_margin_deg < 0.0 || min_phase_margin_deg >= 90.0) {
    return Fail(why, "min_phase_margin_deg must be in [0, 90), got " + Str(min_phase_margin_deg));
  }
  if (!Finite(attitude_damping) || attitude_damping <= 0.0 || attitude_damping > 1.0) {
    return Fail(why, "attitude_damping must be in (0, 1], got " + Str(attitude_damping));
  }
  if (!Finite(algebraic_loop_gain) || algebraic_loop_gain <= 0.0) {
    return Fail(why, "algebraic_loop_gain must be finite and > 0, got " + Str(algebraic_loop_gain));
  }
  if (!Finite(load_relief_fraction) || load_relief_fraction < 0.0 || load_relief_fraction >= 1.0) {
    return Fail(why, "load_relief_fraction must be in [0, 1), got " + Str(load_relief_fraction));
  }
  return true;
}

Eigen::VectorXcd ClosedLoopPoles(const AxisPlant& plant, const AxisGains& gains) {
  ThrowIfInvalid(plant);
  ThrowIfInvalid(gains);
  const LoopModel m = MakeLoopModel(plant, gains);
  const double loop = 1.0 + m.d;
  if (loop == 0.0) {
    throw std::invalid_argument(
        "ClosedLoopPoles: the algebraic loop is singular, 1 + k_acceleration mu_delta + "
        "k_lateral z_delta = 0");
  }
  const Eigen::MatrixXd closed = m.a - m.b * m.c / loop;
  return Eigen::EigenSolver<Eigen::MatrixXd>(closed, false).eigenvalues();
}

Complex LoopTransfer(const AxisPlant& plant, const AxisGains& gains, Complex s) {
  ThrowIfInvalid(plant);
  ThrowIfInvalid(gains);
  return EvaluateLoop(MakeLoopModel(plant, gains), s);
}

AxisMargins ComputeMargins(const AxisPlant& plant, const AxisGains& gains) {
  ThrowIfInvalid(plant);
  ThrowIfInvalid(gains);
  const LoopModel m = MakeLoopModel(plant, gains);
  AxisMargins out;

  // Sweep.
  const int count = static_cast<int>((kLogMaxFrequency - kLogMinFrequency) * kPointsPerDecade);
  std::vector<double> u(count + 1);
  std::vector<Complex> l(count + 1);
  for (int i = 0; i <= count; ++i) {
    u[i] = kLogMinFrequency + (kLogMaxFrequency - kLogMinFrequency) * i / count;
    l[i] = EvaluateLoop(m, Complex(0.0, std::pow(10.0, u[i])));
  }

  // Phase crossovers: L(jw) real and negative; there 1 + k L = 0 for k = -1 / L, a
  // closed-loop pole at jw when the loop gain is multiplied by k.
  double lower = 0.0;
  double lower_w = 0.0;
  double upper = kInf;
  double upper_w = 0.0;
  const auto consider = [&](double k, double w) {
    if (!(k > 0.0) || !std::isfinite(k)) return;
    if (k < 1.0 && k > lower) {
      lower = k;
      lower_w = w;
    } else if (k > 1.0 && k < upper) {
      upper = k;
      upper_w = w;
    }
  };
  const auto imag = [](Complex z) { return z.imag(); };
  for (int i = 0; i < count; ++i) {
    const double i0 = l[i].imag();
    const double i1 = l[i + 1].imag();
    if ((i0 < 0.0) == (i1 < 0.0) && i1 != 0.0) continue;
    if (l[i].real() >= 0.0 && l[i + 1].real() >= 0.0) continue;
    const double w = Bisect(m, imag, u[i], u[i + 1]);
    const Complex lw = EvaluateLoop(m, Complex(0.0, w));
    if (lw.real() < 0.0) consider(-1.0 / lw.real(), w);
  }
  // At infinite frequency L = d: the algebraic loop 1 + k d is singular at k = -1 / d.
  if (m.d < 0.0) consider(-1.0 / m.d, kInf);
  out.lower_gain_factor = lower;
  out.upper_gain_factor = upper;
  out.lower_gain_margin_db = lower > 0.0 ? -20.0 * std::log10(lower) : kInf;
  out.upper_gain_margin_db = std::isfinite(upper) ? 20.0 * std::log10(upper) : kInf;
  out.lower_phase_crossover_rad_s = lower_w;
  out.upper_phase_crossover_rad_s = upper_w;

  // Gain crossovers |L| = 1 and the phase margin.
  out.phase_margin_deg = kInf;
  const auto log_magnitude = [](Complex z) { return std::log(std::abs(z)); };
  for (int i = 0; i < count; ++i) {
    const double g0 = std::abs(l[i]) - 1.0;
    const double g1 = std::abs(l[i + 1]) - 1.0;
    if ((g0 < 0.0) == (g1 < 0.0) && g1 != 0.0) continue;
    const double w = Bisect(m, log_magnitude, u[i], u[i + 1]);
    const Complex lw = EvaluateLoop(m, Complex(0.0, w));
    const double margin = (kPi - std::abs(std::arg(lw))) * 180.0 / kPi;
    if (margin < out.phase_margin_deg) {
      out.phase_margin_deg = margin;
      out.crossover_rad_s = w;
    }
  }

  // Open-loop poles: 0 (theta), -integral_leak (xi), and the airframe's s^2 + (z_alpha/V) s -
  // mu_alpha (0 twice when alpha is decoupled).
  bool axis_poles = false;  // open-loop poles on the imaginary axis away from the origin
  double smallest = kInf;   // smallest non-zero open-loop pole magnitude
  if (!plant.AlphaDecoupled()) {
    Complex r1, r2;
    QuadraticRoots(plant.z_alpha / plant.speed, -plant.mu_alpha, r1, r2);
    for (const Complex& r : {r1, r2}) {
      if (r == 0.0) continue;
      smallest = std::min(smallest, std::abs(r));
      if (r.real() > 0.0) ++out.open_loop_unstable_poles;
      if (r.real() == 0.0) axis_poles = true;
    }
  }
  if (gains.k_integral != 0.0 && gains.integral_leak > 0.0) {
    smallest = std::min(smallest, gains.integral_leak);
  }
  // Nyquist: Z = P + (clockwise encirclements of 0 by 1 + L) along the D contour traversed
  // clockwise: j eps -> j R, the large arc, -j R -> -j eps, and the indentation round the
  // origin on its right.
  out.nyquist_unstable_poles = -1;
  if (!axis_poles) {
    const double eps = std::min(1e-6, 1e-3 * smallest);
    const double le = std::log10(eps);
    const double lr = std::log10(kContourRadius);
    const int per_decade = 50;
    const int axis_samples = static_cast<int>((lr - le) * per_decade) + 1;
    double total = 0.0;
    bool ok = TracePath(
        m, [](double t) { return Complex(0.0, std::pow(10.0, t)); }, le, lr, axis_samples, &total);
    ok = ok && TracePath(
                   m, [](double t) { return kContourRadius * std::polar(1.0, t); }, 0.5 * kPi,
                   -0.5 * kPi, 64, &total);
    ok = ok && TracePath(
                   m, [](double t) { return Complex(0.0, -std::pow(10.0, t)); }, lr, le,
                   axis_samples, &total);
    ok = ok && TracePath(
                   m, [eps](double t) { return eps * std::polar(1.0, t); }, -0.5 * kPi, 0.5 * kPi,
                   256, &total);
    if (ok) {
      const double turns = -total / (2.0 * kPi);
      const double rounded = std::round(turns);
      if (std::abs(turns - rounded) < 0.05) {
        out.nyquist_unstable_poles = out.open_loop_unstable_poles + static_cast<int>(rounded);
      }
    }
  }
  return out;
}

double QuasiSteadyWindAlphaGain(const AxisPlant& plant, const AxisGains& gains) {
  ThrowIfInvalid(plant);
  ThrowIfInvalid(gains);
  const double ve = plant.mu_delta * plant.z_alpha - plant.mu_alpha * plant.z_delta;
  double lateral = gains.k_lateral;
  if (gains.k_integral != 0.0) {
    if (gains.integral_leak == 0.0) {
      if (gains.k_lateral != 0.0 && ve != 0.0) return 0.0;
    } else {
      lateral *= 1.0 + gains.k_integral / gains.integral_leak;
    }
  }
  const double stiffness = gains.k_attitude * plant.mu_delta + lateral * ve - plant.mu_alpha;
  if (stiffness == 0.0) {
    throw std::invalid_argument(
        "QuasiSteadyWindAlphaGain: no quasi-steady state, k_attitude mu_delta + k_lateral "
        "(z_alpha mu_delta - z_delta mu_alpha) - mu_alpha = 0");
  }
  return -gains.k_attitude * plant.mu_delta / stiffness;
}

AxisDesign DesignAxis(const AxisPlant& plant, const AxisDesignSpec& spec) {
  ThrowIfInvalid(plant);
  ThrowIfInvalid(spec);
  std::vector<std::string> reasons;
  const double limit = spec.PoleLimit();
  const double divergence = plant.UnstablePole();
  if (divergence > limit) {
    reasons.push_back("the airframe's unstable pole " + Num(divergence) +
                      " rad/s exceeds the pole limit " + Num(limit) +
                      " rad/s (pole_step_product / step): a loop within the limit is slower "
                      "than the divergence it must stop");
  }
  AxisDesign design;
  double path_pole = 0.0;  // -r of the pattern; the eigenvalues are checked by Verify
  if (!SolvePlacement(plant, spec, false, 0.0, &design.gains, &path_pole)) {
    reasons.push_back("the pole-placement equations are singular for this plant");
    for (const std::string& reason : reasons) {
      design.why_not += (design.why_not.empty() ? "" : "; ") + reason;
    }
    design.meets_spec = false;
    return design;
  }
  if (spec.load_relief) {
    const double ve = plant.mu_delta * plant.z_alpha - plant.mu_alpha * plant.z_delta;
    const double stiffness = design.gains.k_attitude * plant.mu_delta - plant.mu_alpha;
    AxisGains relief;
    if (stiffness == 0.0) {
      reasons.push_back(
          "the attitude-only design has no quasi-steady wind response (k_attitude mu_delta = "
          "mu_alpha), so no load-relief target (attitude-only gains returned)");
    } else if (ve == 0.0) {
      reasons.push_back(
          "load relief needs a lateral acceleration that senses alpha: z_alpha mu_delta - "
          "z_delta mu_alpha = 0 (attitude-only gains returned)");
    } else if (!SolvePlacement(plant, spec, true,
                               (1.0 - spec.load_relief_fraction) * design.gains.k_attitude *
                                   plant.mu_delta / stiffness,
                               &relief, &path_pole)) {
      reasons.push_back(
          "the load-relief pole-placement equations are singular (attitude-only gains "
          "returned)");
    } else {
      design.gains = relief;
    }
  }
  Verify(plant, spec, reasons, &design);
  return design;
}

AxisDesign DesignRollAxis(double mu_delta_roll, const AxisDesignSpec& spec) {
  if (!Finite(mu_delta_roll) || mu_delta_roll <= 0.0) {
    throw std::invalid_argument("DesignRollAxis: mu_delta_roll must be finite and > 0, got " +
                                Str(mu_delta_roll));
  }
  ThrowIfInvalid(spec);
  const AxisPlant plant{0.0, mu_delta_roll, 0.0, 0.0, 1.0};
  const double w = spec.PoleLimit();
  AxisDesign design;
  design.gains.k_attitude = w * w / mu_delta_roll;
  design.gains.k_rate = 2.0 * spec.attitude_damping * w / mu_delta_roll;
  Verify(plant, spec, {}, &design);
  return design;
}

}  // namespace titan::gnc
