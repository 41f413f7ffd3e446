#pragma once
// The classical flow's step from a 3-DOF optimum to flight parameters. The classical 3-DOF
// optimisation (TargetingForm::kClassical) flies alpha = beta = 0 over load relief by
// construction, so there its attitude is not the open-loop body-rate program (the program's
// rates inside load relief act only over the relief's ramp-in; from load_relief_end the
// program goes on from the relieved attitude). The paper: "the optimized flight parameters,
// such as body rates and target conditions, are transformed into guidance parameters". This is
// that transformation: the pitch and yaw rates (and pitch angular accelerations) of every
// stage 0 segment that ends after load relief starts are fitted, segment after segment from
// the start of the first of them, to the attitude the 3-DOF flight flew, so that the open-loop
// program flown in 6-DOF commands that attitude history.
//
// The fit: the 3-DOF attitude's body-frame rotation from one sample to the next (the rotation
// vector of R_i^T R_i+1) is summed into cumulative pitch and yaw angles; the program's own are
// w (t - a) + wdot (t - a)^2 / 2 (pitch) and r (t - a) (yaw) from the fitted program's value at
// the segment start a (so that the fitted attitude does not drift from one segment to the
// next), fitted by linear least squares over the segment's samples. Cumulative body angles
// ignore that rotations do not commute; the flights here turn mostly about one axis (pitch, by
// tens of degrees, with yaw under a few degrees), and the residual is reported. Only the
// segment quantities that are controls of the spec are fitted; the others keep x's values.

#include <Eigen/Dense>

#include "common/mission/mission.h"
#include "common/sim/flight3dof.h"
#include "common/targeting/targeting_spec.h"

namespace titan::targeting {

struct ClassicalControls {
  Eigen::VectorXd x;             //!< the controls with the fitted ones replaced [SI]
  int segments_fitted = 0;       //!< stage 0 segments refitted
  int clamped = 0;               //!< fitted values clamped to their control's bounds
  double max_pitch_error = 0.0;  //!< [rad] largest |fitted - flown| cumulative pitch angle
  double max_yaw_error = 0.0;    //!< [rad] the same for yaw
};

//! The controls x (SI, spec order) with the open-loop rates of the segments from load relief on
//! refitted to `flight`'s attitude (a 3-DOF flight of x with its history, normally the
//! classical form's). Throws std::invalid_argument if the flight has no history, or no samples
//! in a segment to fit.
ClassicalControls FitOpenLoopControls(const TargetingSpec& spec, const mission::Mission& mission,
                                      const sim::FlightResult& flight, const Eigen::VectorXd& x);

}  // namespace titan::targeting
