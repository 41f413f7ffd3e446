#include "common/sim/tangent_tracker.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace titan::sim {

TangentTracker::TangentTracker(ButcherTableau tableau, TangentSystem& system, TangentScalar t0,
                               TangentVector x0)
    : tableau_(std::move(tableau)), system_(system), t_(t0), x_(std::move(x0)) {
  std::string why;
  if (!tableau_.Validate(&why)) throw std::invalid_argument("TangentTracker: tableau: " + why);
  quiescent_ = DerivativesZero();
}

bool TangentTracker::DerivativesZero() const {
  if (!t_.v.isZero(0.0)) return false;
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    if (!x_[i].v.isZero(0.0)) return false;
  }
  return true;
}

const TangentScalar* TangentTracker::EventTime(std::string_view name) const {
  const auto it = event_times_.find(name);
  return it == event_times_.end() ? nullptr : &it->second;
}

void TangentTracker::BeginPropagation(const StopConditions& stop,
                                      const std::vector<ScheduledOrigin>& origins,
                                      const std::vector<std::string_view>& conditions) {
  (void)stop;
  origins_ = origins;
  conditions_ = conditions;
}

TangentVector TangentTracker::Step(const TangentScalar& t, const TangentScalar& h,
                                   const TangentVector& x,
                                   const std::vector<Eigen::VectorXd>* stage_values) const {
  const int s = tableau_.stages;
  const Eigen::Index n = x.size();
  k_.resize(static_cast<std::size_t>(s));
  TangentVector stage(n);
  for (int i = 0; i < s; ++i) {
    stage = x;
    for (int j = 0; j < i; ++j) {
      const double aij = tableau_.a(i, j);
      if (aij == 0.0) continue;
      const TangentScalar haij = h * aij;
      for (Eigen::Index r = 0; r < n; ++r) stage[r] += haij * k_[static_cast<std::size_t>(j)][r];
    }
    TangentVector& k = k_[static_cast<std::size_t>(i)];
    k.resize(n);
    system_.TangentDerivatives(t + tableau_.c(i) * h, stage, k);
    if (stage_values != nullptr) {
      const Eigen::VectorXd& values = (*stage_values)[static_cast<std::size_t>(i)];
      for (Eigen::Index r = 0; r < n; ++r) k[r].a = values[r];
    }
  }
  TangentVector next = x;
  for (int i = 0; i < s; ++i) {
    const double bi = tableau_.b(i);
    if (bi == 0.0) continue;
    const TangentScalar hbi = h * bi;
    for (Eigen::Index r = 0; r < n; ++r) next[r] += hbi * k_[static_cast<std::size_t>(i)][r];
  }
  return next;
}

TangentScalar TangentTracker::MovedWith(std::string_view event, double value) const {
  const TangentScalar* origin = EventTime(event);
  if (origin == nullptr) {
    throw std::logic_error("TangentTracker: a scheduled time moves with event '" +
                           std::string(event) + "', which has not fired");
  }
  return TangentScalar(value, origin->v);
}

TangentScalar TangentTracker::TargetTime(const StopConditions& stop, int scheduled_index) const {
  if (scheduled_index < 0) return TangentScalar(stop.t_stop);
  const double value = stop.scheduled_times[static_cast<std::size_t>(scheduled_index)];
  const ScheduledOrigin& origin = origins_.at(static_cast<std::size_t>(scheduled_index));
  switch (origin.kind) {
    case ScheduledOrigin::kFixed:
      return TangentScalar(value);
    case ScheduledOrigin::kAfterEvent:
      return MovedWith(origin.event, value);
    case ScheduledOrigin::kBreakTime: {
      const std::string_view event = system_.BreakTimeOrigin(value);
      return event.empty() ? TangentScalar(value) : MovedWith(event, value);
    }
  }
  return TangentScalar(value);
}

void TangentTracker::AlignValues(const Eigen::VectorXd& x) {
  for (Eigen::Index i = 0; i < x.size(); ++i) x_[i].a = x[i];
}

