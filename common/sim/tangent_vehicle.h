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
template <int W>
struct TangentMassProperties {
  TangentVector3<W> cg_B;              //!< [m]
  TangentMatrix3<W> inertia_B;         //!< [kg m^2]
  TangentMatrix3<W> d_inertia_d_mass;  //!< [m^2]
};
//! MassPropertiesModel::Evaluate in jets.
template <int W>
TangentMassProperties<W> TangentMassPropertiesAt(const vehicle::MassPropertiesModel& model,
                                                 const TangentScalar<W>& mass);

//! AerodynamicsModel::Loads(Evaluate(mach, alpha, beta), q, cg_B) in jets.
template <int W>
struct TangentAeroLoads {
  TangentVector3<W> force_B;      //!< [N]
  TangentVector3<W> moment_cg_B;  //!< [N m]
};
template <int W>
TangentAeroLoads<W> TangentAeroLoadsAt(const vehicle::AerodynamicsModel& model,
                                       const TangentAirData<W>& air, const TangentVector3<W>& cg_B);

//! The engines burning (ActiveEngines) with their thrust in jets.
template <int W>
struct TangentEngineSet {
  EngineSet values;                        //!< the double set (points, limits, mix)
  std::array<TangentScalar<W>, 6> thrust;  //!< [N] per engine
  TangentScalar<W> total_thrust;           //!< [N]
  TangentScalar<W> flow;                   //!< [kg/s]
};
//! ActiveEngines in jets; srm_time is the time since SRM ignition.
template <int W>
TangentEngineSet<W> TangentActiveEngines(const vehicle::Vehicle& vehicle, bool srm,
                                         const TangentScalar<W>& srm_time, bool stage1, bool stage2,
                                         const TangentScalar<W>& p_ambient);

//! ThrustAt's force and moment in jets (no Jacobians: the derivatives are in the jets).
template <int W>
struct TangentThrustLoads {
  TangentVector3<W> force_B;   //!< [N]
  TangentVector3<W> moment_B;  //!< [N m] about the cg
};
template <int W>
TangentThrustLoads<W> TangentThrustAt(const TangentEngineSet<W>& set, const TangentVector3<W>& cg_B,
                                      const TangentVector3<W>& c, bool clamp);

//! x = A^-1 b for a symmetric positive definite A in jets: the value by Cholesky, the
//! derivative A0^-1 (db - dA x0).
template <int W>
TangentVector3<W> TangentSolveSpd(const TangentMatrix3<W>& A, const TangentVector3<W>& b);

}  // namespace titan::sim
