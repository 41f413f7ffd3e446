#pragma once
// Upper-air soundings in the University of Wyoming "TEXT:LIST" format, as a wind profile:
//
//   72206 JAX Jacksonville Observations at 12Z 13 Dec 2026
//   -----------------------------------------------------------------------------
//      PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV
//       hPa     m      C      C      %    g/kg    deg   knot     K      K      K
//   -----------------------------------------------------------------------------
//    1020.0     11   14.0   10.0     77   7.71    340      8  285.5  307.1  286.9
//    ...
//   Station information and sounding indices
//
// The columns are fixed-width (7 characters, right-aligned under their header name) and a
// missing value is left blank, so the columns are located from the header line. Lines before
// the header (a station title, HTML tags of a saved page) are skipped; the table ends at the
// first line after it that is not a data row. A data row missing HGHT, DRCT or SKNT is skipped
// (the wind needs only those); the other columns are not read.
//
// HGHT is the sounding's geopotential height above mean sea level [m]. It is taken as the
// geodetic height above the WGS-84 ellipsoid, where the flight looks the wind up: the
// difference (geoid undulation, about -30 m at Cape Canaveral, and the geopotential-to-geometric
// correction, under 0.5 % below 30 km) is well below the vertical scale of the wind features
// that matter to the flight. DRCT is the direction the wind blows FROM [deg] (360 is read as
// 0), SKNT the speed [knots, 1852/3600 m/s exactly].

#include <string>
#include <string_view>
#include <vector>

#include "common/environment/wind_profile.h"

namespace titan::mission {

//! True if `text` holds a TEXT:LIST header line (PRES HGHT ... DRCT SKNT ...).
bool LooksLikeSounding(std::string_view text);

//! The wind rows (SI) of a TEXT:LIST sounding, in file order; `source` names the text in
//! messages. Throws std::invalid_argument naming the source and line: no header line, a column
//! missing from the header, a field that is not a number, or no data rows.
std::vector<environment::WindRow> ParseSoundingWindRows(std::string_view text,
                                                        const std::string& source);

//! The rows of ParseSoundingWindRows as a WindProfile (its rules apply; errors are prefixed
//! with the source).
environment::WindProfile SoundingWindProfile(
    std::string_view text, const std::string& source,
    environment::WindInterpolation method = environment::WindInterpolation::kMonotoneCubic);

}  // namespace titan::mission
