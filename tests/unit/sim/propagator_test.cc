#include "common/sim/propagator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace titan::sim {
namespace {

using testing::ElementsAre;
using testing::HasSubstr;

constexpr double kG = 9.80665;  // [m/s^2] standard gravity

// Vertical fall without drag: x = (height [m], upward velocity [m/s]). The solution is quadratic
// in t, so every method of order >= 2 integrates it exactly.
class FreeFall : public OdeSystem {
 public:
  int size() const override { return 2; }
  void Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override {
    xdot(0) = x(1);
    xdot(1) = -kG;
  }
  // Time at which the height reaches 0 from (h0, v0) at t = 0.
  static double ImpactTime(double h0, double v0) {
    return (v0 + std::sqrt(v0 * v0 + 2.0 * kG * h0)) / kG;
  }
};

// x' = 3t^2 - 12t + 11, x(0) = -6: x = (t - 1)(t - 2)(t - 3), exact with RKL3 (degree 2 < 3).
class Cubic : public OdeSystem {
 public:
  int size() const override { return 1; }
  void Derivatives(double t, const Eigen::VectorXd&, Eigen::VectorXd& xdot) const override {
    xdot(0) = (3.0 * t - 12.0) * t + 11.0;
  }
};

// Rotation at 1 rad/s.
class Rotation : public OdeSystem {
 public:
  int size() const override { return 2; }
  void Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override {
    xdot(0) = -x(1);
    xdot(1) = x(0);
  }
};

ConditionEvent Condition(std::string name, int entry, EventDirection direction) {
  return {std::move(name), [entry](double, const Eigen::VectorXd& x) { return x(entry); },
          direction};
}

Eigen::VectorXd Vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x(i++) = e;
  return x;
}

void ExpectBitIdentical(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  ASSERT_EQ(a.size(), b.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) EXPECT_EQ(a(i), b(i)) << "entry " << i;
}

TEST(Propagator, LandsExactlyOnScheduledTimes) {
  const Rotation system;
  Propagator propagator;
  const PropagatorOptions options;  // RKL3, 0.5 s
  StopConditions stop;
  stop.t_stop = 3.2;
  // Unsorted, with a duplicate, one at t0 and one beyond t_stop (both ignored).
  stop.scheduled_times = {1.7, 0.3, 10.0, 1.7, 0.0};
  const Eigen::VectorXd x0 = Vec({1.0, 0.0});
  std::vector<double> observed;
  const StepObserver observer = [&](double t, const Eigen::VectorXd&) { observed.push_back(t); };

  const PropagationResult first = propagator.Propagate(options, system, 0.0, x0, stop, observer);
  EXPECT_EQ(first.reason, StopReason::kScheduledTime);
  EXPECT_EQ(first.scheduled_index, 1);
  EXPECT_EQ(first.t, 0.3);
  EXPECT_EQ(first.steps, 1);
  EXPECT_EQ(first.derivative_evaluations, 3);
  RungeKuttaWorkspace ws;
  Eigen::VectorXd x_step;
  Step(Rkl3(), system, 0.0, 0.3, x0, x_step, ws);
  ExpectBitIdentical(first.x, x_step);
  EXPECT_EQ(first.step_start_t, 0.0);
  EXPECT_EQ(first.last_step, 0.3);

  const PropagationResult second =
      propagator.Propagate(options, system, first.t, first.x, stop, observer);
  EXPECT_EQ(second.reason, StopReason::kScheduledTime);
  EXPECT_EQ(second.scheduled_index, 0);  // tie between entries 0 and 3: the lower index
  EXPECT_EQ(second.t, 1.7);
  EXPECT_EQ(second.steps, 3);  // 0.5, 0.5, 0.4

  const PropagationResult third =
      propagator.Propagate(options, system, second.t, second.x, stop, observer);
  EXPECT_EQ(third.reason, StopReason::kStopTime);
  EXPECT_EQ(third.scheduled_index, -1);
  EXPECT_EQ(third.t, 3.2);
  EXPECT_EQ(third.steps, 3);  // 1.5 s in nominal steps, the last one landing on t_stop
  EXPECT_EQ(observed.size(), 7u);
  EXPECT_EQ(observed.back(), 3.2);
  for (std::size_t k = 1; k < observed.size(); ++k) EXPECT_LT(observed[k - 1], observed[k]);
  // Against the exact rotation: RKL3's error per step of length h is |exp(ih) - R(ih)| ~
  // h^4 / 24 (R the degree-3 Taylor polynomial; the rest of the series adds < 10% for h <= 0.5)
  // and |R(ih)| < 1, so the global error is at most the sum over the steps taken.
  double bound = 0.0;
  for (double h : {0.3, 0.5, 0.5, 0.4, 0.5, 0.5, 0.5}) bound += 1.1 * std::pow(h, 4) / 24.0;
  EXPECT_LT((third.x - Vec({std::cos(3.2), std::sin(3.2)})).norm(), bound);

  // t_stop = t0: nothing to do.
  stop.t_stop = 0.0;
  const PropagationResult none = propagator.Propagate(options, system, 0.0, x0, stop);
  EXPECT_EQ(none.reason, StopReason::kStopTime);
  EXPECT_EQ(none.steps, 0);
  EXPECT_EQ(none.derivative_evaluations, 0);
  ExpectBitIdentical(none.x, x0);
}

