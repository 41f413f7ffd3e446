#include "server/worker_pool.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace titan::server {
namespace {

using ::testing::HasSubstr;

TEST(WorkerPool, RunsEveryTaskExactlyOnce) {
  for (int threads : {0, 1, 3}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int count : {1, 2, 7, 1000}) {
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(count));
      pool.ParallelFor(count, [&runs](int k) { ++runs[static_cast<std::size_t>(k)]; });
      for (int k = 0; k < count; ++k) {
        EXPECT_EQ(runs[static_cast<std::size_t>(k)].load(), 1)
            << threads << " " << count << " " << k;
      }
    }
    int calls = 0;
    pool.ParallelFor(0, [&calls](int) { ++calls; });
    pool.ParallelFor(-3, [&calls](int) { ++calls; });
    EXPECT_EQ(calls, 0);
  }
}

TEST(WorkerPool, WithoutThreadsTheCallerRunsEverything) {
  WorkerPool pool(0);
  const std::thread::id caller = std::this_thread::get_id();
  int elsewhere = 0;
  pool.ParallelFor(5, [&](int) { elsewhere += std::this_thread::get_id() != caller; });
  EXPECT_EQ(elsewhere, 0);
}

TEST(WorkerPool, ConcurrentCallersEachGetTheirOwnResults) {
  WorkerPool pool(2);
  constexpr int kCallers = 4;
  constexpr int kCount = 200;
  constexpr int kRounds = 20;
  std::vector<std::vector<long>> out(kCallers, std::vector<long>(kCount, 0));
  std::vector<std::thread> callers;
  for (int c = 0; c < kCallers; ++c) {
    callers.emplace_back([&pool, &out, c] {
      for (int round = 1; round <= kRounds; ++round) {
        pool.ParallelFor(kCount, [&out, c, round](int k) {
          out[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)] += 1000L * c + k + round;
        });
      }
    });
  }
  for (std::thread& t : callers) t.join();
  for (int c = 0; c < kCallers; ++c) {
    for (int k = 0; k < kCount; ++k) {
      // sum over the rounds of (1000 c + k + round)
      const long expected = kRounds * (1000L * c + k) + kRounds * (kRounds + 1) / 2;
      EXPECT_EQ(out[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)], expected)
          << c << " " << k;
    }
  }
}

// The only pool thread is held by caller A's batch; caller B still completes, every one of its
// tasks on its own thread (it would hang if callers waited for the pool).
TEST(WorkerPool, ACallerProgressesWhileThePoolIsBusy) {
  WorkerPool pool(1);
  std::promise<void> pool_busy;
  std::shared_future<void> busy = pool_busy.get_future().share();
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::thread a([&] {
    // Task 0 is the caller's (it takes its first task before the pool can); it waits until the
    // pool thread holds task 1, which waits for the release.
    pool.ParallelFor(2, [&](int k) {
      if (k == 0) {
        busy.wait();
      } else {
        pool_busy.set_value();
        released.wait();
      }
    });
  });
  busy.wait();
  const std::thread::id b_id = std::this_thread::get_id();
  std::vector<int> on_b(10, 0);
  pool.ParallelFor(10, [&](int k) {
    on_b[static_cast<std::size_t>(k)] = std::this_thread::get_id() == b_id ? 1 : 0;
  });
  for (int k = 0; k < 10; ++k) EXPECT_EQ(on_b[static_cast<std::size_t>(k)], 1) << k;
  release.set_value();
  a.join();
}

TEST(WorkerPool, ATaskMayCallParallelForOnTheSamePool) {
  WorkerPool pool(1);
  std::atomic<int> inner{0};
  pool.ParallelFor(3, [&](int) { pool.ParallelFor(4, [&](int) { ++inner; }); });
  EXPECT_EQ(inner.load(), 12);
}

// A throwing task does not stop the others; the caller gets the exception of the lowest task
// index that threw, and a concurrent caller is not affected.
TEST(WorkerPool, ExceptionsReachTheirOwnCaller) {
  WorkerPool pool(2);
  for (int round = 0; round < 20; ++round) {
    std::atomic<int> ran{0};
    std::atomic<int> other_ran{0};
    bool other_threw = false;
    std::thread other([&] {
      try {
        pool.ParallelFor(50, [&](int) { ++other_ran; });
      } catch (...) {
        other_threw = true;
      }
    });
    EXPECT_THAT(
        [&] {
          pool.ParallelFor(10, [&](int k) {
            ++ran;
            if (k == 3 || k == 7) throw std::runtime_error("task " + std::to_string(k) + " failed");
          });
        },
        ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("task 3 failed")));
    other.join();
    EXPECT_EQ(ran.load(), 10);
    EXPECT_EQ(other_ran.load(), 50);
    EXPECT_FALSE(other_threw);
  }
  // The pool still works afterwards.
  std::atomic<int> after{0};
  pool.ParallelFor(8, [&](int) { ++after; });
  EXPECT_EQ(after.load(), 8);
}

std::atomic<int> g_exited{0};
// One per thread that ran a task; counts the thread's exit.
struct ExitCounter {
  ~ExitCounter() { ++g_exited; }
};

// The destructor joins the pool threads: once it returns, every pool thread that ran a task has
// exited (its thread_local destroyed). An idle pool is destroyed too (the test would hang if a
// thread were left waiting).
TEST(WorkerPool, DestructorJoinsItsThreads) {
  { WorkerPool idle(3); }
  std::mutex mutex;
  std::set<std::thread::id> pool_threads;
  g_exited = 0;
  {
    WorkerPool used(2);
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> elsewhere{0};
    // The caller's task 0 waits until tasks 1 and 2 have run, so a pool thread ran them.
    used.ParallelFor(3, [&](int k) {
      if (k == 0) {
        while (elsewhere.load() < 2) std::this_thread::yield();
        return;
      }
      thread_local ExitCounter counter;
      {
        const std::lock_guard lock(mutex);
        pool_threads.insert(std::this_thread::get_id());
      }
      ++elsewhere;
    });
    EXPECT_EQ(pool_threads.count(caller), 0u);
  }
  EXPECT_GE(pool_threads.size(), 1u);
  EXPECT_EQ(g_exited.load(), static_cast<int>(pool_threads.size()));
}

TEST(WorkerPool, RejectsANegativeThreadCount) {
  EXPECT_THAT([] { WorkerPool pool(-1); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::AllOf(HasSubstr("threads"), HasSubstr(">= 0"), HasSubstr("-1"))));
}

}  // namespace
}  // namespace titan::server
