#include "common/sim/tangent_flight.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/sim/ascent_modes.h"
#include "common/sim/flight3dof.h"
#include "common/sim/flight6dof.h"
#include "tests/unit/sim/bundled_mission.h"

namespace titan::sim {
namespace {

// The narrow pass's jets (the wide pass's partials: NavePartials.WidthsGiveTheSamePartials).
using TangentScalar = sim::TangentScalar<kTangentWidth>;
using TangentFlightResult = sim::TangentFlightResult<kTangentWidth>;

using testing_support::Titan4;
using testing_support::Wind;

// One stage 0 control: where it sits in the mission's steering and in the schedule.
struct Control {
  const char* name;
  std::size_t segment;  // schedule segment (0 roll, k pitch_yaw_k)
  bool acceleration;
  int axis;
  double step;  // central-difference step [rad/s or rad/s^2]
};

const std::vector<Control>& Controls() {
  static const std::vector<Control> c{
      {"roll_rate", 0, false, 0, 1e-5},    {"pitch_rate_1", 1, false, 1, 1e-6},
      {"pitch_rate_2", 2, false, 1, 1e-6}, {"pitch_acceleration_2", 2, true, 1, 1e-7},
      {"pitch_rate_3", 3, false, 1, 1e-6}, {"yaw_rate_1", 1, false, 2, 1e-6},
      {"yaw_rate_3", 3, false, 2, 1e-6},   {"pitch_acceleration_4", 4, true, 1, 1e-7},
  };
  return c;
}

FlightOptions Perturbed(const Control& c, double delta) {
  mission::Stage0Steering s = Titan4().stage0_steering();
  if (c.segment == 0) {
    s.roll_rate += delta;
  } else {
    auto& seg = s.segments.at(c.segment - 1);
    double& value = c.axis == 1 ? (c.acceleration ? seg.pitch_acceleration : seg.pitch_rate)
                                : (c.acceleration ? seg.yaw_acceleration : seg.yaw_rate);
    value += delta;
  }
  FlightOptions o;
  o.steering = s;
  return o;
}

// What the comparison reads of a flight: the time of SRM separation, the state there, the
// largest stage 0 dynamic pressure sample, alpha and beta at separation.
constexpr int kQuantities = 11;
const char* kQuantityNames[kQuantities] = {"t_sep", "p_x",   "p_y",   "p_z",  "v_x",        "v_y",
                                           "v_z",   "max_q", "alpha", "beta", "q_alpha_max"};

Eigen::VectorXd Quantities(const FlightResult& f, double load_relief_start,
                           double load_relief_end) {
  double t_sep = 0.0;
  for (const auto& e : f.events) {
    if (e.name == "srm_separation") t_sep = e.t;
  }
  Eigen::VectorXd q(kQuantities);
  q.setZero();
  double max_q = 0.0, max_qa = 0.0;
  for (const auto& s : f.history) {
    if (s.t <= t_sep) max_q = std::max(max_q, s.dynamic_pressure);
    if (s.t >= load_relief_start && s.t <= load_relief_end) {
      max_qa = std::max(max_qa, std::abs(s.dynamic_pressure * s.alpha));
    }
  }
  for (const auto& s : f.history) {
    if (s.t == t_sep) {
      q << t_sep, s.p_I, s.v_I, max_q, s.alpha, s.beta, max_qa;
      break;
    }
  }
  return q;
}

enum class Model { k3Dof, k6Dof };

FlightResult FlyModel(Model model, const environment::WindProfile& wind, const FlightOptions& o) {
  return model == Model::k3Dof ? Fly3Dof(Titan4(), &wind, o, true)
                               : Fly6Dof(Titan4(), &wind, o, true, &testing_support::Autopilot());
}

// The stage 0 partials of the quantities above with respect to eight stage 0 controls, from
// the variational pass, against central differences of the same flight.
void CheckStageZeroPartials(Model model, const std::string& wind_name) {
  const auto wind = Wind(wind_name);
  const char* label = model == Model::k3Dof ? "3-DOF" : "6-DOF";
  const double lr0 = Titan4().event(mission::EventId::kLoadReliefStart).time;
  const double lr1 = Titan4().event(mission::EventId::kLoadReliefEnd).time;
  TangentSeeds seeds;
  for (std::size_t k = 0; k < Controls().size(); ++k) {
    const Control& c = Controls()[k];
    seeds.open_loop.push_back({c.segment, c.acceleration, c.axis, static_cast<int>(k)});
  }
  const TangentFlightResult t =
      model == Model::k3Dof ? Fly3DofTangent<kTangentWidth>(Titan4(), &wind, FlightOptions{}, seeds)
                            : Fly6DofTangent<kTangentWidth>(Titan4(), &wind, FlightOptions{}, seeds,
                                                            &testing_support::Autopilot());
  ASSERT_TRUE(t.flight.completed) << t.flight.message;
  // The jets' value side is the double flight.
  const FlightResult plain = FlyModel(model, wind, FlightOptions{});
  ASSERT_EQ(plain.history.size(), t.flight.history.size());
  const Eigen::VectorXd q0 = Quantities(plain, lr0, lr1);
  ASSERT_EQ(q0, Quantities(t.flight, lr0, lr1));

  // The same quantities from the jets.
  double t_sep = 0.0;
  for (const auto& e : t.flight.events) {
    if (e.name == "srm_separation") t_sep = e.t;
  }
  std::vector<TangentScalar> jets(kQuantities);
  std::size_t i_max_q = 0, i_max_qa = 0, i_sep = 0;
  double max_q = 0.0, max_qa = 0.0;
  ASSERT_LE(t.samples.size(), t.flight.history.size());
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    const auto& s = t.flight.history[i];
    // The jets' values are the double model's to rounding (the same formulas, in jets).
    EXPECT_NEAR(t.samples[i].dynamic_pressure.a, s.dynamic_pressure,
                1e-12 * std::max(s.dynamic_pressure, 1.0))
        << "sample " << i;
    EXPECT_NEAR(t.samples[i].alpha.a, s.alpha, 1e-12) << "sample " << i;
    if (s.dynamic_pressure > max_q) max_q = s.dynamic_pressure, i_max_q = i;
    if (s.t >= lr0 && s.t <= lr1 && std::abs(s.dynamic_pressure * s.alpha) > max_qa) {
      max_qa = std::abs(s.dynamic_pressure * s.alpha), i_max_qa = i;
    }
    if (s.t == t_sep && i_sep == 0) i_sep = i;
  }
  ASSERT_GT(i_sep, 0u);
  jets[0] = t.samples[i_sep].t;
  for (int j = 0; j < 6; ++j) jets[static_cast<std::size_t>(1 + j)] = t.x_end[j];
  jets[7] = t.samples[i_max_q].dynamic_pressure;
  jets[8] = t.samples[i_sep].alpha;
  jets[9] = t.samples[i_sep].beta;
  const auto& sa = t.samples[i_max_qa];
  jets[10] = sa.alpha.a < 0.0 ? -(sa.dynamic_pressure * sa.alpha) : sa.dynamic_pressure * sa.alpha;

