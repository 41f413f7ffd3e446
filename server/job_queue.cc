#include "server/job_queue.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace titan::server {

std::vector<JobQueue::Slot> JobQueue::Order() const {
  std::vector<Slot> slots;
  slots.reserve(size_);
  for (const auto& [client, jobs] : clients_) {
    for (std::size_t k = 0; k < jobs.entries.size(); ++k) {
      slots.push_back({jobs.start_round + k, jobs.entries[k].sequence, &client, k});
    }
  }
  std::sort(slots.begin(), slots.end(), [](const Slot& a, const Slot& b) {
    return std::tie(a.round, a.sequence) < std::tie(b.round, b.sequence);
  });
  return slots;
}

std::map<std::string, JobQueue::ClientJobs>::iterator JobQueue::Next() {
  auto best = clients_.begin();
  for (auto it = clients_.begin(); it != clients_.end(); ++it) {
    if (std::tie(it->second.start_round, it->second.entries.front().sequence) <
        std::tie(best->second.start_round, best->second.entries.front().sequence)) {
      best = it;
    }
  }
  return best;
}

std::size_t JobQueue::Push(Job job) {
  std::size_t position = 0;
  {
    const std::lock_guard lock(mutex_);
    if (closed_) throw std::logic_error("job queue: closed, request " + job.request_id);
    const std::string client = job.client_id;
    const std::string id = job.request_id;
    auto it = clients_.find(client);
    if (it == clients_.end()) {
      ClientJobs jobs;
      jobs.start_round = round_;
      if (const auto s = served_.find(client); s != served_.end()) {
        jobs.start_round = std::max(round_, s->second + 1);
        served_.erase(s);
      }
      it = clients_.emplace(client, std::move(jobs)).first;
    }
    it->second.entries.push_back({std::move(job), sequence_++});
    ++size_;
    const std::vector<Slot> order = Order();
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (order[i].request_id(clients_) == id) position = i + 1;
    }
  }
  changed_.notify_one();
  return position;
}

std::optional<Job> JobQueue::Pop() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return closed_ || size_ > 0; });
  if (closed_) return std::nullopt;
  const auto it = Next();
  ClientJobs& jobs = it->second;
  round_ = jobs.start_round;
  Job job = std::move(jobs.entries.front().job);
  jobs.entries.pop_front();
  --size_;
  // Clients served before this round are no different from new ones: forget them.
  std::erase_if(served_, [this](const auto& s) { return s.second < round_; });
  if (jobs.entries.empty()) {
    served_[it->first] = round_;
    clients_.erase(it);
  } else {
    ++jobs.start_round;
  }
  return job;
}

std::optional<Job> JobQueue::Remove(const std::string& request_id) {
  const std::lock_guard lock(mutex_);
  for (auto c = clients_.begin(); c != clients_.end(); ++c) {
    auto& entries = c->second.entries;
    for (auto it = entries.begin(); it != entries.end(); ++it) {
      if (it->job.request_id == request_id) {
        Job job = std::move(it->job);
        entries.erase(it);  // the client's later jobs move up one round
        --size_;
        if (entries.empty()) {
          // Its next job takes the round this one had (not an earlier one).
          if (c->second.start_round > round_) served_[c->first] = c->second.start_round - 1;
          clients_.erase(c);
        }
        return job;
      }
    }
  }
  return std::nullopt;
}

std::size_t JobQueue::Position(const std::string& request_id) const {
  const std::lock_guard lock(mutex_);
  const std::vector<Slot> order = Order();
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (order[i].request_id(clients_) == request_id) return i + 1;
  }
  return 0;
}

std::vector<std::string> JobQueue::Waiting() const {
  const std::lock_guard lock(mutex_);
  std::vector<std::string> ids;
  for (const Slot& s : Order()) ids.push_back(s.request_id(clients_));
  return ids;
}

std::size_t JobQueue::size() const {
  const std::lock_guard lock(mutex_);
  return size_;
}

std::vector<Job> JobQueue::Close() {
  std::vector<Job> left;
  {
    const std::lock_guard lock(mutex_);
    closed_ = true;
    for (const Slot& s : Order())
      left.push_back(std::move(clients_[*s.client].entries[s.index].job));
    clients_.clear();
    served_.clear();
    size_ = 0;
  }
  changed_.notify_all();
  return left;
}

}  // namespace titan::server
