#include "common/sim/tangent_tracker.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace titan::sim {

template <int W>
TangentTracker<W>::TangentTracker(ButcherTableau tableau, TangentSystem<W>& system,
                                  TangentScalar<W> t0, TangentVector<W> x0)
    : tableau_(std::move(tableau)), system_(system), t_(t0), x_(std::move(x0)) {
  std::string why;
  if (!tableau_.Validate(&why)) throw std::invalid_argument("TangentTracker<W>: tableau: " + why);
  quiescent_ = DerivativesZero();
}

template <int W>
bool TangentTracker<W>::DerivativesZero() const {
  if (!t_.v.isZero(0.0)) return false;
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    if (!x_[i].v.isZero(0.0)) return false;
  }
  return true;
}

template <int W>
const TangentScalar<W>* TangentTracker<W>::EventTime(std::string_view name) const {
  const auto it = event_times_.find(name);
  return it == event_times_.end() ? nullptr : &it->second;
}

template <int W>
void TangentTracker<W>::BeginPropagation(const StopConditions& stop,
                                         const std::vector<ScheduledOrigin>& origins,
                                         const std::vector<std::string_view>& conditions) {
  (void)stop;
  origins_ = origins;
  conditions_ = conditions;
}

template <int W>
TangentVector<W> TangentTracker<W>::Step(const TangentScalar<W>& t, const TangentScalar<W>& h,
                                         const TangentVector<W>& x,
                                         const std::vector<Eigen::VectorXd>* stage_values) const {
  const int s = tableau_.stages;
  const Eigen::Index n = x.size();
  k_.resize(static_cast<std::size_t>(s));
  TangentVector<W> stage(n);
  for (int i = 0; i < s; ++i) {
    stage = x;
    for (int j = 0; j < i; ++j) {
      const double aij = tableau_.a(i, j);
      if (aij == 0.0) continue;
      const TangentScalar<W> haij = h * aij;
      for (Eigen::Index r = 0; r < n; ++r) stage[r] += haij * k_[static_cast<std::size_t>(j)][r];
    }
    TangentVector<W>& k = k_[static_cast<std::size_t>(i)];
    k.resize(n);
    system_.TangentDerivatives(t + tableau_.c(i) * h, stage, k);
    if (stage_values != nullptr) {
      const Eigen::VectorXd& values = (*stage_values)[static_cast<std::size_t>(i)];
      for (Eigen::Index r = 0; r < n; ++r) k[r].a = values[r];
    }
  }
  TangentVector<W> next = x;
  for (int i = 0; i < s; ++i) {
    const double bi = tableau_.b(i);
    if (bi == 0.0) continue;
    const TangentScalar<W> hbi = h * bi;
    for (Eigen::Index r = 0; r < n; ++r) next[r] += hbi * k_[static_cast<std::size_t>(i)][r];
  }
  return next;
}

template <int W>
TangentScalar<W> TangentTracker<W>::MovedWith(std::string_view event, double value) const {
  const TangentScalar<W>* origin = EventTime(event);
  if (origin == nullptr) {
    throw std::logic_error("TangentTracker<W>: a scheduled time moves with event '" +
                           std::string(event) + "', which has not fired");
  }
  return TangentScalar<W>(value, origin->v);
}

template <int W>
TangentScalar<W> TangentTracker<W>::TargetTime(const StopConditions& stop,
                                               int scheduled_index) const {
  if (scheduled_index < 0) return TangentScalar<W>(stop.t_stop);
  const double value = stop.scheduled_times[static_cast<std::size_t>(scheduled_index)];
  const ScheduledOrigin& origin = origins_.at(static_cast<std::size_t>(scheduled_index));
  switch (origin.kind) {
    case ScheduledOrigin::kFixed:
      return TangentScalar<W>(value);
    case ScheduledOrigin::kAfterEvent:
      return MovedWith(origin.event, value);
    case ScheduledOrigin::kBreakTime: {
      const std::string_view event = system_.BreakTimeOrigin(value);
      return event.empty() ? TangentScalar<W>(value) : MovedWith(event, value);
    }
  }
  return TangentScalar<W>(value);
}

template <int W>
void TangentTracker<W>::AlignValues(const Eigen::VectorXd& x) {
  for (Eigen::Index i = 0; i < x.size(); ++i) x_[i].a = x[i];
}

