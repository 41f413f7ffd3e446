#include "common/gnc/autopilot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/util/messages.h"

namespace titan::gnc {

namespace {

bool AllFinite(const AutopilotGains& g) {
  for (const auto* set : {&g.channel, &g.relief}) {
    for (const auto& c : *set) {
      for (double v :
           {c.attitude, c.attitude_integral, c.rate, c.acceleration, c.lateral, c.integral}) {
        if (!std::isfinite(v)) return false;
      }
    }
  }
  return true;
}

ChannelGains Blend(const ChannelGains& a, const ChannelGains& b, double u) {
  auto mix = [u](double x, double y) { return x + u * (y - x); };
  return {mix(a.attitude, b.attitude), mix(a.attitude_integral, b.attitude_integral),
          mix(a.rate, b.rate),         mix(a.acceleration, b.acceleration),
          mix(a.lateral, b.lateral),   mix(a.integral, b.integral)};
}

}  // namespace

GainTable::GainTable(std::vector<double> times, std::vector<AutopilotGains> gains)
    : times_(std::move(times)), gains_(std::move(gains)) {
  using util::Str;
  if (times_.empty() || times_.size() != gains_.size()) {
    throw std::invalid_argument(
        "GainTable needs one gain set per break time and at least "
        "one; got " +
        std::to_string(times_.size()) + " times and " + std::to_string(gains_.size()) +
        " gain sets");
  }
  for (std::size_t k = 0; k < times_.size(); ++k) {
    if (!std::isfinite(times_[k]) || (k > 0 && !(times_[k] > times_[k - 1]))) {
      throw std::invalid_argument(
          "GainTable times must be finite and strictly increasing; "
          "time " +
          std::to_string(k) + " is " + Str(times_[k]) + " s");
    }
    if (!AllFinite(gains_[k])) {
      throw std::invalid_argument("GainTable gains at break " + std::to_string(k) +
                                  " (t = " + Str(times_[k]) + " s) are not all finite");
    }
  }
}

AutopilotGains GainTable::At(double t) const {
  if (times_.empty()) return {};
  if (t <= times_.front()) return gains_.front();
  if (t >= times_.back()) return gains_.back();
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - times_.begin()) - 1;
  const double u = (t - times_[k]) / (times_[k + 1] - times_[k]);
  AutopilotGains g;
  for (std::size_t c = 0; c < 3; ++c) {
    g.channel[c] = Blend(gains_[k].channel[c], gains_[k + 1].channel[c], u);
    g.relief[c] = Blend(gains_[k].relief[c], gains_[k + 1].relief[c], u);
  }
  return g;
}

AutopilotGains GainTable::Slope(double t) const {
  if (times_.empty() || t <= times_.front() || t >= times_.back()) return {};
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - times_.begin()) - 1;
  const double inv = 1.0 / (times_[k + 1] - times_[k]);
  auto slope = [inv](const ChannelGains& a, const ChannelGains& b) {
    auto d = [inv](double x, double y) { return (y - x) * inv; };
    return ChannelGains{d(a.attitude, b.attitude), d(a.attitude_integral, b.attitude_integral),
                        d(a.rate, b.rate),         d(a.acceleration, b.acceleration),
                        d(a.lateral, b.lateral),   d(a.integral, b.integral)};
  };
  AutopilotGains g;
  for (std::size_t c = 0; c < 3; ++c) {
    g.channel[c] = slope(gains_[k].channel[c], gains_[k + 1].channel[c]);
    g.relief[c] = slope(gains_[k].relief[c], gains_[k + 1].relief[c]);
  }
  return g;
}

std::array<ChannelGains, 3> AutopilotGains::Blend(double r) const {
  std::array<ChannelGains, 3> out;
  for (std::size_t c = 0; c < 3; ++c) out[c] = titan::gnc::Blend(channel[c], relief[c], r);
  return out;
}

const char* AutopilotPhaseName(AutopilotPhase phase) {
  switch (phase) {
    case AutopilotPhase::kSrm:
      return "srm";
    case AutopilotPhase::kSrmAndStage1:
      return "srm_and_stage1";
    case AutopilotPhase::kStage1:
      return "stage1";
    case AutopilotPhase::kStage2:
      return "stage2";
    case AutopilotPhase::kCoast:
      return "coast";
  }
  return "unknown";
}

std::vector<double> AutopilotSchedule::BreakTimes() const {
  std::vector<double> all;
  for (const auto& t : tables_) all.insert(all.end(), t.times().begin(), t.times().end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

bool AutopilotSchedule::empty() const {
  return std::all_of(tables_.begin(), tables_.end(), [](const GainTable& t) { return t.empty(); });
}

double LoadReliefRamp(double t, double start, double end, double ramp) {
  if (t <= start || t >= end) return 0.0;
  return std::min({1.0, (t - start) / ramp, (end - t) / ramp});
}

double LoadReliefRampSlope(double t, double start, double end, double ramp) {
  if (t <= start || t >= end) return 0.0;
  const double rise = (t - start) / ramp;
  const double fall = (end - t) / ramp;
  // The piece std::min picks in LoadReliefRamp (the first of equal ones).
  if (1.0 <= rise && 1.0 <= fall) return 0.0;
  return rise <= fall ? 1.0 / ramp : -1.0 / ramp;
}

}  // namespace titan::gnc
