#include "server/job_queue.h"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <stdexcept>
#include <string>

namespace titan::server {
namespace {

Job JobWithId(const std::string& id) {
  Job job;
  job.request_id = id;
  return job;
}

TEST(JobQueue, IsFirstInFirstOutAndReportsPositions) {
  JobQueue q;
  EXPECT_EQ(q.Push(JobWithId("a")), 1u);
  EXPECT_EQ(q.Push(JobWithId("b")), 2u);
  EXPECT_EQ(q.Push(JobWithId("c")), 3u);
  EXPECT_EQ(q.Position("b"), 2u);
  EXPECT_EQ(q.Position("zz"), 0u);
  EXPECT_EQ(q.Pop()->request_id, "a");
  EXPECT_EQ(q.Position("c"), 2u);
  EXPECT_EQ(q.Waiting(), (std::vector<std::string>{"b", "c"}));
  EXPECT_EQ(q.size(), 2u);
}

TEST(JobQueue, RemoveTakesOnlyTheNamedWaitingJob) {
  JobQueue q;
  q.Push(JobWithId("a"));
  q.Push(JobWithId("b"));
  q.Push(JobWithId("c"));
  const auto removed = q.Remove("b");
  ASSERT_TRUE(removed.has_value());
  EXPECT_EQ(removed->request_id, "b");
  EXPECT_FALSE(q.Remove("b").has_value());
  EXPECT_EQ(q.Waiting(), (std::vector<std::string>{"a", "c"}));
}

TEST(JobQueue, PopWaitsForAPush) {
  JobQueue q;
  auto popped = std::async(std::launch::async, [&q] { return q.Pop(); });
  EXPECT_EQ(popped.wait_for(std::chrono::milliseconds(50)), std::future_status::timeout);
  q.Push(JobWithId("late"));
  const auto job = popped.get();
  ASSERT_TRUE(job.has_value());
  EXPECT_EQ(job->request_id, "late");
}

TEST(JobQueue, CloseWakesWaitersAndHandsBackTheWaitingJobs) {
  JobQueue q;
  auto popped = std::async(std::launch::async, [&q] { return q.Pop(); });
  EXPECT_EQ(popped.wait_for(std::chrono::milliseconds(20)), std::future_status::timeout);
  EXPECT_TRUE(q.Close().empty());
  EXPECT_FALSE(popped.get().has_value());

  JobQueue r;
  r.Push(JobWithId("x"));
  r.Push(JobWithId("y"));
  const auto left = r.Close();
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].request_id, "x");
  EXPECT_EQ(left[1].request_id, "y");
  EXPECT_FALSE(r.Pop().has_value());
  EXPECT_THROW(r.Push(JobWithId("z")), std::logic_error);
}

}  // namespace
}  // namespace titan::server
