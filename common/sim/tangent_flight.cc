#include "common/sim/tangent_flight.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace titan::sim {

SeedActivity SeedActivity::Of(const TangentSeeds& seeds, const gnc::OpenLoopSchedule& schedule) {
  SeedActivity out;
  for (const OpenLoopSeed& s : seeds.open_loop) {
    out.open_loop_start = std::min(out.open_loop_start, schedule.segments().at(s.segment).t_start);
  }
  out.aims = seeds.stage1_aim_radius >= 0 || seeds.stage1_aim_radius_rate >= 0 ||
             seeds.stage2_cutoff_true_anomaly >= 0;
  out.initial_state = seeds.initial_state.size() > 0;
  return out;
}

void TangentSeeds::Validate(std::size_t schedule_segments, int state_size, int width) const {
  if (width != kTangentWidth && width != kWideTangentWidth) {
    throw std::invalid_argument("TangentSeeds: width " + std::to_string(width) + " is not " +
                                std::to_string(kTangentWidth) + " or " +
                                std::to_string(kWideTangentWidth));
  }
  std::vector<bool> used(static_cast<std::size_t>(width), false);
  for (std::size_t i = 0; i < open_loop.size(); ++i) {
    const OpenLoopSeed& s = open_loop[i];
    const std::string who = "TangentSeeds.open_loop[" + std::to_string(i) + "]: ";
    if (s.direction < 0 || s.direction >= width) {
      throw std::invalid_argument(who + "direction " + std::to_string(s.direction) +
                                  " is outside [0, " + std::to_string(width) + ")");
    }
    if (used[static_cast<std::size_t>(s.direction)]) {
      throw std::invalid_argument(who + "direction " + std::to_string(s.direction) +
                                  " is seeded twice");
    }
    used[static_cast<std::size_t>(s.direction)] = true;
    if (s.axis < 0 || s.axis > 2) {
      throw std::invalid_argument(who + "axis " + std::to_string(s.axis) + " is not 0, 1 or 2");
    }
    if (s.segment >= schedule_segments) {
      throw std::invalid_argument(who + "segment " + std::to_string(s.segment) +
                                  " is outside the schedule's " +
                                  std::to_string(schedule_segments) + " segments");
    }
  }
  for (const auto& [direction, what] :
       {std::pair{stage1_aim_radius, "stage1_aim_radius"},
        std::pair{stage1_aim_radius_rate, "stage1_aim_radius_rate"},
        std::pair{stage2_cutoff_true_anomaly, "stage2_cutoff_true_anomaly"}}) {
    if (direction < 0) continue;
    if (direction >= width || used[static_cast<std::size_t>(direction)]) {
      throw std::invalid_argument(std::string("TangentSeeds.") + what + ": direction " +
                                  std::to_string(direction) + " is out of range or seeded twice");
    }
    used[static_cast<std::size_t>(direction)] = true;
  }
  if (initial_state.size() != 0 &&
      (initial_state.rows() != state_size || initial_state.cols() != width)) {
    throw std::invalid_argument(
        "TangentSeeds.initial_state is " + std::to_string(initial_state.rows()) + " x " +
        std::to_string(initial_state.cols()) + "; it must be " + std::to_string(state_size) +
        " x " + std::to_string(width) + " (or empty)");
  }
}

}  // namespace titan::sim
