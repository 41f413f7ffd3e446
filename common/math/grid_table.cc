#include "common/math/grid_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <utility>

#include "common/math/monotone_cubic.h"

namespace titan::math {
namespace {

// Most nodes a query uses along one axis: the interval's two nodes and one neighbour each side
// (PCHIP node slopes depend only on the node's neighbours).
constexpr std::size_t kMaxStencil = 4;

// An intermediate interpolant and its partial derivatives with respect to the query
// coordinates of the axes already interpolated: after interpolating along axis A, v and g[A..N-1]
// are set and g[0..A-1] are not used. No default member initialisers: the stencil arrays are
// filled before use, and zeroing them on every call costs more than the arithmetic.
template <int N>
struct Dual {
  double v;
  std::array<double, N> g;
};

using AxisQuery = GridAxisQuery;
static_assert(std::tuple_size_v<decltype(AxisQuery::h)> == kMaxStencil - 1);

// GridAxisIndex::Find, inlined into the table queries.
[[gnu::always_inline]] inline std::size_t FindIndexed(const GridAxisIndex& index,
                                                      const std::vector<double>& x, double xq) {
  const std::size_t last = x.size() - 2;  // the last interval
  const double u = (xq - x[0]) * index.inv_bucket_width;
  const std::size_t buckets = index.bucket_interval.size();
  // (signed conversion: a single instruction; u >= 0 here)
  const std::size_t b = u < static_cast<double>(buckets)
                            ? static_cast<std::size_t>(static_cast<std::ptrdiff_t>(u))
                            : buckets - 1;
  std::size_t i = index.bucket_interval[b];
  // The bucket may be one off by rounding, and holds at most one node: step to the interval
  // with x[i] <= xq < x[i+1] (or the last interval), as FindInterval.
  while (i < last && x[i + 1] <= xq) ++i;
  while (i > 0 && x[i] > xq) --i;
  return i;
}

// Interval, stencil and weights for coordinate xq (inside the axis range). The cubic weights
// are the basis of HermiteEvaluate (monotone_cubic.cc) with the same arithmetic, computed once
// per axis instead of once per grid line, so that sum_j w[j] * (y0, d0, y1, d1)[j] in that
// order is HermiteEvaluate's value bit for bit, and on axis 0 dw its slope bit for bit (on the
// later axes the derivative weights multiply by 1 / h instead of dividing: last-bit
// differences in gradient components that no whole-line reference defines).
// Without kGradient only the members the value needs are set (not dw, the inverse stencil
// lengths and the slope-derivative constants).
template <bool kGradient>
[[gnu::always_inline]] inline void LocateOnAxis(const std::vector<double>& x,
                                                const GridAxisIndex& index, double xq, bool clamped,
                                                bool cubic, bool first_axis, bool last_axis,
                                                AxisQuery& q) {
  q.clamped = clamped;
  q.fixed = false;
  const std::size_t i = FindIndexed(index, x, xq);
  q.interval = i;
  q.first = i;
  q.count = 2;
  const double h = index.h[i];
  if (!cubic) {
    q.inv_h = index.inv_h[i];
    q.t = (xq - x[i]) * q.inv_h;
    return;
  }
  if (clamped) {
    q.fixed = true;
    q.node = xq == x.front() ? 0 : x.size() - 1;
    return;
  }
  if (!last_axis) {  // slopes at nodes i and i+1 need their neighbours i-1 and i+2
    q.first = i == 0 ? 0 : i - 1;
    q.count = std::min(i + 2, x.size() - 1) - q.first + 1;
    for (std::size_t s = 0; s + 1 < q.count; ++s) {
      q.h[s] = index.h[q.first + s];
      if constexpr (kGradient) q.inv_h_stencil[s] = index.inv_h[q.first + s];
    }
    if constexpr (kGradient) {
      q.slope_c0 = {index.slope_c0[i], index.slope_c0[i + 1]};
      q.slope_c1 = {index.slope_c1[i], index.slope_c1[i + 1]};
    }
  }
  const double t = (xq - x[i]) / h;
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
  const double h10 = t3 - 2.0 * t2 + t;
  const double h01 = -2.0 * t3 + 3.0 * t2;
  const double h11 = t3 - t2;
  q.w = {h00, h10 * h, h01, h11 * h};
  if constexpr (kGradient) {
    // (-6 t^2 + 6 t) / h is exactly -(6 t^2 - 6 t) / h: one division (none after axis 0).
    const double dw0 =
        first_axis ? (6.0 * t2 - 6.0 * t) / h : (6.0 * t2 - 6.0 * t) * index.inv_h[i];
    q.dw = {dw0, 3.0 * t2 - 4.0 * t + 1.0, -dw0, 3.0 * t2 - 2.0 * t};
  }
}

// Hermite form with weights w on (y0, d0, y1, d1), summed in HermiteEvaluate's order.
inline double Hermite(const std::array<double, 4>& w, double y0, double d0, double y1, double d1) {
  return w[0] * y0 + w[1] * d0 + w[2] * y1 + w[3] * d1;
}

// Derivatives of the slope rules. The rules switch branch where a secant (or the end-slope
// formula) is zero, so each gradient component m is the derivative from above along axis m:
// the branch is the one taken at u + eps * du for a small eps > 0, decided by the value u and,
// where u is exactly zero, by its derivative du. Away from those switches this is the ordinary
// derivative. It matters at exact ties, which are common: antisymmetric data (side force against
// sideslip) have every intermediate value zero at beta = 0, where the interpolant is smooth
// along beta and the slope rule's derivative must enter.

// True if v + eps * g is negative for small eps > 0 (identically zero counts as positive, like
// +0.0 in the rules).
inline bool NegativeAbove(double v, double g) { return v != 0.0 ? v < 0.0 : g < 0.0; }

// The functions below write their results into a Dual passed by reference rather than
// returning it: building a Dual with scalar stores and then copying it costs a store-forwarding
// stall per copy. They set the value and the gradient components above axis A, which are all
// that the next stage reads.

// End-node slope of MonotoneSlopes (monotone_cubic.cc), same arithmetic term for term for the
// value, with its derivatives with respect to the data in the gradient components above axis A.
template <int N, int A>
void EndSlope(double h0, double h1, double inv_sum, const Dual<N>& del0, const Dual<N>& del1,
              Dual<N>& d) {
  const double lin = ((2.0 * h0 + h1) * del0.v - h0 * del1.v) / (h0 + h1);
  d.v = lin;
  if (std::signbit(d.v) != std::signbit(del0.v)) {
    d.v = 0.0;
  } else if (std::signbit(del0.v) != std::signbit(del1.v) &&
             std::abs(d.v) > std::abs(3.0 * del0.v)) {
    d.v = 3.0 * del0.v;
  }
  for (int m = A + 1; m < N; ++m) {
    const double a = del0.g[m];
    const double b = del1.g[m];
    const double lin_g = ((2.0 * h0 + h1) * a - h0 * b) * inv_sum;  // inv_sum = 1 / (h0 + h1)
    const bool neg_lin = NegativeAbove(lin, lin_g);
    const bool neg0 = NegativeAbove(del0.v, a);
    const bool neg1 = NegativeAbove(del1.v, b);
    if (neg_lin != neg0) {
      d.g[m] = 0.0;
      continue;
    }
    // |lin| - 3 |del0| just above the point: value, then derivative where the value is zero.
    const double excess = std::abs(lin) - 3.0 * std::abs(del0.v);
    const double excess_g = (neg_lin ? -lin_g : lin_g) - 3.0 * (neg0 ? -a : a);
    const bool limited = neg0 != neg1 && (excess > 0.0 || (excess == 0.0 && excess_g > 0.0));
    d.g[m] = limited ? 3.0 * a : lin_g;
  }
}

// Interior-node slope of MonotoneSlopes (weighted harmonic mean), same arithmetic for the value,
// with its derivatives. h0, del0 belong to the interval left of the node, h1, del1 to the right.
template <int N, int A>
void InteriorSlope(double h0, double h1, double inv_w_w1, double inv_w_w2, const Dual<N>& del0,
                   const Dual<N>& del1, Dual<N>& d) {
  const double w1 = 2.0 * h1 + h0;
  const double w2 = h1 + 2.0 * h0;
  const bool zero0 = del0.v == 0.0;
  const bool zero1 = del1.v == 0.0;
  d.v = 0.0;
  for (int m = A + 1; m < N; ++m) d.g[m] = 0.0;
  if (!zero0 && !zero1) {
    if (std::signbit(del0.v) != std::signbit(del1.v)) return;  // locally zero
    const double q0 = w1 / del0.v;
    const double q1 = w2 / del1.v;
    d.v = (w1 + w2) / (q0 + q1);
    // d = W / S with S = q0 + q1, q_j = w_j / del_j, so dd/ddel_j = d^2 w_j / (W del_j^2)
    // = (d q_j)^2 / (W w_j): no division beyond the value's (1 / (W w_j) depends on the grid).
    const double dq0 = d.v * q0;
    const double dq1 = d.v * q1;
    const double c0 = dq0 * dq0 * inv_w_w1;
    const double c1 = dq1 * dq1 * inv_w_w2;
    for (int m = A + 1; m < N; ++m) d.g[m] = c0 * del0.g[m] + c1 * del1.g[m];
    return;
  }
  // A secant is exactly zero, so d = 0 here; just above, d ~ W del0 / w1 (del1 fixed) or
  // W / (w1 / del0 + w2 / del1) (both secants growing from zero), if the signs agree.
  for (int m = A + 1; m < N; ++m) {
    const double a = del0.g[m];
    const double b = del1.g[m];
    if ((zero0 && a == 0.0) || (zero1 && b == 0.0) ||
        NegativeAbove(del0.v, a) != NegativeAbove(del1.v, b)) {
      continue;
    }
    if (zero0 && zero1) {
      d.g[m] = (w1 + w2) / (w1 / a + w2 / b);
    } else if (zero0) {
      d.g[m] = (w1 + w2) / w1 * a;
    } else {
      d.g[m] = (w1 + w2) / w2 * b;
    }
  }
}

// 1-D PCHIP along axis A (not the last) of the stencil values y (y[s] at node q.first + s),
// node slopes from the local stencil by the rules of MonotoneSlopes.
template <int N, int A>
void CubicAlong(const std::vector<double>& x, const AxisQuery& q,
                const std::array<Dual<N>, kMaxStencil>& y, Dual<N>& r) {
  const std::size_t n = x.size();
  const std::array<double, kMaxStencil - 1>& h = q.h;
  std::array<Dual<N>, kMaxStencil - 1> del;  // entries below q.count - 1 are filled
  for (std::size_t s = 0; s + 1 < q.count; ++s) {
    del[s].v = (y[s + 1].v - y[s].v) / h[s];
    for (int m = A + 1; m < N; ++m) {
      del[s].g[m] = (y[s + 1].g[m] - y[s].g[m]) * q.inv_h_stencil[s];
    }
  }
  std::array<Dual<N>, 2> d;
  for (std::size_t e = 0; e < 2; ++e) {
    const std::size_t k = q.interval + e;
    const std::size_t s = k - q.first;
    if (n == 2) {
      d[e].v = del[0].v;
      for (int m = A + 1; m < N; ++m) d[e].g[m] = del[0].g[m];
    } else if (k == 0) {
      EndSlope<N, A>(h[0], h[1], q.slope_c0[e], del[0], del[1], d[e]);
    } else if (k == n - 1) {
      EndSlope<N, A>(h[s - 1], h[s - 2], q.slope_c0[e], del[s - 1], del[s - 2], d[e]);
    } else {
      InteriorSlope<N, A>(h[s - 1], h[s], q.slope_c0[e], q.slope_c1[e], del[s - 1], del[s], d[e]);
    }
  }
  const Dual<N>& y0 = y[q.interval - q.first];
  const Dual<N>& y1 = y[q.interval - q.first + 1];
  r.v = Hermite(q.w, y0.v, d[0].v, y1.v, d[1].v);
  r.g[A] = q.clamped ? 0.0 : Hermite(q.dw, y0.v, d[0].v, y1.v, d[1].v);
  // The Hermite form is linear in the node values and slopes, so the partial derivative with
  // respect to a later axis is the same form applied to the partials.
  for (int m = A + 1; m < N; ++m) r.g[m] = Hermite(q.w, y0.g[m], d[0].g[m], y1.g[m], d[1].g[m]);
}

// Interpolates along axes A..N-1 with axes 0..A-1 fixed at the grid node whose flat index is
// offset (axes A..N-1 at index 0), into r. Along the last axis the node slopes were computed
// once by MonotoneSlopes on whole lines (they depend on the data only); along the others the
// stencil values come from recursing into axis A+1.
template <int N, int A, bool kCubic>
[[gnu::always_inline]] inline void Reduce(const std::array<std::vector<double>, N>& axes,
                                          const double* values, const double* slopes,
                                          const std::array<std::size_t, N>& strides,
                                          const std::array<AxisQuery, N>& q, std::size_t offset,
                                          Dual<N>& r) {
  const AxisQuery& qa = q[A];
  if (kCubic && qa.fixed) {
    if constexpr (A == N - 1) {
      r.v = values[offset + qa.node];
    } else {
      Reduce<N, A + 1, kCubic>(axes, values, slopes, strides, q, offset + qa.node * strides[A], r);
    }
    r.g[A] = 0.0;
    return;
  }
  if constexpr (A == N - 1) {
    const std::size_t i = offset + qa.interval;
    const double y0 = values[i];
    const double y1 = values[i + 1];
    if constexpr (kCubic) {
      r.v = Hermite(qa.w, y0, slopes[i], y1, slopes[i + 1]);
      r.g[A] = qa.clamped ? 0.0 : Hermite(qa.dw, y0, slopes[i], y1, slopes[i + 1]);
    } else {
      r.v = y0 + (y1 - y0) * qa.t;
      r.g[A] = qa.clamped ? 0.0 : (y1 - y0) * qa.inv_h;
    }
  } else {
    std::array<Dual<N>, kMaxStencil> y;  // entries below qa.count are filled
    for (std::size_t s = 0; s < qa.count; ++s) {
      Reduce<N, A + 1, kCubic>(axes, values, slopes, strides, q,
                               offset + (qa.first + s) * strides[A], y[s]);
    }
    if constexpr (kCubic) {
      CubicAlong<N, A>(axes[A], qa, y, r);
    } else {
      r.v = y[0].v + (y[1].v - y[0].v) * qa.t;
      r.g[A] = qa.clamped ? 0.0 : (y[1].v - y[0].v) * qa.inv_h;
      for (int m = A + 1; m < N; ++m) r.g[m] = y[0].g[m] + (y[1].g[m] - y[0].g[m]) * qa.t;
    }
  }
}

// The value path: the value arithmetic of EndSlope, InteriorSlope, CubicAlong and Reduce above
// (and so of MonotoneSlopes and HermiteEvaluate), term for term, without the gradient.

// End-node slope of MonotoneSlopes.
inline double EndSlopeValue(double h0, double h1, double del0, double del1) {
  double d = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
  if (std::signbit(d) != std::signbit(del0)) {
    d = 0.0;
  } else if (std::signbit(del0) != std::signbit(del1) && std::abs(d) > std::abs(3.0 * del0)) {
    d = 3.0 * del0;
  }
  return d;
}

// Interior-node slope of MonotoneSlopes (weighted harmonic mean).
inline double InteriorSlopeValue(double h0, double h1, double del0, double del1) {
  if (del0 == 0.0 || del1 == 0.0 || std::signbit(del0) != std::signbit(del1)) return 0.0;
  const double w1 = 2.0 * h1 + h0;
  const double w2 = h1 + 2.0 * h0;
  return (w1 + w2) / (w1 / del0 + w2 / del1);
}

// 1-D PCHIP along an axis other than the last of the stencil values y (n nodes on the axis;
// kCount = q.count stencil nodes, fixed at compile time so that the loops unroll).
template <std::size_t kCount>
[[gnu::always_inline]] inline double CubicAlongValue(std::size_t n, const AxisQuery& q,
                                                     const std::array<double, kMaxStencil>& y) {
  const std::array<double, kMaxStencil - 1>& h = q.h;
  std::array<double, kMaxStencil - 1> del;  // entries below kCount - 1 are filled
  for (std::size_t s = 0; s + 1 < kCount; ++s) del[s] = (y[s + 1] - y[s]) / h[s];
  if constexpr (kCount == 2) {
    // Two stencil nodes only on a two-node axis (LocateOnAxis): both slopes are the secant.
    static_cast<void>(n);
    return Hermite(q.w, y[0], del[0], y[1], del[0]);
  }
  std::array<double, 2> d;
  for (std::size_t e = 0; e < 2; ++e) {
    const std::size_t k = q.interval + e;
    const std::size_t s = k - q.first;
    if (n == 2) {
      d[e] = del[0];
    } else if (k == 0) {
      d[e] = EndSlopeValue(h[0], h[1], del[0], del[1]);
    } else if (k == n - 1) {
      d[e] = EndSlopeValue(h[s - 1], h[s - 2], del[s - 1], del[s - 2]);
    } else {
      d[e] = InteriorSlopeValue(h[s - 1], h[s], del[s - 1], del[s]);
    }
  }
  const std::size_t s0 = q.interval - q.first;
  return Hermite(q.w, y[s0], d[0], y[s0 + 1], d[1]);
}

template <int N, int A, bool kCubic>
[[gnu::always_inline]] inline double ReduceValue(const std::array<std::vector<double>, N>& axes,
                                                 const double* values, const double* slopes,
                                                 const std::array<std::size_t, N>& strides,
                                                 const std::array<AxisQuery, N>& q,
                                                 std::size_t offset);

// The cubic reduction along axis A (not the last) over a stencil of kCount nodes: the stencil
// values from axis A + 1, then PCHIP along A.
template <int N, int A, std::size_t kCount>
[[gnu::always_inline]] inline double ReduceStencilValue(
    const std::array<std::vector<double>, N>& axes, const double* values, const double* slopes,
    const std::array<std::size_t, N>& strides, const std::array<AxisQuery, N>& q,
    std::size_t offset) {
  const AxisQuery& qa = q[A];
  std::array<double, kMaxStencil> y;  // entries below kCount are filled
  for (std::size_t s = 0; s < kCount; ++s) {
    y[s] = ReduceValue<N, A + 1, true>(axes, values, slopes, strides, q,
                                       offset + (qa.first + s) * strides[A]);
  }
  return CubicAlongValue<kCount>(axes[A].size(), qa, y);
}

// Reduce without the gradient.
template <int N, int A, bool kCubic>
[[gnu::always_inline]] inline double ReduceValue(const std::array<std::vector<double>, N>& axes,
                                                 const double* values, const double* slopes,
                                                 const std::array<std::size_t, N>& strides,
                                                 const std::array<AxisQuery, N>& q,
                                                 std::size_t offset) {
  const AxisQuery& qa = q[A];
  if (kCubic && qa.fixed) {
    if constexpr (A == N - 1) {
      return values[offset + qa.node];
    } else {
      return ReduceValue<N, A + 1, kCubic>(axes, values, slopes, strides, q,
                                           offset + qa.node * strides[A]);
    }
  }
  if constexpr (A == N - 1) {
    const std::size_t i = offset + qa.interval;
    const double y0 = values[i];
    const double y1 = values[i + 1];
    if constexpr (kCubic) {
      return Hermite(qa.w, y0, slopes[i], y1, slopes[i + 1]);
    } else {
      return y0 + (y1 - y0) * qa.t;
    }
  } else if constexpr (kCubic) {
    // The stencil has 2 to 4 nodes (LocateOnAxis).
    switch (qa.count) {
      case 4:
        return ReduceStencilValue<N, A, 4>(axes, values, slopes, strides, q, offset);
      case 3:
        return ReduceStencilValue<N, A, 3>(axes, values, slopes, strides, q, offset);
      default:
        return ReduceStencilValue<N, A, 2>(axes, values, slopes, strides, q, offset);
    }
  } else {
    const double y0 = ReduceValue<N, A + 1, kCubic>(axes, values, slopes, strides, q,
                                                    offset + qa.first * strides[A]);
    const double y1 = ReduceValue<N, A + 1, kCubic>(axes, values, slopes, strides, q,
                                                    offset + (qa.first + 1) * strides[A]);
    return y0 + (y1 - y0) * qa.t;
  }
}

// The cubic Hermite cell (kCubicHermite): sum over the cell's corners and the derivative masks
// of the node derivatives d[node * 2^N + mask] times the per-axis Hermite weights, axis A
// outermost. node: flat index of the corner fixed so far; mask: the derivative bits so far.
// A clamped axis has the weights of its end node (LocateInto).
template <int N, int A>
[[gnu::always_inline]] inline double CellValue(const double* d,
                                               const std::array<std::size_t, N>& strides,
                                               const std::array<AxisQuery, N>& q, std::size_t node,
                                               std::size_t mask) {
  if constexpr (A == N) {
    return d[(node << N) + mask];
  } else {
    const AxisQuery& qa = q[A];
    constexpr std::size_t kBit = std::size_t{1} << A;
    const std::size_t n0 = node + qa.interval * strides[A];
    const std::size_t n1 = n0 + strides[A];
    return qa.w[0] * CellValue<N, A + 1>(d, strides, q, n0, mask) +
           qa.w[1] * CellValue<N, A + 1>(d, strides, q, n0, mask | kBit) +
           qa.w[2] * CellValue<N, A + 1>(d, strides, q, n1, mask) +
           qa.w[3] * CellValue<N, A + 1>(d, strides, q, n1, mask | kBit);
  }
}

// CellValue with the gradient: sets r.v and r.g[A..N-1].
template <int N, int A>
[[gnu::always_inline]] inline void CellDual(const double* d,
                                            const std::array<std::size_t, N>& strides,
                                            const std::array<AxisQuery, N>& q, std::size_t node,
                                            std::size_t mask, Dual<N>& r) {
  if constexpr (A == N) {
    r.v = d[(node << N) + mask];
  } else {
    const AxisQuery& qa = q[A];
    constexpr std::size_t kBit = std::size_t{1} << A;
    const std::size_t n0 = node + qa.interval * strides[A];
    const std::size_t n1 = n0 + strides[A];
    std::array<Dual<N>, 4> s;  // (y0, d0, y1, d1) along axis A
    CellDual<N, A + 1>(d, strides, q, n0, mask, s[0]);
    CellDual<N, A + 1>(d, strides, q, n0, mask | kBit, s[1]);
    CellDual<N, A + 1>(d, strides, q, n1, mask, s[2]);
    CellDual<N, A + 1>(d, strides, q, n1, mask | kBit, s[3]);
    r.v = Hermite(qa.w, s[0].v, s[1].v, s[2].v, s[3].v);
    r.g[A] = Hermite(qa.dw, s[0].v, s[1].v, s[2].v, s[3].v);
    for (std::size_t m = A + 1; m < N; ++m) {
      r.g[m] = Hermite(qa.w, s[0].g[m], s[1].g[m], s[2].g[m], s[3].g[m]);
    }
  }
}

// Shortest round-trip text of a double, for messages.
std::string Num(double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return {buf.data(), res.ptr};
}

}  // namespace

GridAxisIndex::GridAxisIndex(const std::vector<double>& x) {
  const std::size_t n = x.size();
  h.resize(n - 1);
  inv_h.resize(n - 1);
  double shortest = x[n - 1] - x[0];
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    inv_h[i] = 1.0 / h[i];
    shortest = std::min(shortest, h[i]);
  }
  // Slope-derivative constants per node (see AxisQuery): interior nodes 1 / (W w1) and
  // 1 / (W w2) of the harmonic mean, with w1 = 2 h_right + h_left, w2 = h_right + 2 h_left,
  // W = w1 + w2; end nodes 1 / (h0 + h1) of the end-slope formula (in slope_c0).
  slope_c0.assign(n, 0.0);
  slope_c1.assign(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double w1 = 2.0 * h[k] + h[k - 1];
    const double w2 = h[k] + 2.0 * h[k - 1];
    slope_c0[k] = 1.0 / ((w1 + w2) * w1);
    slope_c1[k] = 1.0 / ((w1 + w2) * w2);
  }
  if (n > 2) {
    slope_c0[0] = 1.0 / (h[0] + h[1]);
    slope_c0[n - 1] = 1.0 / (h[n - 2] + h[n - 3]);
  }
  // Buckets no wider than the shortest interval (so a bucket holds at most one interior node),
  // at least one per interval and at most kMaxBuckets.
  constexpr double kMaxBuckets = 1024.0;
  const double range = x[n - 1] - x[0];
  const double buckets =
      std::clamp(std::ceil(range / shortest), static_cast<double>(n - 1), kMaxBuckets);
  inv_bucket_width = buckets / range;
  bucket_interval.resize(static_cast<std::size_t>(buckets));
  for (std::size_t b = 0; b < bucket_interval.size(); ++b) {
    const double edge = x[0] + static_cast<double>(b) / inv_bucket_width;
    bucket_interval[b] = static_cast<std::uint32_t>(FindInterval(x, std::min(edge, x[n - 1])));
  }
}