TEST(Propagator, LocatesAFallingBodyOnTheDiscreteMap) {
  const FreeFall system;
  Propagator propagator;
  const PropagatorOptions options;
  StopConditions stop;
  stop.t_stop = 100.0;
  stop.events = {Condition("ground", 0, EventDirection::kFalling)};
  const double h0 = 100.0;
  const double v0 = 5.0;
  const Eigen::VectorXd x0 = Vec({h0, v0});
  const PropagationResult r = propagator.Propagate(options, system, 0.0, x0, stop);
  const double exact = FreeFall::ImpactTime(h0, v0);  // 5.0364... s
  ASSERT_EQ(r.reason, StopReason::kEvent);
  EXPECT_EQ(r.event_index, 0);
  EXPECT_THAT(r.simultaneous_events, ElementsAre(0));
  // RKL3 integrates this exactly, so the located time is within the bracket tolerance (1e-9 s)
  // of the analytic one; 1e-12 s allows for roundoff in t.
  EXPECT_NEAR(r.t, exact, options.event_time_tolerance + 1e-12);
  std::printf("[ measure  ] free fall impact: |t - t_exact| = %.3g s, %lld event iterations\n",
              std::abs(r.t - exact), r.event_iterations);
  // The returned state is on the triggered side and |height| <= |v| * tolerance.
  EXPECT_LE(r.x(0), 0.0);
  EXPECT_LE(std::abs(r.x(0)), std::abs(r.x(1)) * (options.event_time_tolerance + 1e-12));
  // No whole-step overshoot: the last step starts on the 0.5 s grid and is shorter than 0.5 s.
  EXPECT_EQ(r.step_start_t, 5.0);
  EXPECT_GT(r.last_step, 0.0);
  EXPECT_LT(r.last_step, 0.5);
  EXPECT_EQ(r.step_start_t + r.last_step, r.t);
  // The step start is the plain nominal-step chain from x0, and the event state is exactly ONE
  // Runge-Kutta step of length h* from it.
  RungeKuttaWorkspace ws;
  Eigen::VectorXd x = x0;
  for (int k = 0; k < 10; ++k) Step(Rkl3(), system, 0.5 * k, 0.5, x, x, ws);
  ExpectBitIdentical(r.step_start_x, x);
  Step(Rkl3(), system, r.step_start_t, r.last_step, r.step_start_x, x, ws);
  ExpectBitIdentical(r.x, x);
  // Accounting: 3 evaluations per accepted step, 2 per trial step (the first stage is shared).
  EXPECT_EQ(r.steps, 11);
  EXPECT_EQ(r.derivative_evaluations, 3 * r.steps + 2 * r.event_iterations);
  EXPECT_GT(r.event_iterations, 0);
  EXPECT_LT(r.event_iterations, 20);
}

