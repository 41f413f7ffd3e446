#include "common/targeting/nave_problem.h"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/targeting/nave_partials.h"

namespace titan::targeting {

NaveProblem::NaveProblem(const TrajectoryProblem& inner, Options options)
    : inner_(inner), options_(std::move(options)) {
  if (inner_.model() == FlightModel::k3Dof && inner_.spec().form == TargetingForm::kClassical) {
    throw std::invalid_argument(
        "NAVE partials: the classical 3-DOF form (ideal load relief, alpha = beta = 0) has no "
        "variational pass; use finite differences");
  }
  std::string why;
  if (!options_.fallback.Validate(&why)) {
    throw std::invalid_argument("NaveProblem.Options.fallback: " + why);
  }
  if (options_.threads < 1) {
    throw std::invalid_argument("NaveProblem.Options.threads is " +
                                std::to_string(options_.threads) + "; it must be at least 1");
  }
}

SolverOptions WithNaveGradients(SolverOptions options) {
  options.use_problem_gradients = true;
  options.problem_gradients_on_request = true;
  return options;
}

NaveProblem::Options NaveOptionsFrom(const FiniteDifferenceOptions& gradients) {
  NaveProblem::Options o;
  o.fallback = gradients;
  o.parallel_for = gradients.parallel_for;
  o.threads = std::max(1, gradients.threads);
  if (!o.parallel_for && gradients.threads > 1) {
    o.parallel_for = ThreadPerTaskExecutor(gradients.threads);
  }
  return o;
}

NaveProblem::Counters NaveProblem::counters() const {
  Counters c;
  c.gradients = gradients_.load();
  c.kept = kept_served_.load();
  c.passes = passes_.load();
  c.width = width_.load();
  c.fallbacks = fallbacks_.load();
  c.fallback_evaluations = fallback_evaluations_.load();
  return c;
}

namespace {
// Points kept: SLSQP asks for a point's derivatives right after its value.
constexpr std::size_t kKeptPoints = 2;
}  // namespace

bool NaveProblem::Passes(const Eigen::VectorXd& x, Kept* out) const {
  out->x = x;
  out->covered = false;
  NavePartials p;
  try {
    NavePartialsOptions o;
    o.threads = options_.threads;
    p = ComputeNavePartials(inner_, x, options_.parallel_for, o);
    passes_ += p.passes;
    width_ = p.width;
    bool covered = p.objective_covered;
    for (bool c : p.constraint_covered) covered = covered && c;
    for (bool c : p.control_covered) covered = covered && c;
    if (!covered) return false;
  } catch (const std::exception&) {
    // The pass could not follow this flight (it ended before stage 0 did, or a guidance solve
    // of the jets failed): the plain evaluation and, if it is usable, finite differences.
    return false;
  }
  // A fixed control (lower == upper) has a zero column, as in the finite differences.
  for (Eigen::Index j = 0; j < p.jacobian.cols(); ++j) {
    const ControlInfo& c = controls()[static_cast<std::size_t>(j)];
    if (c.lower == c.upper) {
      p.jacobian.col(j).setZero();
      p.jacobian_objective[j] = 0.0;
    }
  }
  out->covered = true;
  out->value = Evaluation{};
  out->value.objective = p.objective;
  out->value.message = std::move(p.message);
  out->value.constraints = std::move(p.constraints);
  out->d_objective = std::move(p.jacobian_objective);
  out->d_constraints = std::move(p.jacobian);
  return true;
}

Evaluation NaveProblem::Evaluate(const Eigen::VectorXd& x) const {
  if (!options_.passes_with_values) return inner_.Evaluate(x);
  Kept k;
  Passes(x, &k);
  if (!k.covered) {
    k.value = inner_.Evaluate(x);
    ++fallback_evaluations_;
  }
  Evaluation value = k.value;
  std::lock_guard<std::mutex> lock(kept_mutex_);
  kept_.push_back(std::move(k));
  if (kept_.size() > kKeptPoints) kept_.pop_front();
  return value;
}

bool NaveProblem::EvaluateWithGradients(const Eigen::VectorXd& x, Evaluation* value,
                                        Eigen::VectorXd* d_objective,
                                        Eigen::MatrixXd* d_constraints) const {
  ++gradients_;
  Kept k;
  bool have = false;
  {
    std::lock_guard<std::mutex> lock(kept_mutex_);
    for (auto it = kept_.begin(); it != kept_.end(); ++it) {
      if (it->x.size() == x.size() && it->x == x) {
        k = std::move(*it);
        kept_.erase(it);
        have = true;
        break;
      }
    }
  }
  if (have) {
    ++kept_served_;
  } else {
    Passes(x, &k);
  }
  if (k.covered) {
    *value = std::move(k.value);
    *d_objective = std::move(k.d_objective);
    *d_constraints = std::move(k.d_constraints);
    return true;
  }
  ++fallbacks_;
  if (have) {
    *value = std::move(k.value);  // the plain evaluation of the point's Evaluate
  } else {
    *value = inner_.Evaluate(x);
    ++fallback_evaluations_;
  }
  const auto n = static_cast<Eigen::Index>(controls().size());
  const auto m = static_cast<Eigen::Index>(constraints().size());
  std::string why;
  if (!CheckEvaluation(*value, static_cast<int>(m), &why)) {
    // Not usable: the solver reports the evaluation's own failure; the derivatives are sized
    // but unused.
    *d_objective = Eigen::VectorXd::Zero(n);
    *d_constraints = Eigen::MatrixXd::Zero(m, n);
    return true;
  }
  FiniteDifferenceResult fd = FiniteDifferenceJacobian(inner_, x, *value, options_.fallback);
  fallback_evaluations_ += fd.evaluations;
  if (!fd.ok) {
    value->ok = false;
    value->message =
        "the finite differences of a point the NAVE pass does not cover failed: " + fd.message;
    *d_objective = Eigen::VectorXd::Zero(n);
    *d_constraints = Eigen::MatrixXd::Zero(m, n);
    return true;
  }
  *d_objective = std::move(fd.d_objective);
  *d_constraints = std::move(fd.d_constraints);
  return true;
}

}  // namespace titan::targeting
