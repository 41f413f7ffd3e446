#pragma once
// Forward-mode automatic differentiation: a number with its derivatives along N directions.
//
// A Jet<N> holds a value a and the directional derivatives v = (da/ds_1, ..., da/ds_N) with
// respect to N seed parameters s (controls, or the entries of an initial state). Arithmetic and
// the elementary functions below apply the chain rule exactly, so code templated on its scalar
// type and run with jets returns, beside its value, the exact derivative of the computation it
// performs (for an integrator: of the discrete map, not of the differential equation).
// Comparisons look at the values only, so a branch taken at the value is differentiated as
// such (a clamp that is active has zero derivative).
//
// The derivative vector has a fixed size so that a jet allocates nothing and Eigen vectorises
// it. Eigen matrices of jets work (NumTraits below); a double times a jet is a jet.
//
// Lift(value, gradient, arguments) builds a jet from a function evaluated in double with its
// own analytic partials (curve fits, tables): it is how models that already give their partials
// join a jet computation without being templated.

#include <Eigen/Core>
#include <cmath>
#include <limits>

// The jet arithmetic is forced inline: in the large functions of the models the compiler's own
// budget leaves most of it as calls (a third of the variational pass's time went to the calls).
#if defined(__GNUC__)
#define TITAN_JET_INLINE inline __attribute__((always_inline))
#else
#define TITAN_JET_INLINE inline
#endif

//! X(W) for each jet width the flights' variational pass is built for (sim/tangent.h): the
//! explicit instantiations of the tangent code.
#define TITAN_FOR_EACH_TANGENT_WIDTH(X) X(8) X(16)

namespace titan::math {

//! The widths of TITAN_FOR_EACH_TANGENT_WIDTH: the narrow and the wide pass (sim/tangent.h).
inline constexpr int kTangentWidth = 8;
inline constexpr int kWideTangentWidth = 16;

template <int N>
struct Jet {
  using Vector = Eigen::Matrix<double, N, 1>;
  double a = 0.0;  //!< value
  Vector v;        //!< derivatives along the N directions (zero unless given)

  //! Tag of the constructor that leaves v unset (the operators below fill it).
  struct Unset {};

  TITAN_JET_INLINE Jet() { SetZero(); }
  //! A constant (zero derivatives); implicit, so that doubles mix with jets.
  TITAN_JET_INLINE Jet(double value) : a(value) {  // NOLINT(google-explicit-constructor)
    SetZero();
  }
  TITAN_JET_INLINE Jet(double value, const Vector& derivatives) : a(value) {
    for (int i = 0; i < N; ++i) v.data()[i] = derivatives.data()[i];
  }
  TITAN_JET_INLINE Jet(double value, Unset) : a(value) {}
  //! The seed of direction k: value with derivative 1 along k.
  static Jet Seed(double value, int k) {
    Jet j(value);
    j.v[k] = 1.0;
    return j;
  }

  TITAN_JET_INLINE Jet& operator+=(const Jet& o) {
    a += o.a;
    for (int i = 0; i < N; ++i) v.data()[i] += o.v.data()[i];
    return *this;
  }
  TITAN_JET_INLINE Jet& operator-=(const Jet& o) {
    a -= o.a;
    for (int i = 0; i < N; ++i) v.data()[i] -= o.v.data()[i];
    return *this;
  }
  TITAN_JET_INLINE Jet& operator*=(const Jet& o) {
    for (int i = 0; i < N; ++i) v.data()[i] = o.a * v.data()[i] + a * o.v.data()[i];
    a *= o.a;
    return *this;
  }
  TITAN_JET_INLINE Jet& operator/=(const Jet& o) {
    a /= o.a;
    const double r = 1.0 / o.a;
    for (int i = 0; i < N; ++i) v.data()[i] = (v.data()[i] - a * o.v.data()[i]) * r;
    return *this;
  }
  TITAN_JET_INLINE Jet& operator+=(double s) {
    a += s;
    return *this;
  }
  TITAN_JET_INLINE Jet& operator-=(double s) {
    a -= s;
    return *this;
  }
  TITAN_JET_INLINE Jet& operator*=(double s) {
    a *= s;
    for (int i = 0; i < N; ++i) v.data()[i] *= s;
    return *this;
  }
  TITAN_JET_INLINE Jet& operator/=(double s) {
    a /= s;
    const double r = 1.0 / s;
    for (int i = 0; i < N; ++i) v.data()[i] *= r;
    return *this;
  }

