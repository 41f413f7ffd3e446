#include "service/client_filter.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <exception>
#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <stdexcept>

namespace titan::service {

namespace dds = eprosima::fastdds::dds;

namespace {

class ClientIdFilter final : public dds::IContentFilter {
 public:
  explicit ClientIdFilter(std::string client_id) : client_id_(std::move(client_id)) {}

  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& /*info*/,
                const GUID_t& /*reader*/) const override {
    return ClientIdOfPayload(payload.data, payload.length) == client_id_;
  }

 private:
  std::string client_id_;
};

class ClientIdFilterFactory final : public dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* /*filter_class_name*/, const char* /*type_name*/,
                                     const dds::TopicDataType* /*data_type*/,
                                     const char* filter_expression,
                                     const ParameterSeq& /*filter_parameters*/,
                                     dds::IContentFilter*& filter_instance) override {
    if (filter_expression == nullptr || *filter_expression == '\0') {
      return ReturnCode_t::RETCODE_BAD_PARAMETER;
    }
    // Called again with the same instance when the expression changes.
    delete static_cast<ClientIdFilter*>(filter_instance);
    filter_instance = new ClientIdFilter(filter_expression);
    return ReturnCode_t::RETCODE_OK;
  }

  ReturnCode_t delete_content_filter(const char* /*filter_class_name*/,
                                     dds::IContentFilter* filter_instance) override {
    delete static_cast<ClientIdFilter*>(filter_instance);
    return ReturnCode_t::RETCODE_OK;
  }
};

// Stateless, shared by every participant of the process; it must outlive them.
ClientIdFilterFactory& Factory() {
  static ClientIdFilterFactory factory;
  return factory;
}

}  // namespace

std::string ClientIdOfPayload(const unsigned char* data, unsigned length) {
  if (data == nullptr || length < 4) return "";
  try {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<unsigned char*>(data)),
                                         length);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    std::string request_id;
    std::string client_id;
    cdr >> request_id >> client_id;
    return client_id;
  } catch (const std::exception&) {
    return "";
  }
}

void RegisterClientIdFilter(dds::DomainParticipant* participant) {
  if (participant->lookup_content_filter_factory(kClientIdFilterClass) != nullptr) return;
  if (participant->register_content_filter_factory(kClientIdFilterClass, &Factory()) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("could not register the client-id content filter");
  }
}

dds::ContentFilteredTopic* ClientFilteredTopic(dds::DomainParticipant* participant,
                                               dds::Topic* topic, const std::string& client_id) {
  if (client_id.empty()) throw std::invalid_argument("client id: must not be empty");
  RegisterClientIdFilter(participant);
  dds::ContentFilteredTopic* filtered = participant->create_contentfilteredtopic(
      topic->get_name() + "/" + client_id, topic, client_id, {}, kClientIdFilterClass);
  if (filtered == nullptr) {
    throw std::runtime_error("could not create the filtered topic on " + topic->get_name() +
                             " for client " + client_id);
  }
  return filtered;
}

}  // namespace titan::service
