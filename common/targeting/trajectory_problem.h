#pragma once
// The trajectory optimisation problem of a mission: its targeting spec's controls flown in the
// 6-DOF (or 3-DOF) flight with a wind, the constraints measured on the flight, the stage II
// propellant margin as the objective (maximised). Thread-safe: every evaluation flies its own
// flight; the mission, wind and autopilot schedule are shared read-only.

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "common/environment/wind_profile.h"
#include "common/gnc/autopilot.h"
#include "common/mission/mission.h"
#include "common/sim/flight3dof.h"
#include "common/targeting/problem.h"
#include "common/targeting/targeting_spec.h"

namespace titan::targeting {

enum class FlightModel { k6Dof, k3Dof };

//! "6dof" or "3dof".
const char* FlightModelName(FlightModel model);

//! The constraint values of a flight (spec order, SI). Throws std::invalid_argument if the
//! flight lacks what a constraint needs (a history for the load-relief aggregates, the SRM
//! separation sample).
Eigen::VectorXd ConstraintValues(const TargetingSpec& spec, const mission::Mission& mission,
                                 const sim::FlightResult& flight);

//! `options` with the controls x (SI, spec order) applied: the stage 0 steering, the stage I
//! aim and the stage II cutoff that the flight flies instead of the mission's (the ideal load
//! relief of the classical form is the caller's: TrajectoryProblem sets it for 3-DOF).
sim::FlightOptions WithControls(const TargetingSpec& spec, const mission::Mission& mission,
                                const Eigen::VectorXd& x, sim::FlightOptions options);

class TrajectoryProblem final : public Problem {
 public:
  //! All references must outlive the problem; wind may be null (calm), autopilot is used in
  //! 6-DOF (null: designed once here). options: the flights' integrator and guidance options
  //! (their steering and stage I aim are replaced by the controls).
  TrajectoryProblem(const mission::Mission& mission, const TargetingSpec& spec,
                    const environment::WindProfile* wind, FlightModel model,
                    const sim::FlightOptions& options = {},
                    const gnc::AutopilotSchedule* autopilot = nullptr);

  const std::vector<ControlInfo>& controls() const override { return controls_; }
  const std::vector<ConstraintInfo>& constraints() const override { return constraints_; }
  //! Objective: the stage II propellant margin [kg]. A flight that reached stage II but not its
  //! cutoff is measured where it ended (message set, ok true); one that ended earlier is an
  //! evaluation with ok = false and the flight's message.
  Evaluation Evaluate(const Eigen::VectorXd& x) const override;

  //! The flight of controls x (SI, spec order), with its history.
  sim::FlightResult Fly(const Eigen::VectorXd& x) const;
  //! The mission's own controls.
  Eigen::VectorXd Seed() const;
  const TargetingSpec& spec() const { return spec_; }
  FlightModel model() const { return model_; }
  const mission::Mission& mission() const { return mission_; }
  const environment::WindProfile* wind() const { return wind_; }
  //! The flights' options (without the controls).
  const sim::FlightOptions& options() const { return options_; }
  //! The autopilot schedule of the 6-DOF flights (null in 3-DOF).
  const gnc::AutopilotSchedule* autopilot() const { return autopilot_; }

 private:
  const mission::Mission& mission_;
  TargetingSpec spec_;
  const environment::WindProfile* wind_;
  FlightModel model_;
  sim::FlightOptions options_;
  gnc::AutopilotSchedule designed_;
  const gnc::AutopilotSchedule* autopilot_;
  std::vector<ControlInfo> controls_;
  std::vector<ConstraintInfo> constraints_;
};

}  // namespace titan::targeting