std::size_t GridAxisIndex::Find(const std::vector<double>& x, double xq) const {
  return FindIndexed(*this, x, xq);
}

template <int N>
GridTable<N>::GridTable(std::string name, std::array<std::vector<double>, N> axes,
                        std::vector<double> values, GridInterpolation method, OutOfGrid policy,
                        std::array<std::string, N> axis_names)
    : name_(std::move(name)),
      axes_(std::move(axes)),
      values_(std::move(values)),
      method_(method),
      policy_(policy),
      axis_names_(std::move(axis_names)) {
  for (std::size_t k = 0; k < N; ++k) {
    const std::vector<double>& x = axes_[k];
    if (x.size() < 2) {
      throw std::invalid_argument(Prefix() + AxisLabel(k) + " has " + std::to_string(x.size()) +
                                  " point(s); at least 2 are required");
    }
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (!std::isfinite(x[j])) {
        throw std::invalid_argument(Prefix() + AxisLabel(k) + " node " + std::to_string(j) +
                                    " is not finite (" + Num(x[j]) + ")");
      }
      if (j > 0 && !(x[j] > x[j - 1])) {
        throw std::invalid_argument(Prefix() + AxisLabel(k) +
                                    " is not strictly increasing at node " + std::to_string(j) +
                                    " (x[" + std::to_string(j - 1) + "] = " + Num(x[j - 1]) +
                                    ", x[" + std::to_string(j) + "] = " + Num(x[j]) + ")");
      }
    }
  }
  for (std::size_t k = 0; k < N; ++k) index_[k] = GridAxisIndex(axes_[k]);
  std::size_t expected = 1;
  std::string shape;
  for (std::size_t k = 0; k < N; ++k) {
    expected *= axes_[k].size();
    shape += (k == 0 ? "" : " x ") + std::to_string(axes_[k].size());
  }
  if (values_.size() != expected) {
    throw std::invalid_argument(Prefix() + "values has " + std::to_string(values_.size()) +
                                " entries but the axes need " + std::to_string(expected) + " (" +
                                shape + ")");
  }
  strides_[N - 1] = 1;
  for (std::size_t k = N - 1; k > 0; --k) strides_[k - 1] = strides_[k] * axes_[k].size();
  for (std::size_t f = 0; f < values_.size(); ++f) {
    if (!std::isfinite(values_[f])) {
      std::string node;
      for (std::size_t k = 0; k < N; ++k) {
        node += (k == 0 ? "" : ", ") + std::to_string((f / strides_[k]) % axes_[k].size());
      }
      throw std::invalid_argument(Prefix() + "value at flat index " + std::to_string(f) +
                                  " (node [" + node + "]) is not finite (" + Num(values_[f]) + ")");
    }
  }
  if (method_ == GridInterpolation::kCubicHermite) {
    // The node derivatives: mask 0 the values; a mask's derivative is D_k (MonotoneSlopes along
    // axis k, its lowest bit) of the derivative of the mask without that bit, computed before it.
    constexpr std::size_t kPer = std::size_t{1} << N;
    const std::size_t nodes = values_.size();
    node_derivatives_.assign(nodes * kPer, 0.0);
    for (std::size_t f = 0; f < nodes; ++f) node_derivatives_[f * kPer] = values_[f];
    std::vector<double> line;
    for (std::size_t mask = 1; mask < kPer; ++mask) {
      std::size_t k = 0;
      while (((mask >> k) & 1U) == 0) ++k;
      const std::size_t from = mask & (mask - 1);  // without bit k
      const std::size_t n = axes_[k].size();
      const std::size_t stride = strides_[k];
      line.resize(n);
      for (std::size_t f = 0; f < nodes; ++f) {
        if ((f / stride) % n != 0) continue;  // one pass per line, from its first node
        for (std::size_t j = 0; j < n; ++j)
          line[j] = node_derivatives_[(f + j * stride) * kPer + from];
        const std::vector<double> slopes = MonotoneSlopes(axes_[k], line);
        for (std::size_t j = 0; j < n; ++j)
          node_derivatives_[(f + j * stride) * kPer + mask] = slopes[j];
      }
    }
  }
  if (method_ == GridInterpolation::kMonotoneCubic) {
    // Node slopes along the last axis depend on the data only: one MonotoneSlopes per line.
    const std::size_t n = axes_[N - 1].size();
    slopes_.resize(values_.size());
    for (std::size_t start = 0; start < values_.size(); start += n) {
      const std::span<const double> line(values_.data() + start, n);
      const std::vector<double> d = MonotoneSlopes(axes_[N - 1], line);
      std::copy(d.begin(), d.end(), slopes_.begin() + static_cast<std::ptrdiff_t>(start));
    }
  }
}

