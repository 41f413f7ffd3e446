#include "common/sim/engine_set.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "common/dynamics/rigid_body.h"
#include "common/dynamics/thrust_vector.h"
#include "common/gnc/autopilot.h"

namespace titan::sim {

Eigen::Vector2d RollMix(const Eigen::Vector3d& point_B) {
  const Eigen::Vector2d yz(point_B.y(), point_B.z());
  const double r = yz.norm();
  return r > 0.1 ? Eigen::Vector2d(yz / r) : Eigen::Vector2d::Zero();
}

EngineSet ActiveEngines(const vehicle::Vehicle& vehicle, bool srm, double srm_time, bool stage1,
                        bool stage2, double p_ambient) {
  EngineSet set;
  if (srm) {
    const auto& motors = vehicle.srm();
    for (int k = 0; k < motors.count(); ++k) {
      const auto f = motors.MotorThrust(k, srm_time, p_ambient);
      ActiveEngine& e = set.engine[static_cast<std::size_t>(set.count++)];
      e.thrust = f.thrust;
      e.point_B = motors.motors()[static_cast<std::size_t>(k)].thrust_point_B;
      e.max_deflection = motors.tvc().max_deflection;
      e.roll_mix = RollMix(e.point_B);
      set.thrust += f.thrust;
      set.flow += f.flow;
    }
  }
  for (int s = 0; s < 2; ++s) {
    if (!(s == 0 ? stage1 : stage2)) continue;
    const auto& stage = vehicle.stage(s);
    for (const auto& engine : stage.engines) {
      if (set.count == static_cast<int>(set.engine.size())) break;
      const auto f = engine.Thrust(p_ambient);
      ActiveEngine& e = set.engine[static_cast<std::size_t>(set.count++)];
      e.thrust = f.thrust;
      e.point_B = engine.gimbal_point_B();
      e.max_deflection = engine.tvc().max_deflection;
      e.roll_mix = RollMix(e.point_B);
      set.thrust += f.thrust;
      set.flow += f.flow;
    }
    set.roll_jet_torque = std::max(set.roll_jet_torque, stage.roll_control_max_torque);
  }
  return set;
}

namespace {

// std::tan of the deflection angles of one ThrustAt call, each distinct angle once: engines
// with the same roll mixing (the two SRMs in yaw, the two stage I engines in pitch) share
// their deflection along an axis, and a zero angle (the autopilot loop starts from c = 0) is
// its own tangent. Bit for bit std::tan.
class TangentMemo {
 public:
  double operator()(double angle) {
    if (angle == 0.0) return angle;  // tan(+-0) = +-0
    const auto bits = std::bit_cast<std::uint64_t>(angle);
    for (int k = 0; k < count_; ++k) {
      if (bits_[static_cast<std::size_t>(k)] == bits) return tan_[static_cast<std::size_t>(k)];
    }
    const double t = std::tan(angle);
    if (count_ < static_cast<int>(bits_.size())) {
      bits_[static_cast<std::size_t>(count_)] = bits;
      tan_[static_cast<std::size_t>(count_)] = t;
      ++count_;
    }
    return t;
  }

 private:
  std::array<std::uint64_t, 12> bits_;  // filled below count_
  std::array<double, 12> tan_;
  int count_ = 0;
};

}  // namespace

ThrustLoads ThrustAt(const EngineSet& set, const Eigen::Vector3d& cg_B, const Eigen::Vector3d& c,
                     bool clamp, bool jacobians) {
  ThrustLoads out;
  TangentMemo tangent;
  for (int k = 0; k < set.count; ++k) {
    const ActiveEngine& e = set.engine[static_cast<std::size_t>(k)];
    double pitch = c[gnc::kPitch] + e.roll_mix[0] * c[gnc::kRoll];
    double yaw = c[gnc::kYaw] + e.roll_mix[1] * c[gnc::kRoll];
    if (clamp) {
      const double lim = e.max_deflection;
      if (std::abs(pitch) > lim || std::abs(yaw) > lim) out.limited = true;
      pitch = std::clamp(pitch, -lim, lim);
      yaw = std::clamp(yaw, -lim, lim);
    }
    out.max_deflection = std::max({out.max_deflection, std::abs(pitch), std::abs(yaw)});
    if (!jacobians) {
      const auto fm = dynamics::EngineForceMoment(
          e.thrust, dynamics::ThrustDirectionVectorFromTangents(tangent(pitch), tangent(yaw)),
          e.point_B, cg_B);
      out.force_B += fm.force_B;
      out.moment_B += fm.moment_B;
      continue;
    }
    const auto d = dynamics::ThrustDirectionFromTangents(tangent(pitch), tangent(yaw));
    const auto fm = dynamics::EngineForceMoment(e.thrust, d.direction_B, e.point_B, cg_B);
    out.force_B += fm.force_B;
    out.moment_B += fm.moment_B;
    Eigen::Matrix3d dF;
    dF.col(gnc::kRoll) = e.thrust * (e.roll_mix[0] * d.d_pitch + e.roll_mix[1] * d.d_yaw);
    dF.col(gnc::kPitch) = e.thrust * d.d_pitch;
    dF.col(gnc::kYaw) = e.thrust * d.d_yaw;
    out.d_force_dc += dF;
    out.d_moment_dc += dynamics::Skew(e.point_B - cg_B) * dF;
  }
  if (set.roll_jet_torque > 0.0) {
    double u = c[gnc::kRoll] / kRollJetFullCommand;
    if (clamp) {
      if (std::abs(u) > 1.0) out.limited = true;
      u = std::clamp(u, -1.0, 1.0);
    }
    out.moment_B.x() += set.roll_jet_torque * u;
    if (jacobians) out.d_moment_dc(0, gnc::kRoll) += set.roll_jet_torque / kRollJetFullCommand;
  }
  return out;
}

}  // namespace titan::sim
