#include "server/worker_pool.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace titan::server {

WorkerPool::WorkerPool(int threads) {
  if (threads < 0) {
    throw std::invalid_argument("WorkerPool: threads must be >= 0 (value " +
                                std::to_string(threads) + ")");
  }
  threads_.reserve(static_cast<std::size_t>(threads));
  try {
    for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { Loop(); });
  } catch (...) {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    work_.notify_all();
    for (std::thread& t : threads_) t.join();
    throw;
  }
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_.notify_all();
  for (std::thread& t : threads_) t.join();
}

int WorkerPool::Take(Batch* batch) {
  const int k = batch->next++;
  if (batch->next == batch->count) {
    const auto it = std::find(waiting_.begin(), waiting_.end(), batch);
    if (it != waiting_.end()) waiting_.erase(it);
  }
  return k;
}

void WorkerPool::Run(Batch* batch, int k, std::unique_lock<std::mutex>* lock) {
  lock->unlock();
  std::exception_ptr error;
  try {
    (*batch->task)(k);
  } catch (...) {
    error = std::current_exception();
  }
  lock->lock();
  if (error) batch->errors[static_cast<std::size_t>(k)] = error;
  // Notified under the lock: the caller may destroy the batch as soon as it sees 0.
  if (--batch->unfinished == 0) batch->done.notify_all();
}

void WorkerPool::Loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_.wait(lock, [this] { return stopping_ || !waiting_.empty(); });
    if (waiting_.empty()) return;  // stopping, nothing left to take
    Batch* batch = waiting_.front();
    const int k = Take(batch);
    if (batch->next < batch->count) {  // round robin: behind the other waiting batches
      waiting_.pop_front();
      waiting_.push_back(batch);
    }
    Run(batch, k, &lock);
  }
}

void WorkerPool::ParallelFor(int count, const std::function<void(int)>& task) {
  if (count <= 0) return;
  Batch batch;
  batch.task = &task;
  batch.count = count;
  batch.unfinished = count;
  batch.errors.resize(static_cast<std::size_t>(count));
  std::unique_lock lock(mutex_);
  if (count > 1 && !threads_.empty()) {  // else the caller runs it all
    waiting_.push_back(&batch);
    work_.notify_all();
  }
  // The caller takes its own batch's tasks while any are left, then waits for the pool's.
  while (batch.next < batch.count) Run(&batch, Take(&batch), &lock);
  batch.done.wait(lock, [&batch] { return batch.unfinished == 0; });
  lock.unlock();
  for (const std::exception_ptr& e : batch.errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace titan::server
