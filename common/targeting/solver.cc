#include "common/targeting/solver.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <nlopt.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/targeting/scaling.h"

namespace titan::targeting {
namespace {

// Failed trial points in a row after which the solve ends (kFailure). SLSQP's line search
// halves its step after an infinite objective and accepts its eleventh trial whatever it is, so
// fewer than ten: the solve never goes on from a failed point.
constexpr int kMaxFailedTrials = 8;

// One point the solver asked for (finite-difference points are not entries).
struct Entry {
  Eigen::VectorXd x;  // [control units]
  Evaluation value;
  bool has_gradient = false;
  Eigen::VectorXd d_objective;    // d objective / dx (n)
  Eigen::MatrixXd d_constraints;  // dc / dx (m x n)
  double max_violation = 0.0;     // [constraint units]
  double worst_ratio = 0.0;       // max_i violation_i / tolerance_i [-]
  int worst_constraint = -1;
  bool feasible = true;
  //! The flight at this point failed (a trial point of the line search). The solver sees an
  //! infinite objective there, a rejected step (see solver.h).
  bool failed = false;
};

// One scaled NLopt row: weight * sign * (c_constraint - bound).
struct Row {
  int constraint;
  double sign;
  double bound;
};

std::string Number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

class Session {
 public:
  Session(const Problem& problem, const Eigen::VectorXd& seed, const SolverOptions& options)
      : problem_(problem),
        options_(options),
        seed_(seed),
        n_(static_cast<int>(problem.controls().size())),
        m_(static_cast<int>(problem.constraints().size())) {
    lower_.resize(n_);
    upper_.resize(n_);
    scale_.resize(n_);
    for (int j = 0; j < n_; ++j) {
      const ControlInfo& c = problem.controls()[static_cast<std::size_t>(j)];
      lower_(j) = c.lower;
      upper_(j) = c.upper;
      scale_(j) = c.scale;
    }
    for (int i = 0; i < m_; ++i) {
      const ConstraintInfo& c = problem.constraints()[static_cast<std::size_t>(i)];
      if (c.lower == c.upper) {
        equalities_.push_back({i, 1.0, c.lower});
      } else {
        if (std::isfinite(c.upper)) inequalities_.push_back({i, 1.0, c.upper});
        if (std::isfinite(c.lower)) inequalities_.push_back({i, -1.0, c.lower});
      }
    }
    weight_ = Eigen::VectorXd::Ones(m_);
    tolerance_ = Eigen::VectorXd::Constant(m_, options.constraint_tolerance);
  }

  SolverSummary Run();

 private:
  enum class Halt { kNone, kStopped, kMaxIterations, kMaxTime, kFailure };

  double Now() const { return options_.clock_s ? options_.clock_s() - start_s_ : 0.0; }
  void Stop(Halt reason, const std::string& message);
  bool Poll();
  Entry* Value(const double* u);
  std::string DerivativesProblem(const Entry& e) const;
  bool ComputeJacobian(Entry* e);
  bool Gradient(const double* u, Entry* e);
  void Classify(Entry* e) const;
  static bool Better(const Entry& a, const Entry& b);
  void FillRows(const std::vector<Row>& rows, const Entry& e, double* result, double* grad) const;
  const Entry* Result() const;
  void Finish(SolverSummary* summary) const;

  static double ObjectiveCallback(unsigned n, const double* u, double* grad, void* data);
  static void EqualityCallback(unsigned m, double* result, unsigned n, const double* u,
                               double* grad, void* data);
  static void InequalityCallback(unsigned m, double* result, unsigned n, const double* u,
                                 double* grad, void* data);
  void RowsCallback(const std::vector<Row>& rows, double* result, const double* u, double* grad);

  const Problem& problem_;
  const SolverOptions& options_;
  const Eigen::VectorXd seed_;
  const int n_;
  const int m_;
  Eigen::VectorXd lower_, upper_, scale_;
  std::vector<Row> equalities_, inequalities_;
  Eigen::VectorXd weight_;     // constraint row weights
  Eigen::VectorXd tolerance_;  // per constraint [own units]
  double objective_weight_ = 1.0;
  double start_s_ = 0.0;

