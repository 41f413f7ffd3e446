#include "common/vehicle/aero_coefficient_table.h"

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
  const auto method = math::GridInterpolation::kMonotoneCubic;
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
  AeroValue out;
  const double point[3] = {mach, alpha, beta};
  switch (axes_.size()) {
    case 0:
      out.value = constant_;
      break;
    case 1: {
      const auto r = table1_->Evaluate({point[axes_[0]]});
      out.value = r.value;
      Scatter(axes_, r.gradient.data(), out);
      break;
    }
    case 2: {
      const auto r = table2_->Evaluate({point[axes_[0]], point[axes_[1]]});
      out.value = r.value;
      Scatter(axes_, r.gradient.data(), out);
      break;
    }
    default: {
      const auto r = table3_->Evaluate({point[axes_[0]], point[axes_[1]], point[axes_[2]]});
      out.value = r.value;
      Scatter(axes_, r.gradient.data(), out);
      break;
    }
  }
  return out;
}

void AeroCoefficientTable::Locate(double mach, double alpha, double beta,
                                  AeroLocation& location) const {
  const double point[3] = {mach, alpha, beta};
  switch (axes_.size()) {
    case 0:
      break;
    case 1:
      table1_->Locate({point[axes_[0]]}, location.one);
      break;
    case 2:
      table2_->Locate({point[axes_[0]], point[axes_[1]]}, location.two);
      break;
    default:
      table3_->Locate({point[axes_[0]], point[axes_[1]], point[axes_[2]]}, location.three);
      break;
  }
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
