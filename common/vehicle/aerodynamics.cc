#include "common/vehicle/aerodynamics.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/util/json.h"

namespace titan::vehicle {

const char* AeroCoefficientName(int id) {
  static constexpr const char* kNames[kAeroCoefficientCount] = {
      "c_axial", "c_side", "c_normal", "c_roll", "c_pitch", "c_yaw", "x_cp_normal", "x_cp_side"};
  if (id < 0 || id >= kAeroCoefficientCount) return "?";
  return kNames[id];
}

const AeroValue& AeroCoefficients::operator[](int id) const {
  switch (id) {
    case kAxialForce:
      return axial;
    case kSideForce:
      return side;
    case kNormalForce:
      return normal;
    case kRollMoment:
      return roll;
    case kPitchMoment:
      return pitch;
    case kYawMoment:
      return yaw;
    case kCpNormal:
      return x_cp_normal;
    case kCpSide:
      return x_cp_side;
  }
  throw std::out_of_range("aerodynamic coefficient id " + std::to_string(id) + " is not in [0, " +
                          std::to_string(kAeroCoefficientCount) + ")");
}

AerodynamicsModel::AerodynamicsModel(std::string name, const AeroReference& reference,
                                     std::vector<AeroCoefficientTable> tables)
    : name_(std::move(name)), reference_(reference), tables_(std::move(tables)) {
  const std::string prefix = "aerodynamics '" + name_ + "': ";
  if (tables_.size() != kAeroCoefficientCount) {
    throw std::invalid_argument(prefix + "needs " + std::to_string(kAeroCoefficientCount) +
                                " coefficient tables, got " + std::to_string(tables_.size()));
  }
  if (!(std::isfinite(reference.area) && reference.area > 0.0)) {
    throw std::invalid_argument(prefix + "reference_area must be positive, got " +
                                util::Json::FormatNumber(reference.area));
  }
  if (!(std::isfinite(reference.length) && reference.length > 0.0)) {
    throw std::invalid_argument(prefix + "reference_length must be positive, got " +
                                util::Json::FormatNumber(reference.length));
  }
  if (!reference.moment_reference_point_B.allFinite()) {
    throw std::invalid_argument(prefix + "moment reference point must be finite");
  }
  for (int k = 0; k < kAeroCoefficientCount; ++k) {
    int j = 0;
    while (j < k && !tables_[j].SameGrid(tables_[k])) ++j;
    location_of_[k] = j;
  }
}

AeroCoefficients AerodynamicsModel::Evaluate(double mach, double alpha, double beta) const {
  return Partials(kAeroCoefficientCount, mach, alpha, beta);
}

AeroCoefficients AerodynamicsModel::EvaluateForces(double mach, double alpha, double beta) const {
  return Partials(kRollMoment, mach, alpha, beta);
}

AeroCoefficients AerodynamicsModel::EvaluateLoads(double mach, double alpha, double beta) const {
  return Partials(kCpNormal, mach, alpha, beta);
}

AeroCoefficients AerodynamicsModel::Partials(int count, double mach, double alpha,
                                             double beta) const {
  return Gather<true>(count, mach, alpha, beta);
}

AeroCoefficients AerodynamicsModel::Values(int count, double mach, double alpha,
                                           double beta) const {
  return Gather<false>(count, mach, alpha, beta);
}

template <bool kPartials>
AeroCoefficients AerodynamicsModel::Gather(int count, double mach, double alpha,
                                           double beta) const {
  std::array<AeroLocation, kAeroCoefficientCount> location;  // filled where located
  std::array<AeroValue, kAeroCoefficientCount> value{};
  for (int k = 0; k < count; ++k) {
    const auto& table = tables_[static_cast<std::size_t>(k)];
    const int j = location_of_[static_cast<std::size_t>(k)];
    AeroLocation& where = location[static_cast<std::size_t>(j)];
    AeroValue& out = value[static_cast<std::size_t>(k)];
    if constexpr (kPartials) {
      if (j == k) table.LocateWithGradient(mach, alpha, beta, where);
      out = table.EvaluateAt(where);
    } else {
      if (j == k) table.Locate(mach, alpha, beta, where);
      out.value = table.ValueAt(where);
    }
  }
  AeroCoefficients c;
  c.axial = value[kAxialForce];
  c.side = value[kSideForce];
  c.normal = value[kNormalForce];
  c.roll = value[kRollMoment];
  c.pitch = value[kPitchMoment];
  c.yaw = value[kYawMoment];
  c.x_cp_normal = value[kCpNormal];
  c.x_cp_side = value[kCpSide];
  return c;
}

AeroLoads AerodynamicsModel::Loads(const AeroCoefficients& c, double dynamic_pressure,
                                   const Eigen::Vector3d& cg_B) const {
  const double qs = dynamic_pressure * reference_.area;
  AeroLoads out;
  out.force_B = qs * Eigen::Vector3d(-c.axial.value, c.side.value, -c.normal.value);
  const Eigen::Vector3d moment_mrp =
      qs * reference_.length * Eigen::Vector3d(c.roll.value, c.pitch.value, c.yaw.value);
  out.moment_cg_B = moment_mrp + (reference_.moment_reference_point_B - cg_B).cross(out.force_B);
  return out;
}

}  // namespace titan::vehicle
