#pragma once
// The wind-profile CSV format (data/winds/*.csv, and what titan-client sends):
//
//   # comment lines allowed
//   altitude_ft,speed_fps,direction_deg
//   0,10,270
//   ...
//
// One altitude column (altitude_m, altitude_km or altitude_ft: geodetic height above the WGS-84
// ellipsoid, the altitude the flight looks the wind up at; a sounding referenced to the ground
// or to mean sea level is converted by the operator's tool before it is sent), one speed column
// (speed_mps, speed_fps or speed_kt) and direction_deg (the direction the wind blows FROM, degrees
// clockwise from true north, [0,360)). Values are converted to SI with exact factors and handed to
// environment::WindProfile, whose rules (at least 2 rows, altitude strictly increasing, speed >= 0,
// direction in [0, 360), at most WindProfile::kMaxRows rows) apply; its errors are prefixed with
// the file name.

#include <string>
#include <string_view>

#include "common/environment/wind_profile.h"
#include "common/mission/csv_table.h"

namespace titan::mission {

//! Reads a wind-profile CSV file; throws std::invalid_argument naming the file, the column or
//! row and the rule broken.
environment::WindProfile ReadWindProfile(
    const std::string& path,
    environment::WindInterpolation method = environment::WindInterpolation::kMonotoneCubic);

//! Reads a wind file in either format, detected by content: a University of Wyoming TEXT:LIST
//! sounding (common/mission/sounding_file.h) if it holds that header line, else the CSV above.
//! Errors name the file as the two readers do.
environment::WindProfile ReadWindFile(
    const std::string& path,
    environment::WindInterpolation method = environment::WindInterpolation::kMonotoneCubic);

//! The same from an already parsed table (e.g. text received over the wire).
environment::WindProfile WindProfileFromTable(
    const CsvTable& table,
    environment::WindInterpolation method = environment::WindInterpolation::kMonotoneCubic);

}  // namespace titan::mission
