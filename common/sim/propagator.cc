#include "common/sim/propagator.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/util/messages.h"

namespace titan::sim {

namespace {

using util::Fail;
using util::Str;

// The step reaching a target may be up to this much (relative) longer than nominal, so that
// accumulated rounding does not leave a sliver step of a few ulp before the target.
constexpr double kLandingStretch = 1e-9;

// Regula falsi steps allowed without halving the bracket before a bisection step is forced.
constexpr int kStallLimit = 3;

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// True if g at the start is strictly on the pre side of `direction` and g at the end is on the
// triggered side or zero.
bool Crossed(EventDirection direction, double g_start, double g_end) {
  const bool rising = g_start < 0.0 && g_end >= 0.0;
  const bool falling = g_start > 0.0 && g_end <= 0.0;
  switch (direction) {
    case EventDirection::kRising:
      return rising;
    case EventDirection::kFalling:
      return falling;
    case EventDirection::kEither:
      return rising || falling;
  }
  return false;
}

double EvaluateCondition(const StopConditions& stop, int i, double t, const Eigen::VectorXd& x) {
  const ConditionEvent& event = stop.events[static_cast<std::size_t>(i)];
  const double g = event.condition(t, x);
  if (!std::isfinite(g)) {
    throw std::invalid_argument("Propagator: event " + std::to_string(i) + " ('" + event.name +
                                "') condition is not finite at t = " + Str(t) + " s (got " +
                                Str(g) + ")");
  }
  return g;
}

void EvaluateConditions(const StopConditions& stop, double t, const Eigen::VectorXd& x,
                        std::vector<double>& g) {
  g.resize(stop.events.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    g[i] = EvaluateCondition(stop, static_cast<int>(i), t, x);
  }
}

void CheckFinite(const Eigen::VectorXd& x, double t, double h) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) {
      throw std::runtime_error(
          "Propagator: state entry " + std::to_string(i) + " became non-finite (" + Str(x(i)) +
          ") in the step from t = " + Str(t) + " s of length " + Str(h) + " s");
    }
  }
}

// True if a and b are the same options, field by field (NaN fields are never the same).
bool SameOptions(const PropagatorOptions& a, const std::optional<PropagatorOptions>& b) {
  if (!b) return false;
  const ButcherTableau& ta = a.tableau;
  const ButcherTableau& tb = b->tableau;
  const auto same = [](const auto& u, const auto& v) {
    return u.rows() == v.rows() && u.cols() == v.cols() && u == v;
  };
  return ta.stages == tb.stages && ta.order == tb.order && same(ta.c, tb.c) && same(ta.a, tb.a) &&
         same(ta.b, tb.b) && ta.name == tb.name && a.nominal_step == b->nominal_step &&
         a.event_time_tolerance == b->event_time_tolerance &&
         a.max_event_iterations == b->max_event_iterations && a.max_steps == b->max_steps;
}

}  // namespace

std::string_view ToString(StopReason reason) {
  switch (reason) {
    case StopReason::kStopTime:
      return "stop time";
    case StopReason::kScheduledTime:
      return "scheduled time";
    case StopReason::kEvent:
      return "event";
    case StopReason::kStepLimit:
      return "step limit";
  }
  return "unknown";
}

bool PropagatorOptions::Validate(std::string* why) const {
  std::string tableau_why;
  if (!tableau.Validate(&tableau_why)) return Fail(why, "tableau: " + tableau_why);
  if (!PositiveFinite(nominal_step)) {
    return Fail(why, "nominal_step must be > 0 and finite (got " + Str(nominal_step) + " s)");
  }
  if (!PositiveFinite(event_time_tolerance)) {
    return Fail(why, "event_time_tolerance must be > 0 and finite (got " +
                         Str(event_time_tolerance) + " s)");
  }
  if (max_event_iterations <= 0) {
    return Fail(
        why, "max_event_iterations must be > 0 (got " + std::to_string(max_event_iterations) + ")");
  }
  if (max_steps <= 0) {
    return Fail(why, "max_steps must be > 0 (got " + std::to_string(max_steps) + ")");
  }
  return true;
}

