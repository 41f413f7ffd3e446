#include "server/result_builder.h"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "common/mission/mission.h"
#include "common/targeting/targeting_spec.h"
#include "service/client_filter.h"
#include "titanPubSubTypes.h"

namespace titan::server {
namespace {

sim::FlightResult FakeFlight(bool completed) {
  sim::FlightResult f;
  f.completed = completed;
  f.message = completed ? "" : "guidance cannot meet its aim";
  f.events = {{"srm_ignition", 0.0}, {"upper_stage_separation", 10.0}};
  // A circular orbit at radius r: speed sqrt(mu/r), velocity perpendicular to the radius.
  const double mu = 3.986004418e14;
  const double r = 6378137.0 + 150000.0;
  f.poi.t = 10.0;
  f.poi.p_I = Eigen::Vector3d(r, 0.0, 0.0);
  f.poi.v_I = Eigen::Vector3d(0.0, std::sqrt(mu / r), 0.0);
  f.margin = 1000.0;
  f.max_dynamic_pressure = 33000.0;
  for (int i = 0; i <= 20; ++i) {
    sim::FlightSample s;
    s.t = 0.5 * i;
    s.altitude = 100.0 * i;
    f.history.push_back(s);
  }
  return f;
}

Job JobOf(double history_interval_s) {
  return Job{.request_id = std::string("r-1"),
             .client_id = std::string("c"),
             .model = std::string("3dof"),
             .history_interval_s = history_interval_s};
}

TEST(ResultBuilder, SimulatedFlightCarriesEventsPoiAndLoads) {
  const auto r = SimulationResult(JobOf(0.0), "srv", FakeFlight(true));
  EXPECT_EQ(r.status(), "SIMULATED");
  EXPECT_EQ(r.request_id(), "r-1");
  EXPECT_EQ(r.client_id(), "c");
  EXPECT_EQ(r.server_id(), "srv");
  EXPECT_TRUE(r.has_flight());
  ASSERT_EQ(r.events().size(), 2u);
  EXPECT_EQ(r.events()[1].name(), "upper_stage_separation");
  EXPECT_EQ(r.margin_kg(), 1000.0);
  EXPECT_EQ(r.max_q_pa(), 33000.0);
  EXPECT_EQ(r.evaluations(), 1);
  // Circular orbit: perigee = apogee = 150 km, flight-path angle 0, equatorial (i = 0).
  EXPECT_NEAR(r.poi().perigee_altitude_m(), 150000.0, 1e-3);
  EXPECT_NEAR(r.poi().apogee_altitude_m(), 150000.0, 1e-3);
  EXPECT_NEAR(r.poi().flight_path_angle_rad(), 0.0, 1e-12);
  EXPECT_NEAR(r.poi().inclination_rad(), 0.0, 1e-12);
  EXPECT_NEAR(r.poi().radius_m(), 6378137.0 + 150000.0, 1e-6);
  EXPECT_TRUE(r.history().empty());  // no interval, no history
}

TEST(ResultBuilder, IncompleteFlightIsFailedWithItsMessage) {
  const auto r = SimulationResult(JobOf(0.0), "srv", FakeFlight(false));
  EXPECT_EQ(r.status(), "FAILED");
  EXPECT_EQ(r.message(), "guidance cannot meet its aim");
}

TEST(ResultBuilder, HistoryIsSampledAtTheIntervalWithTheLastRowKept) {
  // Samples every 0.5 s on [0, 10]; every 2 s gives 0, 2, ..., 10 (10 is also the last).
  auto r = SimulationResult(JobOf(2.0), "srv", FakeFlight(true));
  ASSERT_EQ(r.history().size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(r.history()[i].t_s(), 2.0 * i);
  EXPECT_DOUBLE_EQ(r.history()[5].altitude_m(), 2000.0);
  // 3 s: 0, 3, 6, 9, then the last sample 10.
  r = SimulationResult(JobOf(3.0), "srv", FakeFlight(true));
  ASSERT_EQ(r.history().size(), 5u);
  EXPECT_DOUBLE_EQ(r.history()[3].t_s(), 9.0);
  EXPECT_DOUBLE_EQ(r.history()[4].t_s(), 10.0);
}

TEST(ResultBuilder, OptimisationStatusMapsEveryTermination) {
  using S = targeting::SolverSummary;
  EXPECT_STREQ(OptimisationStatus(S::kConverged), "CONVERGED");
  EXPECT_STREQ(OptimisationStatus(S::kMaxIterations), "NOT_CONVERGED");
  EXPECT_STREQ(OptimisationStatus(S::kMaxTime), "NOT_CONVERGED");
  EXPECT_STREQ(OptimisationStatus(S::kInfeasible), "INFEASIBLE");
  EXPECT_STREQ(OptimisationStatus(S::kStopped), "CANCELLED");
  EXPECT_STREQ(OptimisationStatus(S::kFailure), "FAILED");
}

TEST(ResultBuilder, SolutionRowsAreInTheMissionFilesUnitsWithSatisfied) {
  const auto mission = mission::LoadMission(std::string(TITAN_DATA_DIR) + "/missions/titan4");
  const auto spec = targeting::LoadTargetingSpec(mission);
  const auto values = targeting::MissionControlValues(mission, spec);
  const Eigen::VectorXd x =
      Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  // Every constraint at a finite bound (met), except max_q: 2 tolerances above its upper bound.
  Eigen::VectorXd g(static_cast<Eigen::Index>(spec.constraints.size()));
  int max_q = -1;
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    const auto& c = spec.constraints[k];
    g[static_cast<Eigen::Index>(k)] = std::isfinite(c.lower) ? c.lower : c.upper;
    if (c.name == "max_q") {
      max_q = static_cast<int>(k);
      g[static_cast<Eigen::Index>(k)] = c.upper + 2.0 * c.tolerance;
    }
  }
  ASSERT_GE(max_q, 0);
  titan::Result r;
  AddSolutionRows(spec, x, g, &r);
  ASSERT_EQ(r.controls().size(), spec.controls.size());
  EXPECT_EQ(r.controls()[0].name(), "roll_rate");
  EXPECT_GT(r.controls()[0].value(), 3.0);  // deg/s, within the file's bounds [3, 6] deg/s
  EXPECT_LT(r.controls()[0].value(), 6.0);
  for (std::size_t k = 0; k < spec.controls.size(); ++k) {
    EXPECT_EQ(r.controls()[k].name(), spec.controls[k].name);
    // In the file's unit: the SI value divided by the unit's factor (deg/s, km, ...).
    EXPECT_DOUBLE_EQ(r.controls()[k].value() * spec.controls[k].unit_factor,
                     x[static_cast<Eigen::Index>(k)])
        << spec.controls[k].name;
  }
  ASSERT_EQ(r.constraints().size(), spec.constraints.size());
  const double psf = 47.880258980335843;  // Pa
  const auto& q = r.constraints()[static_cast<std::size_t>(max_q)];
  EXPECT_EQ(q.name(), "max_q");
  EXPECT_NEAR(q.upper(), 730.0, 1e-9);  // psf, as written in mission.json
  EXPECT_NEAR(q.value(), 731.0, 1e-9);  // 730 + 2 x 0.5 psf
  EXPECT_FALSE(q.satisfied());
  EXPECT_NEAR(spec.constraints[static_cast<std::size_t>(max_q)].upper, 730.0 * psf, 1e-6);
  EXPECT_TRUE(std::isinf(q.lower()) && q.lower() < 0.0);  // one-sided: no lower bound
  for (std::size_t k = 0; k < r.constraints().size(); ++k) {
    if (static_cast<int>(k) != max_q) {
      EXPECT_TRUE(r.constraints()[k].satisfied()) << k;
    }
  }
  // The wrong sizes add nothing.
  titan::Result empty;
  AddSolutionRows(spec, Eigen::VectorXd(2), Eigen::VectorXd(), &empty);
  EXPECT_TRUE(empty.controls().empty());
  EXPECT_TRUE(empty.constraints().empty());
}

TEST(ClientIdFilter, ReadsTheClientIdOfSerialisedReplies) {
  auto result = SimulationResult(JobOf(0.5), "srv", FakeFlight(true));
  result.client_id("client-with-a-long-name-42");
  titan::ResultPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&result)());
  ASSERT_TRUE(type.serialize(&result, &payload));
  EXPECT_EQ(service::ClientIdOfPayload(payload.data, payload.length), "client-with-a-long-name-42");

  titan::Progress progress;
  progress.request_id("r-9");
  progress.client_id("c-9");
  titan::ProgressPubSubType ptype;
  eprosima::fastrtps::rtps::SerializedPayload_t ppayload(
      ptype.getSerializedSizeProvider(&progress)());
  ASSERT_TRUE(ptype.serialize(&progress, &ppayload));
  EXPECT_EQ(service::ClientIdOfPayload(ppayload.data, ppayload.length), "c-9");
  // A truncated payload is not a match for anyone.
  EXPECT_EQ(service::ClientIdOfPayload(ppayload.data, 6), "");
}

}  // namespace
}  // namespace titan::server