// What a listener sees of a located event: the bracket it started from and every trial step,
// each the condition of one Runge-Kutta step of its length from the step start, ending on the
// located length (what a variational pass replays in jets).
TEST(Propagator, ListenerSeesTheEventLocationsTrialSteps) {
  struct Recorder final : StepListener {
    void OnStep(const StopConditions&, const StepRecord& step) override {
      if (step.end != StepEnd::kEvent) return;
      ++event_steps;
      record = step;
      x_start = *step.x_start;
      ASSERT_EQ(step.location_count, 1);
      location = step.locations[0];
    }
    int event_steps = 0;
    StepRecord record;
    Eigen::VectorXd x_start;
    EventLocation location;
  };
  const Rotation system;
  Propagator propagator;
  const PropagatorOptions options;
  StopConditions stop;
  stop.t_stop = 10.0;
  stop.events = {Condition("x0 falls", 0, EventDirection::kFalling)};
  Recorder recorder;
  PropagationResult r;
  propagator.Propagate(options, system, 0.0, Vec({1.0, 0.0}), stop, nullptr, r, &recorder);
  ASSERT_EQ(r.reason, StopReason::kEvent);
  // cos t falls through 0 at pi / 2; the RKL3 map with 0.5 s steps has a phase error of ~3e-3.
  EXPECT_NEAR(r.t, 0.5 * std::acos(-1.0), 1e-2);
  ASSERT_EQ(recorder.event_steps, 1);
  const StepRecord& step = recorder.record;
  const EventLocation& location = recorder.location;
  EXPECT_EQ(step.full_step, 0.5);
  EXPECT_FALSE(step.full_step_landed);
  EXPECT_EQ(location.event_index, 0);
  EXPECT_EQ(location.b, 0.5);
  EXPECT_TRUE(location.shortened);
  EXPECT_EQ(location.trial_count, r.event_iterations);
  ASSERT_GE(location.trial_count, 2);
  RungeKuttaWorkspace ws;
  Eigen::VectorXd x;
  Step(Rkl3(), system, step.t, 0.5, recorder.x_start, x, ws);
  EXPECT_EQ(location.g_start, recorder.x_start(0));
  EXPECT_EQ(location.g_b, x(0));
  // The first trial is the regula falsi point of the whole step, bit for bit.
  const EventTrial& first = location.trials[0];
  EXPECT_FALSE(first.bisection);
  EXPECT_EQ(first.h, 0.5 - location.g_b * 0.5 / (location.g_b - location.g_start));
  double located = location.b;
  for (int k = 0; k < location.trial_count; ++k) {
    const EventTrial& trial = location.trials[static_cast<std::size_t>(k)];
    Step(Rkl3(), system, step.t, trial.h, recorder.x_start, x, ws);
    EXPECT_EQ(trial.g, x(0)) << "trial " << k;
    EXPECT_EQ(trial.triggered, trial.g <= 0.0) << "trial " << k;
    if (trial.triggered) located = trial.h;
  }
  EXPECT_EQ(located, step.h);
  EXPECT_EQ(step.t + step.h, r.t);
}

