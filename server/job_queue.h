#pragma once
// The queue of accepted jobs waiting for a worker: first in, first out for now, behind this
// small interface so that the order (fair share between clients, priorities) can change
// without touching the server. Thread-safe.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "server/job.h"

namespace titan::server {

class JobQueue {
 public:
  //! Adds a job at the back and returns its 1-based position. Throws std::logic_error once the
  //! queue is closed.
  std::size_t Push(Job job);

  //! Blocks until a job is waiting (returns it, removed) or the queue is closed (returns
  //! nullopt, even if jobs are left: Close hands those back).
  std::optional<Job> Pop();

  //! Removes the waiting job with this request id and returns it; nullopt if none waits.
  std::optional<Job> Remove(const std::string& request_id);

  //! The 1-based position of the waiting job with this request id; 0 if none waits.
  std::size_t Position(const std::string& request_id) const;

  //! Request ids of the waiting jobs, next to run first.
  std::vector<std::string> Waiting() const;

  std::size_t size() const;

  //! Closes the queue: Push throws and Pop returns nullopt from now on. Returns the jobs that
  //! were waiting, in order.
  std::vector<Job> Close();

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  bool closed_ = false;
};

}  // namespace titan::server
