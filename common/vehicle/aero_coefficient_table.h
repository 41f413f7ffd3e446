#pragma once
// One aerodynamic coefficient over the subset of (Mach, alpha, beta) it depends on: a constant,
// or a 1-, 2- or 3-D GridTable (monotone cubic, clamped at the grid edges), evaluated at the full
// (Mach, alpha, beta) point with its gradient along all three.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/math/grid_table.h"

namespace titan::vehicle {

//! The aerodynamic table axes, in the order of the long-format CSV files.
enum AeroAxis : int { kMach = 0, kAlpha = 1, kBeta = 2 };

//! "mach", "alpha", "beta".
const char* AeroAxisName(int axis);

//! Value of a coefficient with its partial derivatives.
struct AeroValue {
  double value = 0.0;    //!< coefficient [-] (cp stations [m])
  double d_mach = 0.0;   //!< per unit Mach
  double d_alpha = 0.0;  //!< per rad
  double d_beta = 0.0;   //!< per rad
};

//! Where a (Mach, alpha, beta) query lies on a coefficient table's grid
//! (AeroCoefficientTable::Locate), to reuse for the tables on the same grid. Only the member of
//! the table's dimension is filled.
struct AeroLocation {
  math::GridLocation<1> one;
  math::GridLocation<2> two;
  math::GridLocation<3> three;
};

//! How far a table's interpolant is from sequential PCHIP of the same data
//! (AeroCoefficientTable::DifferenceFromSequentialPchip).
struct InterpolantDifference {
  int points = 0;              //!< points compared: 3^N per cell, at t = 1/4, 1/2, 3/4 of each axis
  double largest = 0.0;        //!< largest |difference| there [the coefficient's unit]
  double value_range = 0.0;    //!< max - min of the table's node values [the coefficient's unit]
  std::array<double, 3> at{};  //!< (mach, alpha [rad], beta [rad]) of the largest (axes used)
};

//! A coefficient depending on a subset of the axes; immutable, allocation-free queries.
class AeroCoefficientTable {
 public:
  //! A constant (depends on no axis).
  explicit AeroCoefficientTable(std::string name, double constant);
  //! A table over `axes` (1 to 3 distinct AeroAxis values, strictly increasing, e.g. {kAlpha,
  //! kBeta}); grid[k] are the coordinates of axes[k] (Mach [-], alpha and beta [rad]); values
  //! row-major, last axis fastest (GridTable's layout). Throws std::invalid_argument naming the
  //! coefficient and the rule broken.
  AeroCoefficientTable(std::string name, std::vector<int> axes,
                       std::vector<std::vector<double>> grid, std::vector<double> values);

  //! Value and partial derivatives at (mach, alpha [rad], beta [rad]); coordinates outside the
  //! grid are clamped to it (partial derivative along that axis zero).
  AeroValue Evaluate(double mach, double alpha, double beta) const;
  //! The value alone, bit for bit Evaluate(mach, alpha, beta).value.
  double Value(double mach, double alpha, double beta) const;
  //! Where (mach, alpha [rad], beta [rad]) lies on the grid, into location (nothing for a
  //! constant), for ValueAt of this table or of one with SameGrid; errors as Evaluate.
  void Locate(double mach, double alpha, double beta, AeroLocation& location) const;
  //! The value at a location from Locate of this table or of a table with SameGrid(*this).
  double ValueAt(const AeroLocation& location) const;
  //! Locate with the weights of the partials as well, for EvaluateAt.
  void LocateWithGradient(double mach, double alpha, double beta, AeroLocation& location) const;
  //! Value and partials at a location from LocateWithGradient of this table or of a table with
  //! SameGrid(*this); bit for bit Evaluate.
  AeroValue EvaluateAt(const AeroLocation& location) const;
  //! True if both are tables (not constants) over the same axes with the same grid.
  bool SameGrid(const AeroCoefficientTable& other) const;
  //! Over the inside of every cell, how far this table's interpolant (the cubic Hermite cells
  //! of two and three axes) is from the sequential PCHIP of the same data; zero points for a
  //! constant or a one-axis table (PCHIP itself).
  InterpolantDifference DifferenceFromSequentialPchip() const;

  const std::string& name() const { return name_; }
  //! The axes it depends on (empty for a constant).
  const std::vector<int>& axes() const { return axes_; }

 private:
  // Locate (kGradient false) or LocateWithGradient.
  template <bool kGradient>
  void LocateOn(double mach, double alpha, double beta, AeroLocation& location) const;

  std::string name_;
  std::vector<int> axes_;
  double constant_ = 0.0;
  std::optional<math::Table1> table1_;
  std::optional<math::Table2> table2_;
  std::optional<math::Table3> table3_;
};

}  // namespace titan::vehicle
