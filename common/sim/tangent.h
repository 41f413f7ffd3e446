#pragma once
// The tangent (forward-sensitivity) side of a flight: the scalar and vector types of the
// variational pass and the interface a hybrid system implements to take part in it.
//
// A tangent run flies the trajectory in double as usual and, step by step, carries jets
// (math/jet.h) beside it: each state entry and the time hold their derivatives along W seed
// directions (controls, or the entries of an initial state; W is kTangentWidth or
// kWideTangentWidth). The jets are advanced with the same Runge-Kutta stages as the values, so they
// are the exact derivative of the discrete map; with seeds on the initial state they are the
// columns of the state transition matrix Phi, with seeds on controls the control transition vectors
// theta chained through Phi (the paper's eqs. 7-10). See sim/tangent_tracker.h for the chain across
// steps and events.

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "common/math/jet.h"

namespace titan::sim {

//! The jet widths the variational pass is built for: the seed directions one pass carries
//! (several passes cover more). A pass costs about as much as 9 directions more than its
//! directions alone (docs/benchmarks.md, "The jets' width"), so the narrow passes split a
//! problem's directions over threads and the wide one carries them in one pass.
inline constexpr int kTangentWidth = math::kTangentWidth;
inline constexpr int kWideTangentWidth = math::kWideTangentWidth;

template <int W>
using TangentScalar = math::Jet<W>;
template <int W>
using TangentVector = Eigen::Matrix<TangentScalar<W>, Eigen::Dynamic, 1>;
template <int W>
using TangentVector3 = Eigen::Matrix<TangentScalar<W>, 3, 1>;
template <int W>
using TangentVector4 = Eigen::Matrix<TangentScalar<W>, 4, 1>;
template <int W>
using TangentMatrix3 = Eigen::Matrix<TangentScalar<W>, 3, 3>;

//! A double vector as jets (constants: zero derivatives).
template <int W>
TangentVector3<W> TangentConstant(const Eigen::Vector3d& v) {
  return TangentVector3<W>(TangentScalar<W>(v.x()), TangentScalar<W>(v.y()),
                           TangentScalar<W>(v.z()));
}

//! One optional T<W> per built width (the tangent state of a system that can take part in a
//! pass of either width).
template <template <int> class T>
struct TangentPerWidth {
  std::optional<T<kTangentWidth>> narrow;
  std::optional<T<kWideTangentWidth>> wide;
  template <int W>
  std::optional<T<W>>& get() {
    static_assert(W == kTangentWidth || W == kWideTangentWidth, "a width not built");
    if constexpr (W == kTangentWidth) {
      return narrow;
    } else {
      return wide;
    }
  }
  template <int W>
  const std::optional<T<W>>& get() const {
    return const_cast<TangentPerWidth*>(this)->template get<W>();
  }
  //! Whether one of the widths holds a value.
  bool any() const { return narrow.has_value() || wide.has_value(); }
};

//! The jet form of a hybrid system's right-hand side, conditions and event jumps, in the mode
//! the system is in (the double run changes the modes; the tangent pass reads them).
template <int W>
class TangentSystem {
 public:
  using TangentScalar = sim::TangentScalar<W>;
  using TangentVector = sim::TangentVector<W>;

  virtual ~TangentSystem() = default;
  //! f(t, x) in jets; xdot arrives sized. Throws std::logic_error in a mode it does not cover.
  virtual void TangentDerivatives(const TangentScalar& t, const TangentVector& x,
                                  TangentVector& xdot) const = 0;
  //! The condition `condition` (a HybridSystem condition name) in jets.
  virtual TangentScalar TangentCondition(std::string_view condition, const TangentScalar& t,
                                         const TangentVector& x) const = 0;
  //! The event whose time the break time b moves with (a guidance cycle counted from the event
  //! that started guidance); empty for a break time fixed in absolute time (the default).
  virtual std::string_view BreakTimeOrigin(double b) const {
    (void)b;
    return {};
  }
  //! After the double OnBreakTime at a break time: held discrete state in jets (guidance).
  virtual void TangentBreakTime(const TangentScalar& t, const TangentVector& x) {
    (void)t;
    (void)x;
  }
  //! The jet form of the state jump of event `event` (called after the double OnEvent, so the
  //! system is in the mode after the event; x holds the jets from before the jump). The
  //! default is no jump other than constants (mass jettisons), which leave derivatives alone.
  virtual void TangentJump(std::string_view event, const TangentScalar& t, TangentVector& x) {
    (void)event;
    (void)t;
    (void)x;
  }
  //! Whether the seeds can enter the derivatives of a step from t0 to t1 [s] (in the mode the
  //! step is taken in). While they cannot and every jet's derivatives are still zero, the
  //! step's derivatives are zero too, and the tracker follows the values alone. Default: true.
  virtual bool TangentSeedsAct(double t0, double t1) const {
    (void)t0;
    (void)t1;
    return true;
  }
};

}  // namespace titan::sim
