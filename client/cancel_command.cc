// titan-client cancel REQUEST_ID: asks the servers to cancel a request and reports its answer.
// A queued request is removed and answered CANCELLED; a running optimisation stops within about
// one trajectory and is answered CANCELLED with its best point; a running simulation is not
// interrupted (it finishes and its result stands).

#include <chrono>
#include <cstdio>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <string>
#include <thread>

#include "client/client_commands.h"
#include "client/reader_wakeup.h"
#include "service/participant.h"
#include "service/qos.h"
#include "service/topics.h"
#include "titanPubSubTypes.h"

namespace titan::client {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

int RunCancel(const util::CommandLine& cl) {
  if (cl.positional().size() != 2) {
    throw std::invalid_argument("cancel: give exactly one request id (titan-client cancel ID)");
  }
  const std::string request_id = cl.positional()[1];
  if (request_id.empty()) throw std::invalid_argument("cancel: the request id is empty");
  const int domain = service::ResolveDomain(cl.GetInt("domain", -1));
  const double timeout_s = cl.GetDouble("timeout", 5.0);
  if (!(timeout_s > 0.0)) throw std::invalid_argument("option --timeout: must be > 0");

  const auto start = Clock::now();
  auto since = [&start] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  service::Participant participant(domain, "titan-client cancel");
  auto* cancel_topic =
      participant.Topic(service::kCancelTopic, dds::TypeSupport(new titan::CancelPubSubType()));
  auto* result_topic =
      participant.Topic(service::kResultTopic, dds::TypeSupport(new titan::ResultPubSubType()));
  ReaderWakeup wakeup;
  auto* result_reader = participant.Reader(result_topic, service::ResultReaderQos(), &wakeup);
  auto* writer = participant.Writer(cancel_topic, service::CancelWriterQos());
  for (;;) {
    dds::PublicationMatchedStatus status;
    writer->get_publication_matched_status(status);
    if (status.current_count > 0) break;
    if (since() >= timeout_s) {
      std::cerr << "titan-client: no server answered on domain " << domain << " within "
                << timeout_s << " s\n";
      return 3;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // Give the other servers of the domain a moment to match too.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  titan::Cancel cancel;
  cancel.request_id(request_id);
  cancel.client_id("titan-client-cancel");
  writer->write(&cancel);
  writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));

  while (since() < timeout_s) {
    wakeup.Wait(std::chrono::milliseconds(100));
    titan::Result result;
    dds::SampleInfo info;
    while (result_reader->take_next_sample(&result, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || result.request_id() != request_id) continue;
      if (result.status() == "CANCELLED") {
        std::printf("%s: CANCELLED by %s (%s)\n", request_id.c_str(), result.server_id().c_str(),
                    result.message().c_str());
        return 0;
      }
      std::printf("%s: already finished on %s: %s%s%s\n", request_id.c_str(),
                  result.server_id().c_str(), result.status().c_str(),
                  result.message().empty() ? "" : ": ", result.message().c_str());
      return 1;
    }
  }
  std::cerr << "titan-client: no answer for " << request_id << " within " << timeout_s
            << " s (unknown request, or a running simulation, which is not interrupted)\n";
  return 3;
}

}  // namespace titan::client
