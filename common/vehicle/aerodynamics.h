#pragma once
// Aerodynamic force and moment coefficients of one configuration against Mach, angle of attack
// and sideslip, with partial derivatives (for the variational equations), and the loads they
// give.
//
// Conventions (body axes X_B forward, Y_B right, Z_B down; alpha, beta as in air_angles.h):
//   force  F_B = q S (-C_A, C_Y, -C_N):  C_A > 0 pushes aft; C_N > 0 pushes along -Z_B ("up"),
//          and is positive for positive alpha; C_Y > 0 pushes along +Y_B and is negative for
//          positive beta (the side force opposes the sideslip);
//   moment M_B = q S L (C_l, C_m, C_n) about the moment reference point (MRP): roll about X_B,
//          pitch about Y_B (positive nose up), yaw about Z_B (positive nose right);
//   centre of pressure: x_cp_normal is the X_B station (from O_R) where the normal force acts,
//          C_m = C_N (x_cp_normal - x_MRP) / L, and x_cp_side the station of the side force,
//          C_n = C_Y (x_cp_side - x_MRP) / L (both defined as limits where the force is zero).
//          A cp ahead of (greater x than) the cg is statically unstable.
// q is the dynamic pressure [Pa], S the reference area [m^2], L the reference length [m].

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "common/vehicle/aero_coefficient_table.h"

namespace titan::vehicle {

//! The coefficients of an aerodynamics table, in the order of the CSV columns.
enum AeroCoefficientId : int {
  kAxialForce = 0,  //!< c_axial, C_A
  kSideForce,       //!< c_side, C_Y
  kNormalForce,     //!< c_normal, C_N
  kRollMoment,      //!< c_roll, C_l
  kPitchMoment,     //!< c_pitch, C_m
  kYawMoment,       //!< c_yaw, C_n
  kCpNormal,        //!< x_cp_normal [m]
  kCpSide,          //!< x_cp_side [m]
  kAeroCoefficientCount,
};

//! The CSV column name of a coefficient without unit suffix ("c_axial", ..., "x_cp_side").
const char* AeroCoefficientName(int id);

//! Reference quantities of a table.
struct AeroReference {
  double area = 0.0;                                                   //!< [m^2] S
  double length = 0.0;                                                 //!< [m] L
  Eigen::Vector3d moment_reference_point_B = Eigen::Vector3d::Zero();  //!< [m] from O_R
};

//! All coefficients at one (Mach, alpha, beta), each with its partial derivatives.
struct AeroCoefficients {
  AeroValue axial;        //!< C_A [-]
  AeroValue side;         //!< C_Y [-]
  AeroValue normal;       //!< C_N [-]
  AeroValue roll;         //!< C_l [-]
  AeroValue pitch;        //!< C_m [-] about the MRP
  AeroValue yaw;          //!< C_n [-] about the MRP
  AeroValue x_cp_normal;  //!< [m] from O_R
  AeroValue x_cp_side;    //!< [m] from O_R

  //! By AeroCoefficientId.
  const AeroValue& operator[](int id) const;
};

//! Aerodynamic force and moment at one instant.
struct AeroLoads {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();      //!< [N]
  Eigen::Vector3d moment_cg_B = Eigen::Vector3d::Zero();  //!< [N m] about the cg
};

//! One configuration's aerodynamics; immutable, allocation-free queries.
class AerodynamicsModel {
 public:
  //! tables[k] per AeroCoefficientId (kAeroCoefficientCount); reference area and length > 0,
  //! MRP finite. Throws std::invalid_argument naming the model and the rule broken.
  AerodynamicsModel(std::string name, const AeroReference& reference,
                    std::vector<AeroCoefficientTable> tables);

  //! All coefficients and partials at (mach [-], alpha [rad], beta [rad]); outside the grid
  //! each coordinate is clamped to it (partial along it zero).
  AeroCoefficients Evaluate(double mach, double alpha, double beta) const;
  //! Only the force coefficients (axial, side, normal; the others left zero), for the 3-DOF
  //! flight, which has no use for the moments.
  AeroCoefficients EvaluateForces(double mach, double alpha, double beta) const;
  //! The force and moment coefficients with their partials (the centres of pressure left
  //! zero), bit for bit those of Evaluate: what Loads reads.
  AeroCoefficients EvaluateLoads(double mach, double alpha, double beta) const;
  //! The values alone (partials zero) of the force coefficients (axial, side, normal; the
  //! others zero), bit for bit those of EvaluateForces: for the 3-DOF flight, which reads no
  //! partial. Tables on the same grid share the location of the query.
  AeroCoefficients ForceValues(double mach, double alpha, double beta) const {
    return Values(kRollMoment, mach, alpha, beta);
  }
  //! The values alone (partials zero) of the force and moment coefficients (axial to yaw; the
  //! cp stations zero), bit for bit those of Evaluate: all that Loads reads.
  AeroCoefficients LoadValues(double mach, double alpha, double beta) const {
    return Values(kCpNormal, mach, alpha, beta);
  }

  //! Force and moment about cg_B [m] at dynamic pressure q [Pa]: F_B = q S (-C_A, C_Y, -C_N),
  //! M_cg = q S L (C_l, C_m, C_n) + (r_MRP - r_cg) x F_B.
  AeroLoads Loads(const AeroCoefficients& c, double dynamic_pressure,
                  const Eigen::Vector3d& cg_B) const;

  const std::string& name() const { return name_; }
  const AeroReference& reference() const { return reference_; }
  const AeroCoefficientTable& table(int id) const { return tables_[static_cast<std::size_t>(id)]; }

 private:
  // Values of the coefficients with id below count, partials zero.
  AeroCoefficients Values(int count, double mach, double alpha, double beta) const;
  // Values and partials of the coefficients with id below count (the others zero), tables on
  // the same grid sharing the location of the query.
  AeroCoefficients Partials(int count, double mach, double alpha, double beta) const;
  // Values (kPartials false) or Partials.
  template <bool kPartials>
  AeroCoefficients Gather(int count, double mach, double alpha, double beta) const;

  std::string name_;
  AeroReference reference_;
  std::vector<AeroCoefficientTable> tables_;
  //! Per coefficient, the first coefficient (itself if none before) whose table has the same
  //! grid: where its query is located.
  std::array<int, kAeroCoefficientCount> location_of_{};
};

}  // namespace titan::vehicle
