#pragma once
// Test support: the bundled Titan IV mission, its winds and its autopilot schedule, loaded or
// designed once per test binary (shared by the flight and targeting tests).

#include <string>

#include "common/gnc/autopilot.h"
#include "common/mission/mission.h"
#include "common/mission/wind_file.h"
#include "common/sim/autopilot_schedule_design.h"

namespace titan::sim::testing_support {

inline const mission::Mission& Titan4() {
  static const mission::Mission m =
      mission::LoadMission(std::string(TITAN_DATA_DIR) + "/missions/titan4");
  return m;
}

inline environment::WindProfile Wind(const std::string& name) {
  return mission::ReadWindProfile(std::string(TITAN_DATA_DIR) + "/winds/" + name + ".csv");
}

inline const gnc::AutopilotSchedule& Autopilot() {
  static const gnc::AutopilotSchedule a = DesignAutopilot(Titan4());
  return a;
}

}  // namespace titan::sim::testing_support
