#include "server/request_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/mission/mission.h"
#include "common/util/json.h"

namespace titan::server {
namespace {

using ::testing::HasSubstr;

constexpr const char* kServer = "srv-1";

const MissionCatalog& Missions() {
  static const MissionCatalog catalog = [] {
    MissionCatalog c;
    c.Add("titan4", std::make_shared<const mission::Mission>(
                        mission::LoadMission(std::string(TITAN_DATA_DIR) + "/missions/titan4")));
    return c;
  }();
  return catalog;
}

// titan4 as "plain": a copy of the bundled mission whose mission.json has no targeting section.
const MissionCatalog& MissionsWithoutTargeting() {
  static const MissionCatalog catalog = [] {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("titan-validation-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy(std::string(TITAN_DATA_DIR) + "/missions/titan4", dir / "plain",
             fs::copy_options::recursive);
    const util::Json original = util::Json::ReadFile((dir / "plain" / "mission.json").string());
    util::Json stripped = util::Json::Object();
    for (std::size_t k = 0; k < original.size(); ++k) {
      if (original.key(k) != "targeting") stripped[original.key(k)] = original.value(k);
    }
    stripped.WriteFile((dir / "plain" / "mission.json").string());
    MissionCatalog c;
    c.Add("plain",
          std::make_shared<const mission::Mission>(mission::LoadMission((dir / "plain").string())));
    fs::remove_all(dir);
    return c;
  }();
  return catalog;
}

titan::ControlSeed Seed(const std::string& name, double value) {
  titan::ControlSeed seed;
  seed.name(name);
  seed.value(value);
  return seed;
}

titan::WindRow Row(double altitude, double speed, double direction) {
  titan::WindRow r;
  r.altitude_m(altitude);
  r.speed_mps(speed);
  r.direction_deg(direction);
  return r;
}

titan::TargetingRequest GoodRequest() {
  titan::TargetingRequest r;
  r.request_id("client-a-1");
  r.client_id("client-a");
  r.target_server_id(kServer);
  r.mission("titan4");
  r.wind({Row(0.0, 5.0, 270.0), Row(12000.0, 60.0, 280.0), Row(30000.0, 10.0, 90.0)});
  titan::RequestOptions o;
  o.model("3dof");
  o.simulate_only(true);
  o.history_interval_s(0.0);
  r.options(o);
  return r;
}

std::string ErrorOf(const titan::TargetingRequest& request) {
  try {
    (void)ValidateRequest(request, Missions(), kServer);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RequestValidation, AcceptsAGoodRequestAndCarriesItsFields) {
  auto request = GoodRequest();
  request.options().history_interval_s(2.5);
  const Job job = ValidateRequest(request, Missions(), kServer);
  EXPECT_EQ(job.request_id, "client-a-1");
  EXPECT_EQ(job.client_id, "client-a");
  EXPECT_EQ(job.mission_name, "titan4");
  ASSERT_NE(job.mission, nullptr);
  EXPECT_EQ(job.mission.get(), Missions().Find("titan4").get());  // shared, not copied
  ASSERT_NE(job.wind, nullptr);
  ASSERT_EQ(job.wind->rows().size(), 3u);
  EXPECT_EQ(job.wind->rows()[1].altitude, 12000.0);
  EXPECT_EQ(job.wind->rows()[1].speed, 60.0);
  EXPECT_EQ(job.wind->rows()[1].direction_deg, 280.0);
  EXPECT_EQ(job.model, "3dof");
  EXPECT_EQ(job.history_interval_s, 2.5);
}

TEST(RequestValidation, RejectsMissingIdsAndAnEmptyTarget) {
  auto r = GoodRequest();
  r.request_id("");
  EXPECT_THAT(ErrorOf(r), HasSubstr("request_id: must not be empty"));
  r = GoodRequest();
  r.client_id("");
  EXPECT_THAT(ErrorOf(r), HasSubstr("client_id: must not be empty"));
  r = GoodRequest();
  r.request_id(std::string(kMaxIdLength + 1, 'x'));
  EXPECT_THAT(ErrorOf(r), HasSubstr("request_id: 201 characters"));
  r = GoodRequest();
  r.target_server_id("");
  EXPECT_THAT(ErrorOf(r), HasSubstr("target_server_id: empty"));
  r = GoodRequest();
  r.target_server_id("other");
  EXPECT_THAT(ErrorOf(r), HasSubstr("target_server_id: 'other' is not this server"));
}

TEST(RequestValidation, RejectsAnUnknownMissionListingTheKnownOnes) {
  auto r = GoodRequest();
  r.mission("atlas5");
  const std::string e = ErrorOf(r);
  EXPECT_THAT(e, HasSubstr("mission: unknown mission 'atlas5'"));
  EXPECT_THAT(e, HasSubstr("titan4"));
}

TEST(RequestValidation, AcceptsBothModelsAndGivesSixDofItsAutopilot) {
  auto r = GoodRequest();
  r.options().model("6dof");
  const Job job = ValidateRequest(r, Missions(), kServer);
  EXPECT_EQ(job.model, "6dof");
  ASSERT_NE(job.autopilot, nullptr);
  EXPECT_FALSE(job.autopilot->empty());
}

TEST(RequestValidation, RejectsUnknownModels) {
  auto r = GoodRequest();
  r.options().model("2dof");
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.model: unknown model '2dof'"));
}

TEST(RequestValidation, AcceptsAnOptimisationWithTheDefaultsForZeroOptions) {
  auto r = GoodRequest();
  r.options().simulate_only(false);
  const Job job = ValidateRequest(r, Missions(), kServer);
  EXPECT_FALSE(job.simulate_only);
  ASSERT_NE(job.spec, nullptr);
  EXPECT_EQ(job.spec.get(), Missions().Targeting("titan4").get());  // loaded once, shared
  EXPECT_EQ(job.max_iterations, kDefaultMaxIterations);
  EXPECT_EQ(job.max_iterations, 50);
  EXPECT_EQ(job.max_time_s, 0.0);
  EXPECT_EQ(job.ftol_rel, kDefaultTolerance);
  // NAVE partials by default (the mission's problem has the loads form: a variational pass),
  // central differences at the points they do not cover.
  EXPECT_EQ(job.scheme, targeting::FiniteDifferenceOptions::kCentral);
  EXPECT_EQ(job.gradient_method, "nave");
  // The seed is the mission's own control vector (no seeds sent).
  const auto mission_values = targeting::MissionControlValues(*job.mission, *job.spec);
  ASSERT_EQ(job.controls.size(), static_cast<Eigen::Index>(mission_values.size()));
  for (std::size_t k = 0; k < mission_values.size(); ++k) {
    EXPECT_EQ(job.controls[static_cast<Eigen::Index>(k)], mission_values[k]) << k;
  }
}

TEST(RequestValidation, CarriesTheOptimiserOptionsGiven) {
  auto r = GoodRequest();
  r.options().simulate_only(false);
  r.options().gradient_method("forward");
  r.options().max_iterations(7);
  r.options().max_time_s(30.0);
  r.options().tolerance(1e-5);
  r.options().cancel_on_disconnect(true);
  const Job job = ValidateRequest(r, Missions(), kServer);
  EXPECT_EQ(job.scheme, targeting::FiniteDifferenceOptions::kForward);
  EXPECT_EQ(job.gradient_method, "forward");
  EXPECT_EQ(job.max_iterations, 7);
  EXPECT_EQ(job.max_time_s, 30.0);
  EXPECT_EQ(job.ftol_rel, 1e-5);
  EXPECT_TRUE(job.cancel_on_disconnect);
  r.options().gradient_method("central");
  EXPECT_EQ(ValidateRequest(r, Missions(), kServer).scheme,
            targeting::FiniteDifferenceOptions::kCentral);
}

TEST(RequestValidation, AcceptsNaveGradientsAndRejectsAnUnknownMethodNamingIt) {
  auto r = GoodRequest();
  r.options().simulate_only(false);
  r.options().gradient_method("nave");
  EXPECT_EQ(ErrorOf(r), "");
  EXPECT_EQ(ValidateRequest(r, Missions(), kServer).gradient_method, "nave");
  r.options().gradient_method("adjoint");
  const std::string e = ErrorOf(r);
  EXPECT_THAT(e, HasSubstr("options.gradient_method: unknown method 'adjoint'"));
  EXPECT_THAT(e, HasSubstr("expected nave, central, forward"));
  r.options().gradient_method("");
  EXPECT_EQ(ValidateRequest(r, Missions(), kServer).gradient_method, "nave");
  r.options().model("3dof");  // the loads form in 3-DOF has its variational pass too
  EXPECT_EQ(ValidateRequest(r, Missions(), kServer).gradient_method, "nave");
  r.options().gradient_method("central");
  EXPECT_EQ(ValidateRequest(r, Missions(), kServer).gradient_method, "central");
}

TEST(RequestValidation, RejectsAnOptimisationOfAMissionWithoutTargetingNamingIt) {
  ASSERT_EQ(MissionsWithoutTargeting().Targeting("plain"), nullptr);
  EXPECT_THAT(MissionsWithoutTargeting().TargetingError("plain"), HasSubstr("targeting"));
  auto r = GoodRequest();
  r.mission("plain");
  r.options().simulate_only(false);
  std::string e;
  try {
    (void)ValidateRequest(r, MissionsWithoutTargeting(), kServer);
  } catch (const std::invalid_argument& ex) {
    e = ex.what();
  }
  EXPECT_THAT(e, HasSubstr("options.simulate_only is false: mission 'plain' defines no "
                           "targeting problem"));
  EXPECT_THAT(e, HasSubstr("mission.json"));  // LoadTargetingSpec's message names the file
  // Its simulations are served; seeds are not (no controls).
  r.options().simulate_only(true);
  const Job job = ValidateRequest(r, MissionsWithoutTargeting(), kServer);
  EXPECT_EQ(job.spec, nullptr);
  EXPECT_EQ(job.controls.size(), 0);
  r.seeds({Seed("roll_rate", 4.0)});
  e.clear();
  try {
    (void)ValidateRequest(r, MissionsWithoutTargeting(), kServer);
  } catch (const std::invalid_argument& ex) {
    e = ex.what();
  }
  EXPECT_THAT(e, HasSubstr("seeds: mission 'plain' defines no targeting problem"));
}

TEST(RequestValidation, RejectsBadOptions) {
  auto r = GoodRequest();
  r.options().history_interval_s(-1.0);
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.history_interval_s: -1 is negative"));
  r = GoodRequest();
  r.options().history_interval_s(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.history_interval_s: not a finite number"));
  r = GoodRequest();
  r.options().max_iterations(-3);
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.max_iterations: -3 is negative"));
  r = GoodRequest();
  r.options().tolerance(-1e-6);
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.tolerance"));
  r = GoodRequest();
  r.options().max_time_s(std::numeric_limits<double>::infinity());
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.max_time_s: not a finite number"));
  r = GoodRequest();
  r.options().gradient_method("secant");
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.gradient_method: unknown method 'secant'"));
  r.options().simulate_only(false);
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.gradient_method: unknown method 'secant'"));
  r = GoodRequest();
  r.options().simulate_only(false);
  r.options().max_iterations(-1);
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.max_iterations: -1 is negative"));
}

TEST(RequestValidation, RejectsAnUnknownSeedNamingIt) {
  auto r = GoodRequest();
  r.options().simulate_only(false);
  r.seeds({Seed("roll_rate", 4.0), Seed("pitch", 0.1)});
  const std::string e = ErrorOf(r);
  EXPECT_THAT(e, HasSubstr("seeds[1] (pitch): unknown control 'pitch'"));
  EXPECT_THAT(e, HasSubstr("pitch_rate_1"));  // the controls the problem has are listed
}

TEST(RequestValidation, AppliesAKnownSeedInItsOwnUnit) {
  auto r = GoodRequest();
  r.options().simulate_only(false);
  // roll_rate is in deg/s in the mission file, bounds [3, 6] deg/s; stage1_aim_radius in km.
  r.seeds({Seed("roll_rate", 4.5), Seed("stage1_aim_radius", 6550.0)});
  const Job job = ValidateRequest(r, Missions(), kServer);
  const auto& controls = job.spec->controls;
  ASSERT_EQ(job.controls.size(), static_cast<Eigen::Index>(controls.size()));
  const auto mission_values = targeting::MissionControlValues(*job.mission, *job.spec);
  for (std::size_t k = 0; k < controls.size(); ++k) {
    const double got = job.controls[static_cast<Eigen::Index>(k)];
    if (controls[k].name == "roll_rate") {
      EXPECT_DOUBLE_EQ(got, 4.5 * std::numbers::pi / 180.0);
    } else if (controls[k].name == "stage1_aim_radius") {
      EXPECT_DOUBLE_EQ(got, 6550.0e3);
    } else {
      EXPECT_EQ(got, mission_values[k]) << controls[k].name;  // the others keep the mission's
    }
  }
  // A simulation with seeds flies those controls.
  r.options().simulate_only(true);
  EXPECT_EQ(ValidateRequest(r, Missions(), kServer).controls, job.controls);
}

TEST(RequestValidation, RejectsAnOutOfBoundsOrRepeatedSeedNamingIt) {
  auto r = GoodRequest();
  r.options().simulate_only(false);
  r.seeds({Seed("roll_rate", 7.0)});
  const std::string e = ErrorOf(r);
  EXPECT_THAT(e, HasSubstr("seeds[0] (roll_rate): 7 deg/s is outside the bounds [3, 6] deg/s"));
  r.seeds({Seed("roll_rate", 4.0), Seed("roll_rate", 5.0)});
  EXPECT_THAT(ErrorOf(r), HasSubstr("seeds[1] (roll_rate): the control is named twice"));
  r.seeds({Seed("roll_rate", std::numeric_limits<double>::quiet_NaN())});
  EXPECT_THAT(ErrorOf(r), HasSubstr("seeds[0] (roll_rate): value nan is not finite"));
  // The same rules for a simulation's seeds.
  r.options().simulate_only(true);
  r.seeds({Seed("roll_rate", 2.0)});
  EXPECT_THAT(ErrorOf(r), HasSubstr("seeds[0] (roll_rate): 2 deg/s is outside the bounds"));
}

TEST(RequestValidation, RejectsEmptyShortAndOversizedWinds) {
  auto r = GoodRequest();
  r.wind({});
  EXPECT_THAT(ErrorOf(r), HasSubstr("wind: empty"));
  r.wind({Row(0.0, 1.0, 0.0)});
  EXPECT_THAT(ErrorOf(r), HasSubstr("wind: 1 row, fewer than the 2 needed"));
  std::vector<titan::WindRow> rows;
  for (std::size_t i = 0; i <= kMaxWindRows; ++i) rows.push_back(Row(10.0 * i, 1.0, 0.0));
  r.wind(rows);
  EXPECT_THAT(ErrorOf(r), HasSubstr("wind: 2001 rows, more than the 2000 accepted"));
  rows.pop_back();
  r.wind(rows);
  EXPECT_EQ(ErrorOf(r), "");  // exactly the limit is accepted
}

TEST(RequestValidation, RejectsBadWindRowsNamingTheRowAndField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto r = GoodRequest();
  r.wind({Row(0.0, 5.0, 270.0), Row(nan, 6.0, 270.0), Row(3000.0, 7.0, 270.0)});
  EXPECT_THAT(ErrorOf(r), HasSubstr("wind[1].altitude_m: not a finite number"));
  r.wind({Row(0.0, 5.0, 270.0), Row(2000.0, 6.0, 270.0), Row(2000.0, 7.0, 270.0)});
  EXPECT_THAT(ErrorOf(r),
              HasSubstr("wind[2].altitude_m: 2000 is not above the previous row's 2000"));
  r.wind({Row(0.0, 5.0, 270.0), Row(1000.0, 6.0, 270.0), Row(500.0, 7.0, 270.0)});
  EXPECT_THAT(ErrorOf(r), HasSubstr("wind[2].altitude_m: 500 is not above"));
  r.wind({Row(0.0, 5.0, 270.0), Row(1000.0, -0.5, 270.0)});
  EXPECT_THAT(ErrorOf(r), HasSubstr("wind[1].speed_mps: -0.5 is negative"));
  r.wind({Row(0.0, 5.0, 270.0), Row(1000.0, 5.0, 360.0)});
  EXPECT_THAT(ErrorOf(r), HasSubstr("wind[1].direction_deg: 360 is outside [0, 360)"));
  r.wind({Row(0.0, 5.0, -1.0), Row(1000.0, 5.0, 10.0)});
  EXPECT_THAT(ErrorOf(r), HasSubstr("wind[0].direction_deg: -1 is outside [0, 360)"));
}

}  // namespace
}  // namespace titan::server
