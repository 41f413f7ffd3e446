#include "server/request_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/mission/mission.h"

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

TEST(RequestValidation, RejectsUnknownModelsAndOptimisationNotAvailableYet) {
  auto r = GoodRequest();
  r.options().model("2dof");
  EXPECT_THAT(ErrorOf(r), HasSubstr("options.model: unknown model '2dof'"));
  r = GoodRequest();
  r.options().simulate_only(false);
  EXPECT_THAT(ErrorOf(r), HasSubstr("optimisation is not available on this server yet"));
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
}

TEST(RequestValidation, RejectsEveryControlSeedWhileNoControlsAreDefined) {
  auto r = GoodRequest();
  titan::ControlSeed seed;
  seed.name("pitch_rate_1");
  seed.value(0.1);
  r.seeds({seed});
  EXPECT_THAT(ErrorOf(r), HasSubstr("seeds[0].name: unknown control 'pitch_rate_1'"));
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
