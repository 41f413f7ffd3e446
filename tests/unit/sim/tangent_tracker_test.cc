#include "common/sim/tangent_tracker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/sim/event_sequencer.h"

namespace titan::sim {
namespace {

// The narrow pass's jets (the tracker is the same code for every width).
using TangentScalar = sim::TangentScalar<kTangentWidth>;
using TangentVector = sim::TangentVector<kTangentWidth>;
using TangentSystem = sim::TangentSystem<kTangentWidth>;
using TangentTracker = sim::TangentTracker<kTangentWidth>;

// A thrown ball (height y, speed v) pushed by a(t) = sin(t); at its apex (v falls through 0) a
// drag mode starts and the height jumps to 0.9 y; 0.3 s after the apex a burn adds 5 m/s^2;
// guidance-like break times every 0.25 s counted from the apex. Everything a flight's
// variational pass meets: a state-dependent event time, a state jump, an event timed from it,
// break times that move with it, and explicit time dependence.
class Ball final : public HybridSystem, public TangentSystem {
 public:
  int size() const override { return 2; }
  template <typename S>
  void Rhs(const S& t, const S& y, const S& v, S& ydot, S& vdot) const {
    using std::sin;
    ydot = v;
    vdot = -9.81 + sin(t);
    if (drag_) vdot = vdot - 0.2 * v;
    if (burn_) vdot = vdot + 5.0;
    (void)y;
  }
  void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override {
    Rhs(t, x[0], x[1], xdot[0], xdot[1]);
  }
  bool HasCondition(std::string_view name) const override { return name == "falling"; }
  double Condition(std::string_view, double, const Eigen::VectorXd& x) const override {
    return x[1];
  }
  void OnEvent(std::string_view name, double t, Eigen::VectorXd& x) override {
    if (name == "apex") {
      drag_ = true;
      apex_ = t;
      x[0] *= 0.9;
    }
    if (name == "burn") burn_ = true;
  }
  std::vector<double> BreakTimes(double t, double t_max) const override {
    std::vector<double> b;
    if (!drag_) return b;
    const double next = apex_ + 0.25 * (std::floor((t - apex_) / 0.25 + 1e-9) + 1.0);
    if (next <= t_max) b.push_back(next);
    return b;
  }

  void TangentDerivatives(const TangentScalar& t, const TangentVector& x,
                          TangentVector& xdot) const override {
    Rhs(t, x[0], x[1], xdot[0], xdot[1]);
    // The burn's 5 m/s^2 as a seeded parameter (direction 0) when asked for.
    if (burn_ && seed_burn_) xdot[1].v[0] += 1.0;
  }
  bool TangentSeedsAct(double, double) const override { return !say_when_seeds_act_ || burn_; }
  //! The burn's acceleration seeded on direction 0; say_when: TangentSeedsAct says the seed
  //! acts only once the burn has started (else always, the default's answer).
  void SeedBurn(bool say_when) {
    seed_burn_ = true;
    say_when_seeds_act_ = say_when;
  }
  TangentScalar TangentCondition(std::string_view, const TangentScalar&,
                                 const TangentVector& x) const override {
    return x[1];
  }
  void TangentJump(std::string_view event, const TangentScalar&, TangentVector& x) override {
    if (event == "apex") x[0] *= 0.9;
  }
  std::string_view BreakTimeOrigin(double) const override { return "apex"; }

