#include "server/mission_catalog.h"

#include <filesystem>
#include <stdexcept>
#include <utility>

#include "common/sim/autopilot_schedule_design.h"

namespace titan::server {

MissionCatalog MissionCatalog::Load(const std::string& directory) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(directory)) {
    throw std::invalid_argument("missions directory '" + directory + "' is not a directory");
  }
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (entry.is_directory()) dirs.push_back(entry.path());
  }
  if (dirs.empty()) {
    throw std::invalid_argument("missions directory '" + directory +
                                "' holds no mission directory");
  }
  MissionCatalog catalog;
  for (const auto& dir : dirs) {
    catalog.Add(dir.filename().string(),
                std::make_shared<const mission::Mission>(mission::LoadMission(dir.string())));
  }
  return catalog;
}

void MissionCatalog::Add(const std::string& name, std::shared_ptr<const mission::Mission> mission) {
  autopilots_[name] =
      std::make_shared<const gnc::AutopilotSchedule>(sim::DesignAutopilot(*mission));
  specs_.erase(name);
  spec_errors_.erase(name);
  try {
    specs_[name] =
        std::make_shared<const targeting::TargetingSpec>(targeting::LoadTargetingSpec(*mission));
  } catch (const std::exception& e) {
    spec_errors_[name] = e.what();
  }
  missions_[name] = std::move(mission);
}

std::shared_ptr<const gnc::AutopilotSchedule> MissionCatalog::Autopilot(
    const std::string& name) const {
  const auto it = autopilots_.find(name);
  return it == autopilots_.end() ? nullptr : it->second;
}

std::shared_ptr<const targeting::TargetingSpec> MissionCatalog::Targeting(
    const std::string& name) const {
  const auto it = specs_.find(name);
  return it == specs_.end() ? nullptr : it->second;
}

std::string MissionCatalog::TargetingError(const std::string& name) const {
  const auto it = spec_errors_.find(name);
  return it == spec_errors_.end() ? "" : it->second;
}

std::shared_ptr<const mission::Mission> MissionCatalog::Find(const std::string& name) const {
  const auto it = missions_.find(name);
  return it == missions_.end() ? nullptr : it->second;
}

std::vector<std::string> MissionCatalog::Names() const {
  std::vector<std::string> names;
  for (const auto& [name, mission] : missions_) names.push_back(name);
  return names;
}

}  // namespace titan::server
