#include "common/vehicle/aero_coefficient_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace titan::vehicle {
namespace {

template <int N>
std::array<std::vector<double>, N> AxesArray(std::vector<std::vector<double>>& grid) {
  std::array<std::vector<double>, N> out;
  for (int k = 0; k < N; ++k) out[static_cast<std::size_t>(k)] = std::move(grid[k]);
  return out;
}

template <int N>
std::array<std::string, N> AxisNames(const std::vector<int>& axes) {
  std::array<std::string, N> out;
  for (int k = 0; k < N; ++k) out[static_cast<std::size_t>(k)] = AeroAxisName(axes[k]);
  return out;
}

void Scatter(const std::vector<int>& axes, const double* gradient, AeroValue& out) {
  for (std::size_t k = 0; k < axes.size(); ++k) {
    switch (axes[k]) {
      case kMach:
        out.d_mach = gradient[k];
        break;
      case kAlpha:
        out.d_alpha = gradient[k];
        break;
      default:
        out.d_beta = gradient[k];
        break;
    }
  }
}

// DifferenceFromSequentialPchip for an N-axis table.
template <int N>
InterpolantDifference CompareCells(const math::GridTable<N>& table, const std::vector<int>& axes) {
  const math::GridTable<N> pchip(table.name(), table.axes(), table.values(),
                                 math::GridInterpolation::kMonotoneCubic, table.policy());
  InterpolantDifference out;
  const auto [lo, hi] = std::minmax_element(table.values().begin(), table.values().end());
  out.value_range = *hi - *lo;
  std::array<std::size_t, N> cells{};
  std::size_t cell_count = 1;
  for (std::size_t k = 0; k < N; ++k) {
    cells[k] = table.axis(static_cast<int>(k)).size() - 1;
    cell_count *= cells[k];
  }
  constexpr std::array<double, 3> kFractions = {0.25, 0.5, 0.75};
  std::size_t samples = 1;
  for (int k = 0; k < N; ++k) samples *= kFractions.size();
  for (std::size_t c = 0; c < cell_count; ++c) {
    for (std::size_t s = 0; s < samples; ++s) {
      std::array<double, N> p{};
      std::size_t cc = c, ss = s;
      for (std::size_t k = N; k-- > 0;) {
        const std::vector<double>& x = table.axis(static_cast<int>(k));
        const std::size_t i = cc % cells[k];
        const double t = kFractions[ss % kFractions.size()];
        cc /= cells[k];
        ss /= kFractions.size();
        p[k] = x[i] + t * (x[i + 1] - x[i]);
      }
      const double difference = std::abs(table.Value(p) - pchip.Value(p));
      ++out.points;
      if (difference > out.largest) {
        out.largest = difference;
        out.at = {};
        for (std::size_t k = 0; k < N; ++k) out.at[static_cast<std::size_t>(axes[k])] = p[k];
      }
    }
  }
  return out;
}

}  // namespace

const char* AeroAxisName(int axis) {
  switch (axis) {
    case kMach:
      return "mach";
    case kAlpha:
      return "alpha";
    case kBeta:
      return "beta";
  }
  return "?";
}

AeroCoefficientTable::AeroCoefficientTable(std::string name, double constant)
    : name_(std::move(name)), constant_(constant) {
  if (!std::isfinite(constant)) {
    throw std::invalid_argument("aerodynamic coefficient '" + name_ + "': constant is not finite");
  }
}

AeroCoefficientTable::AeroCoefficientTable(std::string name, std::vector<int> axes,
                                           std::vector<std::vector<double>> grid,
                                           std::vector<double> values)
    : name_(std::move(name)), axes_(std::move(axes)) {
  const std::string prefix = "aerodynamic coefficient '" + name_ + "': ";
  if (axes_.empty() || axes_.size() > 3 || grid.size() != axes_.size()) {
    throw std::invalid_argument(prefix + "needs 1 to 3 axes with one grid each, got " +
                                std::to_string(axes_.size()) + " axes and " +
                                std::to_string(grid.size()) + " grids");
  }
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    if (axes_[k] < kMach || axes_[k] > kBeta || (k > 0 && axes_[k] <= axes_[k - 1])) {
      throw std::invalid_argument(prefix + "axes must be distinct, in the order mach, alpha, beta");
    }
  }
  // One axis: PCHIP. Two or three: the cubic Hermite cells fitted to the same node slopes
  // (PCHIP along every grid line, C1, no slope rule at query time; grid_table.h).
  const auto method = axes_.size() == 1 ? math::GridInterpolation::kMonotoneCubic
                                        : math::GridInterpolation::kCubicHermite;
  const auto policy = math::OutOfGrid::kClamp;
  switch (axes_.size()) {
    case 1:
      table1_.emplace(name_, AxesArray<1>(grid), std::move(values), method, policy,
                      AxisNames<1>(axes_));
      break;
    case 2:
      table2_.emplace(name_, AxesArray<2>(grid), std::move(values), method, policy,
                      AxisNames<2>(axes_));
      break;
    default:
      table3_.emplace(name_, AxesArray<3>(grid), std::move(values), method, policy,
                      AxisNames<3>(axes_));
      break;
  }
}

