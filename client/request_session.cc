#include "client/request_session.h"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <thread>
#include <utility>

#include "service/client_filter.h"
#include "service/qos.h"
#include "service/topics.h"
#include "titanPubSubTypes.h"

namespace titan::client {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

RequestSession::RequestSession(service::Participant& participant, std::string client_id)
    : client_id_(std::move(client_id)) {
  if (client_id_.empty()) throw std::invalid_argument("client id: must not be empty");
  service::RegisterClientIdFilter(participant.get());
  auto* request_topic = participant.Topic(
      service::kRequestTopic, dds::TypeSupport(new titan::TargetingRequestPubSubType()));
  auto* progress_topic =
      participant.Topic(service::kProgressTopic, dds::TypeSupport(new titan::ProgressPubSubType()));
  auto* result_topic =
      participant.Topic(service::kResultTopic, dds::TypeSupport(new titan::ResultPubSubType()));
  auto* cancel_topic =
      participant.Topic(service::kCancelTopic, dds::TypeSupport(new titan::CancelPubSubType()));
  progress_reader_ = participant.Reader(
      service::ClientFilteredTopic(participant.get(), progress_topic, client_id_),
      service::ProgressReaderQos(), &wakeup_);
  result_reader_ =
      participant.Reader(service::ClientFilteredTopic(participant.get(), result_topic, client_id_),
                         service::ResultReaderQos(), &wakeup_);
  request_writer_ = participant.Writer(request_topic, service::RequestWriterQos());
  cancel_writer_ = participant.Writer(cancel_topic, service::CancelWriterQos());
}

bool RequestSession::WaitMatched(double timeout_s, Clock::time_point start) {
  for (;;) {
    dds::PublicationMatchedStatus request;
    dds::SubscriptionMatchedStatus progress;
    dds::SubscriptionMatchedStatus result;
    request_writer_->get_publication_matched_status(request);
    progress_reader_->get_subscription_matched_status(progress);
    result_reader_->get_subscription_matched_status(result);
    if (request.current_count > 0 && progress.current_count > 0 && result.current_count > 0) {
      return true;
    }
    if (Since(start) >= timeout_s) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

bool RequestSession::Send(const titan::TargetingRequest& request) {
  request_id_ = request.request_id();
  timings_ = {};
  running_seen_ = false;
  sent_ = Clock::now();
  return static_cast<bool>(request_writer_->write(const_cast<titan::TargetingRequest*>(&request)));
}

void RequestSession::Cancel() {
  titan::Cancel cancel;
  cancel.request_id(request_id_);
  cancel.client_id(client_id_);
  cancel_writer_->write(&cancel);
}

std::optional<titan::Result> RequestSession::Poll(
    const std::function<void(const titan::Progress&, double)>& on_progress) {
  titan::Progress progress;
  dds::SampleInfo info;
  while (progress_reader_->take_next_sample(&progress, &info) == ReturnCode_t::RETCODE_OK) {
    // The filter already passes only this client's messages; the check keeps that true with a
    // server or DDS implementation that does not filter.
    if (!info.valid_data) continue;
    if (progress.client_id() != client_id_) ++timings_.foreign_messages;
    if (progress.client_id() != client_id_ || progress.request_id() != request_id_) continue;
    // With several workers a QUEUED position update may overtake RUNNING: keep the latest.
    if (progress.state() == "QUEUED" && running_seen_) continue;
    running_seen_ = running_seen_ || progress.state() != "QUEUED";
    const double received = Since(sent_);
    if (timings_.progress_messages++ == 0) timings_.first_progress_s = received;
    on_progress(progress, received);
  }
  std::optional<titan::Result> found;
  titan::Result sample;
  while (result_reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (sample.client_id() != client_id_) ++timings_.foreign_messages;
    if (sample.client_id() == client_id_ && sample.request_id() == request_id_) {
      timings_.round_trip_s = Since(sent_);
      found = sample;
    }
  }
  if (found) {
    // A durable result (a repeated request id) can arrive before the request itself has been
    // delivered: let the request reach the server (which logs and re-answers the repeat) before
    // its instance is dropped. Normally it was acknowledged long ago and this returns at once.
    request_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
    // Answered: the request's instance is no longer needed on either side.
    titan::TargetingRequest key;
    key.request_id(request_id_);
    request_writer_->unregister_instance(&key, dds::HANDLE_NIL);
  }
  return found;
}

}  // namespace titan::client
