#include "common/vehicle/mass_properties.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/util/json.h"

namespace titan::vehicle {
namespace {

// Parallel-axis tensor of a unit point mass at offset d: (d.d) E - d d^T.
Eigen::Matrix3d ParallelAxis(const Eigen::Vector3d& d) {
  return d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose();
}

// Directional derivative of ParallelAxis at d along dd.
Eigen::Matrix3d ParallelAxisDerivative(const Eigen::Vector3d& d, const Eigen::Vector3d& dd) {
  return 2.0 * d.dot(dd) * Eigen::Matrix3d::Identity() - dd * d.transpose() - d * dd.transpose();
}

}  // namespace

const char* MassPropertyColumnName(int column) {
  static constexpr const char* kNames[kMassPropertyColumnCount] = {
      "x_cg", "y_cg", "z_cg", "ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
  if (column < 0 || column >= kMassPropertyColumnCount) return "?";
  return kNames[column];
}

MassPropertiesModel::MassPropertiesModel(std::string name, std::vector<math::Polynomial> fits,
                                         std::vector<math::FitReport> reports, double mass_min,
                                         double mass_max, const PayloadCorrection& payload)
    : name_(std::move(name)),
      fits_(std::move(fits)),
      reports_(std::move(reports)),
      mass_min_(mass_min),
      mass_max_(mass_max),
      payload_(payload) {
  const std::string prefix = "mass properties '" + name_ + "': ";
  if (fits_.size() != kMassPropertyColumnCount || reports_.size() != kMassPropertyColumnCount) {
    throw std::invalid_argument(prefix + "needs " + std::to_string(kMassPropertyColumnCount) +
                                " fits and reports, got " + std::to_string(fits_.size()) + " and " +
                                std::to_string(reports_.size()));
  }
  if (!(std::isfinite(mass_min) && std::isfinite(mass_max) && mass_min > 0.0 &&
        mass_max > mass_min)) {
    throw std::invalid_argument(prefix + "mass range must satisfy 0 < min < max, got [" +
                                util::Json::FormatNumber(mass_min) + ", " +
                                util::Json::FormatNumber(mass_max) + "] kg");
  }
  if (!std::isfinite(payload.delta_mass) || !payload.cg_B.allFinite() ||
      !payload.radii_of_gyration.allFinite()) {
    throw std::invalid_argument(prefix + "payload correction must be finite");
  }
  for (const auto& fit : fits_) {
    horner_terms_ = std::max(horner_terms_, fit.coefficients().size());
  }
  constexpr std::size_t kColumns = kMassPropertyColumnCount;
  horner_.assign(horner_terms_ * kColumns, 0.0);
  for (std::size_t c = 0; c < kColumns; ++c) {
    const auto& coefficients = fits_[c].coefficients();
    for (std::size_t k = 0; k < coefficients.size(); ++k) {
      horner_[k * kColumns + c] = coefficients[k];
    }
    fit_x_min_[c] = fits_[c].x_min();
    fit_x_max_[c] = fits_[c].x_max();
  }
}

void MassPropertiesModel::CheckMass(double mass) const {
  if (!std::isfinite(mass)) {
    throw std::invalid_argument("mass properties '" + name_ + "': mass is not finite");
  }
  const double table_mass = mass - payload_.delta_mass;
  if (!(table_mass > 0.0)) {
    throw std::invalid_argument(
        "mass properties '" + name_ + "': mass " + util::Json::FormatNumber(mass) + " kg leaves " +
        util::Json::FormatNumber(table_mass) + " kg for the table part, which must be positive");
  }
}

MassProperties MassPropertiesModel::Evaluate(double mass) const {
  CheckMass(mass);
  const double table_mass = mass - payload_.delta_mass;
  const bool clamped = table_mass < mass_min_ || table_mass > mass_max_;
  const double m_eval = std::clamp(table_mass, mass_min_, mass_max_);
  // Polynomial::Evaluate of every fit at m_eval, term for term, in one loop over the columns.
  constexpr std::size_t kColumns = kMassPropertyColumnCount;
  std::array<double, kColumns> u;
  std::array<double, kColumns> du_dx;
  for (std::size_t c = 0; c < kColumns; ++c) {
    du_dx[c] = 2.0 / (fit_x_max_[c] - fit_x_min_[c]);
    u[c] = (2.0 * m_eval - fit_x_min_[c] - fit_x_max_[c]) / (fit_x_max_[c] - fit_x_min_[c]);
  }
  std::array<double, kColumns> v;  // the values, p of the Horner loop
  std::array<double, kColumns> d;  // the slopes in scaled x, dp of the loop
  // Three columns at a time, their sums in registers.
  static_assert(kColumns % 3 == 0);
  for (std::size_t c = 0; c < kColumns; c += 3) {
    double p0 = 0.0, p1 = 0.0, p2 = 0.0;
    double dp0 = 0.0, dp1 = 0.0, dp2 = 0.0;
    const double u0 = u[c], u1 = u[c + 1], u2 = u[c + 2];
    for (std::size_t k = horner_terms_; k-- > 0;) {
      const double* coefficient = horner_.data() + k * kColumns + c;
      dp0 = dp0 * u0 + p0;
      dp1 = dp1 * u1 + p1;
      dp2 = dp2 * u2 + p2;
      p0 = p0 * u0 + coefficient[0];
      p1 = p1 * u1 + coefficient[1];
      p2 = p2 * u2 + coefficient[2];
    }
    v[c] = p0;
    v[c + 1] = p1;
    v[c + 2] = p2;
    d[c] = dp0;
    d[c + 1] = dp1;
    d[c + 2] = dp2;
  }
  for (std::size_t c = 0; c < kColumns; ++c) d[c] = clamped ? 0.0 : d[c] * du_dx[c];
  MassProperties out;
  out.mass = mass;
  const Eigen::Vector3d c_t(v[kXcg], v[kYcg], v[kZcg]);
  const Eigen::Vector3d dc_t(d[kXcg], d[kYcg], d[kZcg]);
  Eigen::Matrix3d i_t;
  i_t << v[kIxx], v[kIxy], v[kIxz], v[kIxy], v[kIyy], v[kIyz], v[kIxz], v[kIyz], v[kIzz];
  Eigen::Matrix3d di_t;
  di_t << d[kIxx], d[kIxy], d[kIxz], d[kIxy], d[kIyy], d[kIyz], d[kIxz], d[kIyz], d[kIzz];
  const double dm = payload_.delta_mass;
  if (dm == 0.0) {
    out.cg_B = c_t;
    out.d_cg_d_mass = dc_t;
    out.inertia_B = i_t;
    out.d_inertia_d_mass = di_t;
    return out;
  }
  // m c = m_t c_t + dm r_p, with dm fixed, so dm_t/dm = 1.
  const Eigen::Vector3d& r_p = payload_.cg_B;
  const Eigen::Vector3d c = (table_mass * c_t + dm * r_p) / mass;
  const Eigen::Vector3d dc = (c_t + table_mass * dc_t - c) / mass;
  const Eigen::Vector3d d1 = c_t - c;
  const Eigen::Vector3d d2 = r_p - c;
  const Eigen::Matrix3d own =
      dm * payload_.radii_of_gyration.cwiseProduct(payload_.radii_of_gyration).asDiagonal();
  out.cg_B = c;
  out.d_cg_d_mass = dc;
  out.inertia_B = i_t + table_mass * ParallelAxis(d1) + own + dm * ParallelAxis(d2);
  out.d_inertia_d_mass = di_t + ParallelAxis(d1) +
                         table_mass * ParallelAxisDerivative(d1, dc_t - dc) +
                         dm * ParallelAxisDerivative(d2, -dc);
  return out;
}

}  // namespace titan::vehicle
