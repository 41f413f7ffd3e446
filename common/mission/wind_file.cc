#include "common/mission/wind_file.h"

#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/mission/sounding_file.h"

namespace titan::mission {

namespace {

struct UnitColumn {
  std::string_view name;
  double to_si;  // multiply the column by this to get SI
};

constexpr std::array<UnitColumn, 3> kAltitudeColumns{
    {{"altitude_m", 1.0}, {"altitude_km", 1000.0}, {"altitude_ft", 0.3048}}};
constexpr std::array<UnitColumn, 3> kSpeedColumns{
    {{"speed_mps", 1.0}, {"speed_fps", 0.3048}, {"speed_kt", 1852.0 / 3600.0}}};

template <std::size_t N>
std::pair<const std::vector<double>*, double> FindColumn(const CsvTable& table,
                                                         const std::array<UnitColumn, N>& options,
                                                         std::string_view what) {
  const std::vector<double>* found = nullptr;
  double factor = 1.0;
  std::string accepted;
  for (const auto& option : options) {
    accepted += (accepted.empty() ? "" : ", ") + std::string(option.name);
    if (!table.HasColumn(option.name)) continue;
    if (found != nullptr) {
      throw std::invalid_argument(table.source() + ": more than one " + std::string(what) +
                                  " column (accepted, exactly one of: " + accepted + ")");
    }
    found = &table.Column(option.name);
    factor = option.to_si;
  }
  if (found == nullptr) {
    std::string all;
    for (const auto& option : options) all += (all.empty() ? "" : ", ") + std::string(option.name);
    throw std::invalid_argument(table.source() + ": no " + std::string(what) +
                                " column (expected one of: " + all + ")");
  }
  return {found, factor};
}

}  // namespace

environment::WindProfile WindProfileFromTable(const CsvTable& table,
                                              environment::WindInterpolation method) {
  const auto [altitude, altitude_factor] = FindColumn(table, kAltitudeColumns, "altitude");
  const auto [speed, speed_factor] = FindColumn(table, kSpeedColumns, "speed");
  if (!table.HasColumn("direction_deg")) {
    throw std::invalid_argument(table.source() + ": no direction_deg column");
  }
  const auto& direction = table.Column("direction_deg");
  std::vector<environment::WindRow> rows(table.rows());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i] = {(*altitude)[i] * altitude_factor, (*speed)[i] * speed_factor, direction[i]};
  }
  try {
    return environment::WindProfile(std::move(rows), method);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(table.source() + ": " + e.what());
  }
}

environment::WindProfile ReadWindProfile(const std::string& path,
                                         environment::WindInterpolation method) {
  return WindProfileFromTable(CsvTable::Read(path), method);
}

environment::WindProfile ReadWindFile(const std::string& path,
                                      environment::WindInterpolation method) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the wind file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  if (LooksLikeSounding(content)) return SoundingWindProfile(content, path, method);
  return WindProfileFromTable(CsvTable::Parse(content, path), method);
}

}  // namespace titan::mission
