#include "server/job_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

#include "common/mission/mission.h"
#include "server/mission_catalog.h"
#include "server/request_validation.h"

namespace titan::server {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const MissionCatalog& Missions() {
  static const MissionCatalog catalog = [] {
    MissionCatalog c;
    c.Add("titan4", std::make_shared<const mission::Mission>(
                        mission::LoadMission(std::string(TITAN_DATA_DIR) + "/missions/titan4")));
    return c;
  }();
  return catalog;
}

// A validated 3-DOF optimisation job of the bundled mission in calm air (a 3-DOF flight takes
// milliseconds, so a few iterations stay cheap).
Job OptimisationJob(int max_iterations) {
  titan::TargetingRequest r;
  r.request_id("r-1");
  r.client_id("c");
  r.target_server_id("srv");
  r.mission("titan4");
  titan::WindRow low, high;
  low.altitude_m(0.0);
  high.altitude_m(100000.0);
  r.wind({low, high});
  titan::RequestOptions o;
  o.model("3dof");
  o.simulate_only(false);
  o.gradient_method("forward");
  o.max_iterations(max_iterations);
  r.options(o);
  return ValidateRequest(r, Missions(), "srv");
}

TEST(JobRunner, AnIterationLimitIsNotConvergedWithRowsFlightAndProgress) {
  const Job job = OptimisationJob(2);
  std::vector<targeting::IterationReport> reports;
  WorkerPool pool(2);
  const auto r =
      RunOptimisation(job, "srv", pool,
                      [&reports](const targeting::IterationReport& it) { reports.push_back(it); });
  EXPECT_EQ(r.status(), "NOT_CONVERGED") << r.message();
  EXPECT_THAT(r.message(), HasSubstr("iteration limit 2 reached"));
  EXPECT_EQ(r.iterations(), 2);
  ASSERT_EQ(reports.size(), 3u);  // iterations 0, 1, 2
  for (std::size_t k = 0; k < reports.size(); ++k)
    EXPECT_EQ(reports[k].iteration, static_cast<int>(k));
  EXPECT_EQ(reports[0].step_norm, 0.0);
  EXPECT_GT(reports[1].step_norm, 0.0);
  // Seed: one flight, then a forward-difference Jacobian of one flight per control.
  EXPECT_EQ(reports[0].evaluations, 1 + static_cast<int>(job.spec->controls.size()));
  EXPECT_GE(r.evaluations(), reports.back().evaluations);
  EXPECT_EQ(r.controls().size(), job.spec->controls.size());
  EXPECT_EQ(r.constraints().size(), job.spec->constraints.size());
  EXPECT_TRUE(r.has_flight());
  EXPECT_EQ(r.model(), "3dof");
  // The objective is the margin of the result point, which was flown again for the report.
  EXPECT_NEAR(r.objective(), r.margin_kg(), 1e-9 * std::abs(r.margin_kg()));
  EXPECT_FALSE(r.events().empty());
}

TEST(JobRunner, AStopRequestEndsTheOptimisationCancelledWithItsReason) {
  const Job job = OptimisationJob(50);
  int reports = 0;
  WorkerPool pool(1);
  const auto r = RunOptimisation(job, "srv", pool, [&](const targeting::IterationReport& it) {
    ++reports;
    if (it.iteration == 1) job.stop->Request(StopReason::kCancel);
  });
  EXPECT_EQ(r.status(), "CANCELLED");
  EXPECT_THAT(r.message(), StartsWith("cancelled while running (after iteration 1"));
  EXPECT_EQ(reports, 2);
  EXPECT_EQ(r.iterations(), 1);
  EXPECT_EQ(r.controls().size(), job.spec->controls.size());  // the best point so far
  EXPECT_TRUE(r.has_flight());

  const Job other = OptimisationJob(50);
  const auto s = RunOptimisation(other, "srv", pool, [&](const targeting::IterationReport&) {
    other.stop->Request(StopReason::kShutdown);
  });
  EXPECT_EQ(s.status(), "CANCELLED");
  EXPECT_THAT(s.message(), StartsWith("server srv stopped while the job ran"));
}

// Two optimisations at once on one shared pool give the same bits as one alone on its own
// threads: the pool changes where the columns are computed, not what.
TEST(JobRunner, ConcurrentOptimisationsOnASharedPoolMatchOneAlone) {
  const Job alone_job = OptimisationJob(2);
  WorkerPool one(1);
  const auto alone =
      RunOptimisation(alone_job, "srv", one, [](const targeting::IterationReport&) {});
  WorkerPool pool(2);
  const Job a_job = OptimisationJob(2);
  const Job b_job = OptimisationJob(2);
  titan::Result a;
  titan::Result b;
  std::thread other(
      [&] { b = RunOptimisation(b_job, "srv", pool, [](const targeting::IterationReport&) {}); });
  a = RunOptimisation(a_job, "srv", pool, [](const targeting::IterationReport&) {});
  other.join();
  for (const titan::Result* r : {&a, &b}) {
    EXPECT_EQ(r->status(), alone.status()) << r->message();
    EXPECT_EQ(r->evaluations(), alone.evaluations());
    EXPECT_EQ(r->objective(), alone.objective());
    ASSERT_EQ(r->controls().size(), alone.controls().size());
    for (std::size_t j = 0; j < alone.controls().size(); ++j) {
      EXPECT_EQ(r->controls()[j].value(), alone.controls()[j].value()) << j;
    }
  }
}

TEST(JobRunner, ASimulationWithSeedsFliesThem) {
  titan::TargetingRequest r;
  r.request_id("r-2");
  r.client_id("c");
  r.target_server_id("srv");
  r.mission("titan4");
  titan::WindRow low, high;
  low.altitude_m(0.0);
  high.altitude_m(100000.0);
  r.wind({low, high});
  titan::RequestOptions o;
  o.model("3dof");
  o.simulate_only(true);
  r.options(o);
  const auto plain = RunSimulation(ValidateRequest(r, Missions(), "srv"), "srv");
  EXPECT_EQ(plain.status(), "SIMULATED");
  titan::ControlSeed seed;
  seed.name("stage1_aim_radius_rate");
  seed.value(150.0);  // m/s, inside [-100, 400]
  r.seeds({seed});
  const auto seeded = RunSimulation(ValidateRequest(r, Missions(), "srv"), "srv");
  EXPECT_EQ(seeded.status(), "SIMULATED") << seeded.message();
  EXPECT_NE(seeded.margin_kg(), plain.margin_kg());  // another stage I aim, another margin
}

}  // namespace
}  // namespace titan::server
