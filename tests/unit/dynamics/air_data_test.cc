#include "common/dynamics/air_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "common/environment/earth_frames.h"
#include "common/environment/wgs84.h"
#include "common/math/quaternion.h"

namespace titan::dynamics {
namespace {

namespace env = titan::environment;
constexpr double kDeg = std::numbers::pi / 180.0;

// Cape Canaveral at 10 km altitude; body frame aligned with local NED turned nose-up
// (x_B along local up): R_LB maps x_B -> -down.
struct Fixture {
  env::Geodetic site{28.56 * kDeg, -80.58 * kDeg, 10000.0};
  double theta = 0.3;
  env::AtmosphereFit atmosphere;
  Eigen::Matrix3d R_IL = env::RotationInertialFromLocal(site.latitude, site.longitude, theta);
  env::PositionVelocity ground = env::GroundPointInertial(site, theta);
};

TEST(AirData, AtRestOverTheGroundInCalmAirHasNoAirspeed) {
  Fixture f;
  AirDataInputs in{f.ground.position, f.ground.velocity, f.R_IL, f.theta};
  const auto air = ComputeAirData(in, f.atmosphere, nullptr);
  EXPECT_NEAR(air.airspeed, 0.0, 1e-9);
  EXPECT_NEAR(air.position.height, 10000.0, 1e-6);
  EXPECT_NEAR(air.position.latitude, f.site.latitude, 1e-12);
  EXPECT_EQ(air.alpha, 0.0);
  // The geodetic round trip is good to ~1e-8 m, so density agrees to ~1e-12 relative.
  EXPECT_NEAR(air.atmosphere.density / f.atmosphere.Evaluate(10000.0).density, 1.0, 1e-12);
}

TEST(AirData, WindFromTheNorthSeenByAHoveringVehicle) {
  Fixture f;
  // Wind from the north (0 deg) at 20 m/s: air moves south; the vehicle at rest over the
  // ground meets air coming from the north, so its air-relative velocity points north.
  const env::WindProfile wind({{0.0, 20.0, 0.0}, {20000.0, 20.0, 0.0}});
  // Body: x_B = north, y_B = east, z_B = down (R_LB = I).
  AirDataInputs in{f.ground.position, f.ground.velocity, f.R_IL, f.theta};
  const auto air = ComputeAirData(in, f.atmosphere, &wind);
  EXPECT_NEAR(air.airspeed, 20.0, 1e-9);
  EXPECT_NEAR(air.v_air_B.x(), 20.0, 1e-9);
  EXPECT_NEAR(air.alpha, 0.0, 1e-12);
  EXPECT_NEAR(air.beta, 0.0, 1e-12);
  const double rho = f.atmosphere.Evaluate(10000.0).density;
  EXPECT_NEAR(air.dynamic_pressure, 0.5 * rho * 400.0, 1e-9);
  EXPECT_NEAR(air.mach, 20.0 / f.atmosphere.Evaluate(10000.0).speed_of_sound, 1e-12);
}

TEST(AirData, AlphaAndBetaSigns) {
  Fixture f;
  // The vehicle flies north at 100 m/s relative to the ground, level (x_B north, z_B down).
  const Eigen::Vector3d v_rel_I = f.R_IL * Eigen::Vector3d(100.0, 0.0, 0.0);
  // Pitch the nose up by 5 deg about y_B (east): air then comes from below the nose: alpha > 0.
  const Eigen::Matrix3d pitch_up =
      math::RotationMatrix(math::QuaternionFromAxisAngle(Eigen::Vector3d::UnitY(), 5.0 * kDeg));
  AirDataInputs in{f.ground.position, f.ground.velocity + v_rel_I, f.R_IL * pitch_up, f.theta};
  auto air = ComputeAirData(in, f.atmosphere, nullptr);
  EXPECT_NEAR(air.alpha, 5.0 * kDeg, 1e-9);
  EXPECT_NEAR(air.beta, 0.0, 1e-9);
  EXPECT_NEAR(air.q_alpha, air.dynamic_pressure * 5.0 * kDeg, 1e-9);
  // Yaw the nose left by 3 deg about z_B (down): the air comes from the right: beta > 0.
  const Eigen::Matrix3d yaw_left =
      math::RotationMatrix(math::QuaternionFromAxisAngle(Eigen::Vector3d::UnitZ(), -3.0 * kDeg));
  in.R_IB = f.R_IL * yaw_left;
  air = ComputeAirData(in, f.atmosphere, nullptr);
  EXPECT_NEAR(air.beta, 3.0 * kDeg, 1e-9);
  EXPECT_NEAR(air.alpha, 0.0, 1e-9);
  EXPECT_NEAR(air.q_beta, air.dynamic_pressure * 3.0 * kDeg, 1e-9);
}

TEST(AirData, WindIsTakenInTheVehiclesOwnLocalFrame) {
  // Far from the pad (on the equator at 90 deg E), a wind from the north still blows towards
  // the local south there: a vehicle hovering over that point meets air from its local north.
  env::AtmosphereFit atmosphere;
  const env::Geodetic here{0.0, 90.0 * kDeg, 5000.0};
  const double theta = 0.7;
  const auto ground = env::GroundPointInertial(here, theta);
  const Eigen::Matrix3d R_IL = env::RotationInertialFromLocal(here.latitude, here.longitude, theta);
  const env::WindProfile wind({{0.0, 15.0, 0.0}, {20000.0, 15.0, 0.0}});
  AirDataInputs in{ground.position, ground.velocity, R_IL, theta};
  const auto air = ComputeAirData(in, atmosphere, &wind);
  EXPECT_NEAR((air.v_air_B - Eigen::Vector3d(15.0, 0.0, 0.0)).norm(), 0.0, 1e-9);
}

TEST(AirData, WithoutGeodeticAnglesEverythingElseIsTheSame) {
  Fixture f;
  const env::WindProfile wind({{0.0, 15.0, 30.0}, {20000.0, 25.0, 300.0}});
  AirDataInputs in{f.ground.position, f.ground.velocity + Eigen::Vector3d(120.0, -40.0, 310.0),
                   f.R_IL, f.theta};
  const AirData with = ComputeAirData(in, f.atmosphere, &wind);
  in.geodetic_angles = false;
  const AirData without = ComputeAirData(in, f.atmosphere, &wind);
  EXPECT_TRUE(std::isnan(without.position.latitude));
  EXPECT_TRUE(std::isnan(without.position.longitude));
  EXPECT_EQ(without.position.height, with.position.height);
  EXPECT_EQ(without.atmosphere.density, with.atmosphere.density);
  EXPECT_EQ(without.R_IL, with.R_IL);
  EXPECT_EQ(without.v_air_B, with.v_air_B);
  EXPECT_EQ(without.wind_L, with.wind_L);
  EXPECT_EQ(without.dwind_dh_L, with.dwind_dh_L);
  EXPECT_EQ(without.mach, with.mach);
  EXPECT_EQ(without.dynamic_pressure, with.dynamic_pressure);
  EXPECT_EQ(without.alpha, with.alpha);
  EXPECT_EQ(without.beta, with.beta);
  EXPECT_GT(with.airspeed, 100.0);
}

// Above the atmosphere's top the air data are skipped: q 0 as the full computation has it, the
// height a lower bound of the geodetic one; the full computation on request.
TEST(AirData, AboveTheTopOnlyTheBoundAndTheAirRelativeVelocityAreFormed) {
  const env::AtmosphereFit atmosphere(env::StandardAtmosphere1976(),
                                      env::AtmosphereTop{120000.0, 140000.0});
  const double theta = 0.3;
  for (double latitude : {0.0, 28.56, 60.0, 89.0}) {
    for (double height : {100000.0, 139000.0, 141000.0, 150000.0, 400000.0}) {
      const env::Geodetic here{latitude * kDeg, -80.58 * kDeg, height};
      const auto ground = env::GroundPointInertial(here, theta);
      const Eigen::Matrix3d R_IL =
          env::RotationInertialFromLocal(here.latitude, here.longitude, theta);
      AirDataInputs in{ground.position,
                       ground.velocity + R_IL * Eigen::Vector3d(7000.0, 0.0, -50.0), R_IL, theta,
                       false};
      const AirData fast = ComputeAirData(in, atmosphere, nullptr);
      in.skip_above_top = false;
      const AirData full = ComputeAirData(in, atmosphere, nullptr);
      EXPECT_FALSE(full.above_top);
      // The shortcut is taken only where |p| - a is above the top, never below the top.
      const double bound = ground.position.norm() - env::wgs84::kSemiMajorAxis;
      EXPECT_EQ(fast.above_top, bound > 140000.0) << latitude << " " << height;
      EXPECT_LE(bound, height + 1e-6);
      if (!fast.above_top) {
        EXPECT_EQ(fast.position.height, full.position.height);
        EXPECT_EQ(fast.dynamic_pressure, full.dynamic_pressure);
        continue;
      }
      EXPECT_EQ(full.dynamic_pressure, 0.0);
      EXPECT_EQ(fast.dynamic_pressure, 0.0);
      EXPECT_EQ(fast.atmosphere.pressure, 0.0);
      EXPECT_EQ(fast.atmosphere.density, 0.0);
      EXPECT_EQ(fast.position.height, bound);
      EXPECT_LE(fast.position.height, full.position.height + 1e-6);
      EXPECT_TRUE(std::isnan(fast.position.latitude));
      EXPECT_NEAR((fast.v_air_B - full.v_air_B).norm(), 0.0, 1e-9);
      EXPECT_EQ(fast.airspeed, fast.v_air_B.norm());
      EXPECT_GT(full.mach, 5.0);
      EXPECT_EQ(fast.mach, 0.0);
    }
  }
}

}  // namespace
}  // namespace titan::dynamics
