#pragma once
// The vehicle models of the 6-DOF equations of motion in jets (sim/tangent.h): mass
// properties, aerodynamic loads, the engines' thrust and the thrust loads for the autopilot's
// channel commands. Each gives its double counterpart's value to rounding and the exact
// derivative of that value (tables and fits through their analytic partials; the mass
// properties' mass slope through the fits' second derivatives).

#include <array>

#include "common/sim/engine_set.h"
#include "common/sim/tangent.h"
#include "common/sim/tangent_models.h"
#include "common/vehicle/aerodynamics.h"
#include "common/vehicle/mass_properties.h"
#include "common/vehicle/vehicle.h"

namespace titan::sim {

//! vehicle::MassProperties in jets.
struct TangentMassProperties {
  TangentVector3 cg_B;              //!< [m]
  TangentMatrix3 inertia_B;         //!< [kg m^2]
  TangentMatrix3 d_inertia_d_mass;  //!< [m^2]
};
//! MassPropertiesModel::Evaluate in jets.
TangentMassProperties TangentMassPropertiesAt(const vehicle::MassPropertiesModel& model,
                                              const TangentScalar& mass);

//! AerodynamicsModel::Loads(Evaluate(mach, alpha, beta), q, cg_B) in jets.
struct TangentAeroLoads {
  TangentVector3 force_B;      //!< [N]
  TangentVector3 moment_cg_B;  //!< [N m]
};
TangentAeroLoads TangentAeroLoadsAt(const vehicle::AerodynamicsModel& model,
                                    const TangentAirData& air, const TangentVector3& cg_B);

//! The engines burning (ActiveEngines) with their thrust in jets.
struct TangentEngineSet {
  EngineSet values;                     //!< the double set (points, limits, mix)
  std::array<TangentScalar, 6> thrust;  //!< [N] per engine
  TangentScalar total_thrust;           //!< [N]
  TangentScalar flow;                   //!< [kg/s]
};
//! ActiveEngines in jets; srm_time is the time since SRM ignition.
TangentEngineSet TangentActiveEngines(const vehicle::Vehicle& vehicle, bool srm,
                                      const TangentScalar& srm_time, bool stage1, bool stage2,
                                      const TangentScalar& p_ambient);

//! ThrustAt's force and moment in jets (no Jacobians: the derivatives are in the jets).
struct TangentThrustLoads {
  TangentVector3 force_B;   //!< [N]
  TangentVector3 moment_B;  //!< [N m] about the cg
};
TangentThrustLoads TangentThrustAt(const TangentEngineSet& set, const TangentVector3& cg_B,
                                   const TangentVector3& c, bool clamp);

//! x = A^-1 b for a symmetric positive definite A in jets: the value by Cholesky, the
//! derivative A0^-1 (db - dA x0).
TangentVector3 TangentSolveSpd(const TangentMatrix3& A, const TangentVector3& b);

}  // namespace titan::sim
