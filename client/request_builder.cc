#include "client/request_builder.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>
#include <stdexcept>

#include "common/mission/wind_file.h"
#include "common/targeting/solution_table.h"
#include "common/util/json.h"

namespace titan::client {

std::string NewClientId() {
  char host[128] = {};
  if (gethostname(host, sizeof(host) - 1) != 0 || host[0] == '\0') std::snprintf(host, 6, "titan");
  std::random_device random;
  char tail[16];
  std::snprintf(tail, sizeof(tail), "%08x", static_cast<unsigned>(random()));
  return std::string(host) + "-" + std::to_string(getpid()) + "-" + tail;
}

std::vector<titan::WindRow> WindRowsFromFile(const std::string& path) {
  std::vector<titan::WindRow> rows;
  auto add = [&rows](double altitude, double speed, double direction) {
    titan::WindRow row;
    row.altitude_m(altitude);
    row.speed_mps(speed);
    row.direction_deg(direction);
    rows.push_back(row);
  };
  if (path.empty()) {
    add(0.0, 0.0, 0.0);
    add(100000.0, 0.0, 0.0);
    return rows;
  }
  const auto profile = mission::ReadWindFile(path);
  for (const auto& r : profile.rows()) add(r.altitude, r.speed, r.direction_deg);
  return rows;
}

std::vector<titan::ControlSeed> ParseSeeds(const std::string& text) {
  std::vector<titan::ControlSeed> seeds;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("option --seeds: '" + item + "' is not NAME=VALUE");
    }
    titan::ControlSeed seed;
    seed.name(item.substr(0, eq));
    const std::string value = item.substr(eq + 1);
    char* end = nullptr;
    seed.value(std::strtod(value.c_str(), &end));
    if (value.empty() || *end != '\0') {
      throw std::invalid_argument("option --seeds: '" + value + "' of " + seed.name() +
                                  " is not a number");
    }
    seeds.push_back(seed);
  }
  return seeds;
}

std::vector<titan::ControlSeed> ReadSeedsFile(const std::string& path) {
  std::vector<titan::ControlSeed> seeds;
  for (const auto& v : targeting::ReadNamedControlsFile(path)) {
    titan::ControlSeed seed;
    seed.name(v.name);
    seed.value(v.value);
    seeds.push_back(seed);
  }
  return seeds;
}

std::vector<titan::ControlSeed> SeedsFromArgument(const std::string& argument) {
  const bool json_name =
      argument.size() >= 5 && argument.compare(argument.size() - 5, 5, ".json") == 0;
  std::error_code error;
  if (json_name || (!argument.empty() && std::filesystem::is_regular_file(argument, error))) {
    return ReadSeedsFile(argument);
  }
  return ParseSeeds(argument);
}

}  // namespace titan::client
