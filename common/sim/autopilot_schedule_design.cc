#include "common/sim/autopilot_schedule_design.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/environment/atmosphere_fit.h"
#include "common/sim/ascent_modes.h"
#include "common/sim/engine_set.h"
#include "common/util/messages.h"

namespace titan::sim {

namespace {

using gnc::AutopilotPhase;
using vehicle::Configuration;

using gnc::kPseudoIntegralLeak;

// Gains of an attitude loop with an attitude-error integral under guidance, where the plant is
// a pure inertia (q ~ 0): theta'' = mu_alpha theta + mu_delta (K_a e + K_e z - K_r theta'),
// z' = e, so that s^3 + mu_delta K_r s^2 + (mu_delta K_a - mu_alpha) s + mu_delta K_e =
// (s^2 + 2 zeta w s + w^2)(s + p). p = 0 gives the pair alone (no integral).
gnc::ChannelGains IntegralDesign(const gnc::AxisPlant& plant, double w, double zeta, double p) {
  gnc::ChannelGains g;
  g.attitude = (w * w + 2.0 * zeta * w * p + plant.mu_alpha) / plant.mu_delta;
  g.rate = (2.0 * zeta * w + p) / plant.mu_delta;
  g.attitude_integral = w * w * p / plant.mu_delta;
  return g;
}

// The pseudo integral of the lateral specific force (the paper's low-frequency wind response):
// half of the designed relief gain K_n moves into the integral, K_n (n + K_i xi) with
// xi' = n - leak xi and K_i = leak, so that the quasi-steady relief is the designed one and the
// high-frequency lateral gain is halved; K_w keeps the algebraic-loop gain 1 + K_w mu_delta +
// K_n z_delta of the design. Checked again (poles within the limit, margins): if the check
// fails, the proportional design is kept.
gnc::AxisDesign WithPseudoIntegral(const gnc::AxisPlant& plant, const gnc::AxisDesign& relief,
                                   const gnc::AxisDesignSpec& spec, double leak) {
  if (relief.gains.k_lateral == 0.0 || !(leak > 0.0)) return relief;
  gnc::AxisDesign d = relief;
  const double loop_gain =
      1.0 + relief.gains.k_acceleration * plant.mu_delta + relief.gains.k_lateral * plant.z_delta;
  d.gains.k_lateral = 0.5 * relief.gains.k_lateral;
  d.gains.k_integral = leak;
  d.gains.integral_leak = leak;
  d.gains.k_acceleration = (loop_gain - 1.0 - d.gains.k_lateral * plant.z_delta) / plant.mu_delta;
  const Eigen::VectorXcd poles = gnc::ClosedLoopPoles(plant, d.gains);
  const gnc::AxisMargins m = gnc::ComputeMargins(plant, d.gains);
  d.closed_loop_poles = poles;
  d.max_pole_magnitude = poles.cwiseAbs().maxCoeff();
  d.lower_gain_margin_db = m.lower_gain_margin_db;
  d.upper_gain_margin_db = m.upper_gain_margin_db;
  d.phase_margin_deg = m.phase_margin_deg;
  d.crossover_rad_s = m.crossover_rad_s;
  d.margins = m;
  d.wind_alpha_gain = gnc::QuasiSteadyWindAlphaGain(plant, d.gains);
  const bool stable = (poles.real().array() < 0.0).all();
  const bool ok = stable && d.max_pole_magnitude <= spec.PoleLimit() * (1.0 + 1e-9) &&
                  m.lower_gain_margin_db >= spec.min_gain_margin_db &&
                  m.upper_gain_margin_db >= spec.min_gain_margin_db &&
                  m.phase_margin_deg >= spec.min_phase_margin_deg;
  return ok ? d : relief;
}

gnc::ChannelGains FromAxis(const gnc::AxisGains& a) {
  gnc::ChannelGains g;
  g.attitude = a.k_attitude;
  g.rate = a.k_rate;
  g.acceleration = a.k_acceleration;
  g.lateral = a.k_lateral;
  g.integral = a.k_integral;
  return g;
}

// The report of a guided-phase channel: the poles are placed exactly (at w, and at -p), and the
// margins come from a frequency sweep of the loop broken at the command,
//   L(jw) = mu_delta (K_a + K_e / (jw) + K_r jw) / ((jw)^2 - mu_alpha),
// 200 points a decade over 1e-4..1e3 rad/s with the crossings refined by bisection: the phase
// margin at every gain crossover |L| = 1 and the gain factors at every phase crossover
// (angle -180 deg).
gnc::AxisDesign IntegralAxisDesign(const gnc::AxisPlant& plant, const gnc::ChannelGains& g,
                                   double w, const gnc::AxisDesignSpec& spec) {
  using C = std::complex<double>;
  auto loop = [&](double omega) {
    const C s(0.0, omega);
    return plant.mu_delta * (g.attitude + g.attitude_integral / s + g.rate * s) /
           (s * s - plant.mu_alpha);
  };
  auto magnitude_minus_one = [&](double omega) { return std::abs(loop(omega)) - 1.0; };
  // Imaginary part of L along the negative real axis: a phase crossover where Im L changes sign
  // with Re L < 0.
  auto imag = [&](double omega) { return loop(omega).imag(); };
  auto refine = [](auto f, double a, double b) {
    double fa = f(a);
    for (int it = 0; it < 60; ++it) {
      const double m = std::sqrt(a * b);
      const double fm = f(m);
      if ((fm < 0.0) == (fa < 0.0)) {
        a = m;
        fa = fm;
      } else {
        b = m;
      }
    }
    return std::sqrt(a * b);
  };
  gnc::AxisDesign d;
  d.gains.k_attitude = g.attitude;
  d.gains.k_rate = g.rate;
  d.max_pole_magnitude = w;
  d.phase_margin_deg = std::numeric_limits<double>::infinity();
  double lower = 0.0;
  double upper = std::numeric_limits<double>::infinity();
  const int n = 1400;
  for (int k = 0; k < n; ++k) {
    const double a = std::pow(10.0, -4.0 + 7.0 * k / n);
    const double b = std::pow(10.0, -4.0 + 7.0 * (k + 1) / n);
    if ((magnitude_minus_one(a) < 0.0) != (magnitude_minus_one(b) < 0.0)) {
      const double wc = refine(magnitude_minus_one, a, b);
      const double pm = 180.0 + std::arg(loop(wc)) * 180.0 / std::numbers::pi;
      const double margin = std::min(std::abs(pm), std::abs(360.0 - pm));
      if (margin < d.phase_margin_deg) {
        d.phase_margin_deg = margin;
        d.crossover_rad_s = wc;
      }
    }
    if ((imag(a) < 0.0) != (imag(b) < 0.0)) {
      const double wp = refine(imag, a, b);
      const C l = loop(wp);
      if (l.real() < 0.0) {
        const double factor = 1.0 / std::abs(l);
        if (factor < 1.0) lower = std::max(lower, factor);
        if (factor > 1.0) upper = std::min(upper, factor);
      }
    }
  }
  d.lower_gain_margin_db =
      lower > 0.0 ? -20.0 * std::log10(lower) : std::numeric_limits<double>::infinity();
  d.upper_gain_margin_db =
      std::isfinite(upper) ? 20.0 * std::log10(upper) : std::numeric_limits<double>::infinity();
  d.meets_spec = d.lower_gain_margin_db >= spec.min_gain_margin_db &&
                 d.upper_gain_margin_db >= spec.min_gain_margin_db &&
                 d.phase_margin_deg >= spec.min_phase_margin_deg &&
                 w * spec.step <= spec.pole_step_product * (1.0 + 1e-12);
  if (!d.meets_spec) {
    d.why_not = "guided-phase PID: lower gain margin " + util::Str(d.lower_gain_margin_db) +
                " dB, upper " + util::Str(d.upper_gain_margin_db) + " dB, phase margin " +
                util::Str(d.phase_margin_deg) + " deg";
  }
  return d;
}

}  // namespace

ChannelPlants LinearisedPlant(const vehicle::Vehicle& vehicle, const FlightSample& sample,
                              Configuration configuration, bool srm, double srm_time, bool stage1,
                              bool stage2) {
  const auto& model = vehicle.model(configuration);
  const auto mp = model.mass_properties.Evaluate(sample.mass);
  const environment::AtmosphereFit& atmosphere = SharedAtmosphere();
  const auto air = atmosphere.Evaluate(std::max(sample.altitude, 0.0));
  const EngineSet set = ActiveEngines(vehicle, srm, srm_time, stage1, stage2, air.pressure);
  // Control moment per rad of command about each axis (the mixing of engine_set.h).
  double pitch_moment = 0.0;  // [N m / rad]
  double yaw_moment = 0.0;
  double roll_moment = set.roll_jet_torque / kRollJetFullCommand;
  for (int k = 0; k < set.count; ++k) {
    const ActiveEngine& e = set.engine[static_cast<std::size_t>(k)];
    const Eigen::Vector3d r = e.point_B - mp.cg_B;
    pitch_moment += e.thrust * -r.x();
    yaw_moment += e.thrust * -r.x();
    roll_moment += e.thrust * e.roll_mix.dot(Eigen::Vector2d(r.y(), r.z()));
  }
  const auto c = model.aerodynamics.Evaluate(sample.mach, 0.0, 0.0);
  const double qS = sample.dynamic_pressure * model.aerodynamics.reference().area;
  const double speed = std::max(sample.mach * air.speed_of_sound, 1.0);
  ChannelPlants plants;
  // Pitch: the normal force qS C_N_alpha alpha acts at the centre of pressure; yaw alike with the
  // side force (C_Y_beta < 0, flow angle -beta). The deflection's side force is -T c (n sense).
  const double pitch_arm = c.x_cp_normal.value - mp.cg_B.x();
  const double yaw_arm = c.x_cp_side.value - mp.cg_B.x();
  plants[gnc::kPitch] = {qS * c.normal.d_alpha * pitch_arm / mp.inertia_B(1, 1),
                         pitch_moment / mp.inertia_B(1, 1), qS * c.normal.d_alpha / sample.mass,
                         -set.thrust / sample.mass, speed};
  plants[gnc::kYaw] = {-qS * c.side.d_beta * yaw_arm / mp.inertia_B(2, 2),
                       yaw_moment / mp.inertia_B(2, 2), -qS * c.side.d_beta / sample.mass,
                       -set.thrust / sample.mass, speed};
  plants[gnc::kRoll] = {0.0, roll_moment / mp.inertia_B(0, 0), 0.0, 0.0, speed};
  return plants;
}

AutopilotScheduleDesign DesignAutopilotSchedule(const mission::Mission& mission,
                                                const FlightOptions& options,
                                                const AutopilotDesignOptions& design) {
  std::string why;
  if (!design.spec.Validate(&why)) throw std::invalid_argument("AutopilotDesignOptions: " + why);
  if (!(design.max_pole_step_product >= design.spec.pole_step_product) ||
      !std::isfinite(design.max_pole_step_product)) {
    throw std::invalid_argument(
        "AutopilotDesignOptions.max_pole_step_product must be finite and >= "
        "spec.pole_step_product; got " +
        util::Str(design.max_pole_step_product));
  }
  if (!(design.unstable_pole_factor > 0.0) || !std::isfinite(design.unstable_pole_factor)) {
    throw std::invalid_argument(
        "AutopilotDesignOptions.unstable_pole_factor must be finite and > 0; got " +
        util::Str(design.unstable_pole_factor));
  }
  if (!(design.integral_pole >= 0.0) || !std::isfinite(design.integral_pole)) {
    throw std::invalid_argument(
        "AutopilotDesignOptions.integral_pole must be finite and >= 0; got " +
        util::Str(design.integral_pole));
  }
  // The reference need not reach the orbit (controls far from nominal may not): its flight
  // conditions up to where it ends serve, as long as it staged into stage II.
  const environment::WindProfile* calm = nullptr;
  const FlightResult reference = Fly3Dof(mission, calm, options, true);
  auto event_time = [&](const char* name) {
    for (const auto& e : reference.events) {
      if (e.name == name) return e.t;
    }
    if (std::string_view(name) == "stage2_shutdown" && !reference.history.empty()) {
      return reference.history.back().t;
    }
    throw std::invalid_argument(
        std::string("DesignAutopilot: the calm 3-DOF reference flight has no event ") + name +
        (reference.completed ? "" : " (it failed: " + reference.message + ")"));
  };
  const double srm_ignition = event_time("srm_ignition");
  const double stage1_ignition = event_time("stage1_ignition");
  const double srm_separation = event_time("srm_separation");
  const double fairing_separation = event_time("fairing_separation");
  const double stage1_shutdown = event_time("stage1_shutdown");
  const double stage12_separation = event_time("stage12_separation");
  const double stage2_shutdown = event_time("stage2_shutdown");

  // Design points per phase, just inside each phase's span (every engine of the phase burning).
  auto grid = [](double a, double b, double step) {
    std::vector<double> t;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / step)));
    for (int k = 0; k <= n; ++k) t.push_back(a + (b - a) * k / n);
    return t;
  };
  constexpr double kInside = 0.05;  // [s]
  std::array<std::vector<double>, gnc::kAutopilotPhaseCount> points;
  // SRMs alone: every 5 s, every second through the tail-off (thrust falls from 105 s).
  const double tail_off = srm_ignition + 104.0;
  auto& srm_points = points[static_cast<int>(AutopilotPhase::kSrm)];
  srm_points = grid(srm_ignition + 1.0, tail_off, 5.0);
  for (double t : grid(tail_off + 1.0, stage1_ignition - kInside, 1.0)) srm_points.push_back(t);
  points[static_cast<int>(AutopilotPhase::kSrmAndStage1)] =
      grid(stage1_ignition + kInside, srm_separation - kInside, 1.0);
  points[static_cast<int>(AutopilotPhase::kStage1)] =
      grid(srm_separation + kInside, stage1_shutdown - kInside, 10.0);
  points[static_cast<int>(AutopilotPhase::kStage2)] =
      grid(stage12_separation + kInside, stage2_shutdown - kInside, 10.0);

  const double zeta = design.spec.attitude_damping;

  AutopilotScheduleDesign out;
  std::array<gnc::GainTable, gnc::kAutopilotPhaseCount> tables;
  for (int phase = 0; phase < gnc::kAutopilotPhaseCount; ++phase) {
    const auto& times = points[static_cast<std::size_t>(phase)];
    if (times.empty()) continue;
    const auto p = static_cast<AutopilotPhase>(phase);
    const bool srm = p == AutopilotPhase::kSrm || p == AutopilotPhase::kSrmAndStage1;
    const bool s1 = p == AutopilotPhase::kSrmAndStage1 || p == AutopilotPhase::kStage1;
    const bool s2 = p == AutopilotPhase::kStage2;
    const bool guided = p == AutopilotPhase::kStage1 || p == AutopilotPhase::kStage2;
    std::vector<gnc::AutopilotGains> gains;
    for (double t : times) {
      const auto it = std::min_element(reference.history.begin(), reference.history.end(),
                                       [t](const FlightSample& a, const FlightSample& b) {
                                         return std::abs(a.t - t) < std::abs(b.t - t);
                                       });
      Configuration config = Configuration::kStage2;
      if (t < srm_separation) {
        config = Configuration::kStage0;
      } else if (t < fairing_separation) {
        config = Configuration::kStage1WithFairing;
      } else if (t < stage12_separation) {
        config = Configuration::kStage1;
      }
      FlightSample sample = *it;
      sample.t = t;
      AutopilotDesignPoint point;
      point.phase = p;
      point.t = t;
      point.configuration = config;
      point.dynamic_pressure = sample.dynamic_pressure;
      point.mach = sample.mach;
      point.plant =
          LinearisedPlant(mission.vehicle(), sample, config, srm, t - srm_ignition, s1, s2);
      // The pole limit of this point: the base one, raised for a fast airframe divergence.
      double sigma = 0.0;
      for (const auto& plant : point.plant) {
        if (plant.mu_delta > 0.0) sigma = std::max(sigma, plant.UnstablePole());
      }
      gnc::AxisDesignSpec plain_spec = design.spec;
      plain_spec.load_relief = false;
      plain_spec.pole_step_product =
          std::clamp(design.unstable_pole_factor * sigma * design.spec.step,
                     design.spec.pole_step_product, design.max_pole_step_product);
      gnc::AxisDesignSpec relief_spec = plain_spec;
      relief_spec.load_relief = true;
      const double w = plain_spec.PoleLimit();
      point.pole_limit = w;
      gnc::AutopilotGains g;
      for (int c = 0; c < 3; ++c) {
        const auto k = static_cast<std::size_t>(c);
        const gnc::AxisPlant& plant = point.plant[k];
        if (!(plant.mu_delta > 0.0)) continue;  // no authority: the channel stays open
        if (guided) {
          g.channel[k] = IntegralDesign(plant, w, zeta, design.integral_pole);
          point.design[k] = IntegralAxisDesign(plant, g.channel[k], w, plain_spec);
          g.relief[k] = g.channel[k];
          point.relief[k] = point.design[k];
        } else if (c == gnc::kRoll) {
          point.design[k] = gnc::DesignRollAxis(plant.mu_delta, plain_spec);
          g.channel[k] = FromAxis(point.design[k].gains);
          g.relief[k] = g.channel[k];
          point.relief[k] = point.design[k];
        } else {
          point.design[k] = gnc::DesignAxis(plant, plain_spec);
          point.relief[k] = WithPseudoIntegral(plant, gnc::DesignAxis(plant, relief_spec),
                                               relief_spec, kPseudoIntegralLeak);
          g.channel[k] = FromAxis(point.design[k].gains);
          g.relief[k] = FromAxis(point.relief[k].gains);
        }
        for (const auto* d : {&point.design[k], &point.relief[k]}) {
          if (!d->meets_spec) {
            out.misses.push_back(std::string(gnc::AutopilotPhaseName(p)) + " t = " + util::Str(t) +
                                 " s channel " + std::to_string(c) + ": " + d->why_not);
          }
        }
      }
      gains.push_back(g);
      out.points.push_back(point);
    }
    tables[static_cast<std::size_t>(phase)] = gnc::GainTable(times, std::move(gains));
  }
  out.schedule = gnc::AutopilotSchedule(std::move(tables));
  return out;
}

gnc::AutopilotSchedule DesignAutopilot(const mission::Mission& mission,
                                       const FlightOptions& options) {
  return DesignAutopilotSchedule(mission, options).schedule;
}

}  // namespace titan::sim