AeroValue AeroCoefficientTable::Evaluate(double mach, double alpha, double beta) const {
  AeroLocation location;  // filled by LocateWithGradient
  LocateWithGradient(mach, alpha, beta, location);
  return EvaluateAt(location);
}

void AeroCoefficientTable::LocateWithGradient(double mach, double alpha, double beta,
                                              AeroLocation& location) const {
  LocateOn<true>(mach, alpha, beta, location);
}

template <bool kGradient>
void AeroCoefficientTable::LocateOn(double mach, double alpha, double beta,
                                    AeroLocation& location) const {
  const double point[3] = {mach, alpha, beta};
  const auto locate = [](const auto& table, const auto& at, auto& where) {
    if constexpr (kGradient) {
      table.LocateWithGradient(at, where);
    } else {
      table.Locate(at, where);
    }
  };
  switch (axes_.size()) {
    case 0:
      break;
    case 1:
      locate(*table1_, std::array<double, 1>{point[axes_[0]]}, location.one);
      break;
    case 2:
      locate(*table2_, std::array<double, 2>{point[axes_[0]], point[axes_[1]]}, location.two);
      break;
    default:
      locate(*table3_, std::array<double, 3>{point[axes_[0]], point[axes_[1]], point[axes_[2]]},
             location.three);
      break;
  }
}

AeroValue AeroCoefficientTable::EvaluateAt(const AeroLocation& location) const {
  AeroValue out;
  switch (axes_.size()) {
    case 0:
      out.value = constant_;
      break;
    case 1: {
      const auto r = table1_->EvaluateAt(location.one);
      out.value = r.value;
      Scatter(axes_, r.gradient.data(), out);
      break;
    }
    case 2: {
      const auto r = table2_->EvaluateAt(location.two);
      out.value = r.value;
      Scatter(axes_, r.gradient.data(), out);
      break;
    }
    default: {
      const auto r = table3_->EvaluateAt(location.three);
      out.value = r.value;
      Scatter(axes_, r.gradient.data(), out);
      break;
    }
  }
  return out;
}

void AeroCoefficientTable::Locate(double mach, double alpha, double beta,
                                  AeroLocation& location) const {
  LocateOn<false>(mach, alpha, beta, location);
}

double AeroCoefficientTable::Value(double mach, double alpha, double beta) const {
  AeroLocation location;  // filled by Locate
  Locate(mach, alpha, beta, location);
  return ValueAt(location);
}

double AeroCoefficientTable::ValueAt(const AeroLocation& location) const {
  switch (axes_.size()) {
    case 0:
      return constant_;
    case 1:
      return table1_->ValueAt(location.one);
    case 2:
      return table2_->ValueAt(location.two);
    default:
      return table3_->ValueAt(location.three);
  }
}

InterpolantDifference AeroCoefficientTable::DifferenceFromSequentialPchip() const {
  switch (axes_.size()) {
    case 2:
      return CompareCells(*table2_, axes_);
    case 3:
      return CompareCells(*table3_, axes_);
    default:
      return {};
  }
}

bool AeroCoefficientTable::SameGrid(const AeroCoefficientTable& other) const {
  if (axes_.empty() || axes_ != other.axes_) return false;
  switch (axes_.size()) {
    case 1:
      return table1_->SameGrid(*other.table1_);
    case 2:
      return table2_->SameGrid(*other.table2_);
    default:
      return table3_->SameGrid(*other.table3_);
  }
}

}  // namespace titan::vehicle