  // Central differences of the same discrete map with a step sweep (x10, x1, x0.1 of the
  // nominal step). An entry agrees when its best relative difference over the sweep is below
  // 1e-5, or, where the differences themselves are noisy (tiny partials: the event location
  // and the step grid after it leave noise of order 1e-12 relative in the flight), when the
  // difference is within the spread of the central differences over the sweep.
  int by_relative = 0, by_spread = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < Controls().size(); ++k) {
    const Control& c = Controls()[k];
    std::vector<Eigen::VectorXd> cds;
    for (double scale : {10.0, 1.0, 0.1}) {
      const double d = c.step * scale;
      const auto up = FlyModel(model, wind, Perturbed(c, d));
      const auto down = FlyModel(model, wind, Perturbed(c, -d));
      cds.push_back((Quantities(up, lr0, lr1) - Quantities(down, lr0, lr1)) / (2 * d));
    }
    for (int j = 0; j < kQuantities; ++j) {
      const double nave = jets[static_cast<std::size_t>(j)].v[static_cast<int>(k)];
      double best = 1e300, lo = 1e300, hi = -1e300, best_abs = 0.0;
      for (const auto& cd : cds) {
        const double abs_diff = std::abs(nave - cd[j]);
        const double rel = abs_diff / std::max(std::abs(cd[j]), 1e-300);
        if (cd[j] == 0.0 && nave == 0.0) best = 0.0, best_abs = 0.0;
        if (rel < best) best = rel, best_abs = abs_diff;
        lo = std::min(lo, cd[j]);
        hi = std::max(hi, cd[j]);
      }
      const double spread = hi - lo;
      std::printf(
          "[ measure ] %s d(%s)/d(%s): tangent %+.9e, central %+.9e, best relative %.1e, "
          "central spread %.1e\n",
          label, kQuantityNames[j], c.name, nave, cds[1][j], best, spread);
      if (best < 1e-5) {
        ++by_relative;
        worst = std::max(worst, best);
      } else {
        ++by_spread;
        EXPECT_LT(best_abs, spread) << kQuantityNames[j] << " by " << c.name;
      }
    }
  }
  std::printf(
      "[ measure ] stage 0 partials, %s %s: %d agree to < 1e-5 relative (worst %.1e), "
      "%d within the central differences' own spread\n",
      label, wind_name.c_str(), by_relative, worst, by_spread);
  EXPECT_GE(by_relative, static_cast<int>(Controls().size()) * kQuantities - 3);
}

