#include "server/job_queue.h"

#include <stdexcept>
#include <utility>

namespace titan::server {

std::size_t JobQueue::Push(Job job) {
  std::size_t position = 0;
  {
    const std::lock_guard lock(mutex_);
    if (closed_) throw std::logic_error("job queue: closed, request " + job.request_id);
    jobs_.push_back(std::move(job));
    position = jobs_.size();
  }
  changed_.notify_one();
  return position;
}

std::optional<Job> JobQueue::Pop() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return closed_ || !jobs_.empty(); });
  if (closed_) return std::nullopt;
  Job job = std::move(jobs_.front());
  jobs_.pop_front();
  return job;
}

std::optional<Job> JobQueue::Remove(const std::string& request_id) {
  const std::lock_guard lock(mutex_);
  for (auto it = jobs_.begin(); it != jobs_.end(); ++it) {
    if (it->request_id == request_id) {
      Job job = std::move(*it);
      jobs_.erase(it);
      return job;
    }
  }
  return std::nullopt;
}

std::size_t JobQueue::Position(const std::string& request_id) const {
  const std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < jobs_.size(); ++i) {
    if (jobs_[i].request_id == request_id) return i + 1;
  }
  return 0;
}

std::vector<std::string> JobQueue::Waiting() const {
  const std::lock_guard lock(mutex_);
  std::vector<std::string> ids;
  for (const auto& job : jobs_) ids.push_back(job.request_id);
  return ids;
}

std::size_t JobQueue::size() const {
  const std::lock_guard lock(mutex_);
  return jobs_.size();
}

std::vector<Job> JobQueue::Close() {
  std::vector<Job> left;
  {
    const std::lock_guard lock(mutex_);
    closed_ = true;
    left.assign(std::make_move_iterator(jobs_.begin()), std::make_move_iterator(jobs_.end()));
    jobs_.clear();
  }
  changed_.notify_all();
  return left;
}

}  // namespace titan::server
