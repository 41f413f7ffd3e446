#pragma once
// Mass properties (centre of gravity and inertia tensor) of one configuration against its gross
// mass, as polynomial curve fits of a table (the paper's "Curve Fit" section and Table 2, rows
// "Stage 0, x_cg / I_xx / I_yz"), with their derivatives with respect to mass so that the
// inertia-rate term of the rotational equation (5) is dI/dt = dI/dm * dm/dt.
//
// Conventions: cg_B is the position of the centre of gravity from the vehicle reference point O_R
// (core centreline at the stage I nozzle exit plane) in body axes (X_B forward, Y_B right, Z_B
// down). inertia_B is the inertia TENSOR about the cg in body axes: diagonal I_xx = integral of
// (y^2 + z^2) dm etc., off-diagonal I_xy = -integral of x y dm etc. (so a positive-definite
// symmetric matrix usable directly in h = I w).

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "common/math/fit_report.h"
#include "common/math/polynomial_fit.h"

namespace titan::vehicle {

//! Mass properties at one gross mass, with derivatives with respect to that mass.
struct MassProperties {
  double mass = 0.0;                                           //!< [kg] gross mass asked for
  Eigen::Vector3d cg_B = Eigen::Vector3d::Zero();              //!< [m] from O_R, body axes
  Eigen::Matrix3d inertia_B = Eigen::Matrix3d::Zero();         //!< [kg m^2] about the cg
  Eigen::Vector3d d_cg_d_mass = Eigen::Vector3d::Zero();       //!< [m/kg]
  Eigen::Matrix3d d_inertia_d_mass = Eigen::Matrix3d::Zero();  //!< [m^2] (kg m^2 per kg)
};

//! The fitted columns of a mass-properties table, in this order.
enum MassPropertyColumn : int {
  kXcg = 0,  //!< x_cg [m]
  kYcg,      //!< y_cg [m]
  kZcg,      //!< z_cg [m]
  kIxx,      //!< [kg m^2]
  kIyy,
  kIzz,
  kIxy,  //!< tensor element, -integral x y dm
  kIxz,
  kIyz,
  kMassPropertyColumnCount,
};

//! The column names of the mass-properties CSV files without their unit suffix ("x_cg", ...,
//! "iyz"), indexed by MassPropertyColumn.
const char* MassPropertyColumnName(int column);

//! A payload whose mass differs from the one the table was built with: the difference is added
//! (or removed) as a body of mass delta_mass at cg_B with inertia delta_mass * diag(k^2) about
//! its own cg (the payload's radii of gyration), so the payload can be calibrated without
//! regenerating the tables.
struct PayloadCorrection {
  double delta_mass = 0.0;                                      //!< [kg] mass - table mass
  Eigen::Vector3d cg_B = Eigen::Vector3d::Zero();               //!< [m] payload cg
  Eigen::Vector3d radii_of_gyration = Eigen::Vector3d::Zero();  //!< [m] principal, B axes
};

//! Polynomial fits of one configuration's mass properties; immutable, allocation-free queries.
class MassPropertiesModel {
 public:
  //! fits[k] and reports[k] per MassPropertyColumn (kMassPropertyColumnCount each), all over
  //! the table's mass range [mass_min, mass_max] (kg, 0 < mass_min < mass_max); payload values
  //! finite. Throws std::invalid_argument naming the model and the rule broken.
  MassPropertiesModel(std::string name, std::vector<math::Polynomial> fits,
                      std::vector<math::FitReport> reports, double mass_min, double mass_max,
                      const PayloadCorrection& payload = {});

  //! Mass properties at gross mass [kg]. The table part is evaluated at mass - delta_mass,
  //! clamped to [mass_min, mass_max] (outside the range it is held at the end value with zero
  //! derivative); then the payload correction is combined exactly (parallel-axis theorem) with
  //! its exact derivatives. Throws std::invalid_argument if mass is not finite or the table
  //! part would be at or below zero mass.
  MassProperties Evaluate(double mass) const;
  //! Evaluate's checks of mass alone (it throws as Evaluate does), for callers that form the
  //! properties themselves.
  void CheckMass(double mass) const;

  const std::string& name() const { return name_; }
  //! Fit of column k (MassPropertyColumn) against the table mass [kg].
  const math::Polynomial& fit(int column) const { return fits_[static_cast<std::size_t>(column)]; }
  const math::FitReport& report(int column) const {
    return reports_[static_cast<std::size_t>(column)];
  }
  double mass_min() const { return mass_min_; }  //!< [kg] of the table (without correction)
  double mass_max() const { return mass_max_; }  //!< [kg]
  const PayloadCorrection& payload_correction() const { return payload_; }

 private:
  std::string name_;
  std::vector<math::Polynomial> fits_;
  std::vector<math::FitReport> reports_;
  double mass_min_;
  double mass_max_;
  PayloadCorrection payload_;
  //! The fits laid out for evaluating every column in one Horner loop (independent sums the
  //! processor overlaps): coefficient k of column c at horner_[k * kMassPropertyColumnCount + c],
  //! zero above a column's degree (a leading zero leaves Horner's sums exactly as they start),
  //! and per column the fit's scaled-x range [kg].
  std::vector<double> horner_;
  std::size_t horner_terms_ = 0;
  std::array<double, kMassPropertyColumnCount> fit_x_min_{};
  std::array<double, kMassPropertyColumnCount> fit_x_max_{};
};

}  // namespace titan::vehicle
