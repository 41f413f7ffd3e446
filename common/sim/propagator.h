#pragma once
// Fixed-step explicit Runge-Kutta propagation from t0 to the first of: a stop time, a scheduled
// time, or a condition event g_i(t, x) = 0; and the types shared with the CVODES reference
// integrator (cvodes_integrator.h), which has the same interface.
//
// Stepping. Steps have the nominal length from the current time on, except the step that
// reaches the next target (the earliest scheduled time after the current time, or the stop
// time), which is cut (or stretched by at most 1e-9 relative) to land on it exactly: the
// returned time equals the scheduled time bit for bit. The caller (a phase sequencer) applies any
// state jump and calls Propagate again from there; a scheduled time equal to t0 is not a target.
//
// Events. After every step each condition is evaluated at the step end. Event i is triggered in
// a step when g_i is strictly on its pre side at the step start (g < 0 for kRising, g > 0 for
// kFalling, either for kEither) and on the other side or zero at the end. It is then located ON
// THE DISCRETE MAP: the length h* in (0, h] with g_i(t + h*, Step(t, x, h*)) = 0 is bracketed by
// the Illinois variant of regula falsi (with bisection when it stalls) until the bracket is no
// wider than event_time_tolerance, and the end of the bracket on the triggered side is returned.
// The returned state is therefore exactly one Runge-Kutta step of length h* from the step start
// (the same first stage, the same tableau), so it is a smooth function of the initial state up
// to where h* lies in its final bracket (at most event_time_tolerance), and g_i there is on the
// triggered side (so resuming from it does not trigger event i again). A StepListener sees each
// location's bracket and trial steps (EventLocation), so that a variational pass can follow the
// located length itself rather than the root it approximates.
// When several events trigger in one step the earliest is returned, where an event located less
// than the tolerance before a lower-indexed one does not count as earlier; every event on its
// triggered side at the returned state is listed in simultaneous_events.
// An event has priority over a scheduled or stop time reached by the same step. A condition that
// crosses zero and back within one step is not seen; choose the nominal step accordingly.

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/sim/ode_system.h"
#include "common/sim/runge_kutta.h"

namespace titan::sim {

//! Which zero crossings of a condition g trigger its event.
enum class EventDirection {
  kRising,   //!< g goes from < 0 to >= 0
  kFalling,  //!< g goes from > 0 to <= 0
  kEither,   //!< either of the above
};

//! A condition event: g(t, x) = 0 crossed in the given direction.
struct ConditionEvent {
  std::string name;  //!< for messages
  //! g(t [s], x) in any unit; must be finite and deterministic.
  std::function<double(double t, const Eigen::VectorXd& x)> condition;
  EventDirection direction = EventDirection::kEither;  //!< crossings that count
};

//! Where a propagation stops.
struct StopConditions {
  double t_stop = 0.0;  //!< [s], finite, >= t0
  //! [s], finite, any order; only those in (t0, t_stop] matter; each is landed on exactly.
  std::vector<double> scheduled_times;
  std::vector<ConditionEvent> events;  //!< condition events, in priority order for ties
};

//! Why a propagation returned.
enum class StopReason {
  kStopTime,       //!< reached StopConditions::t_stop
  kScheduledTime,  //!< reached scheduled_times[scheduled_index]
  kEvent,          //!< events[event_index] triggered
  kStepLimit,      //!< max_steps accepted steps were taken first
};

//! "stop time", "scheduled time", "event" or "step limit".
std::string_view ToString(StopReason reason);

//! Called after every accepted step with its end time [s] and state (not for the initial state).
using StepObserver = std::function<void(double t, const Eigen::VectorXd& x)>;

//! How an accepted step ended: at its nominal length, on a target (a scheduled time or the stop
//! time), or on a located event.
enum class StepEnd { kFree, kTarget, kEvent };

//! The bracket of an event's location within a step, (a, b] with a on the pre side and b on the
//! triggered side, and its Illinois regula falsi (the stagnant end's condition halved): on
//! doubles in the locator, in jets where a variational pass replays it.
template <typename S>
struct EventBracket {
  S a, fa;             //!< [s] pre-side end and its condition
  S b, fb;             //!< [s] triggered end and its condition
  int last_moved = 0;  //!< +1: b moved last, -1: a moved last

