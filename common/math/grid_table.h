#pragma once
// Gridded tables in one, two and three dimensions on a rectilinear grid (aerodynamic
// coefficients against Mach, angle of attack and sideslip): multilinear or tensor-product
// monotone cubic (PCHIP) interpolation, returning the value and the exact gradient of the
// interpolant.
//
// Monotone cubic is the tensor product of the 1-D PCHIP of common/math/monotone_cubic.h applied
// sequentially from the last axis to the first: first along the last axis on the grid lines
// around the query, then along the axis before it on those results, and so on. Because PCHIP
// node slopes depend nonlinearly on the data, that order is part of the definition. The node
// slopes along the last axis depend on the data only and are computed once, at construction, by
// MonotoneSlopes; along the other axes they are computed per query from a local stencil (at most
// 4 nodes per axis) by the same rules. The result equals whole-line PCHIP done in that order bit
// for bit.
//
// Gradient: the exact partial derivatives of the interpolant (not finite differences), including
// the dependence of the PCHIP slopes along the earlier axes on the intermediate values. Where the
// interpolant is not differentiable, gradient[k] is the derivative from above along axis k
// (from below at the upper end of an axis). Linear has kinks at knots. Cubic is C1 along axis 0;
// along a later axis it has a kink where two neighbouring intermediate values along an earlier
// axis become equal and the PCHIP slope rule switches branch (two grid lines crossing inside a
// cell, or repeated data at a knot). Exact ties of the whole stencil, as in antisymmetric data
// at zero (side force against sideslip at beta = 0), are smooth and handled exactly.
// A clamped coordinate (OutOfGrid::kClamp, outside the range) has gradient component zero.
//
// Cubic Hermite (kCubicHermite) is the curve-fit form of the same data: at construction every
// node gets the derivatives of the interpolant, the PCHIP node slopes along each axis and, for
// the mixed derivatives, the PCHIP slopes along the earlier axis of the slopes along the later
// (d2f/dx0dx1 = D_0 D_1 f, D_k the MonotoneSlopes of the grid lines along axis k, the last axis
// applied first, as above). A query evaluates the tensor-product cubic Hermite polynomial of its
// cell from the 2^N derivatives at each of the cell's corners: no slope rule at query time, so
// its cost does not grow with the stencil and its gradient is the polynomial's. On every grid
// line (all coordinates but one at nodes) it is the 1-D PCHIP of the data along that line, so
// it keeps their monotonicity along grid lines, and it is exact on multilinear data; inside a
// cell it differs from sequential PCHIP (docs/models.md gives by how much for the bundled
// aerodynamic tables). The node derivatives are shared by the cells that meet at the node, so
// the interpolant is C1 everywhere.
//
// The table is unit-agnostic: the value carries the unit of `values`, axis k the unit of
// axes[k] (SI inside titan::core, e.g. angles in rad), and gradient[k] is value unit per axis-k
// unit.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace titan::math {

//! What a GridTable derives from one axis at construction for its queries (not part of its
//! interface): the interval lengths and their inverses, and an index of equal-width buckets over
//! the axis range for the interval search.
struct GridAxisIndex {
  std::vector<double> h;          //!< x[i+1] - x[i] [axis unit]
  std::vector<double> inv_h;      //!< 1 / h [1 / axis unit]
  double inv_bucket_width = 0.0;  //!< buckets per axis unit
  //! Interval of FindInterval (monotone_cubic.h) at each bucket's lower edge.
  std::vector<std::uint32_t> bucket_interval;
  //! Per node, constants of the derivatives of the PCHIP node slopes: at an interior node
  //! 1 / (W w1) and 1 / (W w2) of the weighted harmonic mean (w1 = 2 h_right + h_left,
  //! w2 = h_right + 2 h_left, W = w1 + w2); at an end node slope_c0 is 1 / (h0 + h1) of the
  //! end-slope formula. Zero where unused (two-node axes).
  std::vector<double> slope_c0;
  std::vector<double> slope_c1;