TEST(Propagator, EventTimeIsASmoothFunctionOfTheInitialState) {
  // dt*/dh0 = 1 / sqrt(v0^2 + 2 g h0) for the free fall. The central difference with dh0 = 1e-3 m
  // has a truncation error ~1e-11 relative; each located time may sit anywhere in its final
  // bracket, which adds up to event_time_tolerance / dh0 [s/m] to the difference quotient:
  // 4.5e-5 relative at the default 1e-9 s, 4.5e-9 at 1e-13 s.
  const FreeFall system;
  Propagator propagator;
  StopConditions stop;
  stop.t_stop = 100.0;
  stop.events = {Condition("ground", 0, EventDirection::kFalling)};
  const double h0 = 100.0;
  const double v0 = 5.0;
  const double dh0 = 1e-3;
  const double exact = 1.0 / std::sqrt(v0 * v0 + 2.0 * kG * h0);
  for (const auto& [tolerance, allowed] : {std::pair{1e-9, 1e-4}, std::pair{1e-13, 1e-7}}) {
    PropagatorOptions options;
    options.event_time_tolerance = tolerance;
    const double t_plus = propagator.Propagate(options, system, 0.0, Vec({h0 + dh0, v0}), stop).t;
    const double t_minus = propagator.Propagate(options, system, 0.0, Vec({h0 - dh0, v0}), stop).t;
    const double derivative = (t_plus - t_minus) / (2.0 * dh0);
    EXPECT_NEAR(derivative / exact, 1.0, allowed) << "tolerance " << tolerance;
    std::printf(
        "[ measure  ] d t_event / d h0 by central difference, tolerance %.0e s: relative "
        "error %.3g\n",
        tolerance, std::abs(derivative / exact - 1.0));
  }
}

TEST(Propagator, FiltersEventsByDirection) {
  const Cubic system;  // x = (t-1)(t-2)(t-3): rises through 0 at 1 and 3, falls at 2
  Propagator propagator;
  const PropagatorOptions options;
  const Eigen::VectorXd x0 = Vec({-6.0});
  const double tol = options.event_time_tolerance + 1e-12;
  StopConditions stop;
  stop.t_stop = 4.0;

  stop.events = {Condition("rising", 0, EventDirection::kRising)};
  PropagationResult r = propagator.Propagate(options, system, 0.0, x0, stop);
  EXPECT_EQ(r.reason, StopReason::kEvent);
  EXPECT_NEAR(r.t, 1.0, tol);
  r = propagator.Propagate(options, system, r.t, r.x, stop);  // resumes: not again at 1
  EXPECT_EQ(r.reason, StopReason::kEvent);
  EXPECT_NEAR(r.t, 3.0, tol);
  EXPECT_GE(r.x(0), 0.0);

  stop.events = {Condition("falling", 0, EventDirection::kFalling)};
  r = propagator.Propagate(options, system, 0.0, x0, stop);
  EXPECT_EQ(r.reason, StopReason::kEvent);
  EXPECT_NEAR(r.t, 2.0, tol);
  EXPECT_LE(r.x(0), 0.0);
  r = propagator.Propagate(options, system, r.t, r.x, stop);
  EXPECT_EQ(r.reason, StopReason::kStopTime);
  EXPECT_EQ(r.t, 4.0);

  stop.events = {Condition("either", 0, EventDirection::kEither)};
  std::vector<double> times;
  double t = 0.0;
  Eigen::VectorXd x = x0;
  for (int k = 0; k < 4; ++k) {
    r = propagator.Propagate(options, system, t, x, stop);
    if (r.reason != StopReason::kEvent) break;
    times.push_back(r.t);
    t = r.t;
    x = r.x;
  }
  ASSERT_EQ(times.size(), 3u);
  EXPECT_NEAR(times[0], 1.0, tol);
  EXPECT_NEAR(times[1], 2.0, tol);
  EXPECT_NEAR(times[2], 3.0, tol);
  EXPECT_EQ(r.reason, StopReason::kStopTime);

  // Several events: the earliest triggered wins; equal roots are reported together.
  stop.events = {Condition("falling", 0, EventDirection::kFalling),
                 Condition("rising", 0, EventDirection::kRising),
                 Condition("either", 0, EventDirection::kEither),
                 {"clock", [](double tt, const Eigen::VectorXd&) { return tt - 2.5; },
                  EventDirection::kRising}};
  r = propagator.Propagate(options, system, 0.0, x0, stop);
  EXPECT_EQ(r.event_index, 1);
  EXPECT_THAT(r.simultaneous_events, ElementsAre(1, 2));
  EXPECT_NEAR(r.t, 1.0, tol);
  r = propagator.Propagate(options, system, r.t, r.x, stop);
  EXPECT_EQ(r.event_index, 0);
  EXPECT_THAT(r.simultaneous_events, ElementsAre(0, 2));
  EXPECT_NEAR(r.t, 2.0, tol);
  r = propagator.Propagate(options, system, r.t, r.x, stop);
  EXPECT_EQ(r.event_index, 3);
  EXPECT_THAT(r.simultaneous_events, ElementsAre(3));
  EXPECT_NEAR(r.t, 2.5, tol);
}

