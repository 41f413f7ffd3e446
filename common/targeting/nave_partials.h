#pragma once
// NAVE partials of a trajectory problem: constraint derivatives from the variational pass of
// the flight (sim/tangent_flight.h), the exact derivative of the discrete RKL3 map, instead of
// 2n + 1 flights of finite differences.
//
// Coverage: every constraint (stage 0's max q, q-alpha and q-beta aggregates and alpha at SRM
// separation; the park-orbit rows at POI) and the objective (the margin, through the cutoff
// mass), with respect to every control: the stage 0 rates, the stage I aim (radius, radius
// rate) and the stage II cutoff's true anomaly (through the stage II aim's radius, radius rate
// and speed): the variational pass follows the whole flight through the closed-loop guidance.
// Not covered (NaN, marked): the POI rows and objective of a flight that missed its cutoff.

#include <Eigen/Dense>
#include <cstddef>
#include <string>
#include <vector>

#include "common/sim/tangent.h"
#include "common/targeting/finite_differences.h"
#include "common/targeting/trajectory_problem.h"

namespace titan::targeting {

struct NavePartials {
  Eigen::VectorXd constraints;         //!< every constraint's value at x (spec order, SI)
  Eigen::MatrixXd jacobian;            //!< d constraint_i / d control_j (SI); NaN if not covered
  double objective = 0.0;              //!< the margin at x [kg]
  Eigen::VectorXd jacobian_objective;  //!< d margin / d control_j [kg / SI]; NaN if not covered
  bool objective_covered = false;
  std::vector<bool> control_covered;     //!< per control
  std::vector<bool> constraint_covered;  //!< per constraint
  int passes = 0;                        //!< flights with a variational pass
  int width = 0;                         //!< the passes' jet width (directions each carries)
  std::string message;                   //!< the flight's message (FlightResult::message)
};

//! Options of ComputeNavePartials.
struct NavePartialsOptions {
  //! true: only the stage 0 rows (max q, q-alpha, q-beta, alpha at SRM separation) against the
  //! stage 0 rate controls, the variational pass stopping after SRM separation (the flight
  //! itself continues without jets); the other rows, the stage I aim columns and the objective
  //! are then not covered. false: the whole flight (every covered row and column).
  bool stage0_only = false;
  //! The threads parallel_for runs the passes on at once (the width's choice); >= 1.
  int threads = 1;
  //! The passes' jet width: sim::kTangentWidth or sim::kWideTangentWidth; 0 (the default)
  //! chooses the cheaper one, ChooseTangentWidth(covered controls, threads) (1 thread without
  //! parallel_for). Every width gives the same partials: each direction is computed apart.
  int width = 0;
};

//! What one pass costs beyond its directions, in directions: measured, the 6-DOF pass of the
//! bundled problem costs about 114 M instructions plus 12.3 M per direction of its width
//! (callgrind, docs/benchmarks.md "The jets' width").
inline constexpr int kNavePassOverhead = 9;

//! The jet width that covers `directions` seed directions, the passes on `threads` threads, in
//! the least wall time by the cost model rounds x (kNavePassOverhead + width), a round being a
//! batch of `threads` passes at once: for the bundled problem's 15 controls the narrow width on
//! two threads (two passes at once) and the wide one on one (one pass instead of two). Throws
//! std::invalid_argument if either is below 1.
int ChooseTangentWidth(int directions, int threads);

//! The NAVE partials of the problem at controls x (SI, spec order), one variational pass of the
//! whole flight (of stage 0 with options.stage0_only) per options.width covered controls,
//! the passes run through parallel_for if given (FiniteDifferenceOptions::ParallelFor; else one
//! after another). Throws std::invalid_argument for an x of the wrong size or bad options,
//! std::runtime_error if a flight does not complete stage 0.
NavePartials ComputeNavePartials(const TrajectoryProblem& problem, const Eigen::VectorXd& x,
                                 const FiniteDifferenceOptions::ParallelFor& parallel_for = {},
                                 const NavePartialsOptions& options = {});

//! One covered entry of a NAVE-against-central-differences check.
struct PartialCheckEntry {
  std::size_t constraint = 0;   //!< spec index; spec.constraints.size() for the objective
  std::size_t control = 0;      //!< spec index
  double nave = 0.0;            //!< NAVE partial (SI)
  std::vector<double> central;  //!< central differences, one per step of the sweep (SI)
  double best_relative = 0.0;   //!< min over the sweep of |nave - central| / |central|
  double best_absolute = 0.0;   //!< |nave - central| at that step
  double spread = 0.0;          //!< max - min of the central differences over the sweep
  //! best_relative < kAgreement, or (the central differences noise-limited) best_absolute
  //! within their spread
  bool agrees = false;
  //! not `agrees`, but best_relative < kLooseAgreement: reported apart, never in the headline
  bool agrees_loosely = false;
};

struct PartialCheck {
  static constexpr double kAgreement = 1e-5;  //!< relative agreement asked for
  //! The looser agreement of the entries reported apart (PartialCheckEntry::agrees_loosely).
  static constexpr double kLooseAgreement = 5e-3;
  std::vector<double> relative_steps;      //!< the sweep (FiniteDifferenceOptions steps)
  std::vector<PartialCheckEntry> entries;  //!< every covered entry
  int within_relative = 0;                 //!< entries with best_relative < kAgreement
  int within_spread = 0;                   //!< the others that agree within the spread
  int within_loose = 0;                    //!< the others within kLooseAgreement (reported apart)
  double worst_loose = 0.0;                //!< largest best_relative among within_loose
  double worst_relative = 0.0;             //!< largest best_relative among within_relative
  int evaluations = 0;                     //!< trajectories of the central differences
};

//! Checks `nave` (ComputeNavePartials at x), the objective's row as the last constraint index
//! (spec.constraints.size()), against central differences of the same problem
//! at each relative step (FiniteDifferenceOptions::relative_step, each in (0, 0.1]; `base`
//! gives the threads and executor). Throws std::invalid_argument for a bad step and
//! std::runtime_error if a difference evaluation fails.
PartialCheck CheckNavePartials(const TrajectoryProblem& problem, const Eigen::VectorXd& x,
                               const NavePartials& nave, const std::vector<double>& relative_steps,
                               const FiniteDifferenceOptions& base = {});

}  // namespace titan::targeting
