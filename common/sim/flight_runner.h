#pragma once
// The part of a flight run that the 3-DOF and 6-DOF flights share: the event sequence with the
// options' integrator (RKL3/RK4 or CVODES), a runtime failure (step limit, integrator error)
// turned into an incomplete result with its message, and the result's events, step counts,
// POI sample, completion, message, cutoff mass and margin.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/mission/mission.h"
#include "common/sim/ascent_modes.h"
#include "common/sim/event_sequencer.h"
#include "common/sim/flight3dof.h"

namespace titan::sim {

//! Flies `flight` (a HybridSystem with InitialState(t0), Sample(t, x), modes() and
//! max_q_at_event()) from go-inertial through `specs`, calling observe(t, x) at step ends, and
//! completes *result (whose loads and history the observer fills).
//! A listener (the fixed-step integrators only) follows every step (sim/tangent_tracker.h).
template <typename Flight, typename Observe>
void RunFlight(const mission::Mission& mission, const FlightOptions& options, Flight& flight,
               const std::vector<EventSpec>& specs, Observe&& observe, FlightResult* result,
               SequenceListener* listener = nullptr) {
  const double t0 = mission.event(mission::EventId::kGoInertial).time;
  if (listener != nullptr && options.use_cvodes) {
    throw std::invalid_argument(
        "FlightOptions.use_cvodes: the variational pass follows the fixed-step integrators only");
  }
  SequenceResult run;
  try {
    run = options.use_cvodes ? RunSequence(options.cvodes, flight, t0, flight.InitialState(t0),
                                           specs, options.t_max, observe)
                             : RunSequence(options.integrator, flight, t0, flight.InitialState(t0),
                                           specs, options.t_max, observe, listener);
  } catch (const std::runtime_error& e) {
    result->completed = false;
    result->message = e.what();
    return;
  }
  for (const auto& e : run.events) result->events.push_back({e.name, e.t});
  result->max_dynamic_pressure = std::max(result->max_dynamic_pressure, flight.max_q_at_event());
  result->steps = run.steps;
  result->derivative_evaluations = run.derivative_evaluations;
  result->poi = flight.Sample(run.t, run.x);
  const std::string failure = flight.modes().guidance_failure();
  result->completed = run.terminated && failure.empty();
  if (!run.terminated) {
    result->message =
        "the flight did not reach upper-stage separation by t = " + std::to_string(run.t) + " s";
  }
  if (!failure.empty()) result->message = failure;
  // Without a guidance cutoff (a flight that starved or lost its guidance) the mass where it
  // ended stands for the cutoff mass: the margin is then at most minus the reserve, not minus
  // the whole burnout mass; a stage II that starved also owes the propellant its missing speed
  // would have needed (AscentModes::shortfall_mass).
  result->cutoff_mass =
      flight.modes().cutoff_mass() > 0.0 ? flight.modes().cutoff_mass() : run.x[kMassIndex];
  result->margin =
      mission.propellant_margin().Margin(result->cutoff_mass) - flight.modes().shortfall_mass();
}

}  // namespace titan::sim