TEST(TangentFlight, ThreeDofStageZeroPartialsAgreeWithCentralDifferences) {
  CheckStageZeroPartials(Model::k3Dof, "calm");
}

TEST(TangentFlight, SixDofStageZeroPartialsAgreeWithCentralDifferences) {
  CheckStageZeroPartials(Model::k6Dof, "calm");
}

TEST(TangentFlight, SixDofStageZeroPartialsAgreeInTheSevereWind) {
  CheckStageZeroPartials(Model::k6Dof, "severe");
}

TEST(TangentFlight, ThreeDofStageZeroPartialsAgreeInTheSevereWind) {
  CheckStageZeroPartials(Model::k3Dof, "severe");
}

// The whole flight, through the closed-loop guidance: the POI state, the cutoff mass and the
// cutoff time with respect to six stage 0 controls and the stage I aim (radius, radius rate).
struct WholeControl {
  const char* name;
  int kind;  // 0: schedule parameter (segment, acceleration, axis), 1: aim radius, 2: aim rate
  std::size_t segment;
  bool acceleration;
  int axis;
  double step;
};

const std::vector<WholeControl>& WholeControls() {
  static const std::vector<WholeControl> c{
      {"pitch_rate_1", 0, 1, false, 1, 1e-6},      {"pitch_acceleration_2", 0, 2, true, 1, 1e-7},
      {"pitch_rate_4", 0, 4, false, 1, 1e-6},      {"yaw_rate_2", 0, 2, false, 2, 1e-6},
      {"roll_rate", 0, 0, false, 0, 1e-5},         {"pitch_acceleration_4", 0, 4, true, 1, 1e-7},
      {"stage1_aim_radius", 1, 0, false, 0, 10.0}, {"stage1_aim_radius_rate", 2, 0, false, 0, 0.1},
  };
  return c;
}

FlightOptions WholePerturbed(const WholeControl& c, double delta) {
  FlightOptions o;
  if (c.kind == 0) {
    o = Perturbed({c.name, c.segment, c.acceleration, c.axis, c.step}, delta);
  } else {
    mission::BurnoutAim aim = Titan4().stage1_burnout_aim();
    (c.kind == 1 ? aim.radius : aim.radius_rate) += delta;
    o.stage1_aim = aim;
  }
  return o;
}

constexpr int kWholeQuantities = 9;
const char* kWholeNames[kWholeQuantities] = {"p_x", "p_y",  "p_z",      "v_x",  "v_y",
                                             "v_z", "mass", "t_cutoff", "t_sep"};

Eigen::VectorXd WholeQuantities(const FlightResult& f) {
  Eigen::VectorXd q(kWholeQuantities);
  double t_cut = 0.0, t_sep = 0.0;
  for (const auto& e : f.events) {
    if (e.name == "stage2_shutdown") t_cut = e.t;
    if (e.name == "srm_separation") t_sep = e.t;
  }
  q << f.poi.p_I, f.poi.v_I, f.poi.mass, t_cut, t_sep;
  return q;
}

