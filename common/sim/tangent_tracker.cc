#include "common/sim/tangent_tracker.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/util/messages.h"

namespace titan::sim {

TangentTracker::TangentTracker(ButcherTableau tableau, TangentSystem& system, TangentScalar t0,
                               TangentVector x0)
    : tableau_(std::move(tableau)), system_(system), t_(t0), x_(std::move(x0)) {
  std::string why;
  if (!tableau_.Validate(&why)) throw std::invalid_argument("TangentTracker: tableau: " + why);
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
      const std::string_view condition = conditions_.at(static_cast<std::size_t>(step.event_index));
      // At the located length, derivatives at fixed h.
      const TangentScalar h(step.h);
      TangentVector x_fixed = Step(t_, h, x_);
      for (Eigen::Index i = 0; i < x_fixed.size(); ++i) x_fixed[i].a = (*step.x_end)[i];
      const TangentScalar g_fixed = system_.TangentCondition(condition, t_ + h, x_fixed);
      // The derivative of the step and of g along h alone: a pass with h seeded along direction
      // 0 and the time and state held, less the same pass with h held. The difference takes
      // out what the system's own jets (seeded controls, held guidance parameters) put on
      // direction 0.
      TangentVector x_values(x_.size());
      for (Eigen::Index i = 0; i < x_.size(); ++i) x_values[i] = TangentScalar(x_[i].a);
      const TangentScalar t_value(t_.a);
      const TangentScalar h_seed = TangentScalar::Seed(step.h, 0);
      TangentVector x_h = Step(t_value, h_seed, x_values);
      TangentVector x_0 = Step(t_value, h, x_values);
      for (Eigen::Index i = 0; i < x_h.size(); ++i) x_h[i].a = x_0[i].a = (*step.x_end)[i];
      const double dg_dh = system_.TangentCondition(condition, t_value + h_seed, x_h).v[0] -
                           system_.TangentCondition(condition, t_value + h, x_0).v[0];
      for (Eigen::Index i = 0; i < x_h.size(); ++i) x_h[i].v[0] -= x_0[i].v[0];
      if (!(std::abs(dg_dh) > 0.0) || !std::isfinite(dg_dh)) {
        throw std::runtime_error(
            "TangentTracker: event condition '" + std::string(condition) +
            "' does not cross zero transversally at t = " + util::Str(step.t + step.h) +
            " s (dg/dt = " + util::Str(dg_dh) + "): its time has no derivative");
      }
      const TangentScalar::Vector dh = -g_fixed.v / dg_dh;
      for (Eigen::Index i = 0; i < x_fixed.size(); ++i) x_fixed[i].v += x_h[i].v[0] * dh;
      x_ = std::move(x_fixed);
      t_ = TangentScalar(t_.a + step.h, t_.v + dh);
      break;
    }
  }
  t_.a = step.end == StepEnd::kTarget ? t_.a : step.t + step.h;
  AlignValues(*step.x_end);
}

void TangentTracker::OnEventFired(std::string_view name, double t, const Eigen::VectorXd& x) {
  if (!active_) return;
  t_.a = t;
  event_times_.insert_or_assign(std::string(name), t_);
  system_.TangentJump(name, t_, x_);
  AlignValues(x);
  if (name == stop_after_) active_ = false;
}

void TangentTracker::OnBreakTimeReached(double t, const Eigen::VectorXd& x) {
  if (!active_) return;
  t_.a = t;
  system_.TangentBreakTime(t_, x_);
  AlignValues(x);
}

}  // namespace titan::sim