 private:
  bool drag_ = false;
  bool burn_ = false;
  double apex_ = 0.0;
  bool seed_burn_ = false;
  bool say_when_seeds_act_ = false;
};

std::vector<EventSpec> Specs() {
  return {EventSpec::When("apex", "falling", EventDirection::kFalling),
          EventSpec::After("burn", "apex", 0.3)};
}

constexpr double kTMax = 4.1;  // [s]

// The initial state's jets seeded along directions 0 (height) and 1 (speed): the columns of Phi.
TangentVector SeededState(const Eigen::Vector2d& x0) {
  TangentVector x(2);
  x[0] = TangentScalar::Seed(x0[0], 0);
  x[1] = TangentScalar::Seed(x0[1], 1);
  return x;
}

SequenceResult RunBall(const Eigen::Vector2d& x0, TangentTracker* tracker = nullptr,
                       Ball* ball = nullptr, double event_time_tolerance = 1e-9) {
  Ball own;
  Ball& b = ball != nullptr ? *ball : own;
  PropagatorOptions options;
  options.nominal_step = 0.2;
  options.event_time_tolerance = event_time_tolerance;
  return RunSequence(options, b, 0.0, x0, Specs(), kTMax, nullptr, tracker);
}

TEST(TangentTracker, StateTransitionMatrixIsTheDerivativeOfTheDiscreteMapAcrossEvents) {
  const Eigen::Vector2d x0(1.0, 12.0);
  Ball ball;
  PropagatorOptions options;
  TangentTracker tracker(options.tableau, ball, TangentScalar(0.0), SeededState(x0));
  const SequenceResult r = RunBall(x0, &tracker, &ball);
  ASSERT_NE(r.Find("apex"), nullptr);
  ASSERT_NE(r.Find("burn"), nullptr);
  EXPECT_GT(tracker.steps(), 15);
  // The jets' values are the run's.
  EXPECT_EQ(tracker.x()[0].a, r.x[0]);
  EXPECT_EQ(tracker.t().a, r.t);

  // Central differences of the whole run (step 1e-6: the map is smooth; the apex is located
  // to 1e-9 s on the discrete map, well inside the resulting noise).
  for (int j = 0; j < 2; ++j) {
    const double d = 1e-6;
    Eigen::Vector2d up = x0, down = x0;
    up[j] += d;
    down[j] -= d;
    const SequenceResult ru = RunBall(up), rd = RunBall(down);
    const Eigen::VectorXd phi = (ru.x - rd.x) / (2 * d);
    const double apex = (ru.Find("apex")->t - rd.Find("apex")->t) / (2 * d);
    std::printf(
        "[ measure ] Phi column %d: tangent (%.9f, %.9f), central (%.9f, %.9f); "
        "d(t_apex): %.9f vs %.9f\n",
        j, tracker.x()[0].v[j], tracker.x()[1].v[j], phi[0], phi[1],
        tracker.EventTime("apex")->v[j], apex);
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(tracker.x()[i].v[j], phi[i], 1e-7 * (1 + std::abs(phi[i])));
    EXPECT_NEAR(tracker.EventTime("apex")->v[j], apex, 1e-7);
    EXPECT_EQ(tracker.EventTime("burn")->v[j], tracker.EventTime("apex")->v[j]);
  }
  // The apex time depends on v0 (about 1/g per m/s), not on y0.
  EXPECT_NEAR(tracker.EventTime("apex")->v[1], 1.0 / 9.81, 0.02);
  EXPECT_EQ(tracker.EventTime("apex")->v[0], 0.0);
}

// Seeds that act only from the burn on: the tracker follows the steps before it by their values
// alone (their derivatives are zero), and the derivatives at the end are those of the pass that
// differentiates every step, bit for bit.
TEST(TangentTracker, FollowsTheValuesAloneUntilTheSeedsAct) {
  const Eigen::Vector2d x0(1.0, 12.0);
  PropagatorOptions options;
  TangentVector zero(2);
  zero[0] = TangentScalar(x0[0]);
  zero[1] = TangentScalar(x0[1]);
  Ball every_ball;
  every_ball.SeedBurn(false);
  TangentTracker every(options.tableau, every_ball, TangentScalar(0.0), zero);
  const SequenceResult r = RunBall(x0, &every, &every_ball);
  Ball late_ball;
  late_ball.SeedBurn(true);
  TangentTracker late(options.tableau, late_ball, TangentScalar(0.0), zero);
  RunBall(x0, &late, &late_ball);
  EXPECT_EQ(every.value_steps(), 0);
  EXPECT_GT(late.value_steps(), 5);
  EXPECT_LT(late.value_steps(), late.steps());
  EXPECT_EQ(late.steps(), every.steps());
  // d(v_end)/d(burn acceleration): the burn's duration, less what the drag takes back.
  const double burning = r.t - r.Find("burn")->t;
  EXPECT_GT(late.x()[1].v[0], 0.0);
  EXPECT_LT(late.x()[1].v[0], burning);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(late.x()[i].a, every.x()[i].a);
    EXPECT_EQ(late.x()[i].v, every.x()[i].v) << i;
  }
  EXPECT_EQ(late.t().v, every.t().v);
}

// The apex located with a coarse tolerance (1e-3 s): the run's apex is the end of the final
// bracket on the triggered side, where the speed is not zero but a residual that moves with the
// initial state, smoothly while the locator takes the same trial steps. The jets must follow
// that located time (its regula falsi and bisection points in jets), not the root of v = 0:
// with the root's implicit derivative the speed at the apex would have no derivative at all.
TEST(TangentTracker, EventTimeIsTheDerivativeOfTheLocatedTimeNotOfTheRoot) {
  const double tolerance = 1e-3;  // [s]
  const Eigen::Vector2d x0(1.0, 12.0);
  Ball ball;
  TangentTracker tracker(PropagatorOptions{}.tableau, ball, TangentScalar(0.0), SeededState(x0));
  tracker.StopAfter("apex");
  const SequenceResult r = RunBall(x0, &tracker, &ball, tolerance);
  const EventRecord* apex = r.Find("apex");
  ASSERT_NE(apex, nullptr);
  EXPECT_EQ(tracker.x()[1].a, apex->x_after[1]);
  // Central differences of the located apex (step 1e-6: the perturbed runs take the same trial
  // steps, so the located time is smooth across them).
  const double d = 1e-6;
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d up = x0, down = x0;
    up[j] += d;
    down[j] -= d;
    const SequenceResult ru = RunBall(up, nullptr, nullptr, tolerance);
    const SequenceResult rd = RunBall(down, nullptr, nullptr, tolerance);
    const Eigen::VectorXd phi = (ru.Find("apex")->x_after - rd.Find("apex")->x_after) / (2 * d);
    const double dt = (ru.Find("apex")->t - rd.Find("apex")->t) / (2 * d);
    std::printf(
        "[ measure ] apex column %d: tangent (%.9f, %.9f), central (%.9f, %.9f); d(t_apex): "
        "%.9f vs %.9f; v at the apex %.3e m/s\n",
        j, tracker.x()[0].v[j], tracker.x()[1].v[j], phi[0], phi[1],
        tracker.EventTime("apex")->v[j], dt, apex->x_after[1]);
    // The differences' own error: rounding 1e-16 / d and the step's O(d^2), both below 1e-9.
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(tracker.x()[i].v[j], phi[i], 1e-8 * (1 + std::abs(phi[i])));
    }
    EXPECT_NEAR(tracker.EventTime("apex")->v[j], dt, 1e-8);
  }
  // The residual and its derivative along v0 are far above that: the root's derivative (no
  // change of v at the apex) would miss by 1e-6.
  EXPECT_GT(std::abs(apex->x_after[1]), 1e-7);
  EXPECT_GT(std::abs(tracker.x()[1].v[1]), 1e-6);
}

TEST(TangentTracker, StopsFollowingAfterTheNamedEvent) {
  const Eigen::Vector2d x0(1.0, 12.0);
  Ball ball;
  TangentTracker tracker(PropagatorOptions{}.tableau, ball, TangentScalar(0.0), SeededState(x0));
  tracker.StopAfter("apex");
  const SequenceResult r = RunBall(x0, &tracker, &ball);
  EXPECT_FALSE(tracker.active());
  EXPECT_EQ(tracker.t().a, r.Find("apex")->t);
  EXPECT_EQ(tracker.EventTime("burn"), nullptr);
}

}  // namespace
}  // namespace titan::sim
