#include "common/targeting/finite_differences.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

namespace titan::targeting {
namespace {

// The points of one column: offsets d[k] actually taken (x + d[k] is a double within bounds).
struct ColumnPlan {
  enum Formula { kZero, kOnePoint, kCentral, kThreePoint };
  Formula formula = kZero;
  double x_point[2] = {0.0, 0.0};  // evaluated control values
  double d[2] = {0.0, 0.0};        // x_point - x
};

ColumnPlan PlanColumn(double x, double lower, double upper, double h,
                      FiniteDifferenceOptions::Scheme scheme) {
  ColumnPlan plan;
  const double room_up = upper - x;
  const double room_down = x - lower;
  auto set = [&plan, x, lower, upper](int k, double offset) {
    double p = x + offset;
    if (p > upper) p = upper;
    if (p < lower) p = lower;
    plan.x_point[k] = p;
    plan.d[k] = p - x;
  };
  if (scheme == FiniteDifferenceOptions::kCentral) {
    if (h <= room_up && h <= room_down) {
      plan.formula = ColumnPlan::kCentral;
      set(0, h);
      set(1, -h);
      return plan;
    }
    if (2.0 * h <= room_up || 2.0 * h <= room_down) {
      const double sign = 2.0 * h <= room_up ? 1.0 : -1.0;
      plan.formula = ColumnPlan::kThreePoint;
      set(0, sign * h);
      set(1, sign * 2.0 * h);
      return plan;
    }
  }
  if (h <= room_up) {
    set(0, h);
  } else if (h <= room_down) {
    set(0, -h);
  } else if (room_up == 0.0 && room_down == 0.0) {
    return plan;  // fixed control
  } else {
    set(0, room_up >= room_down ? room_up : -room_down);
  }
  plan.formula = ColumnPlan::kOnePoint;
  if (plan.d[0] == 0.0) plan.formula = ColumnPlan::kZero;  // cannot happen for h > 0 and room
  return plan;
}

struct ColumnStatus {
  int evaluations = 0;
  bool ok = true;
  std::string message;
};

Evaluation SafeEvaluate(const Problem& problem, const Eigen::VectorXd& x) {
  try {
    return problem.Evaluate(x);
  } catch (const std::exception& e) {
    Evaluation failed;
    failed.ok = false;
    failed.message = std::string("Evaluate threw: ") + e.what();
    return failed;
  } catch (...) {
    Evaluation failed;
    failed.ok = false;
    failed.message = "Evaluate threw a non-standard exception";
    return failed;
  }
}

void ComputeColumn(const Problem& problem, const Eigen::VectorXd& x, const Evaluation& at_x, int j,
                   const ColumnPlan& plan, FiniteDifferenceResult* result, ColumnStatus* status) {
  const int m = static_cast<int>(at_x.constraints.size());
  const int points = plan.formula == ColumnPlan::kZero       ? 0
                     : plan.formula == ColumnPlan::kOnePoint ? 1
                                                             : 2;
  Evaluation value[2];
  for (int k = 0; k < points; ++k) {
    Eigen::VectorXd xp = x;
    xp(j) = plan.x_point[k];
    value[k] = SafeEvaluate(problem, xp);
    ++status->evaluations;
    std::string why;
    if (!CheckEvaluation(value[k], m, &why)) {
      const ControlInfo& c = problem.controls()[static_cast<std::size_t>(j)];
      std::ostringstream s;
      s.precision(17);
      s << "finite difference of control " << j << " '" << c.name << "' at " << c.name << " = "
        << plan.x_point[k] << " (step " << plan.d[k] << "): " << why;
      status->ok = false;
      status->message = s.str();
      return;
    }
  }
  // Column j of [objective; constraints].
  auto combine = [&plan, &value](double f0, auto&& get) {
    switch (plan.formula) {
      case ColumnPlan::kZero:
        return 0.0;
      case ColumnPlan::kOnePoint:
        return (get(value[0]) - f0) / plan.d[0];
      case ColumnPlan::kCentral:
        return (get(value[0]) - get(value[1])) / (plan.d[0] - plan.d[1]);
      case ColumnPlan::kThreePoint: {
        // Derivative at 0 of the quadratic through (0, f0), (h1, f1), (h2, f2).
        const double h1 = plan.d[0];
        const double h2 = plan.d[1];
        return -(h1 + h2) / (h1 * h2) * f0 + h2 / (h1 * (h2 - h1)) * get(value[0]) -
               h1 / (h2 * (h2 - h1)) * get(value[1]);
      }
    }
    return 0.0;
  };
  result->d_objective(j) = combine(at_x.objective, [](const Evaluation& v) { return v.objective; });
  for (int i = 0; i < m; ++i) {
    result->d_constraints(i, j) =
        combine(at_x.constraints(i), [i](const Evaluation& v) { return v.constraints(i); });
  }
}

}  // namespace

bool FiniteDifferenceOptions::Validate(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (scheme != kForward && scheme != kCentral) {
    return fail("FiniteDifferenceOptions.scheme: not kForward or kCentral (value " +
                std::to_string(static_cast<int>(scheme)) + ")");
  }
  if (!std::isfinite(relative_step) || !(relative_step > 0.0) || relative_step > 0.1) {
    std::ostringstream s;
    s << "FiniteDifferenceOptions.relative_step: must be finite and in (0, 0.1] (value "
      << relative_step << ")";
    return fail(s.str());
  }
  if (threads < 1) {
    return fail("FiniteDifferenceOptions.threads: must be >= 1 (value " + std::to_string(threads) +
                ")");
  }
  return true;
}

FiniteDifferenceOptions::ParallelFor ThreadPerTaskExecutor(int max_threads) {
  return [max_threads](int count, const std::function<void(int)>& task) {
    const int batch = max_threads > 0 ? max_threads : std::max(count, 1);
    for (int first = 0; first < count; first += batch) {
      const int end = std::min(count, first + batch);
      std::vector<std::thread> pool;
      pool.reserve(static_cast<std::size_t>(end - first));
      int started = first + 1;
      try {
        for (; started < end; ++started) pool.emplace_back(task, started);
      } catch (const std::system_error&) {
        // fewer threads: the tasks not started run on the calling thread below
      }
      task(first);
      for (int k = started; k < end; ++k) task(k);
      for (std::thread& t : pool) t.join();
    }
  };
}

FiniteDifferenceResult FiniteDifferenceJacobian(const Problem& problem, const Eigen::VectorXd& x,
                                                const Evaluation& at_x,
                                                const FiniteDifferenceOptions& options) {
  std::string why;
  if (!options.Validate(&why)) throw std::invalid_argument(why);
  const std::vector<ControlInfo>& controls = problem.controls();
  const int n = static_cast<int>(controls.size());
  const int m = static_cast<int>(problem.constraints().size());
  if (x.size() != n) {
    throw std::invalid_argument("FiniteDifferenceJacobian: x has " + std::to_string(x.size()) +
                                " values, the problem has " + std::to_string(n) + " controls");
  }
  for (int j = 0; j < n; ++j) {
    const ControlInfo& c = controls[static_cast<std::size_t>(j)];
    if (!(x(j) >= c.lower && x(j) <= c.upper)) {
      std::ostringstream s;
      s.precision(17);
      s << "FiniteDifferenceJacobian: x of control " << j << " '" << c.name << "' = " << x(j)
        << " is outside [" << c.lower << ", " << c.upper << "]";
      throw std::invalid_argument(s.str());
    }
  }
  if (!CheckEvaluation(at_x, m, &why)) {
    throw std::invalid_argument("FiniteDifferenceJacobian: at_x is not usable: " + why);
  }

  std::vector<ColumnPlan> plans(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const ControlInfo& c = controls[static_cast<std::size_t>(j)];
    plans[static_cast<std::size_t>(j)] =
        PlanColumn(x(j), c.lower, c.upper, options.relative_step * c.scale, options.scheme);
  }

  FiniteDifferenceResult result;
  result.d_objective = Eigen::VectorXd::Zero(n);
  result.d_constraints = Eigen::MatrixXd::Zero(m, n);
  std::vector<ColumnStatus> status(static_cast<std::size_t>(n));
  const int workers = std::max(1, std::min(options.threads, n));
  // Each worker records that it ran and what escaped it (per worker: nothing shared).
  std::vector<char> ran(static_cast<std::size_t>(workers), 0);
  std::vector<std::exception_ptr> escaped(static_cast<std::size_t>(workers));
  auto work = [&](int k) {
    if (k < 0 || k >= workers) return;
    const auto slot = static_cast<std::size_t>(k);
    ran[slot] = 1;
    try {
      for (int j = k; j < n; j += workers) {
        ComputeColumn(problem, x, at_x, j, plans[static_cast<std::size_t>(j)], &result,
                      &status[static_cast<std::size_t>(j)]);
      }
    } catch (...) {
      escaped[slot] = std::current_exception();
    }
  };
  if (workers == 1) {
    work(0);
  } else if (options.parallel_for) {
    options.parallel_for(workers, work);
  } else {
    // Workers 1..workers-1 on their own threads, worker 0 (and any that could not be started)
    // on the calling thread; which thread runs a worker does not change its columns.
    ThreadPerTaskExecutor()(workers, work);
  }
  for (int k = 0; k < workers; ++k) {
    if (ran[static_cast<std::size_t>(k)] == 0) work(k);  // an executor that skipped a task
  }
  for (const std::exception_ptr& e : escaped) {
    if (e) std::rethrow_exception(e);
  }
  for (const ColumnStatus& s : status) {
    result.evaluations += s.evaluations;
    if (!s.ok && result.ok) {
      result.ok = false;
      result.message = s.message;
    }
  }
  return result;
}

}  // namespace titan::targeting
