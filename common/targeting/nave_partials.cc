#include "common/targeting/nave_partials.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/math/orbital_elements.h"
#include "common/sim/ascent_modes.h"
#include "common/sim/flight6dof.h"
#include "common/sim/tangent_flight.h"

namespace titan::targeting {

namespace {

template <int W>
using TangentScalar = sim::TangentScalar<W>;

// The open-loop schedule parameter of a stage 0 control, or false for the others.
bool ScheduleParameter(const ControlDefinition& c, sim::OpenLoopSeed* seed) {
  switch (c.quantity) {
    case ControlQuantity::kRollRate:
      *seed = {0, false, 0, 0};
      return true;
    case ControlQuantity::kPitchRate:
      *seed = {static_cast<std::size_t>(c.segment), false, 1, 0};
      return true;
    case ControlQuantity::kPitchAcceleration:
      *seed = {static_cast<std::size_t>(c.segment), true, 1, 0};
      return true;
    case ControlQuantity::kYawRate:
      *seed = {static_cast<std::size_t>(c.segment), false, 2, 0};
      return true;
    case ControlQuantity::kYawAcceleration:
      *seed = {static_cast<std::size_t>(c.segment), true, 2, 0};
      return true;
    default:
      return false;
  }
}

// The aim controls: 1 stage I radius, 2 stage I radius rate, 3 the stage II cutoff's true
// anomaly, 0 not an aim control.
int AimControl(const ControlDefinition& c) {
  if (c.quantity == ControlQuantity::kStage1AimRadius) return 1;
  if (c.quantity == ControlQuantity::kStage1AimRadiusRate) return 2;
  if (c.quantity == ControlQuantity::kStage2CutoffTrueAnomaly) return 3;
  return 0;
}

bool StageZeroConstraint(ConstraintQuantity q) {
  return q == ConstraintQuantity::kMaxDynamicPressure || q == ConstraintQuantity::kQAlpha ||
         q == ConstraintQuantity::kQBeta || q == ConstraintQuantity::kAlphaAtSeparation;
}

// The POI rows in jets: the semi-major axis from the state's jets, the plane and e cos/sin of
// the argument of perigee through OrbitConstraintJacobian.
template <int W>
TangentScalar<W> PoiJet(ConstraintQuantity q, const sim::TangentVector<W>& x) {
  const sim::TangentVector3<W> p(x[0], x[1], x[2]);
  const sim::TangentVector3<W> v(x[3], x[4], x[5]);
  if (q == ConstraintQuantity::kSemiMajorAxis) {
    const double mu = math::CentralBody{}.mu;
    return 1.0 / (2.0 / sqrt(p.squaredNorm()) - v.squaredNorm() / mu);
  }
  const Eigen::Vector3d p0(p.x().a, p.y().a, p.z().a), v0(v.x().a, v.y().a, v.z().a);
  const math::OrbitConstraints values = math::OrbitConstraintValues(p0, v0);
  const math::OrbitConstraintJacobianMatrix J = math::OrbitConstraintJacobian(p0, v0);
  int row = math::kConstraintInclination;
  if (q == ConstraintQuantity::kNode) row = math::kConstraintNode;
  if (q == ConstraintQuantity::kECosArgPerigee) row = math::kConstraintECosArgPerigee;
  if (q == ConstraintQuantity::kESinArgPerigee) row = math::kConstraintESinArgPerigee;
  TangentScalar<W> out(values[row]);
  for (int k = 0; k < 6; ++k) out.v += J(row, k) * x[k].v;
  return out;
}

// ConstraintValues' Kreisselmeier-Steinhauser bound in jets.
template <int W>
TangentScalar<W> KsAggregate(const std::vector<TangentScalar<W>>& s, double rho) {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& v : s) m = std::max(m, v.a);
  TangentScalar<W> sum(0.0);
  for (const auto& v : s) sum += exp(rho * (v - m));
  return m + log(sum) / rho;
}

// The jets of the stage 0 constraints of one pass (rows of `covered` constraints).
template <int W>
std::vector<TangentScalar<W>> ConstraintJets(const TargetingSpec& spec,
                                             const mission::Mission& mission,
                                             const sim::TangentFlightResult<W>& t) {
  const auto& f = t.flight;
  double t_sep = std::numeric_limits<double>::quiet_NaN();
  for (const auto& e : f.events) {
    if (e.name == "srm_separation") t_sep = e.t;
  }
  if (!std::isfinite(t_sep) || t.samples.empty() || f.history[t.samples.size() - 1].t < t_sep) {
    throw std::runtime_error("NAVE partials: the flight did not complete stage 0 (" + f.message +
                             ")");
  }
  const double relief_start = mission.event(mission::EventId::kLoadReliefStart).time;
  const double relief_end = mission.event(mission::EventId::kLoadReliefEnd).time;
  std::vector<TangentScalar<W>> out(spec.constraints.size());
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    const ConstraintDefinition& d = spec.constraints[k];
    switch (d.quantity) {
      case ConstraintQuantity::kMaxDynamicPressure: {
        std::size_t best = 0;
        for (std::size_t i = 0; i < t.samples.size(); ++i) {
          if (f.history[i].t <= t_sep &&
              f.history[i].dynamic_pressure > f.history[best].dynamic_pressure) {
            best = i;
          }
        }
        out[k] = t.samples[best].dynamic_pressure;
        break;
      }
      case ConstraintQuantity::kQAlpha:
      case ConstraintQuantity::kQBeta: {
        const double limit = d.upper;
        std::vector<TangentScalar<W>> s;
        for (std::size_t i = 0; i < t.samples.size(); ++i) {
          if (f.history[i].t < relief_start || f.history[i].t > relief_end) continue;
          const auto& sample = t.samples[i];
          const TangentScalar<W>& angle =
              d.quantity == ConstraintQuantity::kQAlpha ? sample.alpha : sample.beta;
          const TangentScalar<W> r = sample.dynamic_pressure * angle / limit;
          s.push_back(r * r);
        }
        out[k] = limit * sqrt(KsAggregate(s, spec.ks_rho));
        break;
      }
      case ConstraintQuantity::kAlphaAtSeparation:
        for (std::size_t i = 0; i < t.samples.size(); ++i) {
          if (f.history[i].t == t_sep) {
            out[k] = t.samples[i].alpha;
            break;
          }
        }
        break;
      default:
        out[k] = PoiJet(d.quantity, t.x_end);
        break;
    }
  }
  return out;
}

