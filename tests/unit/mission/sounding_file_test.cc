#include "common/mission/sounding_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/mission/wind_file.h"

namespace titan::mission {
namespace {

using ::testing::HasSubstr;

constexpr double kKnot = 1852.0 / 3600.0;

// A short TEXT:LIST page as saved from the browser: HTML around the table, a level with no
// wind (blank DRCT and SKNT), upper levels without humidity, a north wind given as 360.
constexpr const char* kSounding =
    "<HTML><TITLE>University of Wyoming - Radiosonde Data</TITLE>\n"
    "<H2>72206 JAX Jacksonville Observations at 12Z 13 Dec 2026</H2>\n"
    "<PRE>\n"
    "-----------------------------------------------------------------------------\n"
    "   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV\n"
    "    hPa     m      C      C      %    g/kg    deg   knot     K      K      K \n"
    "-----------------------------------------------------------------------------\n"
    " 1020.0      9   14.0   10.0     77   7.71    340      8  285.5  307.1  286.9\n"
    "  925.0    846    9.2    3.2     66   5.14                288.9  303.8  289.8\n"
    "  850.0   1520    5.0   -2.0     61   3.80    360     20  292.1  303.5  292.8\n"
    "  300.0   9240  -48.3                         250    114  322.6  322.6  322.6\n"
    "</PRE><H3>Station information and sounding indices</H3><PRE>\n"
    "                         Station identifier: JAX\n"
    "                             Station number: 72206\n";

std::string ErrorOf(const std::string& text) {
  try {
    (void)SoundingWindProfile(text, "snd.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SoundingFile, ReadsHeightDirectionAndSpeedSkippingLevelsWithoutWind) {
  ASSERT_TRUE(LooksLikeSounding(kSounding));
  const auto rows = ParseSoundingWindRows(kSounding, "snd.txt");
  ASSERT_EQ(rows.size(), 3u);  // the 925 hPa level has no wind
  EXPECT_EQ(rows[0].altitude, 9.0);
  EXPECT_EQ(rows[0].direction_deg, 340.0);
  EXPECT_DOUBLE_EQ(rows[0].speed, 8.0 * kKnot);
  EXPECT_EQ(rows[1].altitude, 1520.0);
  EXPECT_EQ(rows[1].direction_deg, 0.0);  // 360 is north
  EXPECT_DOUBLE_EQ(rows[1].speed, 20.0 * kKnot);
  // Columns are fixed-width: blank DWPT/RELH/MIXR do not shift DRCT and SKNT.
  EXPECT_EQ(rows[2].altitude, 9240.0);
  EXPECT_EQ(rows[2].direction_deg, 250.0);
  EXPECT_DOUBLE_EQ(rows[2].speed, 114.0 * kKnot);
}

TEST(SoundingFile, CsvIsNotTakenForASounding) {
  EXPECT_FALSE(LooksLikeSounding("altitude_ft,speed_fps,direction_deg\n0,10,270\n"));
}

TEST(SoundingFile, RejectsTextWithoutHeaderOrRowsNamingTheSource) {
  EXPECT_THAT(ErrorOf("just some text\n"), HasSubstr("snd.txt: no sounding header line"));
  EXPECT_THAT(ErrorOf("   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA\n"
                      "    hPa     m      C      C      %    g/kg    deg   knot     K\n"),
              HasSubstr("snd.txt: the sounding has no data row"));
  EXPECT_THAT(ErrorOf("   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   THTA\n"),
              HasSubstr("line 1: the sounding header has no SKNT column"));
}

TEST(SoundingFile, ProfileRulesApplyWithTheSourceNamed) {
  const std::string text =
      "   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV\n"
      " 1000.0    500   14.0   10.0     77   7.71    340      8  285.5  307.1  286.9\n"
      "  950.0    400    9.2    3.2     66   5.14     10     12  288.9  303.8  289.8\n";
  const std::string e = ErrorOf(text);
  EXPECT_THAT(e, HasSubstr("snd.txt: "));
  EXPECT_THAT(e, HasSubstr("row 1"));
}

TEST(SoundingFile, BundledCapeCanaveralSoundingHasAWinterJetNearTwelveKilometres) {
  const std::string path =
      std::string(TITAN_DATA_DIR) + "/winds/cape_canaveral_winter_sounding.txt";
  const auto profile = ReadWindFile(path);  // detected by content
  ASSERT_GE(profile.rows().size(), 30u);
  double peak = 0.0;
  double peak_altitude = 0.0;
  for (const auto& r : profile.rows()) {
    if (r.speed > peak) {
      peak = r.speed;
      peak_altitude = r.altitude;
    }
  }
  // The file's strongest level: 136 kt from 252 deg at 225 hPa, 11,080 m.
  EXPECT_DOUBLE_EQ(peak, 136.0 * kKnot);
  EXPECT_EQ(peak_altitude, 11080.0);
}

}  // namespace
}  // namespace titan::mission