void TangentTracker::OnStep(const StopConditions& stop, const StepRecord& step) {
  if (!active_) return;
  ++steps_;
  if (quiescent_ && !system_.TangentSeedsAct(step.t, step.t + step.h)) {
    // Zero derivatives in, no seed in the step: zero derivatives out.
    ++value_steps_;
    t_ = step.end == StepEnd::kTarget ? TargetTime(stop, step.scheduled_index)
                                      : TangentScalar(step.t + step.h);
    AlignValues(*step.x_end);
    return;
  }
  quiescent_ = false;
  switch (step.end) {
    case StepEnd::kFree: {
      const TangentScalar h(step.h);
      x_ = Step(t_, h, x_, step.stage_derivatives);
      t_ = t_ + h;
      break;
    }
    case StepEnd::kTarget: {
      const TangentScalar target = TargetTime(stop, step.scheduled_index);
      const TangentScalar h = target - t_;
      x_ = Step(t_, TangentScalar(step.h, h.v), x_, step.stage_derivatives);
      t_ = target;
      break;
    }
    case StepEnd::kEvent: {
      // The step's length as the propagator located it: from the full trial step's length,
      // each location's regula falsi and bisection points in jets, taking the branches the
      // double run took. Its derivative is that of the located length itself, which lies
      // within the event time tolerance of the root and moves with the controls as the root
      // does plus the (smooth) change of the condition's residual there.
      TangentScalar hb =
          step.full_step_landed ? TargetTime(stop, step.scheduled_index) - t_ : TangentScalar();
      hb.a = step.full_step;
      TangentVector x_b = Step(t_, hb, x_);
      for (int k = 0; k < step.location_count; ++k) {
        const EventLocation& location = step.locations[k];
        TangentVector x_located;
        const TangentScalar located = LocatedLength(location, hb, x_b, &x_located);
        if (location.shortened) {
          hb = located;
          x_b = std::move(x_located);
        }
      }
      x_ = std::move(x_b);
      t_ = t_ + hb;
      break;
    }
  }
  t_.a = step.end == StepEnd::kTarget ? t_.a : step.t + step.h;
  AlignValues(*step.x_end);
}

TangentScalar TangentTracker::LocatedLength(const EventLocation& location, const TangentScalar& b0,
                                            const TangentVector& x_b0,
                                            TangentVector* x_located) const {
  const std::string_view condition = conditions_.at(static_cast<std::size_t>(location.event_index));
  const auto condition_at = [&](const TangentScalar& h, const TangentVector& x, double value) {
    TangentScalar g = system_.TangentCondition(condition, t_ + h, x);
    g.a = value;
    return g;
  };
  // LocateEvent's bracket (sim/propagator.cc), its trials at the lengths the double run took.
  EventBracket<TangentScalar> k{TangentScalar(0.0),
                                condition_at(TangentScalar(0.0), x_, location.g_start), b0,
                                condition_at(b0, x_b0, location.g_b)};
  *x_located = x_b0;
  for (int n = 0; n < location.trial_count; ++n) {
    const EventTrial& trial = location.trials[static_cast<std::size_t>(n)];
    TangentScalar c = k.Trial(trial.bisection);
    c.a = trial.h;
    TangentVector x_c = Step(t_, c, x_);
    const TangentScalar fc = condition_at(c, x_c, trial.g);
    k.Take(c, fc, trial.triggered);
    if (trial.triggered) *x_located = std::move(x_c);
  }
  return k.b;
}

void TangentTracker::OnEventFired(std::string_view name, double t, const Eigen::VectorXd& x) {
  if (!active_) return;
  t_.a = t;
  event_times_.insert_or_assign(std::string(name), t_);
  system_.TangentJump(name, t_, x_);
  if (quiescent_) quiescent_ = DerivativesZero();
  AlignValues(x);
  if (name == stop_after_) active_ = false;
}

void TangentTracker::OnBreakTimeReached(double t, const Eigen::VectorXd& x) {
  if (!active_) return;
  t_.a = t;
  system_.TangentBreakTime(t_, x_);
  if (quiescent_) quiescent_ = DerivativesZero();
  AlignValues(x);
}

}  // namespace titan::sim
