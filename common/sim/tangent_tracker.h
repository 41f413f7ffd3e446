#pragma once
// Follows a flight's discrete map with jets: the variational (tangent) pass of a sequence run.
//
// Attached to RunSequence as its SequenceListener, it advances jets of the time and the state
// through every accepted step with the same Runge-Kutta stages as the double run, so that the
// jets are the exact derivative of the discrete map with respect to their seeds:
//   - a step of nominal length h from (t, x): x' = Phi_h(t, x), t' = t + h (h a constant);
//   - a step that lands on a target time T: h = T - t, where T is fixed, or moves with the
//     event it is counted from (an event delay, a guidance cycle): its jet is that event's;
//   - a step that ends on a located condition event: h is the length the propagator's locator
//     returned, the end of its final bracket on the triggered side (within the event time
//     tolerance of the root of g(t + h, Phi_h(t, x)) = 0, not on it). Its jet replays the
//     locator (the propagator's EventLocation): the bracket from the step start to the full
//     step, then each trial step's regula falsi or bisection point in jets, the trial step and
//     its condition in jets, the bracket updated on the branches the double run took. So dh is
//     the derivative of the located length itself: the root's implicit derivative -(dg at
//     fixed h) / (dg/dh) plus the change of the condition's residual there, which moves
//     smoothly with the trajectory while the locator takes the same trial steps (and shows in
//     a near-cancelling partial such as the semi-major axis at the cutoff on |v| = v_aim);
//     the time and the state at the event take that dh.
// After each step the jets' values are set to the double run's (the derivatives stay), so the
// linearisation follows the trajectory exactly. When an event fires its time jet is recorded and
// the system's TangentJump applies the jump's derivative. Mode changes need nothing more: the
// steps after the event are differentiated in the new mode, and the event's time jet carries
// the rest.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/sim/event_sequencer.h"
#include "common/sim/runge_kutta.h"
#include "common/sim/tangent.h"

namespace titan::sim {

template <int W>
class TangentTracker final : public SequenceListener {
 public:
  //! Starts at time jet t0 and state jets x0 (their values those the double run starts from).
  TangentTracker(ButcherTableau tableau, TangentSystem<W>& system, TangentScalar<W> t0,
                 TangentVector<W> x0);

  //! Stops following the run once event `name` has fired (the rest of the flight is not
  //! differentiated; the jets stay those just after the event).
  void StopAfter(std::string name) { stop_after_ = std::move(name); }
  bool active() const { return active_; }

  const TangentScalar<W>& t() const { return t_; }  //!< time jet at the last step end or event
  const TangentVector<W>& x() const { return x_; }  //!< state jets there
  //! The time jet of a fired event, or null.
  const TangentScalar<W>* EventTime(std::string_view name) const;
  long long steps() const { return steps_; }  //!< steps followed
  //! Of which followed by their values alone: before the seeds can act (TangentSystem::
  //! TangentSeedsAct) while every derivative is still zero, a step's derivatives are zero.
  long long value_steps() const { return value_steps_; }

  void BeginPropagation(const StopConditions& stop, const std::vector<ScheduledOrigin>& origins,
                        const std::vector<std::string_view>& conditions) override;
  void OnStep(const StopConditions& stop, const StepRecord& step) override;
  void OnEventFired(std::string_view name, double t, const Eigen::VectorXd& x) override;
  void OnBreakTimeReached(double t, const Eigen::VectorXd& x) override;

  //! One Runge-Kutta step in jets from (t, x) with a step-length jet h. stage_values (if not
  //! null): the double step's stage derivatives, which replace the values of the jets' own (so
  //! that the stage states are the double step's bit for bit, not within rounding of them).
  TangentVector<W> Step(const TangentScalar<W>& t, const TangentScalar<W>& h,
                        const TangentVector<W>& x,
                        const std::vector<Eigen::VectorXd>* stage_values = nullptr) const;

 private:
  TangentScalar<W> TargetTime(const StopConditions& stop, int scheduled_index) const;
  TangentScalar<W> MovedWith(std::string_view event, double value) const;
  // The length one event location of the step from (t_, x_) returns, in jets, from the bracket
  // end b0 (state jets x_b0 there); *x_located gets the state jets at that length.
  TangentScalar<W> LocatedLength(const EventLocation& location, const TangentScalar<W>& b0,
                                 const TangentVector<W>& x_b0, TangentVector<W>* x_located) const;
  void AlignValues(const Eigen::VectorXd& x);
  bool DerivativesZero() const;

  ButcherTableau tableau_;
  TangentSystem<W>& system_;
  TangentScalar<W> t_;
  TangentVector<W> x_;
  std::vector<ScheduledOrigin> origins_;
  std::vector<std::string_view> conditions_;
  std::map<std::string, TangentScalar<W>, std::less<>> event_times_;
  std::string stop_after_;
  bool active_ = true;
  bool quiescent_ = true;  // every derivative of t_ and x_ zero so far
  long long steps_ = 0;
  long long value_steps_ = 0;
  mutable std::vector<TangentVector<W>> k_;  // stage derivatives (scratch)
};

}  // namespace titan::sim
