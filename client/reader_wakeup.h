#pragma once
// Wakes a waiting thread when data arrives on any reader it is attached to (a listener that
// signals a condition variable), so that the client reacts to a reply at once instead of on a
// polling period.

#include <chrono>
#include <condition_variable>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <mutex>

namespace titan::client {

class ReaderWakeup : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader* /*reader*/) override {
    {
      const std::lock_guard lock(mutex_);
      ready_ = true;
    }
    changed_.notify_all();
  }

  //! Returns when data arrived since the last call, or after `timeout`.
  void Wait(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [this] { return ready_; });
    ready_ = false;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool ready_ = false;
};

}  // namespace titan::client
