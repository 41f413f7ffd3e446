#pragma once
// One accepted targeting request, validated and ready to run.

#include <chrono>
#include <memory>
#include <string>

#include "common/environment/wind_profile.h"
#include "common/gnc/autopilot.h"
#include "common/mission/mission.h"

namespace titan::server {

struct Job {
  std::string request_id{};
  std::string client_id{};
  std::string mission_name{};
  std::shared_ptr<const mission::Mission> mission{};
  std::shared_ptr<const environment::WindProfile> wind{};
  std::string model{};                                        //!< "6dof" or "3dof"
  std::shared_ptr<const gnc::AutopilotSchedule> autopilot{};  //!< the mission's (6-DOF)
  bool simulate_only = true;                         //!< false: optimise (not available yet)
  double history_interval_s = 0.0;                   //!< [s] 0: no time history
  std::chrono::steady_clock::time_point accepted{};  //!< when the server accepted it
};

}  // namespace titan::server
