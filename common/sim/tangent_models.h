#pragma once
// The models of the equations of motion in jets (sim/tangent.h), for the variational pass:
// each gives the same value as its double counterpart and the exact derivative of that value.
// Where the double model already gives analytic partials (curve fits, tables, gravity) the jet
// is lifted from them (math::Lift); short formulas are written out in jets.
// The altitude slopes of density and wind that the max-q condition reads take their own
// altitude derivatives from AtmosphereFit::DensityCurvature and WindProfile::Curvature.

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "common/environment/atmosphere_fit.h"
#include "common/environment/wind_profile.h"
#include "common/gnc/open_loop_steering.h"
#include "common/sim/tangent.h"
#include "common/vehicle/aerodynamics.h"
#include "common/vehicle/liquid_engine.h"

namespace titan::sim {

//! A seed on a parameter of the stage 0 open-loop rate schedule (gnc::OpenLoopSchedule as built
//! by mission::Stage0Steering::Schedule: segment 0 is the roll, k the k-th pitch-yaw segment).
struct OpenLoopSeed {
  std::size_t segment = 0;    //!< schedule segment
  bool acceleration = false;  //!< wdot_k (true) or w_k (false)
  int axis = 0;               //!< 0 roll, 1 pitch, 2 yaw
  int direction = 0;          //!< jet direction in [0, the pass's width)
};

//! The open-loop schedule's commanded rate in jets: its rates and accelerations as constants
//! plus the seeds.
template <int W>
class OpenLoopRateJets {
 public:
  //! Seeds already checked (TangentSeeds::Validate).
  OpenLoopRateJets(const gnc::OpenLoopSchedule& schedule, const std::vector<OpenLoopSeed>& seeds);
  //! gnc::OpenLoopSchedule::CommandedRate(t, phase_time) in jets [rad/s].
  TangentVector3<W> Rate(const TangentScalar<W>& t, double phase_time) const;

 private:
  const gnc::OpenLoopSchedule& schedule_;
  std::vector<TangentVector3<W>> rate_;   // [rad/s] jets of w_k
  std::vector<TangentVector3<W>> accel_;  // [rad/s^2] jets of wdot_k
};

//! Jets of an initial state: values x0, derivatives the rows of dx0_ds (x0.size() x
//! W; empty: none).
template <int W>
TangentVector<W> InitialJets(const Eigen::VectorXd& x0, const Eigen::MatrixXd& dx0_ds);

//! R(q) of math::RotationMatrix (the homogeneous quadratic form) in jets.
template <int W>
TangentMatrix3<W> TangentRotationMatrix(const TangentVector4<W>& q);
//! math::QuaternionRate in jets.
template <int W>
TangentVector4<W> TangentQuaternionRate(const TangentVector4<W>& q, const TangentVector3<W>& w,
                                        double stabilisation_gain);
//! environment::GravityAcceleration in jets (lifted with GravityJacobian).
template <int W>
TangentVector3<W> TangentGravity(const TangentVector3<W>& r);
//! R_IE(theta) in jets.
template <int W>
TangentMatrix3<W> TangentRotationInertialFromEarthFixed(const TangentScalar<W>& theta);

//! The air data the equations of motion read (dynamics::AirData), in jets.
template <int W>
struct TangentAirData {
  TangentScalar<W> height;            //!< geodetic [m]
  TangentScalar<W> pressure;          //!< [Pa]
  TangentScalar<W> density;           //!< [kg/m^3]
  TangentScalar<W> speed_of_sound;    //!< [m/s]
  TangentScalar<W> ddensity_dh;       //!< [kg/m^4]
  TangentVector3<W> dwind_dh_L;       //!< [1/s]
  TangentMatrix3<W> R_IL;             //!< local NED at the vehicle to I
  TangentVector3<W> v_air_I;          //!< [m/s]
  TangentVector3<W> v_air_B;          //!< [m/s]
  TangentScalar<W> airspeed;          //!< [m/s]
  TangentScalar<W> mach;              //!< [-]
  TangentScalar<W> dynamic_pressure;  //!< [Pa]
  TangentScalar<W> alpha;             //!< [rad]
  TangentScalar<W> beta;              //!< [rad]
  //! Above the atmosphere's top, as dynamics::AirData::above_top: height the bound |p_I| - a,
  //! v_air_I = v_I - w x p_I, v_air_B and airspeed in jets; everything else 0 (R_IL identity).
  //! Exact: above the top density and pressure are 0 with all their derivatives.
  bool above_top = false;
};

//! dynamics::ComputeAirData in jets (the geodetic height and the local frame lifted with their
//! exact gradients: the ellipsoid normal, and north / (M + h), east / ((N + h) cos(lat))), with
//! its shortcut above the atmosphere's top (the same test on the values).
template <int W>
TangentAirData<W> ComputeTangentAirData(const TangentVector3<W>& p_I, const TangentVector3<W>& v_I,
                                        const TangentMatrix3<W>& R_IB,
                                        const TangentScalar<W>& earth_angle,
                                        const environment::AtmosphereFit& atmosphere,
                                        const environment::WindProfile* wind);

//! Thrust and flow of an engine in jets, from its EngineThrust partials: t_since the time since
//! ignition (solid motors), pressure the ambient pressure.
template <int W>
struct TangentThrust {
  TangentScalar<W> thrust;  //!< [N]
  TangentScalar<W> flow;    //!< [kg/s]
};
template <int W>
TangentThrust<W> LiftThrust(const vehicle::EngineThrust& f, const TangentScalar<W>& t_since,
                            const TangentScalar<W>& pressure);

//! The force coefficients (axial, side, normal) of AerodynamicsModel::EvaluateForces in jets.
template <int W>
struct TangentForceCoefficients {
  TangentScalar<W> axial, side, normal;
};
template <int W>
TangentForceCoefficients<W> TangentForceCoefficientsAt(const vehicle::AerodynamicsModel& model,
                                                       const TangentScalar<W>& mach,
                                                       const TangentScalar<W>& alpha,
                                                       const TangentScalar<W>& beta);

//! What a flight's equations of motion give at one (t, x) in jets (both flights' evaluations).
template <int W>
struct TangentEvaluation {
  TangentVector<W> xdot;
  TangentAirData<W> air;
  TangentScalar<W> thrust;        //!< [N]
  TangentScalar<W> sensed_axial;  //!< [m/s^2]
  TangentScalar<W> weight;        //!< [N]
};

//! The flights' shared conditions in jets from their evaluation e at (t, x): liftoff,
//! axial_acceleration (less staging_threshold [m/s^2]), heating (less heating_threshold
//! [W/m^2]), ground, and otherwise max_q.
template <int W>
TangentScalar<W> TangentFlightCondition(std::string_view name, const TangentVector<W>& x,
                                        const TangentEvaluation<W>& e, double staging_threshold,
                                        double heating_threshold);

//! sim::MaxQCondition in jets.
template <int W>
TangentScalar<W> TangentMaxQCondition(const TangentVector3<W>& p_I, const TangentVector3<W>& v_I,
                                      const TangentVector3<W>& a_I, const TangentAirData<W>& air);

}  // namespace titan::sim
