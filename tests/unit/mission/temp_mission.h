#pragma once
// Test support: a copy of the bundled Titan IV mission in a temporary directory, with helpers to
// edit its JSON and CSV files (shared by the mission and vehicle-loader tests).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "common/util/json.h"

namespace titan::mission::testing_support {

namespace fs = std::filesystem;

inline std::string BundledDir() { return std::string(TITAN_DATA_DIR) + "/missions/titan4"; }

// A copy of the bundled mission in a temporary directory, removed at the end of the test, with
// helpers to edit its JSON and CSV files.
class TempMissionDir {
 public:
  TempMissionDir() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("titan_mission_" + std::to_string(::getpid()) + "_" +
                                        std::string(info->test_suite_name()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const auto& entry : fs::directory_iterator(BundledDir())) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".json" || ext == ".csv")
        fs::copy_file(entry.path(), dir_ / entry.path().filename());
    }
  }
  ~TempMissionDir() { fs::remove_all(dir_); }
  TempMissionDir(const TempMissionDir&) = delete;
  TempMissionDir& operator=(const TempMissionDir&) = delete;

  std::string dir() const { return dir_.string(); }
  std::string path(const std::string& file) const { return (dir_ / file).string(); }
  util::Json Read(const std::string& file) const { return util::Json::ReadFile(path(file)); }
  void Write(const std::string& file, const util::Json& json) const { json.WriteFile(path(file)); }
  // Edits vehicle.json.
  void EditVehicle(const std::function<void(util::Json&)>& edit) const {
    util::Json j = util::Json::ReadFile(path("vehicle.json"));
    edit(j);
    j.WriteFile(path("vehicle.json"));
  }
  // Replaces cell `column` (0-based) of data row `row` (1-based) of a CSV file; row 0 is the
  // header.
  void EditCell(const std::string& file, std::size_t row, std::size_t column,
                const std::string& text) const {
    std::vector<std::string> lines = Lines(file);
    std::size_t data = 0;
    for (std::string& line : lines) {
      if (line.empty() || line[0] == '#') continue;
      if (data++ != row) continue;
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      cells.at(column) = text;
      line.clear();
      for (std::size_t k = 0; k < cells.size(); ++k) line += (k ? "," : "") + cells[k];
      break;
    }
    WriteLines(file, lines);
  }
  // Removes the last line of a CSV file.
  void DropLastRow(const std::string& file) const {
    std::vector<std::string> lines = Lines(file);
    lines.pop_back();
    WriteLines(file, lines);
  }

 private:
  std::vector<std::string> Lines(const std::string& file) const {
    std::ifstream in(path(file));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  void WriteLines(const std::string& file, const std::vector<std::string>& lines) const {
    std::ofstream out(path(file));
    for (const std::string& line : lines) out << line << '\n';
  }

  fs::path dir_;
};

}  // namespace titan::mission::testing_support
