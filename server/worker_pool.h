#pragma once
// A fixed pool of threads shared by all running jobs for their trajectory evaluations (the
// finite-difference columns of the optimisations' Jacobians).
//
// ParallelFor(count, task) queues task(0) .. task(count - 1) as one batch and returns when all
// of them have finished. The calling thread runs tasks of its own batch too while it waits, so
// a batch always progresses (even with every pool thread busy on another caller's batch, and
// for a ParallelFor called from inside a task) and never deadlocks. The pool threads take one
// task at a time from the waiting batches in turn (round robin), so concurrent callers share
// the threads. Each task runs exactly once, on the caller's thread or a pool thread.
//
// Exceptions: a task that throws does not stop the others of its batch; once all have finished,
// ParallelFor rethrows the exception of the lowest task index that threw, to its own caller.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace titan::server {

class WorkerPool {
 public:
  //! Starts `threads` threads (>= 0; 0: every task runs on its caller's thread). Throws
  //! std::invalid_argument for a negative count.
  explicit WorkerPool(int threads);
  //! Joins the threads. No ParallelFor may be running (none can be on a thread being joined).
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  //! The number of pool threads.
  int size() const { return static_cast<int>(threads_.size()); }

  //! Runs task(k) for every k in [0, count) (none for count <= 0) and returns when all have
  //! finished; see the file comment. Thread-safe: any number of threads may call it at once.
  void ParallelFor(int count, const std::function<void(int)>& task);

 private:
  struct Batch {
    const std::function<void(int)>* task = nullptr;
    int count = 0;
    int next = 0;                            // the next task index not yet taken
    int unfinished = 0;                      // tasks taken or not, not finished
    std::vector<std::exception_ptr> errors;  // per task index
    std::condition_variable done;            // unfinished reached 0
  };

  //! Takes the next task of batch (under the lock); dequeues the batch once all are taken.
  int Take(Batch* batch);
  //! Runs task k of batch (without the lock), then counts it finished (takes the lock).
  void Run(Batch* batch, int k, std::unique_lock<std::mutex>* lock);
  void Loop();

  std::mutex mutex_;
  std::condition_variable work_;  // a batch was queued, or stopping
  std::deque<Batch*> waiting_;    // batches with tasks not yet taken
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace titan::server