void ValidatePropagationInputs(std::string_view who, const OdeSystem& system, double t0,
                               const Eigen::VectorXd& x0, const StopConditions& stop) {
  const std::string prefix = std::string(who) + ": ";
  if (system.size() <= 0) {
    throw std::invalid_argument(prefix + "system size must be > 0 (got " +
                                std::to_string(system.size()) + ")");
  }
  if (!std::isfinite(t0)) {
    throw std::invalid_argument(prefix + "t0 must be finite (got " + Str(t0) + ")");
  }
  if (x0.size() != system.size()) {
    throw std::invalid_argument(prefix + "x0 has " + std::to_string(x0.size()) +
                                " entries but the system has " + std::to_string(system.size()) +
                                " states");
  }
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    if (!std::isfinite(x0(i))) {
      throw std::invalid_argument(prefix + "x0[" + std::to_string(i) + "] must be finite (got " +
                                  Str(x0(i)) + ")");
    }
  }
  if (!std::isfinite(stop.t_stop)) {
    throw std::invalid_argument(prefix + "StopConditions.t_stop must be finite (got " +
                                Str(stop.t_stop) + ")");
  }
  if (stop.t_stop < t0) {
    throw std::invalid_argument(prefix + "StopConditions.t_stop = " + Str(stop.t_stop) +
                                " s is before t0 = " + Str(t0) + " s");
  }
  for (std::size_t i = 0; i < stop.scheduled_times.size(); ++i) {
    if (!std::isfinite(stop.scheduled_times[i])) {
      throw std::invalid_argument(prefix + "StopConditions.scheduled_times[" + std::to_string(i) +
                                  "] must be finite (got " + Str(stop.scheduled_times[i]) + ")");
    }
  }
  for (std::size_t i = 0; i < stop.events.size(); ++i) {
    const ConditionEvent& event = stop.events[i];
    // The message is built only when it is needed (this runs at every propagation).
    const auto name = [&]() {
      return "StopConditions.events[" + std::to_string(i) + "] ('" + event.name + "')";
    };
    if (!event.condition) throw std::invalid_argument(prefix + name() + " has no condition");
    if (event.direction != EventDirection::kRising && event.direction != EventDirection::kFalling &&
        event.direction != EventDirection::kEither) {
      throw std::invalid_argument(prefix + name() + " has an unknown direction " +
                                  std::to_string(static_cast<int>(event.direction)));
    }
  }
}

StopTarget NextStopTarget(const StopConditions& stop, double t) {
  StopTarget target{stop.t_stop, -1};
  for (std::size_t i = 0; i < stop.scheduled_times.size(); ++i) {
    const double s = stop.scheduled_times[i];
    if (s > t && s <= stop.t_stop && (target.scheduled_index < 0 || s < target.t)) {
      target = {s, static_cast<int>(i)};
    }
  }
  return target;
}

