#pragma once
// Finite-difference Jacobian of a Problem (objective and all constraints), one column per
// control, columns evaluated in parallel.
//
// Step: h_j = relative_step * scale_j, then rounded so that x_j + h_j is a double and the
// quotient divides by the step actually taken ((x + h) - x). Bounds are respected: no point
// outside [lower_j, upper_j] is ever evaluated.
//   kForward: f(x + h); if x + h would leave the box, the backward step f(x - h); if neither
//     fits (box narrower than h), the longer of the two distances to the bounds. O(h).
//   kCentral: (f(x + h) - f(x - h)) / 2h, O(h^2). Within h of a bound it falls back to the
//     second-order one-sided three-point formula on the side that has room for 2h
//     ((-3 f(x) + 4 f(x + h) - f(x + 2h)) / 2h, still O(h^2), also two evaluations); if neither
//     side has room for 2h, to the first-order kForward rule above.
//   A fixed control (lower == upper) gets a zero column and no evaluation.
// Default relative_step 1e-6: for kForward the best step balances truncation h |f''| / 2
// against noise 2 eps_f / h, h* = 2 sqrt(eps_f / |f''|); with a trajectory's relative noise
// eps_f ~ 1e-12 (integrator tolerance) and |f''| ~ |f| / scale^2 that is ~2e-6 scale. For
// kCentral h* = (3 eps_f / |f'''|)^(1/3) is ~1e-5 scale (eps_f 1e-16) to ~1e-4 scale
// (eps_f 1e-12); 1e-6 keeps it O(h^2)-accurate to ~1e-10 relative on smooth problems. The
// sweep on an analytic problem is in tests/unit/targeting/finite_differences_test.cc.
//
// Parallelism: min(threads, n) workers. Worker k takes the columns j with j % workers == k and
// writes only those columns' results; nothing else is shared. Without an executor
// (parallel_for empty) worker 0 runs on the calling thread and the others on std::threads
// started per call (threads = 1 starts none); with one, the workers are its tasks
// parallel_for(workers, task) (a single worker runs on the calling thread). Each column's
// points and arithmetic do not depend on which worker computes it or where, so the result is
// bit-identical for every thread count and executor (given a deterministic Problem::Evaluate).
// An exception from Problem::Evaluate is a failed evaluation (ok = false, see below); any other
// exception inside a worker (std::bad_alloc) ends that worker, the others finish, and the one
// of the lowest worker index is rethrown to the caller.

#include <Eigen/Dense>
#include <functional>
#include <string>

#include "common/targeting/problem.h"

namespace titan::targeting {

//! Options of FiniteDifferenceJacobian.
struct FiniteDifferenceOptions {
  enum Scheme { kForward, kCentral };
  Scheme scheme = kForward;     //!< difference formula (see the file comment)
  double relative_step = 1e-6;  //!< step / control scale [-], finite, in (0, 0.1]
  int threads = 1;              //!< workers (column partitions), >= 1

  //! Executor: runs task(k) for every k in [0, count), possibly in parallel, and returns when
  //! all have finished (it must not return, nor throw, while a task still runs); the tasks it is
  //! given do not throw. A task it did not run is run on the calling thread afterwards.
  using ParallelFor = std::function<void(int count, const std::function<void(int)>& task)>;
  //! empty: the workers other than worker 0 run on std::threads started per call
  ParallelFor parallel_for;

  //! True if every field is valid; otherwise false with *why (if not null) naming the field,
  //! the rule and the value.
  bool Validate(std::string* why) const;
};

//! An executor for FiniteDifferenceOptions::parallel_for (and the NAVE passes): the tasks in
//! batches of at most max_threads (0: all at once), each batch's first on the calling thread and
//! the others on std::threads started for it and joined before the next batch (a task whose
//! thread cannot be started runs on the calling thread). Does not throw for want of threads.
FiniteDifferenceOptions::ParallelFor ThreadPerTaskExecutor(int max_threads = 0);

//! Jacobian estimate.
struct FiniteDifferenceResult {
  Eigen::VectorXd d_objective;    //!< d objective / dx_j [objective unit / control unit] (n)
  Eigen::MatrixXd d_constraints;  //!< dc_i / dx_j (m x n)
  int evaluations = 0;            //!< Problem::Evaluate calls made
  bool ok = true;                 //!< false: some evaluation failed (see message)
  std::string message;            //!< names the first failing control (lowest index) and why
};

//! Jacobian of problem at x (within the bounds) from at_x = problem.Evaluate(x) (must be a
//! usable evaluation). Throws std::invalid_argument for invalid options, an x of the wrong size
//! or outside the bounds, or an unusable at_x. Evaluation failures (ok = false, non-finite
//! values, wrong constraint count, an exception thrown by Evaluate) are returned as ok = false.
FiniteDifferenceResult FiniteDifferenceJacobian(const Problem& problem, const Eigen::VectorXd& x,
                                                const Evaluation& at_x,
                                                const FiniteDifferenceOptions& options);

}  // namespace titan::targeting
