#pragma once
// The simplified analog autopilot of the six-DOF flight (the paper's Fig. 3), as a continuous-time
// law evaluated in every derivative pass. Per channel (roll about X_B, pitch about Y_B, yaw about
// Z_B) it commands a control deflection c [rad] whose positive sense produces a positive moment
// about that axis (docs/models.md, TVC conventions):
//
//   c = K_a e + K_e z - K_r (w - w_cmd) - K_w w' - r(t) K_n (n + K_i xi)
//
// e: attitude error (the rotation from the body to the commanded attitude, in body axes, as
// sin(angle) * axis); z its integral (z' = e where K_e is non-zero, reset when the phase or the
// steering mode changes), which removes the steady error a cg offset's moment would leave;
// w - w_cmd: body rate error; w': body angular acceleration, which depends on
// c itself (the algebraic loop the flight solves exactly before clamping); n: lateral specific
// force of the channel (pitch: -a_z, yaw: +a_y; positive when the nose is above / right of the
// air flow), and xi its pseudo integral, xi' = r(t) n - leak xi (kPseudoIntegralLeak); r(t) the
// load-relief ramp (0 outside load relief). The roll channel has no lateral terms.

#include <array>
#include <string>
#include <vector>

namespace titan::gnc {

//! [1/s] leak of the lateral pseudo integral: xi' = r(t) n - kPseudoIntegralLeak xi.
inline constexpr double kPseudoIntegralLeak = 0.2;

//! Gains of one channel.
struct ChannelGains {
  double attitude = 0.0;           //!< K_a [rad/rad]
  double attitude_integral = 0.0;  //!< K_e [1/s] on the integral of the attitude error
  double rate = 0.0;               //!< K_r [s]
  double acceleration = 0.0;       //!< K_w [s^2]
  double lateral = 0.0;            //!< K_n [rad per m/s^2] (load relief)
  double integral = 0.0;           //!< K_i [1/s], weight of the pseudo integral
};

//! Channels in the order roll, pitch, yaw.
enum AutopilotChannel : int { kRoll = 0, kPitch = 1, kYaw = 2 };

//! The gains of all three channels at one time: without load relief, and the design with load
//! relief that the flight blends in with the ramp r(t): gains = channel + r (relief - channel).
//! Where no relief is designed, relief equals channel.
struct AutopilotGains {
  std::array<ChannelGains, 3> channel;
  std::array<ChannelGains, 3> relief;

  //! The blend at ramp r in [0, 1].
  std::array<ChannelGains, 3> Blend(double r) const;
};

//! Gains piecewise linear in time between break points, held constant outside them.
class GainTable {
 public:
  GainTable() = default;
  //! times strictly increasing and finite, one AutopilotGains per time, every gain finite.
  //! Throws std::invalid_argument naming the index and the rule.
  GainTable(std::vector<double> times, std::vector<AutopilotGains> gains);

  //! Interpolated gains at t [s]; all zero (open loop) for an empty table.
  AutopilotGains At(double t) const;
  //! d(At)/dt [gain units / s] at t: the slope of the piece At(t) interpolates on (zero before
  //! the first and from the last break point, and for an empty table).
  AutopilotGains Slope(double t) const;
  bool empty() const { return times_.empty(); }
  const std::vector<double>& times() const { return times_; }  //!< [s] the break points
  const std::vector<AutopilotGains>& gains() const { return gains_; }

 private:
  std::vector<double> times_;
  std::vector<AutopilotGains> gains_;
};

//! Which engines burn: the plant changes abruptly between phases, so each has its own table
//! (interpolating gains across a staging would mix plants of very different authority).
enum class AutopilotPhase : int {
  kSrm = 0,           //!< SRMs alone
  kSrmAndStage1 = 1,  //!< SRM tail-off with stage I burning
  kStage1 = 2,        //!< stage I alone
  kStage2 = 3,        //!< stage II (roll by its roll-control jets)
  kCoast = 4,         //!< nothing burns: no control
};
inline constexpr int kAutopilotPhaseCount = 5;

//! "srm", "srm_and_stage1", "stage1", "stage2", "coast".
const char* AutopilotPhaseName(AutopilotPhase phase);

//! The autopilot's gain schedule: one table per phase.
class AutopilotSchedule {
 public:
  AutopilotSchedule() = default;
  explicit AutopilotSchedule(std::array<GainTable, kAutopilotPhaseCount> tables)
      : tables_(std::move(tables)) {}

  AutopilotGains At(AutopilotPhase phase, double t) const {
    return tables_[static_cast<std::size_t>(phase)].At(t);
  }
  AutopilotGains Slope(AutopilotPhase phase, double t) const {
    return tables_[static_cast<std::size_t>(phase)].Slope(t);
  }
  const GainTable& table(AutopilotPhase phase) const {
    return tables_[static_cast<std::size_t>(phase)];
  }
  //! Every table's break points, sorted [s].
  std::vector<double> BreakTimes() const;
  bool empty() const;

 private:
  std::array<GainTable, kAutopilotPhaseCount> tables_;
};

//! Load-relief ramp r(t): 0 before start, rising linearly to 1 over `ramp` seconds, 1 until
//! end - ramp, falling to 0 at end (start < end, 0 < ramp <= (end - start) / 2).
double LoadReliefRamp(double t, double start, double end, double ramp);
//! d(LoadReliefRamp)/dt [1/s] at t: of the piece LoadReliefRamp(t) takes (0 where it is 0 or 1).
double LoadReliefRampSlope(double t, double start, double end, double ramp);

}  // namespace titan::gnc