  std::map<std::vector<double>, Entry> cache_;
  const Entry* best_ = nullptr;
  const Entry* last_iterate_ = nullptr;  // the entry of the latest iteration
  int evaluations_ = 0;
  int failed_trials_ = 0;    // trial points whose evaluation failed (all of them)
  int failed_in_a_row_ = 0;  // since the last point that did not
  bool have_gradient_point_ = false;
  std::vector<double> last_gradient_u_;
  int iteration_ = 0;
  std::vector<IterationReport> history_;
  Halt halt_ = Halt::kNone;
  std::string halt_message_;
  nlopt::opt* opt_ = nullptr;
};

void Session::Stop(Halt reason, const std::string& message) {
  if (halt_ == Halt::kNone) {
    halt_ = reason;
    halt_message_ = message;
  }
  if (opt_ != nullptr) opt_->force_stop();
}

bool Session::Poll() {
  if (halt_ != Halt::kNone) {
    if (opt_ != nullptr) opt_->force_stop();
    return true;
  }
  if (options_.stop_requested && options_.stop_requested()) {
    Stop(Halt::kStopped, "stop requested (after iteration " + std::to_string(iteration_) + ")");
    return true;
  }
  if (options_.clock_s && options_.max_time_s > 0.0 && Now() >= options_.max_time_s) {
    Stop(Halt::kMaxTime, "time limit " + Number(options_.max_time_s) + " s reached after " +
                             Number(Now()) + " s (after iteration " + std::to_string(iteration_) +
                             ")");
    return true;
  }
  return false;
}

void Session::Classify(Entry* e) const {
  e->max_violation = 0.0;
  e->worst_ratio = 0.0;
  e->worst_constraint = -1;
  for (int i = 0; i < m_; ++i) {
    const ConstraintInfo& c = problem_.constraints()[static_cast<std::size_t>(i)];
    const double v = e->value.constraints(i);
    const double violation = std::max({0.0, v - c.upper, c.lower - v});
    e->max_violation = std::max(e->max_violation, violation);
    const double ratio = violation / tolerance_(i);
    if (e->worst_constraint < 0 || ratio > e->worst_ratio) {
      e->worst_ratio = ratio;
      e->worst_constraint = i;
    }
  }
  e->feasible = e->worst_ratio <= 1.0;
}

bool Session::Better(const Entry& a, const Entry& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (a.feasible) return a.value.objective > b.value.objective;
  return a.worst_ratio < b.worst_ratio;
}

// What is wrong with the derivatives EvaluateWithGradients left in e ("" if nothing).
constexpr const char* kNonFiniteDerivatives =
    "EvaluateWithGradients returned non-finite derivatives";
std::string Session::DerivativesProblem(const Entry& e) const {
  if (e.d_objective.size() != n_ || e.d_constraints.rows() != m_ || e.d_constraints.cols() != n_) {
    return "EvaluateWithGradients returned derivatives of the wrong size";
  }
  if (!e.d_objective.allFinite() || !e.d_constraints.allFinite()) return kNonFiniteDerivatives;
  return "";
}

Entry* Session::Value(const double* u) {
  std::vector<double> key(u, u + n_);
  auto found = cache_.find(key);
  if (found != cache_.end()) return &found->second;
  Entry e;
  e.x.resize(n_);
  for (int j = 0; j < n_; ++j) {
    e.x(j) = std::clamp(seed_(j) + u[j] * scale_(j), lower_(j), upper_(j));
  }
  std::string why;
  try {
    if (options_.use_problem_gradients && !options_.problem_gradients_on_request) {
      ++evaluations_;
      if (!problem_.EvaluateWithGradients(e.x, &e.value, &e.d_objective, &e.d_constraints)) {
        why = "EvaluateWithGradients returned false";
      } else {
        why = DerivativesProblem(e);
        // A failed evaluation's derivatives are unused: its own failure is reported.
        if (!e.value.ok && why == kNonFiniteDerivatives) why.clear();
      }
      e.has_gradient = why.empty();
    } else {
      ++evaluations_;
      e.value = problem_.Evaluate(e.x);
    }
  } catch (const std::exception& ex) {
    why = std::string("Evaluate threw: ") + ex.what();
  } catch (...) {
    why = "Evaluate threw a non-standard exception";
  }
  if (why.empty()) CheckEvaluation(e.value, m_, &why);
  if (!why.empty()) {
    // Past the seed a failed point is a rejected trial step (an infinite objective, which the
    // line search answers with a shorter step), up to kMaxFailedTrials in a row.
    if (!cache_.empty() && options_.algorithm == SolverOptions::kSlsqp &&
        ++failed_in_a_row_ <= kMaxFailedTrials) {
      ++failed_trials_;
      e.failed = true;
      return &cache_.emplace(std::move(key), std::move(e)).first->second;
    }
    std::ostringstream s;
    s.precision(17);
    s << "evaluation failed (after iteration " << iteration_ << ") at x = ["
      << e.x.transpose().format(Eigen::IOFormat(Eigen::FullPrecision, 0, ", ")) << "]: " << why;
    if (failed_in_a_row_ > kMaxFailedTrials) {
      s << " (" << kMaxFailedTrials << " failed trial points in a row before it)";
    }
    Stop(Halt::kFailure, s.str());
    return nullptr;
  }
  failed_in_a_row_ = 0;
  Classify(&e);
  Entry* stored = &cache_.emplace(std::move(key), std::move(e)).first->second;
  if (best_ == nullptr || Better(*stored, *best_)) best_ = stored;
  return stored;
}

bool Session::ComputeJacobian(Entry* e) {
  if (e->has_gradient) return true;
  if (options_.use_problem_gradients) {
    // On request: the derivatives at a point already evaluated (its cached value is kept).
    std::string why;
    try {
      ++evaluations_;
      Evaluation again;
      if (!problem_.EvaluateWithGradients(e->x, &again, &e->d_objective, &e->d_constraints)) {
        why = "EvaluateWithGradients returned false";
      } else if (!again.ok) {
        why = "the evaluation with derivatives failed: " + again.message;
      } else {
        why = DerivativesProblem(*e);
      }
    } catch (const std::exception& ex) {
      why = std::string("EvaluateWithGradients threw: ") + ex.what();
    }
    if (!why.empty()) {
      Stop(Halt::kFailure,
           "Jacobian failed (after iteration " + std::to_string(iteration_) + "): " + why);
      return false;
    }
    e->has_gradient = true;
    return true;
  }
  try {
    FiniteDifferenceResult fd =
        FiniteDifferenceJacobian(problem_, e->x, e->value, options_.gradients);
    evaluations_ += fd.evaluations;
    if (!fd.ok) {
      Stop(Halt::kFailure,
           "Jacobian failed (after iteration " + std::to_string(iteration_) + "): " + fd.message);
      return false;
    }
    e->d_objective = std::move(fd.d_objective);
    e->d_constraints = std::move(fd.d_constraints);
  } catch (const std::exception& ex) {
    Stop(Halt::kFailure, std::string("Jacobian failed: ") + ex.what());
    return false;
  }
  e->has_gradient = true;
  return true;
}

bool Session::Gradient(const double* u, Entry* e) {
  std::vector<double> key(u, u + n_);
  if (!have_gradient_point_ || key != last_gradient_u_) {
    double step = 0.0;
    if (have_gradient_point_) {
      for (int j = 0; j < n_; ++j)
        step += (u[j] - last_gradient_u_[static_cast<std::size_t>(j)]) *
                (u[j] - last_gradient_u_[static_cast<std::size_t>(j)]);
      ++iteration_;
    }
    have_gradient_point_ = true;
    last_gradient_u_ = std::move(key);
    last_iterate_ = e;
    IterationReport report;
    report.iteration = iteration_;
    report.objective = e->value.objective;
    report.max_violation = e->max_violation;
    report.step_norm = std::sqrt(step);
    report.evaluations = evaluations_;
    report.elapsed_s = Now();
    report.x = e->x;
    history_.push_back(report);
    if (options_.progress) options_.progress(report);
    if (iteration_ >= options_.max_iterations) {
      Stop(Halt::kMaxIterations,
           "iteration limit " + std::to_string(options_.max_iterations) + " reached");
      return false;
    }
    if (Poll()) return false;
  }
  return ComputeJacobian(e);
}

void Session::FillRows(const std::vector<Row>& rows, const Entry& e, double* result,
                       double* grad) const {
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const double w = weight_(r.constraint) * r.sign;
    result[k] = w * (e.value.constraints(r.constraint) - r.bound);
    if (grad != nullptr) {
      for (int j = 0; j < n_; ++j) {
        grad[k * static_cast<std::size_t>(n_) + static_cast<std::size_t>(j)] =
            w * e.d_constraints(r.constraint, j) * scale_(j);
      }
    }
  }
}

double Session::ObjectiveCallback(unsigned /*n*/, const double* u, double* grad, void* data) {
  Session* s = static_cast<Session*>(data);
  try {
    if (s->Poll()) return HUGE_VAL;
    Entry* e = s->Value(u);
    if (e == nullptr || e->failed) return HUGE_VAL;
    if (grad != nullptr) {
      if (!s->Gradient(u, e)) return HUGE_VAL;
      for (int j = 0; j < s->n_; ++j) {
        grad[j] = -s->objective_weight_ * e->d_objective(j) * s->scale_(j);
      }
    }
    return -s->objective_weight_ * e->value.objective;
  } catch (const std::exception& ex) {
    s->Stop(Halt::kFailure, std::string("objective callback: ") + ex.what());
  }
  return HUGE_VAL;
}

void Session::RowsCallback(const std::vector<Row>& rows, double* result, const double* u,
                           double* grad) {
  try {
    if (!Poll()) {
      Entry* e = Value(u);
      if (e != nullptr && !e->failed && (grad == nullptr || Gradient(u, e))) {
        FillRows(rows, *e, result, grad);
        return;
      }
    }
  } catch (const std::exception& ex) {
    Stop(Halt::kFailure, std::string("constraint callback: ") + ex.what());
  }
  for (std::size_t k = 0; k < rows.size(); ++k) result[k] = HUGE_VAL;
}

void Session::EqualityCallback(unsigned /*m*/, double* result, unsigned /*n*/, const double* u,
                               double* grad, void* data) {
  Session* s = static_cast<Session*>(data);
  s->RowsCallback(s->equalities_, result, u, grad);
}

void Session::InequalityCallback(unsigned /*m*/, double* result, unsigned /*n*/, const double* u,
                                 double* grad, void* data) {
  Session* s = static_cast<Session*>(data);
  s->RowsCallback(s->inequalities_, result, u, grad);
}

const char* ResultName(nlopt::result r) {
  return nlopt_result_to_string(static_cast<nlopt_result>(r));
}

const Entry* Session::Result() const {
  if (last_iterate_ != nullptr && last_iterate_->feasible) return last_iterate_;
  return best_;
}

void Session::Finish(SolverSummary* summary) const {
  summary->evaluations = evaluations_;
  summary->failed_trial_points = failed_trials_;
  summary->iterations = iteration_;
  summary->history = history_;
  summary->wall_s = Now();
  summary->constraint_weight = weight_;
  summary->objective_weight = objective_weight_;
  if (const Entry* result = Result(); result != nullptr) {
    summary->x = result->x;
    summary->at_x = result->value;
    summary->max_violation = result->max_violation;
    summary->worst_constraint = result->worst_constraint;
    summary->feasible = result->feasible;
  } else {
    summary->x = seed_;
    summary->feasible = false;
  }
}

SolverSummary Session::Run() {
  SolverSummary summary;
  start_s_ = options_.clock_s ? options_.clock_s() : 0.0;
  const std::vector<double> zero(static_cast<std::size_t>(n_), 0.0);
  Entry* seed = Value(zero.data());
  if (seed == nullptr || Poll() || !ComputeJacobian(seed)) {
    summary.termination = halt_ == Halt::kStopped   ? SolverSummary::kStopped
                          : halt_ == Halt::kMaxTime ? SolverSummary::kMaxTime
                                                    : SolverSummary::kFailure;
    summary.termination_message = "at the seed: " + halt_message_;
    Finish(&summary);
    return summary;
  }

  // Scaling at the seed, then the tolerances that depend on it.
  const ProblemScaling scaling =
      ComputeScaling(seed->d_objective, seed->d_constraints, scale_, options_.scale_constraints,
                     options_.scale_objective);
  weight_ = scaling.constraint_weight;
  objective_weight_ = scaling.objective_weight * options_.objective_scale;
  for (int i = 0; i < m_; ++i) {
    const double own = problem_.constraints()[static_cast<std::size_t>(i)].tolerance;
    tolerance_(i) = own > 0.0 ? own : options_.constraint_tolerance / weight_(i);
  }
  Classify(seed);
  summary.condition_before = ConditionNumber(seed->d_constraints);
  summary.condition_after =
      ConditionNumber(weight_.asDiagonal() * seed->d_constraints * scale_.asDiagonal());

  std::vector<double> lb(static_cast<std::size_t>(n_));
  std::vector<double> ub(static_cast<std::size_t>(n_));
  for (int j = 0; j < n_; ++j) {
    lb[static_cast<std::size_t>(j)] = (lower_(j) - seed_(j)) / scale_(j);
    ub[static_cast<std::size_t>(j)] = (upper_(j) - seed_(j)) / scale_(j);
  }
  auto tolerances = [this](const std::vector<Row>& rows) {
    std::vector<double> t;
    for (const Row& r : rows) t.push_back(weight_(r.constraint) * tolerance_(r.constraint));
    return t;
  };

  enum class End { kResult, kRoundoff, kForced, kError };
  End end = End::kResult;
  nlopt::result result = nlopt::FAILURE;
  std::string nlopt_message;
  std::string algorithm_name = "SLSQP";
  try {
    const unsigned n = static_cast<unsigned>(n_);
    nlopt::opt opt(options_.algorithm == SolverOptions::kSlsqp ? nlopt::LD_SLSQP : nlopt::AUGLAG,
                   n);
    if (options_.algorithm == SolverOptions::kAuglagLbfgs) {
      algorithm_name = "AUGLAG with LD_LBFGS";
      nlopt::opt local(nlopt::LD_LBFGS, n);
      local.set_ftol_rel(options_.ftol_rel);
      local.set_xtol_abs(options_.xtol_rel);
      opt.set_local_optimizer(local);
    }
    opt.set_lower_bounds(lb);
    opt.set_upper_bounds(ub);
    opt.set_min_objective(&Session::ObjectiveCallback, this);
    if (!equalities_.empty()) {
      opt.add_equality_mconstraint(&Session::EqualityCallback, this, tolerances(equalities_));
    }
    if (!inequalities_.empty()) {
      opt.add_inequality_mconstraint(&Session::InequalityCallback, this, tolerances(inequalities_));
    }
    opt.set_ftol_rel(options_.ftol_rel);
    opt.set_xtol_abs(options_.xtol_rel);
    if (options_.max_time_s > 0.0) opt.set_maxtime(options_.max_time_s);
    opt_ = &opt;
    std::vector<double> u = zero;
    double f = 0.0;
    try {
      result = opt.optimize(u, f);
    } catch (const nlopt::roundoff_limited&) {
      end = End::kRoundoff;
      result = nlopt::ROUNDOFF_LIMITED;
    } catch (const nlopt::forced_stop&) {
      end = End::kForced;
      result = nlopt::FORCED_STOP;
    }
    opt_ = nullptr;
  } catch (const std::exception& ex) {
    opt_ = nullptr;
    end = End::kError;
    nlopt_message = ex.what();
  }

  Finish(&summary);
  const Entry* chosen = Result();
  const std::string where =
      chosen != nullptr && chosen->worst_constraint >= 0
          ? "'" + problem_.constraints()[static_cast<std::size_t>(chosen->worst_constraint)].name +
                "'"
          : "";
  const std::string feasibility =
      summary.feasible
          ? "feasible (max violation " + Number(summary.max_violation) + ")"
          : "infeasible: constraint " + where + " violated by " + Number(summary.max_violation) +
                " (" + Number(chosen != nullptr ? chosen->worst_ratio : 0.0) + " tolerances)";
  switch (halt_) {
    case Halt::kStopped:
      summary.termination = SolverSummary::kStopped;
      summary.termination_message = halt_message_ + "; best point " + feasibility;
      return summary;
    case Halt::kMaxIterations:
      summary.termination = SolverSummary::kMaxIterations;
      summary.termination_message = halt_message_ + "; best point " + feasibility;
      return summary;
    case Halt::kMaxTime:
      summary.termination = SolverSummary::kMaxTime;
      summary.termination_message = halt_message_ + "; best point " + feasibility;
      return summary;
    case Halt::kFailure:
      summary.termination = SolverSummary::kFailure;
      summary.termination_message = halt_message_;
      return summary;
    case Halt::kNone:
      break;
  }
  const std::string nlopt_end =
      "NLopt " + algorithm_name + ": " +
      (end == End::kError ? "error: " + nlopt_message : std::string(ResultName(result)));
  if (end == End::kResult && result == nlopt::MAXTIME_REACHED) {
    summary.termination = SolverSummary::kMaxTime;
  } else if (end == End::kError || end == End::kForced) {
    summary.termination = summary.feasible ? SolverSummary::kFailure : SolverSummary::kInfeasible;
  } else {
    summary.termination = summary.feasible ? SolverSummary::kConverged : SolverSummary::kInfeasible;
  }
  summary.termination_message = nlopt_end + "; " + feasibility;
  return summary;
}

}  // namespace

