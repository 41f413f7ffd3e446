#pragma once
// Runs a hybrid system (continuous dynamics plus discrete events) through a sequence of named
// events: the phases and events of a launch-vehicle flight, without knowing about rockets.
//
// An event fires
//   - at an absolute time (kAtTime),
//   - a delay after another event has fired (kAfterEvent; it inherits that event's time, so an
//     event timed from a state-dependent one moves with it), or
//   - when a condition the system provides crosses zero in a direction (kCondition), located
//     within the step on the discrete Runge-Kutta map (sim/propagator.h), once it is armed: after
//     the event named in armed_by (if any) has fired and from armed_time on.
// Each event fires at most once. When it fires the system's OnEvent applies its effect (mode
// changes, jettisons as state jumps) and it is logged with its time and the state before and
// after the jump. Steps also land on the system's break times (e.g. guidance cycles, segment
// boundaries of a rate schedule), where OnBreakTime may update held discrete state. Events due at
// the same time fire in the order of the spec list. The run ends at the first terminal event or
// at t_max.

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/sim/cvodes_integrator.h"
#include "common/sim/ode_system.h"
#include "common/sim/propagator.h"

namespace titan::sim {

enum class TriggerKind { kAtTime, kAfterEvent, kCondition };

struct EventSpec {
  std::string name;
  TriggerKind kind = TriggerKind::kAtTime;
  double time = 0.0;      //!< kAtTime: the time [s]; kAfterEvent: the delay [s], >= 0
  std::string after;      //!< kAfterEvent: the reference event
  std::string condition;  //!< kCondition: the system's condition name
  EventDirection direction = EventDirection::kEither;  //!< kCondition
  std::string armed_by;  //!< kCondition: armed once this event has fired ("" = from the start)
  double armed_time = -std::numeric_limits<double>::infinity();  //!< and from this time on [s]
  bool terminal = false;  //!< the run ends when this event fires

  static EventSpec AtTime(std::string name, double time) {
    EventSpec s;
    s.name = std::move(name);
    s.time = time;
    return s;
  }
  static EventSpec After(std::string name, std::string after, double delay) {
    EventSpec s = AtTime(std::move(name), delay);
    s.kind = TriggerKind::kAfterEvent;
    s.after = std::move(after);
    return s;
  }
  static EventSpec When(std::string name, std::string condition, EventDirection direction,
                        std::string armed_by = "") {
    EventSpec s = AtTime(std::move(name), 0.0);
    s.kind = TriggerKind::kCondition;
    s.condition = std::move(condition);
    s.direction = direction;
    s.armed_by = std::move(armed_by);
    return s;
  }
};

//! A system with discrete modes. Derivatives() (from OdeSystem) sees the current mode; the
//! sequencer changes the mode only between propagations, through OnEvent and OnBreakTime.
class HybridSystem : public OdeSystem {
 public:
  //! True if the system provides a condition of this name.
  virtual bool HasCondition(std::string_view name) const = 0;
  //! The value of a condition at (t, x); a zero crossing is the event.
  virtual double Condition(std::string_view name, double t, const Eigen::VectorXd& x) const = 0;
  //! Applies an event's effect: may change the mode and jump the state x.
  virtual void OnEvent(std::string_view name, double t, Eigen::VectorXd& x) = 0;
  //! Times in (t, t_max] where steps must land, e.g. guidance cycles (called after every stop).
  virtual std::vector<double> BreakTimes(double t, double t_max) const {
    (void)t;
    (void)t_max;
    return {};
  }
  //! Appends BreakTimes(t, t_max) to times (not cleared first). The sequencer calls this one with
  //! a buffer it reuses; a system may override it to fill the buffer without a new vector.
  virtual void AppendBreakTimes(double t, double t_max, std::vector<double>& times) const {
    const std::vector<double> b = BreakTimes(t, t_max);
    times.insert(times.end(), b.begin(), b.end());
  }
  //! Called when a step lands on a break time (after any events due at that time fired).
  virtual void OnBreakTime(double t, Eigen::VectorXd& x) {
    (void)t;
    (void)x;
  }
};

struct EventRecord {
  std::string name;
  double t = 0.0;            //!< [s]
  Eigen::VectorXd x_before;  //!< state when it fired
  Eigen::VectorXd x_after;   //!< state after the system's jump
};

struct SequenceResult {
  std::vector<EventRecord> events;  //!< in the order they fired
  double t = 0.0;                   //!< final time [s]
  Eigen::VectorXd x;                //!< final state
  bool terminated = false;          //!< a terminal event fired (else t_max was reached)
  long long steps = 0;
  long long derivative_evaluations = 0;
  //! The fired event of this name, or null.
  const EventRecord* Find(std::string_view name) const;
};

//! Where a scheduled time of a propagation comes from, for a listener that follows how the
//! times move with the trajectory.
struct ScheduledOrigin {
  enum Kind { kFixed, kAfterEvent, kBreakTime } kind = kFixed;
  std::string_view event;  //!< kAfterEvent: the event whose time (plus a delay) it is
};

//! Follows a sequence run: every propagation's stop conditions, every accepted step, every
//! fired event (sim/tangent_tracker.h is one).
class SequenceListener : public StepListener {
 public:
  //! Before each propagation. origins[i] belongs to stop.scheduled_times[i];
  //! conditions[i] is the system condition of stop.events[i].
  virtual void BeginPropagation(const StopConditions& stop,
                                const std::vector<ScheduledOrigin>& origins,
                                const std::vector<std::string_view>& conditions) = 0;
  //! After event `name` fired at t and the system applied its jump (x is the state after it).
  virtual void OnEventFired(std::string_view name, double t, const Eigen::VectorXd& x) = 0;
  //! After the system's OnBreakTime(t, x) at a break time.
  virtual void OnBreakTimeReached(double t, const Eigen::VectorXd& x) {
    (void)t;
    (void)x;
  }
};

//! Checks the specs against each other and the system: unique non-empty names, known
//! references (after, armed_by), conditions the system has, finite times and non-negative
//! delays, no cycle of kAfterEvent references. Throws std::invalid_argument naming the event
//! and the rule.
void ValidateEventSpecs(const std::vector<EventSpec>& specs, const HybridSystem& system);

//! Runs the system from (t0, x0) to the first terminal event or t_max. Throws as
//! ValidateEventSpecs and Propagator::Propagate.
SequenceResult RunSequence(const PropagatorOptions& options, HybridSystem& system, double t0,
                           Eigen::VectorXd x0, const std::vector<EventSpec>& specs, double t_max,
                           const StepObserver& observer = nullptr,
                           SequenceListener* listener = nullptr);

//! The same with the CVODES reference integrator between the stops.
SequenceResult RunSequence(const CvodesOptions& options, HybridSystem& system, double t0,
                           Eigen::VectorXd x0, const std::vector<EventSpec>& specs, double t_max,
                           const StepObserver& observer = nullptr);

}  // namespace titan::sim
