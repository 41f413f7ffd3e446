#pragma once
// The missions a server flies: every mission directory under one folder, loaded and validated
// once at start-up (common/mission LoadMission), each with its autopilot gain schedule designed
// once (sim::DesignAutopilot), shared read-only by the worker threads.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/gnc/autopilot.h"
#include "common/mission/mission.h"

namespace titan::server {

class MissionCatalog {
 public:
  MissionCatalog() = default;

  //! Loads every sub-directory of `directory` as a mission named after the sub-directory.
  //! Throws std::invalid_argument naming the directory (not a directory, no missions) or, from
  //! LoadMission, the mission file, field and rule broken.
  static MissionCatalog Load(const std::string& directory);

  //! Adds an already loaded mission under `name` (replacing one of that name) and designs its
  //! autopilot schedule.
  void Add(const std::string& name, std::shared_ptr<const mission::Mission> mission);
  //! The autopilot schedule of mission `name`, or null.
  std::shared_ptr<const gnc::AutopilotSchedule> Autopilot(const std::string& name) const;

  //! The mission called `name`, or null.
  std::shared_ptr<const mission::Mission> Find(const std::string& name) const;
  //! Mission names in alphabetical order.
  std::vector<std::string> Names() const;
  bool empty() const { return missions_.empty(); }

 private:
  std::map<std::string, std::shared_ptr<const mission::Mission>> missions_;
  std::map<std::string, std::shared_ptr<const gnc::AutopilotSchedule>> autopilots_;
};

}  // namespace titan::server