bool SolverOptions::Validate(std::string* why) const {
  auto fail = [why](const std::string& field, const std::string& rule, double value) {
    if (why != nullptr)
      *why = "SolverOptions." + field + ": " + rule + " (value " + Number(value) + ")";
    return false;
  };
  if (algorithm != kSlsqp && algorithm != kAuglagLbfgs) {
    return fail("algorithm", "not kSlsqp or kAuglagLbfgs", static_cast<double>(algorithm));
  }
  if (max_iterations < 0) return fail("max_iterations", "must be >= 0", max_iterations);
  if (!std::isfinite(max_time_s) || max_time_s < 0.0) {
    return fail("max_time_s", "must be finite and >= 0", max_time_s);
  }
  if (!std::isfinite(ftol_rel) || ftol_rel < 0.0) {
    return fail("ftol_rel", "must be finite and >= 0", ftol_rel);
  }
  if (!std::isfinite(xtol_rel) || xtol_rel < 0.0) {
    return fail("xtol_rel", "must be finite and >= 0", xtol_rel);
  }
  if (!std::isfinite(constraint_tolerance) || !(constraint_tolerance > 0.0)) {
    return fail("constraint_tolerance", "must be finite and > 0", constraint_tolerance);
  }
  if (!std::isfinite(objective_scale) || !(objective_scale > 0.0)) {
    return fail("objective_scale", "must be finite and > 0", objective_scale);
  }
  std::string fd_why;
  if (!gradients.Validate(&fd_why)) {
    if (why != nullptr) *why = "SolverOptions.gradients: " + fd_why;
    return false;
  }
  return true;
}