void CheckWholeFlightPartials(Model model, const std::string& wind_name) {
  const auto wind = Wind(wind_name);
  const char* label = model == Model::k3Dof ? "3-DOF" : "6-DOF";
  TangentSeeds seeds;
  seeds.stop_after = "upper_stage_separation";
  for (std::size_t k = 0; k < WholeControls().size(); ++k) {
    const WholeControl& c = WholeControls()[k];
    if (c.kind == 0)
      seeds.open_loop.push_back({c.segment, c.acceleration, c.axis, static_cast<int>(k)});
    if (c.kind == 1) seeds.stage1_aim_radius = static_cast<int>(k);
    if (c.kind == 2) seeds.stage1_aim_radius_rate = static_cast<int>(k);
  }
  const TangentFlightResult t =
      model == Model::k3Dof ? Fly3DofTangent<kTangentWidth>(Titan4(), &wind, FlightOptions{}, seeds)
                            : Fly6DofTangent<kTangentWidth>(Titan4(), &wind, FlightOptions{}, seeds,
                                                            &testing_support::Autopilot());
  ASSERT_TRUE(t.flight.completed) << t.flight.message;
  EXPECT_EQ(t.samples.size(), t.flight.history.size());
  std::vector<TangentScalar> jets(kWholeQuantities);
  for (int j = 0; j < 6; ++j) jets[static_cast<std::size_t>(j)] = t.x_end[j];
  jets[6] = t.x_end[kMassIndex];
  for (const auto& [name, jet] : t.event_times) {
    if (name == "stage2_shutdown") jets[7] = jet;
    if (name == "srm_separation") jets[8] = jet;
  }
  int by_relative = 0, by_spread = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < WholeControls().size(); ++k) {
    const WholeControl& c = WholeControls()[k];
    std::vector<Eigen::VectorXd> cds;
    for (double scale : {10.0, 1.0, 0.1}) {
      const double d = c.step * scale;
      cds.push_back((WholeQuantities(FlyModel(model, wind, WholePerturbed(c, d))) -
                     WholeQuantities(FlyModel(model, wind, WholePerturbed(c, -d)))) /
                    (2 * d));
    }
    for (int j = 0; j < kWholeQuantities; ++j) {
      const double nave = jets[static_cast<std::size_t>(j)].v[static_cast<int>(k)];
      double best = 1e300, lo = 1e300, hi = -1e300, best_abs = 0.0;
      for (const auto& cd : cds) {
        const double abs_diff = std::abs(nave - cd[j]);
        const double rel = abs_diff == 0.0 ? 0.0 : abs_diff / std::abs(cd[j]);
        if (rel < best) best = rel, best_abs = abs_diff;
        lo = std::min(lo, cd[j]);
        hi = std::max(hi, cd[j]);
      }
      std::printf(
          "[ measure ] %s whole flight d(%s)/d(%s): tangent %+.9e, central %+.9e, best "
          "relative %.1e, spread %.1e\n",
          label, kWholeNames[j], c.name, nave, cds[1][j], best, hi - lo);
      if (best < 1e-5) {
        ++by_relative;
        worst = std::max(worst, best);
      } else {
        ++by_spread;
        EXPECT_LT(best_abs, hi - lo) << kWholeNames[j] << " by " << c.name;
      }
    }
  }
  std::printf(
      "[ measure ] whole-flight partials, %s %s: %d agree to < 1e-5 relative (worst "
      "%.1e), %d within the central differences' own spread\n",
      label, wind_name.c_str(), by_relative, worst, by_spread);
  EXPECT_GE(by_relative, static_cast<int>(WholeControls().size()) * kWholeQuantities - 4);
}

TEST(TangentFlight, ThreeDofWholeFlightPartialsAgreeWithCentralDifferences) {
  CheckWholeFlightPartials(Model::k3Dof, "calm");
}

TEST(TangentFlight, SixDofWholeFlightPartialsAgreeWithCentralDifferences) {
  CheckWholeFlightPartials(Model::k6Dof, "calm");
}

TEST(TangentFlight, SixDofWholeFlightPartialsAgreeInTheSevereWind) {
  CheckWholeFlightPartials(Model::k6Dof, "severe");
}

// The seeds' directions must lie within the pass's width, which must be a built one.
TEST(TangentSeeds, DirectionsLieWithinTheWidth) {
  TangentSeeds s;
  s.open_loop.push_back({1, false, 1, 8});
  EXPECT_THAT([&] { s.Validate(5, 14, kTangentWidth); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("direction 8 is outside [0, 8)")));
  EXPECT_NO_THROW(s.Validate(5, 14, kWideTangentWidth));
  EXPECT_THAT([&] { s.Validate(5, 14, 12); }, testing::ThrowsMessage<std::invalid_argument>(
                                                  testing::HasSubstr("width 12 is not 8 or 16")));
  s.open_loop.clear();
  s.stage2_cutoff_true_anomaly = 15;
  EXPECT_NO_THROW(s.Validate(5, 14, kWideTangentWidth));
  EXPECT_THAT([&] { s.Validate(5, 14, kTangentWidth); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("stage2_cutoff_true_anomaly: direction 15")));
}

}  // namespace
}  // namespace titan::sim