  //! Builds the index of x (at least 2 strictly increasing finite values).
  explicit GridAxisIndex(const std::vector<double>& x = {0.0, 1.0});
  //! FindInterval(x, xq) for xq in [x.front(), x.back()] (x the axis the index was built from):
  //! a bucket look-up and at most a few steps.
  std::size_t Find(const std::vector<double>& x, double xq) const;
};

//! Where a query coordinate falls on one axis of a GridTable, with the interpolation weights
//! there (part of a GridLocation; filled by the table, not meant to be read). Only the members
//! of the method in use are set, and those of the gradient only by GridTable::Evaluate.
struct GridAxisQuery {
  std::size_t interval;  //!< i: the coordinate lies in [x[i], x[i+1]]
  std::size_t first;     //!< first stencil node
  std::size_t count;     //!< stencil nodes: 2, or 2..4 for cubic on an axis other than the last
  bool clamped;          //!< the coordinate was outside the range (gradient component zero)
  //! Cubic: clamped onto the end node `node`, where the Hermite weights are exactly
  //! (1, 0, 0, 0) or (0, 0, 1, 0): the interpolant along the axis is that node's value (its
  //! slope does not enter), so only that node's line is reduced.
  bool fixed;
  std::size_t node;
  double t;      //!< linear: (x - x[i]) / (x[i+1] - x[i])
  double inv_h;  //!< linear: 1 / (x[i+1] - x[i]) [1 / axis unit]
  //! Cubic: value weights of y[i], d[i], y[i+1], d[i+1] and the weights of the derivative.
  std::array<double, 4> w;
  std::array<double, 4> dw;
  //! Cubic, axis other than the last: lengths of the stencil intervals and their inverses.
  std::array<double, 3> h;
  std::array<double, 3> inv_h_stencil;
  //! Cubic, axis other than the last: grid constants of the slope derivatives at the
  //! interval's two nodes (GridAxisIndex::slope_c0 and slope_c1).
  std::array<double, 2> slope_c0;
  std::array<double, 2> slope_c1;
};

//! Where a query point lies on a table's grid (GridTable::Locate): reused to evaluate several
//! tables on the same grid at one point (GridTable::ValueAt). No member initialisers: filled
//! by Locate, and zeroing it on every query would cost more than the search.
template <int N>
struct GridLocation {
  std::array<GridAxisQuery, N> axis;
};

//! Interpolation scheme of a GridTable.
enum class GridInterpolation {
  kLinear,  //!< multilinear (tensor product of 1-D linear); continuous, kinks at knots
  //! tensor product of 1-D PCHIP, last axis first; continuous, C1 along axis 0, and C1 along
  //! the other axes except where intermediate lines cross (see the file comment)
  kMonotoneCubic,
  //! tensor-product cubic Hermite on each cell from node derivatives fitted once to the data
  //! (see the file comment); C1 everywhere, 1-D PCHIP along every grid line
  kCubicHermite,
};

//! What a GridTable does with a query coordinate outside its axis range.
enum class OutOfGrid {
  kClamp,  //!< clamp the coordinate to the axis range; gradient component along it is zero
  kThrow,  //!< throw std::out_of_range naming the table, the axis, the value and the range
};

//! Value and gradient of a table at one point.
template <int N>
struct GridResult {
  double value = 0.0;                //!< interpolated value [unit of the table's values]
  std::array<double, N> gradient{};  //!< d value / d point[k] [value unit / axis-k unit]
};

//! Table of values on an N-dimensional rectilinear grid (N = 1, 2, 3), immutable once built.
template <int N>
class GridTable {
  static_assert(N >= 1 && N <= 3, "GridTable supports 1, 2 and 3 dimensions");

 public:
  //! Builds the table. axes[k] are the grid coordinates of axis k (at least 2, finite,
  //! strictly increasing); values are row-major with the last axis fastest, so node
  //! (i0, ..., i{N-1}) is values[sum_k ik * stride_k]; all finite. axis_names label the axes
  //! in error messages (an empty name falls back to the axis index). Throws
  //! std::invalid_argument naming the table, the axis, the index and the rule broken. Monotone
  //! cubic tables also store the last-axis node slopes (memory twice the values), cubic Hermite
  //! tables the 2^N node derivatives (memory 2^N times the values).
  GridTable(std::string name, std::array<std::vector<double>, N> axes, std::vector<double> values,
            GridInterpolation method = GridInterpolation::kMonotoneCubic,
            OutOfGrid policy = OutOfGrid::kClamp, std::array<std::string, N> axis_names = {});

