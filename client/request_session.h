#pragma once
// One client's endpoints for targeting requests: the request and cancel writers and the
// progress and result readers filtered to this client (service/client_filter.h), with the
// timing of each request as the client sees it.

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "client/reader_wakeup.h"
#include "client/result_report.h"
#include "service/participant.h"
#include "titan.h"

namespace titan::client {

class RequestSession {
 public:
  RequestSession(service::Participant& participant, std::string client_id);

  //! Waits until a server matches the request writer and the progress and result readers;
  //! false if that takes longer than `timeout_s` from `start`.
  bool WaitMatched(double timeout_s, std::chrono::steady_clock::time_point start);

  //! Writes the request and starts its clock (the timings are reset). False if the write fails.
  bool Send(const titan::TargetingRequest& request);
  //! Writes a Cancel for the request last sent.
  void Cancel();

  //! Waits until data arrives or `timeout` passes.
  void Wait(std::chrono::milliseconds timeout) { wakeup_.Wait(timeout); }

  //! Takes what has arrived for the request last sent: calls `on_progress` for each progress
  //! message (in order; a QUEUED that overtakes RUNNING is dropped) and returns the result once
  //! it is there. Messages for other clients or requests are counted and ignored.
  std::optional<titan::Result> Poll(
      const std::function<void(const titan::Progress&, double received_s)>& on_progress);

  const ClientTimings& timings() const { return timings_; }
  const std::string& client_id() const { return client_id_; }

 private:
  std::string client_id_;
  std::string request_id_;
  ReaderWakeup wakeup_;
  eprosima::fastdds::dds::DataWriter* request_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* cancel_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* progress_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* result_reader_ = nullptr;
  std::chrono::steady_clock::time_point sent_{};
  bool running_seen_ = false;
  ClientTimings timings_;
};

}  // namespace titan::client
