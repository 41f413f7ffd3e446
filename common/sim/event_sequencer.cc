#include "common/sim/event_sequencer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <type_traits>

namespace titan::sim {

const EventRecord* SequenceResult::Find(std::string_view name) const {
  for (const auto& e : events) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

void ValidateEventSpecs(const std::vector<EventSpec>& specs, const HybridSystem& system) {
  std::map<std::string, std::size_t, std::less<>> index;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto& s = specs[i];
    if (s.name.empty()) {
      throw std::invalid_argument("event " + std::to_string(i) + ": name is empty");
    }
    if (!index.emplace(s.name, i).second) {
      throw std::invalid_argument("event '" + s.name + "': defined twice");
    }
  }
  auto known = [&](const EventSpec& s, const std::string& ref, const char* field) {
    if (!index.contains(ref)) {
      throw std::invalid_argument("event '" + s.name + "': " + field + " names unknown event '" +
                                  ref + "'");
    }
  };
  for (const auto& s : specs) {
    const std::string who = "event '" + s.name + "': ";
    switch (s.kind) {
      case TriggerKind::kAtTime:
        if (!std::isfinite(s.time)) throw std::invalid_argument(who + "time must be finite");
        break;
      case TriggerKind::kAfterEvent:
        known(s, s.after, "after");
        if (s.after == s.name) throw std::invalid_argument(who + "cannot follow itself");
        if (!std::isfinite(s.time) || s.time < 0.0) {
          throw std::invalid_argument(who + "delay " + std::to_string(s.time) +
                                      " s must be finite and >= 0");
        }
        break;
      case TriggerKind::kCondition:
        if (!system.HasCondition(s.condition)) {
          throw std::invalid_argument(who + "unknown condition '" + s.condition + "'");
        }
        if (!s.armed_by.empty()) known(s, s.armed_by, "armed_by");
        if (std::isnan(s.armed_time) || s.armed_time == std::numeric_limits<double>::infinity()) {
          throw std::invalid_argument(who + "armed_time must be a number or -infinity");
        }
        break;
    }
  }
  // kAfterEvent chains must end at an event that is not itself kAfterEvent.
  for (const auto& s : specs) {
    const EventSpec* e = &s;
    for (std::size_t hops = 0; e->kind == TriggerKind::kAfterEvent; ++hops) {
      if (hops > specs.size()) {
        throw std::invalid_argument("event '" + s.name + "': its 'after' references form a cycle");
      }
      e = &specs[index.find(e->after)->second];
    }
  }
}

namespace {

template <class Integrator, class Options>
SequenceResult RunSequenceWith(Integrator& integrator, const Options& options, HybridSystem& system,
                               double t0, Eigen::VectorXd x0, const std::vector<EventSpec>& specs,
                               double t_max, const StepObserver& observer,
                               SequenceListener* listener) {
  ValidateEventSpecs(specs, system);
  if (!std::isfinite(t0) || !std::isfinite(t_max) || t_max < t0) {
    throw std::invalid_argument("RunSequence: t0 and t_max must be finite with t_max >= t0");
  }
  const std::size_t n = specs.size();
  std::map<std::string, std::size_t, std::less<>> index;
  for (std::size_t i = 0; i < n; ++i) index.emplace(specs[i].name, i);
  std::vector<bool> fired(n, false);
  std::vector<double> due(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < n; ++i) {
    if (specs[i].kind != TriggerKind::kAtTime) continue;
    if (specs[i].time < t0) {
      throw std::invalid_argument("event '" + specs[i].name + "': time " +
                                  std::to_string(specs[i].time) + " s is before the start " +
                                  std::to_string(t0) + " s");
    }
    due[i] = specs[i].time;
  }

  SequenceResult out;
  double t = t0;
  Eigen::VectorXd x = std::move(x0);
  bool done = false;
  auto fire = [&](std::size_t i) {
    EventRecord record{specs[i].name, t, x, {}};
    system.OnEvent(specs[i].name, t, x);
    if (listener != nullptr) listener->OnEventFired(specs[i].name, t, x);
    record.x_after = x;
    out.events.push_back(std::move(record));
    fired[i] = true;
    for (std::size_t j = 0; j < n; ++j) {
      if (!fired[j] && specs[j].kind == TriggerKind::kAfterEvent &&
          specs[j].after == specs[i].name) {
        due[j] = t + specs[j].time;
      }
    }
    if (specs[i].terminal) done = true;
  };
  auto fire_due = [&]() {
    for (bool progress = true; progress && !done;) {
      progress = false;
      for (std::size_t i = 0; i < n && !done; ++i) {
        if (!fired[i] && !std::isnan(due[i]) && due[i] <= t) {
          fire(i);
          progress = true;
        }
      }
    }
  };
  // The spec that arms each spec (n: none), looked up once rather than at every propagation.
  std::vector<std::size_t> armed_by(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!specs[i].armed_by.empty()) armed_by[i] = index.find(specs[i].armed_by)->second;
  }
  auto armed_from = [&](std::size_t i) { return armed_by[i] == n || fired[armed_by[i]]; };

