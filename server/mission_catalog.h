#pragma once
// The missions a server flies: every mission directory under one folder, loaded and validated
// once at start-up (common/mission LoadMission), each with its autopilot gain schedule designed
// once (sim::DesignAutopilot) and its targeting problem read once (targeting::LoadTargetingSpec),
// shared read-only by the worker threads. A mission without a usable targeting section is
// still flown (simulations); optimisation requests for it are rejected with the reason kept
// here.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/gnc/autopilot.h"
#include "common/mission/mission.h"
#include "common/targeting/targeting_spec.h"

namespace titan::server {

class MissionCatalog {
 public:
  MissionCatalog() = default;

  //! Loads every sub-directory of `directory` as a mission named after the sub-directory.
  //! Throws std::invalid_argument naming the directory (not a directory, no missions) or, from
  //! LoadMission, the mission file, field and rule broken.
  static MissionCatalog Load(const std::string& directory);

  //! Adds an already loaded mission under `name` (replacing one of that name), designs its
  //! autopilot schedule and loads its targeting problem (a failure is kept, not thrown).
  void Add(const std::string& name, std::shared_ptr<const mission::Mission> mission);
  //! The autopilot schedule of mission `name`, or null.
  std::shared_ptr<const gnc::AutopilotSchedule> Autopilot(const std::string& name) const;

  //! The targeting problem of mission `name`, or null (no such mission, or TargetingError).
  std::shared_ptr<const targeting::TargetingSpec> Targeting(const std::string& name) const;
  //! Why mission `name` has no targeting problem (LoadTargetingSpec's message naming the file
  //! and field); empty when it has one or there is no such mission.
  std::string TargetingError(const std::string& name) const;

  //! The mission called `name`, or null.
  std::shared_ptr<const mission::Mission> Find(const std::string& name) const;
  //! Mission names in alphabetical order.
  std::vector<std::string> Names() const;
  bool empty() const { return missions_.empty(); }

 private:
  std::map<std::string, std::shared_ptr<const mission::Mission>> missions_;
  std::map<std::string, std::shared_ptr<const gnc::AutopilotSchedule>> autopilots_;
  std::map<std::string, std::shared_ptr<const targeting::TargetingSpec>> specs_;
  std::map<std::string, std::string> spec_errors_;
};

}  // namespace titan::server
