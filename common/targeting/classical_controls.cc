#include "common/targeting/classical_controls.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/math/quaternion.h"

namespace titan::targeting {

namespace {

// Index of the control with this quantity and segment, or -1.
int ControlIndex(const TargetingSpec& spec, ControlQuantity q, int segment) {
  for (std::size_t k = 0; k < spec.controls.size(); ++k) {
    if (spec.controls[k].quantity == q && spec.controls[k].segment == segment) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

}  // namespace

ClassicalControls FitOpenLoopControls(const TargetingSpec& spec, const mission::Mission& mission,
                                      const sim::FlightResult& flight, const Eigen::VectorXd& x) {
  if (x.size() != static_cast<Eigen::Index>(spec.controls.size())) {
    throw std::invalid_argument("FitOpenLoopControls: " + std::to_string(x.size()) +
                                " values for " + std::to_string(spec.controls.size()) +
                                " controls");
  }
  if (flight.history.size() < 2) {
    throw std::invalid_argument("FitOpenLoopControls: the flight has no history to fit");
  }
  mission::Stage0Steering steering = mission.stage0_steering();
  mission::BurnoutAim aim = mission.stage1_burnout_aim();
  double cutoff = 0.0;
  ApplyControls(spec, std::vector<double>(x.data(), x.data() + x.size()), &steering, &aim, &cutoff);
  const double relief_start = mission.event(mission::EventId::kLoadReliefStart).time;
  // The fit starts where the first segment that ends after relief_start starts.
  double first_start = relief_start;
  for (const auto& seg : steering.segments) {
    if (seg.end > relief_start) first_start = std::min(first_start, seg.start);
  }

  // Cumulative body-frame angles of the flown attitude from first_start on, at each sample.
  std::vector<double> t;
  std::vector<Eigen::Vector3d> angle;
  Eigen::Matrix3d previous;
  for (const auto& s : flight.history) {
    if (s.t < first_start) continue;
    const Eigen::Matrix3d R = math::RotationMatrix(s.q_IB);
    if (t.empty()) {
      angle.push_back(Eigen::Vector3d::Zero());
    } else if (s.t == t.back()) {
      continue;  // an event sample repeats the step end
    } else {
      const Eigen::AngleAxisd step(previous.transpose() * R);
      angle.push_back(angle.back() + step.angle() * step.axis());
    }
    t.push_back(s.t);
    previous = R;
  }

  ClassicalControls out;
  out.x = x;
  double pitch0 = 0.0;  // the fitted program's cumulative angles at the segment start
  double yaw0 = 0.0;
  for (std::size_t k = 0; k < steering.segments.size(); ++k) {
    const auto& seg = steering.segments[k];
    if (seg.end <= relief_start) continue;
    const int segment = static_cast<int>(k) + 1;
    const int i_rate = ControlIndex(spec, ControlQuantity::kPitchRate, segment);
    const int i_accel = ControlIndex(spec, ControlQuantity::kPitchAcceleration, segment);
    const int i_yaw = ControlIndex(spec, ControlQuantity::kYawRate, segment);
    // The flown angles over the segment, relative to the fitted program at its start.
    std::vector<double> tau, pitch, yaw;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < seg.start || t[i] > seg.end) continue;
      tau.push_back(t[i] - seg.start);
      pitch.push_back(angle[i].y() - pitch0);
      yaw.push_back(angle[i].z() - yaw0);
    }
    if (tau.size() < 3) {
      throw std::invalid_argument("FitOpenLoopControls: segment " + std::to_string(segment) +
                                  " has " + std::to_string(tau.size()) +
                                  " samples in the flight's history (3 or more needed)");
    }
    const auto n = static_cast<Eigen::Index>(tau.size());
    const Eigen::Map<const Eigen::VectorXd> tt(tau.data(), n), pp(pitch.data(), n),
        yy(yaw.data(), n);
    // Pitch: rate and acceleration where both are controls, the rate alone where only it is
    // (the acceleration stays), nothing otherwise. Yaw: the rate, its acceleration kept.
    double w = seg.pitch_rate, wdot = seg.pitch_acceleration, r = seg.yaw_rate;
    const Eigen::VectorXd half_t2 = 0.5 * tt.array().square().matrix();
    if (i_rate >= 0 && i_accel >= 0) {
      Eigen::MatrixXd M(n, 2);
      M << tt, half_t2;
      const Eigen::Vector2d c = M.colPivHouseholderQr().solve(pp);
      w = c[0];
      wdot = c[1];
    } else if (i_rate >= 0) {
      w = tt.dot(pp - wdot * half_t2) / tt.squaredNorm();
    }
    const Eigen::VectorXd yaw_accel_part = seg.yaw_acceleration * half_t2;
    if (i_yaw >= 0) r = tt.dot(yy - yaw_accel_part) / tt.squaredNorm();
    // A fitted value outside its control's bounds is clamped (and counted); the residual and
    // the next segment's start are those of the clamped program.
    const auto set = [&](int i, double* v) {
      if (i < 0) return;
      const auto& d = spec.controls[static_cast<std::size_t>(i)];
      const double c = std::clamp(*v, d.lower, d.upper);
      if (c != *v) ++out.clamped;
      *v = c;
      out.x[i] = c;
    };
    set(i_rate, &w);
    set(i_accel, &wdot);
    set(i_yaw, &r);
    const Eigen::VectorXd pitch_fit = w * tt + wdot * half_t2;
    const Eigen::VectorXd yaw_fit = r * tt + yaw_accel_part;
    out.max_pitch_error = std::max(out.max_pitch_error, (pitch_fit - pp).cwiseAbs().maxCoeff());
    out.max_yaw_error = std::max(out.max_yaw_error, (yaw_fit - yy).cwiseAbs().maxCoeff());
    const double d = seg.end - seg.start;
    pitch0 += w * d + 0.5 * wdot * d * d;
    yaw0 += r * d + 0.5 * seg.yaw_acceleration * d * d;
    ++out.segments_fitted;
  }
  return out;
}

}  // namespace titan::targeting