// One covered control: its schedule seed (aim 0) or its aim kind (1..3), and its column.
struct Covered {
  sim::OpenLoopSeed seed;
  int aim = 0;
  Eigen::Index column = 0;
};

// The passes of width W over the covered controls (in their order), and the partials they give.
template <int W>
void RunPasses(const TrajectoryProblem& problem, const sim::FlightOptions& options,
               const std::vector<Covered>& covered,
               const FiniteDifferenceOptions::ParallelFor& parallel_for,
               const NavePartialsOptions& nave_options, NavePartials& out) {
  const TargetingSpec& spec = problem.spec();
  const auto m = static_cast<Eigen::Index>(spec.constraints.size());
  const int passes = std::max(1, static_cast<int>((covered.size() + W - 1) / W));
  out.passes = passes;
  out.width = W;
  std::vector<sim::TangentFlightResult<W>> results(static_cast<std::size_t>(passes));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(passes));
  const auto pass = [&](int p) {
    try {
      sim::TangentSeeds s;
      if (!nave_options.stage0_only) s.stop_after = "upper_stage_separation";
      for (std::size_t i = static_cast<std::size_t>(p) * W;
           i < std::min(covered.size(), static_cast<std::size_t>(p + 1) * W); ++i) {
        const int direction = static_cast<int>(i % W);
        if (covered[i].aim == 1) {
          s.stage1_aim_radius = direction;
        } else if (covered[i].aim == 2) {
          s.stage1_aim_radius_rate = direction;
        } else if (covered[i].aim == 3) {
          s.stage2_cutoff_true_anomaly = direction;
        } else {
          sim::OpenLoopSeed seed = covered[i].seed;
          seed.direction = direction;
          s.open_loop.push_back(seed);
        }
      }
      results[static_cast<std::size_t>(p)] =
          problem.model() == FlightModel::k6Dof
              ? sim::Fly6DofTangent<W>(problem.mission(), problem.wind(), options, s,
                                       problem.autopilot())
              : sim::Fly3DofTangent<W>(problem.mission(), problem.wind(), options, s);
    } catch (...) {
      errors[static_cast<std::size_t>(p)] = std::current_exception();
    }
  };
  if (parallel_for) {
    parallel_for(passes, pass);
  } else {
    for (int p = 0; p < passes; ++p) pass(p);
  }
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  const sim::FlightResult& flight = results.front().flight;
  out.constraints = ConstraintValues(spec, problem.mission(), flight);
  out.objective = flight.margin;
  out.message = flight.message;
  // A flight that missed its cutoff (starved, no guidance solution) has a margin with the
  // shortfall term and an end state that is not the POI: its POI rows and objective are left
  // out.
  const bool complete = !nave_options.stage0_only && flight.completed && flight.cutoff_mass > 0.0;
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    out.constraint_covered[k] = StageZeroConstraint(spec.constraints[k].quantity) || complete;
  }
  out.objective_covered = complete;
  for (int p = 0; p < passes; ++p) {
    const std::vector<TangentScalar<W>> jets =
        ConstraintJets(spec, problem.mission(), results[static_cast<std::size_t>(p)]);
    for (std::size_t i = static_cast<std::size_t>(p) * W;
         i < std::min(covered.size(), static_cast<std::size_t>(p + 1) * W); ++i) {
      const int direction = static_cast<int>(i % W);
      for (Eigen::Index r = 0; r < m; ++r) {
        if (!out.constraint_covered[static_cast<std::size_t>(r)]) continue;
        out.jacobian(r, covered[i].column) = jets[static_cast<std::size_t>(r)].v[direction];
      }
      if (complete) {
        // margin = cutoff mass - burnout mass; the mass at the end is the cutoff mass.
        out.jacobian_objective[covered[i].column] =
            results[static_cast<std::size_t>(p)].x_end[sim::kMassIndex].v[direction];
      }
    }
  }
}

}  // namespace

