#pragma once
// NAVE partials of a trajectory problem: constraint derivatives from the variational pass of
// the flight (sim/tangent_flight.h), the exact derivative of the discrete RKL3 map, instead of
// 2n + 1 flights of finite differences.
//
// Coverage so far: stage 0. The controls covered are the stage 0 rate schedule's (roll rate,
// segment pitch and yaw rates and accelerations); the constraints covered are those stage 0
// decides: max dynamic pressure (at its largest step-end sample, the max-q event's located
// state), the q-alpha and q-beta aggregates over load relief (ConstraintValues' KS form, in
// jets), and alpha at SRM separation. Every other entry (the aim-point and cutoff controls,
// the park-orbit rows, the objective) is left NaN and marked not covered: they need the
// partials through closed-loop guidance.

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

#include "common/targeting/finite_differences.h"
#include "common/targeting/trajectory_problem.h"

namespace titan::targeting {

struct NavePartials {
  Eigen::VectorXd constraints;           //!< every constraint's value at x (spec order, SI)
  Eigen::MatrixXd jacobian;              //!< d constraint_i / d control_j (SI); NaN if not covered
  std::vector<bool> control_covered;     //!< per control
  std::vector<bool> constraint_covered;  //!< per constraint
  int passes = 0;                        //!< flights with a variational pass
};

//! The NAVE partials of the problem's stage 0 constraints at controls x (SI, spec order), one
//! variational pass per sim::kTangentWidth covered controls, the passes run through
//! parallel_for if given (FiniteDifferenceOptions::ParallelFor; else one after another).
//! Throws std::invalid_argument for an x of the wrong size, std::runtime_error if a flight does
//! not complete stage 0.
NavePartials StageZeroNavePartials(const TrajectoryProblem& problem, const Eigen::VectorXd& x,
                                   const FiniteDifferenceOptions::ParallelFor& parallel_for = {});

//! One covered entry of a NAVE-against-central-differences check.
struct PartialCheckEntry {
  std::size_t constraint = 0;   //!< spec index
  std::size_t control = 0;      //!< spec index
  double nave = 0.0;            //!< NAVE partial (SI)
  std::vector<double> central;  //!< central differences, one per step of the sweep (SI)
  double best_relative = 0.0;   //!< min over the sweep of |nave - central| / |central|
  double best_absolute = 0.0;   //!< |nave - central| at that step
  double spread = 0.0;          //!< max - min of the central differences over the sweep
  //! best_relative < kAgreement, or (the central differences noise-limited) best_absolute
  //! within their spread
  bool agrees = false;
};

struct PartialCheck {
  static constexpr double kAgreement = 1e-5;  //!< relative agreement asked for
  std::vector<double> relative_steps;         //!< the sweep (FiniteDifferenceOptions steps)
  std::vector<PartialCheckEntry> entries;     //!< every covered entry
  int within_relative = 0;                    //!< entries with best_relative < kAgreement
  int within_spread = 0;                      //!< the others that agree within the spread
  double worst_relative = 0.0;                //!< largest best_relative among within_relative
  int evaluations = 0;                        //!< trajectories of the central differences
};

//! Checks `nave` (StageZeroNavePartials at x) against central differences of the same problem
//! at each relative step (FiniteDifferenceOptions::relative_step, each in (0, 0.1]; `base`
//! gives the threads and executor). Throws std::invalid_argument for a bad step and
//! std::runtime_error if a difference evaluation fails.
PartialCheck CheckNavePartials(const TrajectoryProblem& problem, const Eigen::VectorXd& x,
                               const NavePartials& nave, const std::vector<double>& relative_steps,
                               const FiniteDifferenceOptions& base = {});

}  // namespace titan::targeting
