#pragma once
// The runs behind titan-top's figures, from titan::core: 6-DOF flights with their time
// histories, the mission's load limits, and a finite-difference optimisation's iteration history.

#include <functional>
#include <string>
#include <vector>

#include "client/plot_figures.h"
#include "client/plot_inputs.h"
#include "common/environment/wind_profile.h"
#include "common/mission/mission.h"
#include "common/targeting/solver.h"

namespace titan::client {

//! The reference flight of the step comparison: "cvodes" (the tight CVODES reference) or an
//! RKL3 step in seconds (e.g. "0.04", the paper's POST step). Throws std::invalid_argument
//! naming the option and the value otherwise.
struct ReferenceIntegrator {
  bool cvodes = true;
  double step_s = 0.0;  //!< [s] RKL3 step when not cvodes
  std::string label;    //!< legend text, e.g. "CVODES reference"
};
ReferenceIntegrator ParseReference(const std::string& text);

//! The mission flown in 6-DOF with RKL3 at step_s, its history labelled "6-DOF, RKL3 <step> s".
//! Throws std::runtime_error with the flight's message if it does not reach orbit.
RunTable Fly6DofHistory(const mission::Mission& mission, const environment::WindProfile* wind,
                        double step_s);

//! The same with the reference integrator.
RunTable Fly6DofReferenceHistory(const mission::Mission& mission,
                                 const environment::WindProfile* wind,
                                 const ReferenceIntegrator& reference);

//! The mission's q_alpha and q_beta constraints (loads form; their upper limits in psf deg)
//! over load relief (load_relief_start to load_relief_end).
LoadLimits MissionLoadLimits(const mission::Mission& mission);

//! A 6-DOF optimisation of the mission (loads form, SQP, the options' finite differences and
//! limits, or with `nave` the NAVE partials with those differences where they do not cover a
//! point) from the mission's controls, its iteration history labelled `label`; progress (if
//! set) is called after every iteration. *summary (if not null) receives the solver summary.
RunTable OptimiseHistory(const mission::Mission& mission, const environment::WindProfile* wind,
                         targeting::SolverOptions options, const std::string& label,
                         targeting::SolverSummary* summary = nullptr, bool nave = false);

}  // namespace titan::client
