#include "server/job_queue.h"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <stdexcept>
#include <string>

namespace titan::server {
namespace {

Job JobWithId(const std::string& id, const std::string& client = "") {
  Job job;
  job.request_id = id;
  job.client_id = client;
  return job;
}

//! "a" + i, built without operator+ (which g++ 12 misreports under -Wrestrict).
std::string AId(int i) {
  std::string id = "a";
  id += std::to_string(i);
  return id;
}

//! Pops every waiting job (the queue must not be closed) and returns their ids in pop order.
std::vector<std::string> PopAll(JobQueue& q) {
  std::vector<std::string> ids;
  while (q.size() > 0) ids.push_back(q.Pop()->request_id);
  return ids;
}

TEST(JobQueue, OneClientsJobsRunInTheOrderSent) {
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

TEST(JobQueue, ClientsTakeTurnsAndPositionsFollowTheRunOrder) {
  JobQueue q;
  // Pushed a1 a2 a3 b1 b2 c1: rounds a 0 1 2, b 0 1, c 0; each push returns its run position.
  EXPECT_EQ(q.Push(JobWithId("a1", "A")), 1u);
  EXPECT_EQ(q.Push(JobWithId("a2", "A")), 2u);
  EXPECT_EQ(q.Push(JobWithId("a3", "A")), 3u);
  EXPECT_EQ(q.Push(JobWithId("b1", "B")), 2u);  // a1 b1 a2 a3
  EXPECT_EQ(q.Push(JobWithId("b2", "B")), 4u);  // a1 b1 a2 b2 a3
  EXPECT_EQ(q.Push(JobWithId("c1", "C")), 3u);  // a1 b1 c1 a2 b2 a3
  const std::vector<std::string> order{"a1", "b1", "c1", "a2", "b2", "a3"};
  EXPECT_EQ(q.Waiting(), order);
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(q.Position(order[i]), i + 1);
  EXPECT_EQ(PopAll(q), order);
}

TEST(JobQueue, AFloodDoesNotStarveAnotherClientsSingleJob) {
  JobQueue q;
  for (int i = 1; i <= 20; ++i) q.Push(JobWithId(AId(i), "A"));
  EXPECT_EQ(q.Pop()->request_id, "a1");  // running
  // B's one job runs next after the running one; A's keep their order behind it.
  EXPECT_EQ(q.Push(JobWithId("b1", "B")), 1u);
  EXPECT_EQ(q.Position("a2"), 2u);
  EXPECT_EQ(q.Position("a20"), 20u);
  std::vector<std::string> expected{"b1"};
  for (int i = 2; i <= 20; ++i) expected.push_back(AId(i));
  EXPECT_EQ(PopAll(q), expected);
}

TEST(JobQueue, AClientServedThisRoundWaitsForTheNextOne) {
  JobQueue q;
  q.Push(JobWithId("a1", "A"));
  EXPECT_EQ(q.Pop()->request_id, "a1");         // A served in round 0
  q.Push(JobWithId("b1", "B"));                 // round 0
  q.Push(JobWithId("b2", "B"));                 // round 1
  EXPECT_EQ(q.Push(JobWithId("a2", "A")), 3u);  // round 1, pushed after b2
  EXPECT_EQ(q.Push(JobWithId("c1", "C")), 2u);  // round 0, after b1
  EXPECT_EQ(PopAll(q), (std::vector<std::string>{"b1", "c1", "b2", "a2"}));
  // A was served in round 1; D's jobs take rounds 1, 2, 3. Once round 2 has started, A is
  // like a new client: its next job runs in the current round, ahead of D's round-3 job.
  for (const char* id : {"d1", "d2", "d3"}) q.Push(JobWithId(id, "D"));
  EXPECT_EQ(q.Pop()->request_id, "d1");
  EXPECT_EQ(q.Push(JobWithId("a3", "A")), 2u);  // round 2, after d2
  ASSERT_TRUE(q.Remove("a3").has_value());
  EXPECT_EQ(q.Pop()->request_id, "d2");         // round 2 starts
  EXPECT_EQ(q.Push(JobWithId("a4", "A")), 1u);  // round 2, before d3
}

TEST(JobQueue, RemoveMovesTheClientsLaterJobsUpOneRound) {
  JobQueue q;
  for (const char* id : {"a1", "a2", "a3"}) q.Push(JobWithId(id, "A"));
  for (const char* id : {"b1", "b2", "b3"}) q.Push(JobWithId(id, "B"));
  EXPECT_EQ(q.Waiting(), (std::vector<std::string>{"a1", "b1", "a2", "b2", "a3", "b3"}));
  ASSERT_EQ(q.Remove("a2")->request_id, "a2");
  EXPECT_EQ(q.Waiting(), (std::vector<std::string>{"a1", "b1", "a3", "b2", "b3"}));
  EXPECT_EQ(q.Position("a3"), 3u);
  ASSERT_TRUE(q.Remove("a1").has_value());
  EXPECT_EQ(q.Waiting(), (std::vector<std::string>{"a3", "b1", "b2", "b3"}));
  EXPECT_EQ(q.size(), 4u);
}

TEST(JobQueue, RemovingAServedClientsLastJobKeepsItsTurnUsed) {
  JobQueue q;
  q.Push(JobWithId("a1", "A"));
  q.Push(JobWithId("a2", "A"));
  EXPECT_EQ(q.Pop()->request_id, "a1");  // A served in round 0, a2 in round 1
  ASSERT_TRUE(q.Remove("a2").has_value());
  q.Push(JobWithId("b1", "B"));  // round 0
  q.Push(JobWithId("a3", "A"));  // round 1: A had its turn in round 0
  q.Push(JobWithId("c1", "C"));  // round 0
  EXPECT_EQ(PopAll(q), (std::vector<std::string>{"b1", "c1", "a3"}));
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
  r.Push(JobWithId("x1", "X"));
  r.Push(JobWithId("x2", "X"));
  r.Push(JobWithId("y1", "Y"));
  const auto left = r.Close();  // in the order they would have run
  ASSERT_EQ(left.size(), 3u);
  EXPECT_EQ(left[0].request_id, "x1");
  EXPECT_EQ(left[1].request_id, "y1");
  EXPECT_EQ(left[2].request_id, "x2");
  EXPECT_EQ(r.size(), 0u);
  EXPECT_TRUE(r.Waiting().empty());
  EXPECT_FALSE(r.Pop().has_value());
  EXPECT_THROW(r.Push(JobWithId("z")), std::logic_error);
}

}  // namespace
}  // namespace titan::server