template <int W>
void TangentTracker<W>::OnStep(const StopConditions& stop, const StepRecord& step) {
  if (!active_) return;
  ++steps_;
  if (quiescent_ && !system_.TangentSeedsAct(step.t, step.t + step.h)) {
    // Zero derivatives in, no seed in the step: zero derivatives out.
    ++value_steps_;
    t_ = step.end == StepEnd::kTarget ? TargetTime(stop, step.scheduled_index)
                                      : TangentScalar<W>(step.t + step.h);
    AlignValues(*step.x_end);
    return;
  }
  quiescent_ = false;
  switch (step.end) {
    case StepEnd::kFree: {
      const TangentScalar<W> h(step.h);
      x_ = Step(t_, h, x_, step.stage_derivatives);
      t_ = t_ + h;
      break;
    }
    case StepEnd::kTarget: {
      const TangentScalar<W> target = TargetTime(stop, step.scheduled_index);
      const TangentScalar<W> h = target - t_;
      x_ = Step(t_, TangentScalar<W>(step.h, h.v), x_, step.stage_derivatives);
      t_ = target;
      break;
    }
    case StepEnd::kEvent: {
      // The step's length as the propagator located it: from the full trial step's length,
      // each location's regula falsi and bisection points in jets, taking the branches the
      // double run took. Its derivative is that of the located length itself, which lies
      // within the event time tolerance of the root and moves with the controls as the root
      // does plus the (smooth) change of the condition's residual there.
      TangentScalar<W> hb =
          step.full_step_landed ? TargetTime(stop, step.scheduled_index) - t_ : TangentScalar<W>();
      hb.a = step.full_step;
      TangentVector<W> x_b = Step(t_, hb, x_);
      for (int k = 0; k < step.location_count; ++k) {
        const EventLocation& location = step.locations[k];
        TangentVector<W> x_located;
        const TangentScalar<W> located = LocatedLength(location, hb, x_b, &x_located);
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

template <int W>
TangentScalar<W> TangentTracker<W>::LocatedLength(const EventLocation& location,
                                                  const TangentScalar<W>& b0,
                                                  const TangentVector<W>& x_b0,
                                                  TangentVector<W>* x_located) const {
  const std::string_view condition = conditions_.at(static_cast<std::size_t>(location.event_index));
  const auto condition_at = [&](const TangentScalar<W>& h, const TangentVector<W>& x,
                                double value) {
    TangentScalar<W> g = system_.TangentCondition(condition, t_ + h, x);
    g.a = value;
    return g;
  };
  // LocateEvent's bracket (sim/propagator.cc), its trials at the lengths the double run took.
  EventBracket<TangentScalar<W>> k{TangentScalar<W>(0.0),
                                   condition_at(TangentScalar<W>(0.0), x_, location.g_start), b0,
                                   condition_at(b0, x_b0, location.g_b)};
  *x_located = x_b0;
  for (int n = 0; n < location.trial_count; ++n) {
    const EventTrial& trial = location.trials[static_cast<std::size_t>(n)];
    TangentScalar<W> c = k.Trial(trial.bisection);
    c.a = trial.h;
    TangentVector<W> x_c = Step(t_, c, x_);
    const TangentScalar<W> fc = condition_at(c, x_c, trial.g);
    k.Take(c, fc, trial.triggered);
    if (trial.triggered) *x_located = std::move(x_c);
  }
  return k.b;
}

template <int W>
void TangentTracker<W>::OnEventFired(std::string_view name, double t, const Eigen::VectorXd& x) {
  if (!active_) return;
  t_.a = t;
  event_times_.insert_or_assign(std::string(name), t_);
  system_.TangentJump(name, t_, x_);
  if (quiescent_) quiescent_ = DerivativesZero();
  AlignValues(x);
  if (name == stop_after_) active_ = false;
}

template <int W>
void TangentTracker<W>::OnBreakTimeReached(double t, const Eigen::VectorXd& x) {
  if (!active_) return;
  t_.a = t;
  system_.TangentBreakTime(t_, x_);
  if (quiescent_) quiescent_ = DerivativesZero();
  AlignValues(x);
}

// The code above for each width the pass is built for (sim/tangent.h).
#define TITAN_INSTANTIATE_TANGENT_TRACKER(W) template class TangentTracker<W>;
TITAN_FOR_EACH_TANGENT_WIDTH(TITAN_INSTANTIATE_TANGENT_TRACKER)
#undef TITAN_INSTANTIATE_TANGENT_TRACKER

}  // namespace titan::sim
