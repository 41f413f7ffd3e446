#include "common/mission/sounding_file.h"

#include <array>
#include <cerrno>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <utility>

namespace titan::mission {

namespace {

constexpr double kKnot = 1852.0 / 3600.0;  // [m/s] exactly
constexpr std::size_t kFieldWidth = 7;

// Splits text into lines (without '\n' or a trailing '\r').
std::vector<std::string_view> Lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

bool IsHeader(std::string_view line) {
  const auto tokens = Tokens(line);
  return tokens.size() >= 8 && tokens[0] == "PRES" && tokens[1] == "HGHT";
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The field [end - width, end) of the line, trimmed ("" if blank or beyond the line).
std::string_view Field(std::string_view line, std::size_t end) {
  const std::size_t begin = end >= kFieldWidth ? end - kFieldWidth : 0;
  if (begin >= line.size()) return {};
  return Trim(line.substr(begin, std::min(end, line.size()) - begin));
}

std::optional<double> Number(std::string_view field) {
  if (field.empty()) return std::nullopt;
  const std::string text(field);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
  return value;
}

// A data row: every non-blank 7-character field up to the last header column is a number,
// and the row has at least one.
bool IsDataRow(std::string_view line, std::size_t last_end) {
  bool any = false;
  for (std::size_t end = kFieldWidth; end <= last_end; end += kFieldWidth) {
    const std::string_view field = Field(line, end);
    if (field.empty()) continue;
    if (!Number(field)) return false;
    any = true;
  }
  return any && line.size() <= last_end + kFieldWidth;
}

}  // namespace

bool LooksLikeSounding(std::string_view text) {
  for (const auto line : Lines(text)) {
    if (IsHeader(line)) return true;
  }
  return false;
}

std::vector<environment::WindRow> ParseSoundingWindRows(std::string_view text,
                                                        const std::string& source) {
  const auto lines = Lines(text);
  std::size_t header = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (IsHeader(lines[i])) {
      header = i;
      break;
    }
  }
  if (header == lines.size()) {
    throw std::invalid_argument(source +
                                ": no sounding header line (PRES HGHT TEMP DWPT RELH MIXR DRCT "
                                "SKNT ...) found");
  }
  const std::string_view head = lines[header];
  auto column_end = [&](std::string_view name) {
    for (std::size_t pos = head.find(name); pos != std::string_view::npos;
         pos = head.find(name, pos + 1)) {
      const std::size_t end = pos + name.size();
      const bool word =
          (pos == 0 || head[pos - 1] == ' ') && (end == head.size() || head[end] == ' ');
      if (word) return end;
    }
    throw std::invalid_argument(source + ": line " + std::to_string(header + 1) +
                                ": the sounding header has no " + std::string(name) + " column");
  };
  const std::size_t hght_end = column_end("HGHT");
  const std::size_t drct_end = column_end("DRCT");
  const std::size_t sknt_end = column_end("SKNT");
  std::size_t last_end = 0;
  for (std::size_t end = head.size(); end > 0; --end) {
    if (head[end - 1] != ' ') {
      last_end = end;
      break;
    }
  }

  std::vector<environment::WindRow> rows;
  bool in_table = false;
  for (std::size_t i = header + 1; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    const auto tokens = Tokens(line);
    if (!in_table) {
      // The units line and the dashed rule between the header and the first row.
      if (tokens.empty() || line.find("hPa") != std::string_view::npos ||
          Trim(line).find_first_not_of('-') == std::string_view::npos) {
        continue;
      }
      in_table = true;
    }
    if (tokens.empty() || !IsDataRow(line, last_end)) break;
    const auto hght = Number(Field(line, hght_end));
    const auto drct = Number(Field(line, drct_end));
    const auto sknt = Number(Field(line, sknt_end));
    if (!hght || !drct || !sknt) continue;  // a level without wind
    double direction = *drct;
    if (direction == 360.0) direction = 0.0;
    rows.push_back({*hght, *sknt * kKnot, direction});
  }
  if (rows.empty()) {
    throw std::invalid_argument(source + ": the sounding has no data row with HGHT, DRCT and SKNT");
  }
  return rows;
}

environment::WindProfile SoundingWindProfile(std::string_view text, const std::string& source,
                                             environment::WindInterpolation method) {
  auto rows = ParseSoundingWindRows(text, source);
  try {
    return environment::WindProfile(std::move(rows), method);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

}  // namespace titan::mission