template <int N>
template <bool kGradient>
void GridTable<N>::LocateInto(const std::array<double, N>& point,
                              std::array<GridAxisQuery, N>& q) const {
  const bool cubic = method_ != GridInterpolation::kLinear;
  // The cubic Hermite cell needs on every axis only the interval's weights, as sequential PCHIP
  // on its last axis.
  const bool cell = method_ == GridInterpolation::kCubicHermite;
  for (std::size_t k = 0; k < N; ++k) {
    const std::vector<double>& x = axes_[k];
    double xq = point[k];
    bool clamped = false;
    if (!(xq >= x.front() && xq <= x.back())) {  // also true for NaN
      if (std::isnan(xq)) {
        throw std::invalid_argument(Prefix() + AxisLabel(k) + " query coordinate is NaN");
      }
      if (policy_ == OutOfGrid::kThrow) {
        throw std::out_of_range(Prefix() + AxisLabel(k) + " query " + Num(xq) +
                                " is outside the range [" + Num(x.front()) + ", " + Num(x.back()) +
                                "]");
      }
      xq = std::clamp(xq, x.front(), x.back());
      clamped = true;
    }
    LocateOnAxis<kGradient>(x, index_[k], xq, clamped, cubic, k == 0, cell || k == N - 1, q[k]);
    if (cell && q[k].fixed) {
      // The cell's sum takes every axis alike: clamped onto an end node, the Hermite weights of
      // the end interval there, (1, 0, 0, 0) or (0, 0, 1, 0), and no derivative.
      const bool low = q[k].node == 0;
      q[k].fixed = false;
      q[k].interval = low ? 0 : x.size() - 2;
      q[k].w = low ? std::array<double, 4>{1.0, 0.0, 0.0, 0.0}
                   : std::array<double, 4>{0.0, 0.0, 1.0, 0.0};
      if constexpr (kGradient) q[k].dw = {0.0, 0.0, 0.0, 0.0};
    }
  }
}