 private:
  TITAN_JET_INLINE void SetZero() {
    for (int i = 0; i < N; ++i) v.data()[i] = 0.0;
  }
};

namespace jet_detail {
//! value with derivatives c * x.v
template <int N>
TITAN_JET_INLINE Jet<N> Scaled(double value, const Jet<N>& x, double c) {
  Jet<N> r(value, typename Jet<N>::Unset{});
  for (int i = 0; i < N; ++i) r.v.data()[i] = x.v.data()[i] * c;
  return r;
}
}  // namespace jet_detail

//! The value of a double or a jet.
inline double Value(double x) { return x; }
template <int N>
TITAN_JET_INLINE double Value(const Jet<N>& x) {
  return x.a;
}

template <int N>
TITAN_JET_INLINE Jet<N> operator-(const Jet<N>& x) {
  Jet<N> r(-x.a, typename Jet<N>::Unset{});
  for (int i = 0; i < N; ++i) r.v.data()[i] = -x.v.data()[i];
  return r;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator+(const Jet<N>& x) {
  return x;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator+(const Jet<N>& x, const Jet<N>& y) {
  Jet<N> r(x.a + y.a, typename Jet<N>::Unset{});
  for (int i = 0; i < N; ++i) r.v.data()[i] = x.v.data()[i] + y.v.data()[i];
  return r;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator+(const Jet<N>& x, double s) {
  Jet<N> r = x;
  r.a = x.a + s;
  return r;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator+(double s, const Jet<N>& x) {
  Jet<N> r = x;
  r.a = s + x.a;
  return r;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator-(const Jet<N>& x, const Jet<N>& y) {
  Jet<N> r(x.a - y.a, typename Jet<N>::Unset{});
  for (int i = 0; i < N; ++i) r.v.data()[i] = x.v.data()[i] - y.v.data()[i];
  return r;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator-(const Jet<N>& x, double s) {
  Jet<N> r = x;
  r.a = x.a - s;
  return r;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator-(double s, const Jet<N>& x) {
  Jet<N> r(s - x.a, typename Jet<N>::Unset{});
  for (int i = 0; i < N; ++i) r.v.data()[i] = -x.v.data()[i];
  return r;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator*(const Jet<N>& x, const Jet<N>& y) {
  Jet<N> r(x.a * y.a, typename Jet<N>::Unset{});
  for (int i = 0; i < N; ++i) r.v.data()[i] = y.a * x.v.data()[i] + x.a * y.v.data()[i];
  return r;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator*(const Jet<N>& x, double s) {
  return jet_detail::Scaled(x.a * s, x, s);
}
template <int N>
TITAN_JET_INLINE Jet<N> operator*(double s, const Jet<N>& x) {
  return jet_detail::Scaled(s * x.a, x, s);
}
// The values of quotients are the double quotients (bit for bit), so that code templated on
// its scalar takes the same branches with jets as with doubles.
template <int N>
TITAN_JET_INLINE Jet<N> operator/(const Jet<N>& x, const Jet<N>& y) {
  const double q = x.a / y.a;
  const double r = 1.0 / y.a;
  Jet<N> out(q, typename Jet<N>::Unset{});
  for (int i = 0; i < N; ++i) out.v.data()[i] = (x.v.data()[i] - q * y.v.data()[i]) * r;
  return out;
}
template <int N>
TITAN_JET_INLINE Jet<N> operator/(const Jet<N>& x, double s) {
  return jet_detail::Scaled(x.a / s, x, 1.0 / s);
}
template <int N>
TITAN_JET_INLINE Jet<N> operator/(double s, const Jet<N>& x) {
  const double q = s / x.a;
  return jet_detail::Scaled(q, x, -q / x.a);
}

// Comparisons: by value.
#define TITAN_JET_COMPARISON(op)                                        \
  template <int N>                                                      \
  TITAN_JET_INLINE bool operator op(const Jet<N>& x, const Jet<N>& y) { \
    return x.a op y.a;                                                  \
  }                                                                     \
  template <int N>                                                      \
  TITAN_JET_INLINE bool operator op(const Jet<N>& x, double s) {        \
    return x.a op s;                                                    \
  }                                                                     \
  template <int N>                                                      \
  TITAN_JET_INLINE bool operator op(double s, const Jet<N>& x) {        \
    return s op x.a;                                                    \
  }
TITAN_JET_COMPARISON(<)
TITAN_JET_COMPARISON(<=)
TITAN_JET_COMPARISON(>)
TITAN_JET_COMPARISON(>=)
TITAN_JET_COMPARISON(==)
TITAN_JET_COMPARISON(!=)
#undef TITAN_JET_COMPARISON

// Elementary functions (found by argument-dependent lookup, as the std:: ones are for double).
template <int N>
TITAN_JET_INLINE Jet<N> sqrt(const Jet<N>& x) {
  const double s = std::sqrt(x.a);
  return jet_detail::Scaled(s, x, (0.5 / s));
}
template <int N>
TITAN_JET_INLINE Jet<N> abs(const Jet<N>& x) {
  return x.a < 0.0 ? -x : x;
}
template <int N>
TITAN_JET_INLINE Jet<N> sin(const Jet<N>& x) {
  return jet_detail::Scaled(std::sin(x.a), x, std::cos(x.a));
}
template <int N>
TITAN_JET_INLINE Jet<N> cos(const Jet<N>& x) {
  return jet_detail::Scaled(std::cos(x.a), x, -std::sin(x.a));
}
template <int N>
TITAN_JET_INLINE Jet<N> tan(const Jet<N>& x) {
  const double t = std::tan(x.a);
  return jet_detail::Scaled(t, x, (1.0 + t * t));
}
template <int N>
TITAN_JET_INLINE Jet<N> asin(const Jet<N>& x) {
  return jet_detail::Scaled(std::asin(x.a), x, (1.0 / std::sqrt(1.0 - x.a * x.a)));
}
template <int N>
TITAN_JET_INLINE Jet<N> acos(const Jet<N>& x) {
  return jet_detail::Scaled(std::acos(x.a), x, (-1.0 / std::sqrt(1.0 - x.a * x.a)));
}
template <int N>
TITAN_JET_INLINE Jet<N> atan(const Jet<N>& x) {
  return jet_detail::Scaled(std::atan(x.a), x, (1.0 / (1.0 + x.a * x.a)));
}
//! atan2(y, x), with the derivative (x dy - y dx) / (x^2 + y^2).
template <int N>
TITAN_JET_INLINE Jet<N> atan2(const Jet<N>& y, const Jet<N>& x) {
  const double r = 1.0 / (x.a * x.a + y.a * y.a);
  Jet<N> out(std::atan2(y.a, x.a), typename Jet<N>::Unset{});
  for (int i = 0; i < N; ++i) out.v.data()[i] = (x.a * y.v.data()[i] - y.a * x.v.data()[i]) * r;
  return out;
}
template <int N>
TITAN_JET_INLINE Jet<N> exp(const Jet<N>& x) {
  const double e = std::exp(x.a);
  return jet_detail::Scaled(e, x, e);
}
template <int N>
TITAN_JET_INLINE Jet<N> expm1(const Jet<N>& x) {
  return jet_detail::Scaled(std::expm1(x.a), x, std::exp(x.a));
}
template <int N>
TITAN_JET_INLINE Jet<N> log1p(const Jet<N>& x) {
  return jet_detail::Scaled(std::log1p(x.a), x, (1.0 / (1.0 + x.a)));
}
template <int N>
TITAN_JET_INLINE Jet<N> log(const Jet<N>& x) {
  return jet_detail::Scaled(std::log(x.a), x, (1.0 / x.a));
}
//! x^p for a constant exponent p.
template <int N>
TITAN_JET_INLINE Jet<N> pow(const Jet<N>& x, double p) {
  const double y = std::pow(x.a, p);
  return jet_detail::Scaled(y, x, (p * std::pow(x.a, p - 1.0)));
}
template <int N>
TITAN_JET_INLINE bool isfinite(const Jet<N>& x) {
  return std::isfinite(x.a) && x.v.allFinite();
}
template <int N>
TITAN_JET_INLINE bool isnan(const Jet<N>& x) {
  return std::isnan(x.a);
}

//! A jet from a function value f(x) and its partials df/dx_i at the values of arguments x_i:
//! v = sum_i df/dx_i v(x_i).
template <int N, int M>
TITAN_JET_INLINE Jet<N> Lift(double value, const Eigen::Matrix<double, M, 1>& gradient,
                             const Eigen::Matrix<Jet<N>, M, 1>& arguments) {
  Jet<N> out(value);
  for (int i = 0; i < M; ++i) {
    for (int k = 0; k < N; ++k) out.v.data()[k] += gradient[i] * arguments[i].v.data()[k];
  }
  return out;
}
//! The one-argument form: f(x) with f'(x).
template <int N>
TITAN_JET_INLINE Jet<N> Lift(double value, double derivative, const Jet<N>& x) {
  return jet_detail::Scaled(value, x, derivative);
}

//! Overloads so that code templated on its scalar can call these for double as well.
inline double Lift(double value, double derivative, double x) {
  (void)derivative;
  (void)x;
  return value;
}

}  // namespace titan::math

namespace Eigen {

template <int N>
struct NumTraits<titan::math::Jet<N>> {
  static constexpr int kCostWidth = N < titan::math::kTangentWidth ? N : titan::math::kTangentWidth;
  using Real = titan::math::Jet<N>;
  using NonInteger = titan::math::Jet<N>;
  using Nested = titan::math::Jet<N>;
  using Literal = titan::math::Jet<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    // Above the narrow width of the pass, the costs of the narrow width: Eigen's choices of
    // evaluation (how far it unrolls a product or a sum, and so the order in which it adds)
    // depend on them, so with the same costs the pass's widths add in the same order and give
    // the same derivatives, bit for bit, direction by direction.
    ReadCost = 1 + kCostWidth,
    AddCost = 1 + kCostWidth,
    MulCost = 1 + 2 * kCostWidth,
  };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real highest() { return Real(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return NumTraits<double>::digits10(); }
};

// A double times a jet (and the reverse) is a jet, in Eigen expressions too.
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<titan::math::Jet<N>, double, BinaryOp> {
  using ReturnType = titan::math::Jet<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, titan::math::Jet<N>, BinaryOp> {
  using ReturnType = titan::math::Jet<N>;
};

}  // namespace Eigen