TEST(Propagator, EventAtAStepEndAndAtTheStart) {
  const Rotation system;
  Propagator propagator;
  const PropagatorOptions options;
  const Eigen::VectorXd x0 = Vec({1.0, 0.0});
  StopConditions stop;
  stop.t_stop = 2.0;
  stop.scheduled_times = {1.0};
  const auto clock = [](double t, const Eigen::VectorXd&) { return t - 1.0; };
  stop.events = {{"clock", clock, EventDirection::kRising}};
  // The condition is exactly 0 at the end of the second step: no iterations; the event has
  // priority over the scheduled time it coincides with.
  PropagationResult r = propagator.Propagate(options, system, 0.0, x0, stop);
  EXPECT_EQ(r.reason, StopReason::kEvent);
  EXPECT_EQ(r.t, 1.0);
  EXPECT_EQ(r.event_iterations, 0);
  EXPECT_EQ(r.steps, 2);
  // Resuming at the root (g = 0 at the start): not triggered again.
  r = propagator.Propagate(options, system, r.t, r.x, stop);
  EXPECT_EQ(r.reason, StopReason::kStopTime);
  EXPECT_EQ(r.t, 2.0);
  // A condition that starts at 0 and moves away does not trigger.
  stop.events = {
      {"t", [](double t, const Eigen::VectorXd&) { return t; }, EventDirection::kEither}};
  stop.scheduled_times.clear();
  r = propagator.Propagate(options, system, 0.0, x0, stop);
  EXPECT_EQ(r.reason, StopReason::kStopTime);
}

TEST(Propagator, StepLimitObserverAndOtherTableau) {
  const Rotation system;
  Propagator propagator;
  PropagatorOptions options;
  options.tableau = Rk4();
  options.nominal_step = 0.25;
  options.max_steps = 3;
  StopConditions stop;
  stop.t_stop = 10.0;
  std::vector<double> times;
  Eigen::VectorXd last;
  const PropagationResult r = propagator.Propagate(options, system, 1.0, Vec({1.0, 0.0}), stop,
                                                   [&](double t, const Eigen::VectorXd& x) {
                                                     times.push_back(t);
                                                     last = x;
                                                   });
  EXPECT_EQ(r.reason, StopReason::kStepLimit);
  EXPECT_EQ(r.t, 1.75);
  EXPECT_EQ(r.steps, 3);
  EXPECT_EQ(r.derivative_evaluations, 12);
  EXPECT_THAT(times, ElementsAre(1.25, 1.5, 1.75));
  ExpectBitIdentical(last, r.x);
  EXPECT_EQ(ToString(r.reason), "step limit");
  EXPECT_EQ(ToString(StopReason::kEvent), "event");
}

// Planar Kepler problem, mu = 1.
class Kepler : public OdeSystem {
 public:
  int size() const override { return 4; }
  void Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override {
    const double r2 = x(0) * x(0) + x(1) * x(1);
    const double r3 = r2 * std::sqrt(r2);
    xdot << x(2), x(3), -x(0) / r3, -x(1) / r3;
  }
};