  //! Value and exact gradient of the interpolant at point (point[k] on axis k); see the file
  //! comment for the gradient at kinks. Allocation-free. Out of range: see OutOfGrid (the range
  //! is closed). A NaN coordinate throws std::invalid_argument naming the table and the axis.
  GridResult<N> Evaluate(const std::array<double, N>& point) const;
  //! The value alone, bit for bit Evaluate(point).value, without the gradient's arithmetic.
  double Value(const std::array<double, N>& point) const;
  //! Where point lies on the grid, into location, for ValueAt of this table or of any table
  //! with SameGrid: the out-of-range policy and the NaN check of this table apply (same errors
  //! as Evaluate).
  void Locate(const std::array<double, N>& point, GridLocation<N>& location) const;
  //! The value at a location found by Locate of this table or of a table with SameGrid(*this)
  //! (a location from another grid gives a meaningless value); bit for bit Evaluate's value.
  double ValueAt(const GridLocation<N>& location) const;
  //! Locate with the weights of the gradient as well, for EvaluateAt.
  void LocateWithGradient(const std::array<double, N>& point, GridLocation<N>& location) const;
  //! Value and gradient at a location found by LocateWithGradient of this table or of a table
  //! with SameGrid(*this); bit for bit Evaluate.
  GridResult<N> EvaluateAt(const GridLocation<N>& location) const;
  //! True if other has the same axes (coordinates equal), interpolation and out-of-range
  //! policy, so that their locations are interchangeable.
  bool SameGrid(const GridTable& other) const {
    return axes_ == other.axes_ && method_ == other.method_ && policy_ == other.policy_;
  }

  const std::string& name() const { return name_; }
  //! Grid coordinates of axis k (0 <= k < N).
  const std::vector<double>& axis(int k) const { return axes_[static_cast<std::size_t>(k)]; }
  const std::array<std::vector<double>, N>& axes() const { return axes_; }
  //! Name of axis k as given (may be empty).
  const std::string& axis_name(int k) const { return axis_names_[static_cast<std::size_t>(k)]; }
  //! Node values, row-major, last axis fastest.
  const std::vector<double>& values() const { return values_; }
  //! Value at grid node index (index[k] < axis(k).size()); throws std::out_of_range otherwise.
  double NodeValue(const std::array<std::size_t, N>& index) const;
  GridInterpolation method() const { return method_; }
  OutOfGrid policy() const { return policy_; }

 private:
  // Fills q for point (policy and NaN check applied); the gradient's weights only if kGradient.
  template <bool kGradient>
  void LocateInto(const std::array<double, N>& point, std::array<GridAxisQuery, N>& q) const;
  std::string AxisLabel(std::size_t k) const;
  std::string Prefix() const;

  std::string name_;
  std::array<std::vector<double>, N> axes_;
  std::vector<double> values_;
  GridInterpolation method_;
  OutOfGrid policy_;
  std::array<std::string, N> axis_names_;
  std::array<std::size_t, N> strides_{};  //!< flat-index step per axis [-]
  std::array<GridAxisIndex, N> index_;    //!< per axis: interval lengths and search index
  //! Monotone cubic only: PCHIP node slopes along the last axis, laid out like values_
  //! [value unit / last-axis unit].
  std::vector<double> slopes_;
  //! Cubic Hermite only: per node (in values_'s order) its 2^N derivatives, entry
  //! node * 2^N + mask the derivative along the axes k with bit k set in mask (mask 0 the value).
  std::vector<double> node_derivatives_;
};

using Table1 = GridTable<1>;
using Table2 = GridTable<2>;
using Table3 = GridTable<3>;

extern template class GridTable<1>;
extern template class GridTable<2>;
extern template class GridTable<3>;

}  // namespace titan::math