double Propagator::LocateEvent(const PropagatorOptions& options, const OdeSystem& system,
                               const StopConditions& stop, int i, double hb,
                               PropagationResult& result, EventLocation* location) {
  const std::size_t ui = static_cast<std::size_t>(i);
  // Pre-side sign: the triggered side is where g * pre_sign <= 0.
  const double pre_sign = g_start_[ui] < 0.0 ? -1.0 : 1.0;
  EventBracket<double> k{0.0, g_start_[ui], hb, g_b_[ui]};
  x_loc_ = x_b_;
  double reference_width = k.b - k.a;
  int stalled = 0;
  int iterations = 0;
  while (k.b - k.a > options.event_time_tolerance && k.fb != 0.0) {
    if (++iterations > options.max_event_iterations) {
      throw std::runtime_error(
          "Propagator: event " + std::to_string(i) + " ('" + stop.events[ui].name +
          "') not located within " + std::to_string(options.max_event_iterations) +
          " iterations (bracket [" + Str(t_ + k.a) + ", " + Str(t_ + k.b) + "] s)");
    }
    bool bisection = stalled >= kStallLimit;
    double c = k.Trial(bisection);
    if (!(c > k.a && c < k.b)) {
      c = k.Trial(true);
      bisection = true;
    }
    if (!(c > k.a && c < k.b)) break;  // the bracket is down to adjacent doubles
    result.derivative_evaluations +=
        CompleteStep(options.tableau, system, t_, c, x_, x_trial_, workspace_);
    ++result.event_iterations;
    CheckFinite(x_trial_, t_, c);
    const double fc = EvaluateCondition(stop, i, t_ + c, x_trial_);
    const bool triggered = fc * pre_sign <= 0.0;
    if (location != nullptr) {
      if (location->trial_count == static_cast<int>(location->trials.size())) {
        location->trials.emplace_back();
      }
      location->trials[static_cast<std::size_t>(location->trial_count++)] = {c, fc, bisection,
                                                                             triggered};
    }
    k.Take(c, fc, triggered);
    if (triggered) x_loc_.swap(x_trial_);
    if (k.b - k.a <= 0.5 * reference_width) {
      reference_width = k.b - k.a;
      stalled = 0;
    } else {
      ++stalled;
    }
  }
  return k.b;
}

PropagationResult Propagator::Propagate(const PropagatorOptions& options, const OdeSystem& system,
                                        double t0, const Eigen::VectorXd& x0,
                                        const StopConditions& stop, const StepObserver& observer) {
  PropagationResult result;
  Propagate(options, system, t0, x0, stop, observer, result);
  return result;
}