int ChooseTangentWidth(int directions, int threads) {
  if (directions < 1 || threads < 1) {
    throw std::invalid_argument("ChooseTangentWidth: directions " + std::to_string(directions) +
                                " and threads " + std::to_string(threads) +
                                " must both be at least 1");
  }
  const auto cost = [&](int width) {
    const int passes = (directions + width - 1) / width;
    const int rounds = (passes + threads - 1) / threads;
    return rounds * (kNavePassOverhead + width);
  };
  return cost(sim::kWideTangentWidth) < cost(sim::kTangentWidth) ? sim::kWideTangentWidth
                                                                 : sim::kTangentWidth;
}

NavePartials ComputeNavePartials(const TrajectoryProblem& problem, const Eigen::VectorXd& x,
                                 const FiniteDifferenceOptions::ParallelFor& parallel_for,
                                 const NavePartialsOptions& nave_options) {
  const TargetingSpec& spec = problem.spec();
  const auto n = static_cast<Eigen::Index>(spec.controls.size());
  const auto m = static_cast<Eigen::Index>(spec.constraints.size());
  if (x.size() != n) {
    throw std::invalid_argument("NAVE partials: x has " + std::to_string(x.size()) +
                                " entries but the problem has " + std::to_string(n) + " controls");
  }
  if (nave_options.threads < 1) {
    throw std::invalid_argument("NavePartialsOptions.threads is " +
                                std::to_string(nave_options.threads) + "; it must be at least 1");
  }
  if (nave_options.width != 0 && nave_options.width != sim::kTangentWidth &&
      nave_options.width != sim::kWideTangentWidth) {
    throw std::invalid_argument("NavePartialsOptions.width is " +
                                std::to_string(nave_options.width) + "; it must be 0 (chosen), " +
                                std::to_string(sim::kTangentWidth) + " or " +
                                std::to_string(sim::kWideTangentWidth));
  }
  NavePartials out;
  out.jacobian = Eigen::MatrixXd::Constant(m, n, std::numeric_limits<double>::quiet_NaN());
  out.control_covered.assign(spec.controls.size(), false);
  out.constraint_covered.assign(spec.constraints.size(), false);
  std::vector<Covered> covered;
  for (Eigen::Index j = 0; j < n; ++j) {
    const ControlDefinition& c = spec.controls[static_cast<std::size_t>(j)];
    sim::OpenLoopSeed seed;
    const int aim = nave_options.stage0_only ? 0 : AimControl(c);
    if (aim != 0 || ScheduleParameter(c, &seed)) {
      covered.push_back({seed, aim, j});
      out.control_covered[static_cast<std::size_t>(j)] = true;
    }
  }
  // The passes' directions in the order the controls enter the flight (the schedule's segments
  // in their order, which is their time order in the bundled mission; then the aims, which act
  // once guidance steers), so that the last pass's seeds act as late as they can: until they
  // do it follows the values alone (sim::SeedActivity). Each direction's derivatives are
  // computed apart from the others', so the order changes no partial.
  const auto entry = [](const Covered& c) {
    return c.aim != 0 ? std::numeric_limits<std::size_t>::max() : c.seed.segment;
  };
  std::stable_sort(covered.begin(), covered.end(),
                   [&](const Covered& a, const Covered& b) { return entry(a) < entry(b); });
  out.jacobian_objective = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  const sim::FlightOptions options = WithControls(spec, problem.mission(), x, problem.options());
  const int width = nave_options.width != 0
                        ? nave_options.width
                        : ChooseTangentWidth(std::max<int>(1, static_cast<int>(covered.size())),
                                             parallel_for ? nave_options.threads : 1);
  if (width == sim::kWideTangentWidth) {
    RunPasses<sim::kWideTangentWidth>(problem, options, covered, parallel_for, nave_options, out);
  } else {
    RunPasses<sim::kTangentWidth>(problem, options, covered, parallel_for, nave_options, out);
  }
  return out;
}

