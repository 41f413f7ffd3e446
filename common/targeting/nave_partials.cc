#include "common/targeting/nave_partials.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/sim/flight6dof.h"
#include "common/sim/tangent_flight.h"

namespace titan::targeting {

namespace {

using sim::kTangentWidth;
using sim::TangentScalar;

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

bool StageZeroConstraint(ConstraintQuantity q) {
  return q == ConstraintQuantity::kMaxDynamicPressure || q == ConstraintQuantity::kQAlpha ||
         q == ConstraintQuantity::kQBeta || q == ConstraintQuantity::kAlphaAtSeparation;
}

// ConstraintValues' Kreisselmeier-Steinhauser bound in jets.
TangentScalar KsAggregate(const std::vector<TangentScalar>& s, double rho) {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& v : s) m = std::max(m, v.a);
  TangentScalar sum(0.0);
  for (const auto& v : s) sum += exp(rho * (v - m));
  return m + log(sum) / rho;
}

// The jets of the stage 0 constraints of one pass (rows of `covered` constraints).
std::vector<TangentScalar> ConstraintJets(const TargetingSpec& spec,
                                          const mission::Mission& mission,
                                          const sim::TangentFlightResult& t) {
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
  std::vector<TangentScalar> out(spec.constraints.size());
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
        std::vector<TangentScalar> s;
        for (std::size_t i = 0; i < t.samples.size(); ++i) {
          if (f.history[i].t < relief_start || f.history[i].t > relief_end) continue;
          const auto& sample = t.samples[i];
          const TangentScalar& angle =
              d.quantity == ConstraintQuantity::kQAlpha ? sample.alpha : sample.beta;
          const TangentScalar r = sample.dynamic_pressure * angle / limit;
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
        break;
    }
  }
  return out;
}

}  // namespace

NavePartials StageZeroNavePartials(const TrajectoryProblem& problem, const Eigen::VectorXd& x,
                                   const FiniteDifferenceOptions::ParallelFor& parallel_for) {
  const TargetingSpec& spec = problem.spec();
  const auto n = static_cast<Eigen::Index>(spec.controls.size());
  const auto m = static_cast<Eigen::Index>(spec.constraints.size());
  if (x.size() != n) {
    throw std::invalid_argument("NAVE partials: x has " + std::to_string(x.size()) +
                                " entries but the problem has " + std::to_string(n) + " controls");
  }
  NavePartials out;
  out.jacobian = Eigen::MatrixXd::Constant(m, n, std::numeric_limits<double>::quiet_NaN());
  out.control_covered.assign(spec.controls.size(), false);
  out.constraint_covered.assign(spec.constraints.size(), false);
  std::vector<sim::OpenLoopSeed> seeds;  // per covered control, direction set per pass
  std::vector<Eigen::Index> columns;
  for (Eigen::Index j = 0; j < n; ++j) {
    sim::OpenLoopSeed seed;
    if (ScheduleParameter(spec.controls[static_cast<std::size_t>(j)], &seed)) {
      seeds.push_back(seed);
      columns.push_back(j);
      out.control_covered[static_cast<std::size_t>(j)] = true;
    }
  }
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    out.constraint_covered[k] = StageZeroConstraint(spec.constraints[k].quantity);
  }
  const int passes =
      std::max(1, static_cast<int>((seeds.size() + kTangentWidth - 1) / kTangentWidth));
  out.passes = passes;
  const sim::FlightOptions options = WithControls(spec, problem.mission(), x, problem.options());
  std::vector<sim::TangentFlightResult> results(static_cast<std::size_t>(passes));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(passes));
  const auto pass = [&](int p) {
    try {
      sim::TangentSeeds s;
      for (std::size_t i = static_cast<std::size_t>(p) * kTangentWidth;
           i < std::min(seeds.size(), static_cast<std::size_t>(p + 1) * kTangentWidth); ++i) {
        sim::OpenLoopSeed seed = seeds[i];
        seed.direction = static_cast<int>(i % kTangentWidth);
        s.open_loop.push_back(seed);
      }
      results[static_cast<std::size_t>(p)] =
          problem.model() == FlightModel::k6Dof
              ? sim::Fly6DofTangent(problem.mission(), problem.wind(), options, s,
                                    problem.autopilot())
              : sim::Fly3DofTangent(problem.mission(), problem.wind(), options, s);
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
  out.constraints = ConstraintValues(spec, problem.mission(), results.front().flight);
  for (int p = 0; p < passes; ++p) {
    const std::vector<TangentScalar> jets =
        ConstraintJets(spec, problem.mission(), results[static_cast<std::size_t>(p)]);
    for (std::size_t i = static_cast<std::size_t>(p) * kTangentWidth;
         i < std::min(seeds.size(), static_cast<std::size_t>(p + 1) * kTangentWidth); ++i) {
      for (Eigen::Index r = 0; r < m; ++r) {
        if (!out.constraint_covered[static_cast<std::size_t>(r)]) continue;
        out.jacobian(r, columns[i]) =
            jets[static_cast<std::size_t>(r)].v[static_cast<int>(i % kTangentWidth)];
      }
    }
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
    central.push_back(r.d_constraints);
  }
  const auto& spec = problem.spec();
  for (std::size_t i = 0; i < spec.constraints.size(); ++i) {
    for (std::size_t j = 0; j < spec.controls.size(); ++j) {
      if (!nave.constraint_covered[i] || !nave.control_covered[j]) continue;
      PartialCheckEntry e;
      e.constraint = i;
      e.control = j;
      e.nave = nave.jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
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
      }
      check.entries.push_back(std::move(e));
    }
  }
  return check;
}

}  // namespace titan::targeting