void Propagator::Propagate(const PropagatorOptions& options, const OdeSystem& system, double t0,
                           const Eigen::VectorXd& x0, const StopConditions& stop,
                           const StepObserver& observer, PropagationResult& result,
                           StepListener* listener) {
  if (!SameOptions(options, validated_options_)) {
    std::string why;
    if (!options.Validate(&why)) {
      throw std::invalid_argument("Propagator: PropagatorOptions." + why);
    }
    validated_options_ = options;  // a sequence of propagations validates its options once
  }
  ValidatePropagationInputs("Propagator", system, t0, x0, stop);
  const ButcherTableau& tableau = options.tableau;
  const int m = static_cast<int>(stop.events.size());
  const double tol = options.event_time_tolerance;

  // Every field is set again; the vectors keep their storage.
  result.reason = StopReason::kStopTime;
  result.event_index = -1;
  result.scheduled_index = -1;
  result.simultaneous_events.clear();
  result.t = t0;
  result.step_start_t = t0;
  result.last_step = 0.0;
  result.steps = 0;
  result.derivative_evaluations = 0;
  result.event_iterations = 0;
  t_ = t0;
  x_ = x0;
  x_start_ = x0;
  double t_start = t0;
  double last_step = 0.0;
  EvaluateConditions(stop, t_, x_, g_start_);
  const StopTarget target = NextStopTarget(stop, t0);

  const auto finish = [&](StopReason reason) {
    result.reason = reason;
    result.t = t_;
    result.x = x_;
    result.step_start_t = t_start;
    result.step_start_x = x_start_;
    result.last_step = last_step;
  };

  // The listener's view of the step just accepted (from t_start over h; x_start_ to x_).
  const auto tell = [&](double h, StepEnd end, int scheduled_index, int event_index,
                        double full_step = 0.0, bool full_step_landed = false) {
    StepRecord step;
    step.stage_derivatives = end == StepEnd::kEvent ? nullptr : &workspace_.k;
    step.t = t_start;
    step.h = h;
    step.x_start = &x_start_;
    step.x_end = &x_;
    step.end = end;
    step.scheduled_index = scheduled_index;
    step.event_index = event_index;
    step.full_step = full_step;
    step.full_step_landed = full_step_landed;
    if (end == StepEnd::kEvent) {
      step.locations = locations_.data();
      step.location_count = location_count_;
    }
    listener->OnStep(stop, step);
  };

  while (true) {
    if (t_ == target.t) {
      result.scheduled_index = target.scheduled_index;
      finish(target.scheduled_index >= 0 ? StopReason::kScheduledTime : StopReason::kStopTime);
      return;
    }
    if (result.steps >= options.max_steps) {
      finish(StopReason::kStepLimit);
      return;
    }

    double h = options.nominal_step;
    bool landing = false;
    if (target.t - t_ <= options.nominal_step * (1.0 + kLandingStretch)) {
      h = target.t - t_;
      landing = true;
    }
    result.derivative_evaluations += EvaluateFirstStage(tableau, system, t_, x_, workspace_);
    result.derivative_evaluations += CompleteStep(tableau, system, t_, h, x_, x_end_, workspace_);
    CheckFinite(x_end_, t_, h);
    const double t_end = landing ? target.t : t_ + h;
    EvaluateConditions(stop, t_end, x_end_, g_end_);

    int first = -1;
    for (int i = 0; i < m; ++i) {
      const std::size_t ui = static_cast<std::size_t>(i);
      if (Crossed(stop.events[ui].direction, g_start_[ui], g_end_[ui])) {
        first = i;
        break;
      }
    }

    if (first < 0) {
      ++result.steps;
      t_start = t_;
      last_step = h;
      t_ = t_end;
      x_start_.swap(x_);
      x_.swap(x_end_);
      g_start_.swap(g_end_);
      if (listener != nullptr) {
        tell(h, landing ? StepEnd::kTarget : StepEnd::kFree, landing ? target.scheduled_index : -1,
             -1);
      }
      if (observer) observer(t_, x_);
      continue;
    }

    // Locate the earliest triggered event on the discrete map.
    double hb = h;
    double tb = t_end;
    x_b_ = x_end_;
    g_b_ = g_end_;
    int primary = -1;
    location_count_ = 0;
    for (int i = first; i < m; ++i) {
      const std::size_t ui = static_cast<std::size_t>(i);
      if (!Crossed(stop.events[ui].direction, g_start_[ui], g_b_[ui])) continue;
      EventLocation* location = nullptr;
      if (listener != nullptr) {
        if (location_count_ == static_cast<int>(locations_.size())) locations_.emplace_back();
        location = &locations_[static_cast<std::size_t>(location_count_++)];
        location->event_index = i;
        location->g_start = g_start_[ui];
        location->b = hb;
        location->g_b = g_b_[ui];
        location->trial_count = 0;
        location->shortened = false;
      }
      const double hi = LocateEvent(options, system, stop, i, hb, result, location);
      if (primary >= 0 && !(hi < hb - tol)) continue;
      primary = i;
      if (hi < hb) {
        if (location != nullptr) location->shortened = true;
        hb = hi;
        tb = t_ + hi;
        x_b_.swap(x_loc_);
        EvaluateConditions(stop, tb, x_b_, g_b_);
      }
    }
    for (int i = 0; i < m; ++i) {
      const std::size_t ui = static_cast<std::size_t>(i);
      if (i != primary && Crossed(stop.events[ui].direction, g_start_[ui], g_b_[ui])) {
        result.simultaneous_events.push_back(i);
      }
    }
    result.simultaneous_events.insert(result.simultaneous_events.begin(), primary);
    result.event_index = primary;
    ++result.steps;
    t_start = t_;
    last_step = hb;
    t_ = tb;
    x_start_.swap(x_);
    x_.swap(x_b_);
    if (listener != nullptr) {
      tell(hb, StepEnd::kEvent, landing ? target.scheduled_index : -1, primary, h, landing);
    }
    if (observer) observer(t_, x_);
    finish(StopReason::kEvent);
    return;
  }
}

}  // namespace titan::sim