PartialCheck CheckNavePartials(const TrajectoryProblem& problem, const Eigen::VectorXd& x,
                               const NavePartials& nave, const std::vector<double>& relative_steps,
                               const FiniteDifferenceOptions& base) {
  PartialCheck check;
  check.relative_steps = relative_steps;
  const Evaluation at_x = problem.Evaluate(x);
  if (!at_x.ok) throw std::runtime_error("NAVE check: the flight at x failed: " + at_x.message);
  std::vector<Eigen::MatrixXd> central;
  for (double step : relative_steps) {
    FiniteDifferenceOptions o = base;
    o.scheme = FiniteDifferenceOptions::kCentral;
    o.relative_step = step;
    std::string why;
    if (!o.Validate(&why)) throw std::invalid_argument("NAVE check: step: " + why);
    const FiniteDifferenceResult r = FiniteDifferenceJacobian(problem, x, at_x, o);
    if (!r.ok) throw std::runtime_error("NAVE check: central differences: " + r.message);
    check.evaluations += r.evaluations;
    // The objective's gradient as one more row.
    Eigen::MatrixXd rows(r.d_constraints.rows() + 1, r.d_constraints.cols());
    rows << r.d_constraints, r.d_objective.transpose();
    central.push_back(std::move(rows));
  }
  const auto& spec = problem.spec();
  const std::size_t m = spec.constraints.size();
  for (std::size_t i = 0; i <= m; ++i) {
    for (std::size_t j = 0; j < spec.controls.size(); ++j) {
      const bool covered = i == m ? nave.objective_covered : nave.constraint_covered[i];
      if (!covered || !nave.control_covered[j]) continue;
      PartialCheckEntry e;
      e.constraint = i;
      e.control = j;
      e.nave = i == m ? nave.jacobian_objective[static_cast<Eigen::Index>(j)]
                      : nave.jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      e.best_relative = std::numeric_limits<double>::infinity();
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      for (const auto& J : central) {
        const double c = J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        e.central.push_back(c);
        const double abs_diff = std::abs(e.nave - c);
        const double rel = abs_diff == 0.0 ? 0.0 : abs_diff / std::abs(c);
        if (rel < e.best_relative) {
          e.best_relative = rel;
          e.best_absolute = abs_diff;
        }
        lo = std::min(lo, c);
        hi = std::max(hi, c);
      }
      e.spread = hi - lo;
      if (e.best_relative < PartialCheck::kAgreement) {
        e.agrees = true;
        ++check.within_relative;
        check.worst_relative = std::max(check.worst_relative, e.best_relative);
      } else if (e.best_absolute < e.spread) {
        e.agrees = true;
        ++check.within_spread;
      } else if (e.best_relative < PartialCheck::kLooseAgreement) {
        e.agrees_loosely = true;
        ++check.within_loose;
        check.worst_loose = std::max(check.worst_loose, e.best_relative);
      }
      check.entries.push_back(std::move(e));
    }
  }
  return check;
}

}  // namespace titan::targeting
