#pragma once
// The queue of accepted jobs waiting for a worker, shared fairly between clients: round robin
// over client ids. Thread-safe.
//
// Each client's jobs run in the order it sent them. The queue counts rounds: the k-th waiting
// job of a client (k from 0) runs in round start + k, where a client that had nothing waiting
// starts at the current round (the round of the job taken last) or, if it was served in that
// round already, the round after. Jobs run by round, and within a round in the order they were
// pushed. So one client's many queued jobs do not starve another's single one: a client that
// arrives while another has 20 waiting runs next after the job(s) already running, and the
// clients then alternate. Removing a waiting job moves the client's later jobs up one round.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "server/job.h"

namespace titan::server {

class JobQueue {
 public:
  //! Adds a job behind its client's waiting jobs and returns its 1-based position in the order
  //! the jobs will run (jobs of other clients behind it move back one place). Throws
  //! std::logic_error once the queue is closed.
  std::size_t Push(Job job);

  //! Blocks until a job is waiting (returns the next in turn, removed) or the queue is closed
  //! (returns nullopt, even if jobs are left: Close hands those back).
  std::optional<Job> Pop();

  //! Removes the waiting job with this request id and returns it; nullopt if none waits.
  std::optional<Job> Remove(const std::string& request_id);

  //! The 1-based position of the waiting job with this request id in the order the jobs will
  //! run; 0 if none waits.
  std::size_t Position(const std::string& request_id) const;

  //! Request ids of the waiting jobs in the order they will run, next first.
  std::vector<std::string> Waiting() const;

  std::size_t size() const;

  //! Closes the queue: Push throws and Pop returns nullopt from now on. Returns the jobs that
  //! were waiting, in the order they would have run.
  std::vector<Job> Close();

 private:
  struct Entry {
    Job job;
    std::uint64_t sequence = 0;  // push order, breaks ties within a round
  };
  struct ClientJobs {
    std::uint64_t start_round = 0;  // the round of the client's first waiting job
    std::deque<Entry> entries;
  };
  struct Slot {
    std::uint64_t round = 0;
    std::uint64_t sequence = 0;
    const std::string* client = nullptr;
    std::size_t index = 0;  // in the client's entries
    const std::string& request_id(const std::map<std::string, ClientJobs>& clients) const {
      return clients.at(*client).entries[index].job.request_id;
    }
  };

  //! Every waiting job in run order (under the lock).
  std::vector<Slot> Order() const;
  //! The client whose first waiting job runs next; clients_ must not be empty (under the lock).
  std::map<std::string, ClientJobs>::iterator Next();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, ClientJobs> clients_;  // clients with waiting jobs
  //! The round in which a client without waiting jobs was last served, kept while that is the
  //! current round (such a client's next job waits for the next round).
  std::map<std::string, std::uint64_t> served_;
  std::uint64_t round_ = 0;     // the round of the job taken last
  std::uint64_t sequence_ = 0;  // pushes so far
  std::size_t size_ = 0;
  bool closed_ = false;
};

}  // namespace titan::server