template <int N>
GridResult<N> GridTable<N>::Evaluate(const std::array<double, N>& point) const {
  GridLocation<N> location;  // filled by LocateWithGradient
  LocateWithGradient(point, location);
  return EvaluateAt(location);
}

template <int N>
void GridTable<N>::LocateWithGradient(const std::array<double, N>& point,
                                      GridLocation<N>& location) const {
  LocateInto<true>(point, location.axis);
}

template <int N>
GridResult<N> GridTable<N>::EvaluateAt(const GridLocation<N>& location) const {
  const std::array<AxisQuery, N>& q = location.axis;
  Dual<N> r;  // Reduce over axes 0..N-1 sets the value and every gradient component
  if (method_ == GridInterpolation::kCubicHermite) {
    CellDual<N, 0>(node_derivatives_.data(), strides_, q, 0, 0, r);
  } else if (method_ == GridInterpolation::kMonotoneCubic) {
    Reduce<N, 0, true>(axes_, values_.data(), slopes_.data(), strides_, q, 0, r);
  } else {
    Reduce<N, 0, false>(axes_, values_.data(), slopes_.data(), strides_, q, 0, r);
  }
  return {r.v, r.g};
}

template <int N>
void GridTable<N>::Locate(const std::array<double, N>& point, GridLocation<N>& location) const {
  LocateInto<false>(point, location.axis);
}