TEST(Propagator, IsDeterministic) {
  const Kepler system;
  PropagatorOptions options;
  options.nominal_step = 0.01;
  StopConditions stop;
  stop.t_stop = 20.0;
  stop.scheduled_times = {3.3};
  stop.events = {Condition("y up", 1, EventDirection::kRising),
                 Condition("x down", 0, EventDirection::kFalling)};
  const Eigen::VectorXd x0 = Vec({0.6, 0.0, 0.0, 1.5});
  const auto run = [&](Propagator& p) {
    std::vector<PropagationResult> results;
    double t = 0.0;
    Eigen::VectorXd x = x0;
    for (int k = 0; k < 6; ++k) {
      results.push_back(p.Propagate(options, system, t, x, stop));
      t = results.back().t;
      x = results.back().x;
    }
    return results;
  };
  Propagator a;
  Propagator b;
  const std::vector<PropagationResult> ra = run(a);
  const std::vector<PropagationResult> rb = run(b);
  const std::vector<PropagationResult> ra2 = run(a);  // reused scratch
  for (const auto* other : {&rb, &ra2}) {
    for (std::size_t k = 0; k < ra.size(); ++k) {
      EXPECT_EQ(ra[k].reason, (*other)[k].reason);
      EXPECT_EQ(ra[k].event_index, (*other)[k].event_index);
      EXPECT_EQ(ra[k].t, (*other)[k].t);
      ExpectBitIdentical(ra[k].x, (*other)[k].x);
      EXPECT_EQ(ra[k].derivative_evaluations, (*other)[k].derivative_evaluations);
    }
  }
  EXPECT_EQ(ra[0].reason, StopReason::kEvent);  // the sequence visits events and the schedule
}

void ExpectRejected(const PropagatorOptions& options, const StopConditions& stop,
                    const Eigen::VectorXd& x0, double t0,
                    const std::vector<std::string>& fragments) {
  const Rotation system;
  Propagator propagator;
  try {
    propagator.Propagate(options, system, t0, x0, stop);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    for (const std::string& f : fragments) EXPECT_THAT(e.what(), HasSubstr(f));
  }
}

TEST(Propagator, RejectsInvalidOptionsAndInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd x0 = Vec({1.0, 0.0});
  StopConditions stop;
  stop.t_stop = 1.0;
  const PropagatorOptions good;
  std::string why;
  EXPECT_TRUE(good.Validate(&why)) << why;

  PropagatorOptions o = good;
  for (double bad : {0.0, -0.5, nan, inf}) {
    o.nominal_step = bad;
    ExpectRejected(o, stop, x0, 0.0, {"PropagatorOptions.nominal_step must be > 0 and finite"});
    EXPECT_FALSE(o.Validate(nullptr));
  }
  o = good;
  o.nominal_step = -0.5;
  ExpectRejected(o, stop, x0, 0.0, {"got -0.5 s"});
  o = good;
  for (double bad : {0.0, -1e-9, nan}) {
    o.event_time_tolerance = bad;
    ExpectRejected(o, stop, x0, 0.0, {"PropagatorOptions.event_time_tolerance must be > 0"});
  }
  o = good;
  o.max_event_iterations = 0;
  ExpectRejected(o, stop, x0, 0.0, {"PropagatorOptions.max_event_iterations must be > 0", "got 0"});
  o = good;
  o.max_steps = -3;
  ExpectRejected(o, stop, x0, 0.0, {"PropagatorOptions.max_steps must be > 0", "got -3"});
  o = good;
  o.tableau.b(0) = nan;
  ExpectRejected(o, stop, x0, 0.0, {"PropagatorOptions.tableau", "b[0] must be finite"});

  ExpectRejected(good, stop, x0, nan, {"Propagator: t0 must be finite"});
  ExpectRejected(good, stop, Vec({1.0}), 0.0, {"x0 has 1 entries", "2 states"});
  ExpectRejected(good, stop, Vec({1.0, inf}), 0.0, {"x0[1] must be finite", "inf"});
  StopConditions s = stop;
  s.t_stop = nan;
  ExpectRejected(good, s, x0, 0.0, {"StopConditions.t_stop must be finite"});
  s.t_stop = -1.0;
  ExpectRejected(good, s, x0, 0.0, {"StopConditions.t_stop = -1 s is before t0 = 0 s"});
  s = stop;
  s.scheduled_times = {0.5, nan};
  ExpectRejected(good, s, x0, 0.0, {"StopConditions.scheduled_times[1] must be finite"});
  s = stop;
  s.events = {Condition("ok", 0, EventDirection::kRising),
              {"empty", nullptr, EventDirection::kRising}};
  ExpectRejected(good, s, x0, 0.0, {"StopConditions.events[1] ('empty') has no condition"});
  s.events = {Condition("odd", 0, static_cast<EventDirection>(7))};
  ExpectRejected(good, s, x0, 0.0, {"events[0] ('odd') has an unknown direction 7"});
  s.events = {{"nan after 0.7 s",
               [](double t, const Eigen::VectorXd&) {
                 return t > 0.7 ? std::numeric_limits<double>::quiet_NaN() : -1.0;
               },
               EventDirection::kEither}};
  ExpectRejected(good, s, x0, 0.0,
                 {"event 0 ('nan after 0.7 s') condition is not finite at t = 1 s", "nan"});
}