  std::vector<std::size_t> condition_spec;   // StopConditions::events index -> spec index
  std::vector<ScheduledOrigin> origins;      // for the listener: one per scheduled time
  std::vector<std::string_view> conditions;  // for the listener: one per condition event
  // Reused from one propagation to the next (their storage is kept).
  StopConditions stop;
  std::vector<std::size_t> event_spec;  // the spec each stop.events entry was last set for
  std::vector<double> breaks;
  PropagationResult r;
  fire_due();
  while (!done && t < t_max) {
    stop.t_stop = t_max;
    stop.scheduled_times.clear();
    condition_spec.clear();
    std::size_t events = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (fired[i]) continue;
      const auto& s = specs[i];
      if (s.kind != TriggerKind::kCondition) {
        if (!std::isnan(due[i]) && due[i] > t) {
          stop.scheduled_times.push_back(due[i]);
          if (listener != nullptr) {
            origins.push_back(s.kind == TriggerKind::kAfterEvent
                                  ? ScheduledOrigin{ScheduledOrigin::kAfterEvent, s.after}
                                  : ScheduledOrigin{});
          }
        }
        continue;
      }
      if (!armed_from(i)) continue;
      if (t >= s.armed_time) {
        if (events == stop.events.size()) {
          stop.events.emplace_back();
          event_spec.push_back(n);
        }
        ConditionEvent& event = stop.events[events];
        // An entry still set for this spec (the same list as the propagation before, as
        // between most steps) keeps its name and closure.
        if (event_spec[events] != i) {
          event_spec[events] = i;
          event.name = s.name;
          // The specs outlive the run: the closure holds a pointer to the condition's name
          // (small enough for std::function to store without allocating).
          event.condition = [&system, condition = &s.condition](double tt,
                                                                const Eigen::VectorXd& xx) {
            return system.Condition(*condition, tt, xx);
          };
          event.direction = s.direction;
        }
        ++events;
        condition_spec.push_back(i);
        if (listener != nullptr) conditions.push_back(s.condition);
      } else {
        stop.scheduled_times.push_back(s.armed_time);  // land there and arm it
        if (listener != nullptr) origins.emplace_back();
      }
    }
    stop.events.resize(events);
    event_spec.resize(events);
    breaks.clear();
    system.AppendBreakTimes(t, t_max, breaks);
    stop.scheduled_times.insert(stop.scheduled_times.end(), breaks.begin(), breaks.end());

    if constexpr (std::is_same_v<Integrator, Propagator>) {
      if (listener != nullptr) {
        origins.resize(stop.scheduled_times.size(),
                       ScheduledOrigin{ScheduledOrigin::kBreakTime, {}});
        listener->BeginPropagation(stop, origins, conditions);
        origins.clear();
        conditions.clear();
      }
      integrator.Propagate(options, system, t, x, stop, observer, r, listener);
    } else {
      r = integrator.Propagate(options, system, t, x, stop, observer);
    }
    t = r.t;
    x = r.x;
    out.steps += r.steps;
    out.derivative_evaluations += r.derivative_evaluations;
    switch (r.reason) {
      case StopReason::kEvent:
        // Conditions triggered here are due now; everything due fires in spec order.
        for (int k : r.simultaneous_events) due[condition_spec[static_cast<std::size_t>(k)]] = t;
        [[fallthrough]];
      case StopReason::kScheduledTime:
      case StopReason::kStopTime:
        fire_due();
        // A step that lands on a break time, whatever else stopped it there, runs the cycle.
        if (!done && std::find(breaks.begin(), breaks.end(), t) != breaks.end()) {
          system.OnBreakTime(t, x);
          if (listener != nullptr) listener->OnBreakTimeReached(t, x);
        }
        break;
      case StopReason::kStepLimit:
        throw std::runtime_error("RunSequence: step limit reached at t = " + std::to_string(t) +
                                 " s");
    }
  }
  out.t = t;
  out.x = x;
  out.terminated = done;
  return out;
}

}  // namespace

SequenceResult RunSequence(const PropagatorOptions& options, HybridSystem& system, double t0,
                           Eigen::VectorXd x0, const std::vector<EventSpec>& specs, double t_max,
                           const StepObserver& observer, SequenceListener* listener) {
  Propagator propagator;
  return RunSequenceWith(propagator, options, system, t0, std::move(x0), specs, t_max, observer,
                         listener);
}

SequenceResult RunSequence(const CvodesOptions& options, HybridSystem& system, double t0,
                           Eigen::VectorXd x0, const std::vector<EventSpec>& specs, double t_max,
                           const StepObserver& observer) {
  const CvodesIntegrator cvodes;
  return RunSequenceWith(cvodes, options, system, t0, std::move(x0), specs, t_max, observer,
                         nullptr);
}

}  // namespace titan::sim
