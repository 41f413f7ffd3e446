#pragma once
// Per-client delivery of progress and results: a custom content filter whose expression is the
// client id. A client subscribes through a ContentFilteredTopic with its own id; the server's
// writers evaluate the filter for each matched reader (writer-side filtering, as the server
// registers the same filter class), so a client receives only its own replies. The built-in
// SQL filter is not used because it needs TypeObjects (see docs/protocol.md).
//
// The filter reads the first two members of the sample, which must be the strings request_id
// and client_id (true of titan::Progress and titan::Result), without deserialising the rest.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <string>

namespace titan::service {

//! Name under which the filter class is registered on every participant.
inline constexpr const char* kClientIdFilterClass = "TITAN_CLIENT_ID";

//! Registers the client-id filter factory on the participant (once; later calls do nothing).
void RegisterClientIdFilter(eprosima::fastdds::dds::DomainParticipant* participant);

//! The client id of a serialised Progress or Result (its second member), or "" if the payload
//! cannot be read.
std::string ClientIdOfPayload(const unsigned char* data, unsigned length);

//! A ContentFilteredTopic over `topic` that passes only samples whose client_id equals
//! `client_id` (non-empty). Registers the filter factory if needed.
eprosima::fastdds::dds::ContentFilteredTopic* ClientFilteredTopic(
    eprosima::fastdds::dds::DomainParticipant* participant, eprosima::fastdds::dds::Topic* topic,
    const std::string& client_id);

}  // namespace titan::service