// One propagator validates its options once and keeps them: any change of them, however small
// and after valid runs, is validated again and an invalid one throws naming the field; and the
// reused-result form gives the returning form's result bit for bit, whatever the result held.
TEST(Propagator, ReusedObjectRevalidatesChangedOptionsAndResultsAreReset) {
  FreeFall fall;
  Propagator propagator;
  StopConditions stop;
  stop.t_stop = 2.0;
  stop.events = {Condition("ground", 0, EventDirection::kFalling)};
  const PropagatorOptions good;
  const PropagationResult first = propagator.Propagate(good, fall, 0.0, Vec({10.0, 0.0}), stop);
  ASSERT_EQ(first.reason, StopReason::kEvent);

  PropagatorOptions bad = good;
  bad.tableau.c(0) = 1e-3;  // no longer explicit-consistent
  try {
    propagator.Propagate(bad, fall, 0.0, Vec({10.0, 0.0}), stop);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("PropagatorOptions.tableau"));
    EXPECT_THAT(e.what(), HasSubstr("c[0] must be 0"));
  }
  bad = good;
  bad.max_event_iterations = -1;
  EXPECT_THROW(propagator.Propagate(bad, fall, 0.0, Vec({10.0, 0.0}), stop), std::invalid_argument);

  // A result object that held another propagation's (event) result is reset completely.
  PropagationResult reused = first;
  StopConditions no_event;
  no_event.t_stop = 0.75;
  no_event.scheduled_times = {0.3};
  propagator.Propagate(good, fall, 0.0, Vec({10.0, 0.0}), no_event, nullptr, reused);
  const PropagationResult fresh = propagator.Propagate(good, fall, 0.0, Vec({10.0, 0.0}), no_event);
  EXPECT_EQ(reused.reason, StopReason::kScheduledTime);
  EXPECT_EQ(reused.reason, fresh.reason);
  EXPECT_EQ(reused.event_index, -1);
  EXPECT_EQ(reused.scheduled_index, fresh.scheduled_index);
  EXPECT_TRUE(reused.simultaneous_events.empty());
  EXPECT_EQ(reused.t, fresh.t);
  EXPECT_EQ(reused.step_start_t, fresh.step_start_t);
  EXPECT_EQ(reused.last_step, fresh.last_step);
  EXPECT_EQ(reused.steps, fresh.steps);
  EXPECT_EQ(reused.derivative_evaluations, fresh.derivative_evaluations);
  EXPECT_EQ(reused.event_iterations, 0);
  ExpectBitIdentical(reused.x, fresh.x);
  ExpectBitIdentical(reused.step_start_x, fresh.step_start_x);
}

// x' = x^2 from x(0) = 1 blows up at t = 1.
class BlowUp : public OdeSystem {
 public:
  int size() const override { return 1; }
  void Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override {
    xdot(0) = x(0) * x(0);
  }
};

TEST(Propagator, ReportsANonFiniteState) {
  const BlowUp system;
  Propagator propagator;
  PropagatorOptions options;
  options.nominal_step = 0.4;
  StopConditions stop;
  stop.t_stop = 10.0;
  try {
    propagator.Propagate(options, system, 0.0, Vec({1.0}), stop);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("state entry 0 became non-finite"));
    EXPECT_THAT(e.what(), HasSubstr("of length 0.4"));
  }
}

}  // namespace
}  // namespace titan::sim
