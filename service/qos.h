#pragma once
// QoS of each topic, set explicitly on both ends (Fast DDS writer and reader defaults differ).
// docs/protocol.md has the table.

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace titan::service {

//! Server status: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per server, so a client that starts
//! late reads every live server's newest announcement at once.
eprosima::fastdds::dds::DataWriterQos StatusWriterQos();
eprosima::fastdds::dds::DataReaderQos StatusReaderQos();

//! Instances (request ids) one endpoint of the request, cancel, progress and result topics holds
//! at most (the Fast DDS default is 10). Finished instances are unregistered, so this bounds
//! the requests in flight plus the results within their lifetime.
inline constexpr int kMaxRequestInstances = 10000;

//! Requests: RELIABLE, VOLATILE, KEEP_LAST 1 per request id (each request is written once; the
//! client waits for a matched server before writing).
eprosima::fastdds::dds::DataWriterQos RequestWriterQos();
eprosima::fastdds::dds::DataReaderQos RequestReaderQos();

//! Progress: RELIABLE, VOLATILE, KEEP_LAST kProgressDepth per request id (a client that is
//! slow to read loses the oldest progress messages, never the newest).
inline constexpr int kProgressDepth = 16;
eprosima::fastdds::dds::DataWriterQos ProgressWriterQos();
eprosima::fastdds::dds::DataReaderQos ProgressReaderQos();

//! Results: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per request id, so a client that matches
//! late still reads its answer; the server unregisters each instance after its result lifetime.
eprosima::fastdds::dds::DataWriterQos ResultWriterQos();
eprosima::fastdds::dds::DataReaderQos ResultReaderQos();

//! Cancel: RELIABLE, VOLATILE, KEEP_LAST 1 per request id.
eprosima::fastdds::dds::DataWriterQos CancelWriterQos();
eprosima::fastdds::dds::DataReaderQos CancelReaderQos();

}  // namespace titan::service