template <int N>
double GridTable<N>::Value(const std::array<double, N>& point) const {
  GridLocation<N> location;  // filled by Locate
  Locate(point, location);
  return ValueAt(location);
}

template <int N>
double GridTable<N>::ValueAt(const GridLocation<N>& location) const {
  if (method_ == GridInterpolation::kCubicHermite) {
    return CellValue<N, 0>(node_derivatives_.data(), strides_, location.axis, 0, 0);
  }
  if (method_ == GridInterpolation::kMonotoneCubic) {
    return ReduceValue<N, 0, true>(axes_, values_.data(), slopes_.data(), strides_, location.axis,
                                   0);
  }
  return ReduceValue<N, 0, false>(axes_, values_.data(), slopes_.data(), strides_, location.axis,
                                  0);
}

template <int N>
double GridTable<N>::NodeValue(const std::array<std::size_t, N>& index) const {
  std::size_t f = 0;
  for (std::size_t k = 0; k < N; ++k) {
    if (index[k] >= axes_[k].size()) {
      throw std::out_of_range(Prefix() + AxisLabel(k) + " node index " + std::to_string(index[k]) +
                              " is not below the axis size " + std::to_string(axes_[k].size()));
    }
    f += index[k] * strides_[k];
  }
  return values_[f];
}

template <int N>
std::string GridTable<N>::AxisLabel(std::size_t k) const {
  if (axis_names_[k].empty()) return "axis " + std::to_string(k);
  return "axis '" + axis_names_[k] + "' (" + std::to_string(k) + ")";
}

template <int N>
std::string GridTable<N>::Prefix() const {
  return "GridTable '" + name_ + "': ";
}

template class GridTable<1>;
template class GridTable<2>;
template class GridTable<3>;

}  // namespace titan::math