const char* TerminationName(SolverSummary::Termination termination) {
  switch (termination) {
    case SolverSummary::kConverged:
      return "CONVERGED";
    case SolverSummary::kMaxIterations:
      return "MAX_ITERATIONS";
    case SolverSummary::kMaxTime:
      return "MAX_TIME";
    case SolverSummary::kStopped:
      return "STOPPED";
    case SolverSummary::kInfeasible:
      return "INFEASIBLE";
    case SolverSummary::kFailure:
      return "FAILURE";
  }
  return "UNKNOWN";
}

std::string SolverSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(10);
  s << TerminationName(termination) << ": objective " << at_x.objective << ", max violation "
    << max_violation << (feasible ? " (feasible)" : " (infeasible)") << ", " << iterations
    << " iterations, " << evaluations << " evaluations";
  if (failed_trial_points > 0) {
    s << " (" << failed_trial_points << " failed trial points, rejected as steps)";
  }
  s << "; " << termination_message;
  return s.str();
}

std::string SolverSummary::FullReport() const {
  std::ostringstream s;
  s.precision(10);
  s << BriefReport() << "\n";
  s << "condition number of the constraint Jacobian at the seed: " << condition_before << " raw, "
    << condition_after << " scaled; objective weight " << objective_weight << "\n";
  s << "iteration  objective  max_violation  step_norm  evaluations  elapsed_s\n";
  for (const IterationReport& r : history) {
    s << r.iteration << "  " << r.objective << "  " << r.max_violation << "  " << r.step_norm
      << "  " << r.evaluations << "  " << r.elapsed_s << "\n";
  }
  return s.str();
}

SolverSummary Solve(const Problem& problem, const Eigen::VectorXd& seed,
                    const SolverOptions& options) {
  std::string why;
  if (!options.Validate(&why)) throw std::invalid_argument(why);
  ValidateProblem(problem, seed);
  if (options.use_problem_gradients && !problem.HasGradients()) {
    throw std::invalid_argument(
        "SolverOptions.use_problem_gradients: set but the problem has no gradients "
        "(HasGradients() is false)");
  }
  Session session(problem, seed, options);
  return session.Run();
}

}  // namespace titan::targeting