  //! The next trial length: the regula falsi point, or the midpoint.
  S Trial(bool bisection) const { return bisection ? 0.5 * (a + b) : b - fb * (b - a) / (fb - fa); }
  //! The bracket after a trial at c with condition fc, on the triggered side or not.
  void Take(const S& c, const S& fc, bool triggered) {
    if (triggered) {
      b = c;
      fb = fc;
      if (last_moved == +1) fa *= 0.5;
      last_moved = +1;
    } else {
      a = c;
      fa = fc;
      if (last_moved == -1) fb *= 0.5;
      last_moved = -1;
    }
  }
};

//! One trial step of an event's location, as a StepListener sees it.
struct EventTrial {
  double h = 0.0;          //!< trial length [s]
  double g = 0.0;          //!< the condition at the trial step's end
  bool bisection = false;  //!< h is the bracket's midpoint (else its regula falsi point)
  bool triggered = false;  //!< g on the triggered side: the bracket's triggered end moved to h
};

//! The location of one triggered event within a step: the bracket (0, b] it started from and
//! its trial steps in order. The length it returns is the bracket's triggered end at the last
//! trial (b itself without a trial that moved it).
struct EventLocation {
  int event_index = -1;  //!< index into StopConditions::events
  double g_start = 0.0;  //!< the condition at the step start (the bracket's end 0)
  double b = 0.0;        //!< [s] the bracket's triggered end it started from
  double g_b = 0.0;      //!< the condition there
  //! The trial steps (the first trial_count entries; the vector keeps its storage).
  std::vector<EventTrial> trials;
  int trial_count = 0;
  //! The located length became the step's (the events located before it in the step, if any,
  //! lie later); the next location of the step starts from it.
  bool shortened = false;
};

//! One accepted step, as a StepListener sees it.
struct StepRecord {
  double t = 0.0;                            //!< start [s]
  double h = 0.0;                            //!< length [s]
  const Eigen::VectorXd* x_start = nullptr;  //!< state at t
  const Eigen::VectorXd* x_end = nullptr;    //!< state at t + h (for kTarget exactly the target)
  StepEnd end = StepEnd::kFree;
  //! kTarget, and kEvent whose full trial step landed on a target (full_step_landed): index into
  //! scheduled_times, -1 for the stop time.
  int scheduled_index = -1;
  int event_index = -1;  //!< kEvent: index into events of the located (primary) event
  //! kEvent: the full trial step's length [s] (the bracket of the first location) and whether it
  //! landed on a target (scheduled_index), and every event located in the step, in order.
  double full_step = 0.0;
  bool full_step_landed = false;
  const EventLocation* locations = nullptr;
  int location_count = 0;
  //! The step's stage derivatives k_i (kFree and kTarget: those the step was taken with); null
  //! for kEvent (the located step's stages are not kept).
  const std::vector<Eigen::VectorXd>* stage_derivatives = nullptr;
};

//! Sees every accepted step (before the StepObserver): what a variational pass needs to follow
//! the discrete map step by step (sim/tangent_tracker.h).
class StepListener {
 public:
  virtual ~StepListener() = default;
  virtual void OnStep(const StopConditions& stop, const StepRecord& step) = 0;
};

//! Outcome of a propagation.
struct PropagationResult {
  StopReason reason = StopReason::kStopTime;  //!< why it stopped
  int event_index = -1;      //!< index into StopConditions::events for kEvent, else -1
  int scheduled_index = -1;  //!< index into StopConditions::scheduled_times for kScheduledTime
  //! For kEvent: every event triggered at the returned state (event_index first), else empty.
  std::vector<int> simultaneous_events;
  double t = 0.0;     //!< time reached [s]
  Eigen::VectorXd x;  //!< state at t
  //! Start time [s] and state of the last accepted step (t0 and x0 if none was taken).
  double step_start_t = 0.0;
  Eigen::VectorXd step_start_x;
  double last_step = 0.0;                //!< length of the last accepted step [s] (0 if none)
  long long steps = 0;                   //!< accepted steps
  long long derivative_evaluations = 0;  //!< calls of OdeSystem::Derivatives
  long long event_iterations = 0;        //!< trial steps spent locating events
};

//! Options of Propagator::Propagate.
struct PropagatorOptions {
  ButcherTableau tableau = Rkl3();     //!< the method; must pass ButcherTableau::Validate
  double nominal_step = 0.5;           //!< [s], > 0 and finite
  double event_time_tolerance = 1e-9;  //!< width of the final event bracket [s], > 0, finite
  int max_event_iterations = 200;      //!< trial steps allowed to locate one event, > 0
  long long max_steps = 10'000'000;    //!< accepted steps per call, > 0

