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

namespace titan::math {

//! The width of the jets of the flights' variational pass (sim/tangent.h).
inline constexpr int kTangentWidth = 8;

template <int N>
struct Jet {
  using Vector = Eigen::Matrix<double, N, 1>;
  double a = 0.0;             //!< value
  Vector v = Vector::Zero();  //!< derivatives along the N directions

  Jet() = default;
  //! A constant (zero derivatives); implicit, so that doubles mix with jets.
  Jet(double value) : a(value) {}  // NOLINT(google-explicit-constructor)
  Jet(double value, const Vector& derivatives) : a(value), v(derivatives) {}
  //! The seed of direction k: value with derivative 1 along k.
  static Jet Seed(double value, int k) {
    Jet j(value);
    j.v[k] = 1.0;
    return j;
  }

  Jet& operator+=(const Jet& o) {
    a += o.a;
    v += o.v;
    return *this;
  }
  Jet& operator-=(const Jet& o) {
    a -= o.a;
    v -= o.v;
    return *this;
  }
  Jet& operator*=(const Jet& o) {
    v = o.a * v + a * o.v;
    a *= o.a;
    return *this;
  }
  Jet& operator/=(const Jet& o) {
    a /= o.a;
    v = (v - a * o.v) * (1.0 / o.a);
    return *this;
  }
  Jet& operator+=(double s) {
    a += s;
    return *this;
  }
  Jet& operator-=(double s) {
    a -= s;
    return *this;
  }
  Jet& operator*=(double s) {
    a *= s;
    v *= s;
    return *this;
  }
  Jet& operator/=(double s) {
    a /= s;
    v *= 1.0 / s;
    return *this;
  }
};

//! The value of a double or a jet.
inline double Value(double x) { return x; }
template <int N>
double Value(const Jet<N>& x) {
  return x.a;
}

template <int N>
Jet<N> operator-(const Jet<N>& x) {
  return Jet<N>(-x.a, -x.v);
}
template <int N>
Jet<N> operator+(const Jet<N>& x) {
  return x;
}
template <int N>
Jet<N> operator+(const Jet<N>& x, const Jet<N>& y) {
  return Jet<N>(x.a + y.a, x.v + y.v);
}
template <int N>
Jet<N> operator+(const Jet<N>& x, double s) {
  return Jet<N>(x.a + s, x.v);
}
template <int N>
Jet<N> operator+(double s, const Jet<N>& x) {
  return Jet<N>(s + x.a, x.v);
}
template <int N>
Jet<N> operator-(const Jet<N>& x, const Jet<N>& y) {
  return Jet<N>(x.a - y.a, x.v - y.v);
}
template <int N>
Jet<N> operator-(const Jet<N>& x, double s) {
  return Jet<N>(x.a - s, x.v);
}
template <int N>
Jet<N> operator-(double s, const Jet<N>& x) {
  return Jet<N>(s - x.a, -x.v);
}
template <int N>
Jet<N> operator*(const Jet<N>& x, const Jet<N>& y) {
  return Jet<N>(x.a * y.a, y.a * x.v + x.a * y.v);
}
template <int N>
Jet<N> operator*(const Jet<N>& x, double s) {
  return Jet<N>(x.a * s, x.v * s);
}
template <int N>
Jet<N> operator*(double s, const Jet<N>& x) {
  return Jet<N>(s * x.a, s * x.v);
}
// The values of quotients are the double quotients (bit for bit), so that code templated on
// its scalar takes the same branches with jets as with doubles.
template <int N>
Jet<N> operator/(const Jet<N>& x, const Jet<N>& y) {
  const double q = x.a / y.a;
  return Jet<N>(q, (x.v - q * y.v) * (1.0 / y.a));
}
template <int N>
Jet<N> operator/(const Jet<N>& x, double s) {
  return Jet<N>(x.a / s, x.v * (1.0 / s));
}
template <int N>
Jet<N> operator/(double s, const Jet<N>& x) {
  const double q = s / x.a;
  return Jet<N>(q, x.v * (-q / x.a));
}

// Comparisons: by value.
#define TITAN_JET_COMPARISON(op)                       \
  template <int N>                                     \
  bool operator op(const Jet<N>& x, const Jet<N>& y) { \
    return x.a op y.a;                                 \
  }                                                    \
  template <int N>                                     \
  bool operator op(const Jet<N>& x, double s) {        \
    return x.a op s;                                   \
  }                                                    \
  template <int N>                                     \
  bool operator op(double s, const Jet<N>& x) {        \
    return s op x.a;                                   \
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
Jet<N> sqrt(const Jet<N>& x) {
  const double s = std::sqrt(x.a);
  return Jet<N>(s, x.v * (0.5 / s));
}
template <int N>
Jet<N> abs(const Jet<N>& x) {
  return x.a < 0.0 ? -x : x;
}
template <int N>
Jet<N> sin(const Jet<N>& x) {
  return Jet<N>(std::sin(x.a), x.v * std::cos(x.a));
}
template <int N>
Jet<N> cos(const Jet<N>& x) {
  return Jet<N>(std::cos(x.a), x.v * -std::sin(x.a));
}
template <int N>
Jet<N> tan(const Jet<N>& x) {
  const double t = std::tan(x.a);
  return Jet<N>(t, x.v * (1.0 + t * t));
}
template <int N>
Jet<N> asin(const Jet<N>& x) {
  return Jet<N>(std::asin(x.a), x.v * (1.0 / std::sqrt(1.0 - x.a * x.a)));
}
template <int N>
Jet<N> acos(const Jet<N>& x) {
  return Jet<N>(std::acos(x.a), x.v * (-1.0 / std::sqrt(1.0 - x.a * x.a)));
}
template <int N>
Jet<N> atan(const Jet<N>& x) {
  return Jet<N>(std::atan(x.a), x.v * (1.0 / (1.0 + x.a * x.a)));
}
//! atan2(y, x), with the derivative (x dy - y dx) / (x^2 + y^2).
template <int N>
Jet<N> atan2(const Jet<N>& y, const Jet<N>& x) {
  const double r2 = x.a * x.a + y.a * y.a;
  return Jet<N>(std::atan2(y.a, x.a), (x.a * y.v - y.a * x.v) * (1.0 / r2));
}
template <int N>
Jet<N> exp(const Jet<N>& x) {
  const double e = std::exp(x.a);
  return Jet<N>(e, x.v * e);
}
template <int N>
Jet<N> expm1(const Jet<N>& x) {
  return Jet<N>(std::expm1(x.a), x.v * std::exp(x.a));
}
template <int N>
Jet<N> log1p(const Jet<N>& x) {
  return Jet<N>(std::log1p(x.a), x.v * (1.0 / (1.0 + x.a)));
}
template <int N>
Jet<N> log(const Jet<N>& x) {
  return Jet<N>(std::log(x.a), x.v * (1.0 / x.a));
}
//! x^p for a constant exponent p.
template <int N>
Jet<N> pow(const Jet<N>& x, double p) {
  const double y = std::pow(x.a, p);
  return Jet<N>(y, x.v * (p * std::pow(x.a, p - 1.0)));
}
template <int N>
bool isfinite(const Jet<N>& x) {
  return std::isfinite(x.a) && x.v.allFinite();
}
template <int N>
bool isnan(const Jet<N>& x) {
  return std::isnan(x.a);
}

//! A jet from a function value f(x) and its partials df/dx_i at the values of arguments x_i:
//! v = sum_i df/dx_i v(x_i).
template <int N, int M>
Jet<N> Lift(double value, const Eigen::Matrix<double, M, 1>& gradient,
            const Eigen::Matrix<Jet<N>, M, 1>& arguments) {
  Jet<N> out(value);
  for (int i = 0; i < M; ++i) out.v += gradient[i] * arguments[i].v;
  return out;
}
//! The one-argument form: f(x) with f'(x).
template <int N>
Jet<N> Lift(double value, double derivative, const Jet<N>& x) {
  return Jet<N>(value, x.v * derivative);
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
  using Real = titan::math::Jet<N>;
  using NonInteger = titan::math::Jet<N>;
  using Nested = titan::math::Jet<N>;
  using Literal = titan::math::Jet<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N,
    AddCost = 1 + N,
    MulCost = 1 + 2 * N,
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