  //! True if every field is valid; otherwise false with *why (if not null) naming the field, the
  //! rule and the offending value.
  bool Validate(std::string* why) const;
};

//! Checks the inputs every propagation shares, throwing std::invalid_argument prefixed by `who`
//! that names the field: system size > 0; t0 finite; x0 of system.size() finite entries; t_stop
//! finite and >= t0; scheduled times finite; every event has a condition and a known direction.
void ValidatePropagationInputs(std::string_view who, const OdeSystem& system, double t0,
                               const Eigen::VectorXd& x0, const StopConditions& stop);

//! The next target after time t: the earliest scheduled time in (t, t_stop] (index >= 0), or
//! t_stop (index -1). On a tie the lowest index wins.
struct StopTarget {
  double t = 0.0;            //!< [s]
  int scheduled_index = -1;  //!< index into scheduled_times, or -1 for t_stop
};
StopTarget NextStopTarget(const StopConditions& stop, double t);

//! Runge-Kutta propagator. Holds only scratch reused across calls, and the options it last
//! validated (so Propagate is not const and an object must not be shared between threads);
//! results depend on the arguments alone.
class Propagator {
 public:
  //! Integrates system from (t0, x0) until the first stop condition (see the file comment).
  //! Throws std::invalid_argument for invalid options (naming the PropagatorOptions field), for
  //! invalid inputs (see ValidatePropagationInputs) and for a condition that returns a
  //! non-finite value; std::runtime_error if the state becomes non-finite or an event cannot be
  //! located within max_event_iterations.
  PropagationResult Propagate(const PropagatorOptions& options, const OdeSystem& system, double t0,
                              const Eigen::VectorXd& x0, const StopConditions& stop,
                              const StepObserver& observer = nullptr);
  //! The same, into result: every field is set, and its vectors keep their storage, so a
  //! sequence of propagations allocates nothing once the buffers are sized. A listener (if not
  //! null) sees every accepted step before the observer.
  void Propagate(const PropagatorOptions& options, const OdeSystem& system, double t0,
                 const Eigen::VectorXd& x0, const StopConditions& stop,
                 const StepObserver& observer, PropagationResult& result,
                 StepListener* listener = nullptr);

 private:
  // Locates event i in (0, hb] of the step from (t_, x_) (first stage in workspace_), with the
  // state at hb in x_b_; returns h* and leaves its state in x_loc_.
  // With `location` (not null) every trial step is recorded there.
  double LocateEvent(const PropagatorOptions& options, const OdeSystem& system,
                     const StopConditions& stop, int i, double hb, PropagationResult& result,
                     EventLocation* location);

  RungeKuttaWorkspace workspace_;
  std::optional<PropagatorOptions> validated_options_;  // the options last found valid
  double t_ = 0.0;               // [s] current time (start of the step being taken)
  Eigen::VectorXd x_;            // state at t_
  Eigen::VectorXd x_start_;      // state at the start of the last accepted step
  Eigen::VectorXd x_end_;        // state at the end of the full trial step
  Eigen::VectorXd x_b_;          // state at the triggered end of the current event bracket
  Eigen::VectorXd x_loc_;        // state at the triggered end while locating one event
  Eigen::VectorXd x_trial_;      // state of one trial step while locating
  std::vector<double> g_start_;  // conditions at (t_, x_)
  std::vector<double> g_end_;    // conditions at the end of the full trial step
  std::vector<double> g_b_;      // conditions at the triggered end of the bracket
  // For a listener: the events located in the current step (the first location_count_).
  std::vector<EventLocation> locations_;
  int location_count_ = 0;
};

}  // namespace titan::sim
