#include "service/participant.h"

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <stdexcept>
#include <string>

namespace titan::service {

namespace dds = eprosima::fastdds::dds;

int ResolveDomain(long from_command_line) {
  long domain = from_command_line;
  std::string origin = "--domain";
  if (domain < 0) {
    domain = 0;
    origin = "the default";
    if (const char* env = std::getenv("TITAN_DDS_DOMAIN"); env != nullptr && *env != '\0') {
      char* end = nullptr;
      domain = std::strtol(env, &end, 10);
      origin = "TITAN_DDS_DOMAIN";
      if (end == env || *end != '\0') {
        throw std::invalid_argument(std::string("TITAN_DDS_DOMAIN: '") + env +
                                    "' is not a whole number");
      }
    }
  }
  if (domain < 0 || domain > 232) {
    throw std::invalid_argument(origin + ": domain " + std::to_string(domain) +
                                " is outside 0..232 (higher ids overflow the port range)");
  }
  return static_cast<int>(domain);
}

Participant::Participant(int domain, const std::string& name) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // Fast DDS 2.9 reads FASTRTPS_DEFAULT_PROFILES_FILE only in load_profiles (create_participant
  // calls it too, but after the QoS below was copied): without this call the default QoS is the
  // built-in one (20 s lease, every interface, multicast discovery) and the profile is ignored.
  if (factory->load_profiles() != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(
        "could not load the Fast DDS XML profiles (FASTRTPS_DEFAULT_PROFILES_FILE)");
  }
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(name);
  participant_ = factory->create_participant(domain, qos);
  if (participant_ == nullptr) {
    throw std::runtime_error("could not create a DDS participant on domain " +
                             std::to_string(domain));
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("could not create the DDS publisher and subscriber");
  }
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Participant::Topic(const std::string& topic_name, dds::TypeSupport type) {
  if (const auto it = topics_.find(topic_name); it != topics_.end()) return it->second;
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty()) {
    type.register_type(participant_);
  }
  dds::Topic* topic = participant_->create_topic(topic_name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("could not create topic " + topic_name);
  topics_[topic_name] = topic;
  return topic;
}

dds::DataWriter* Participant::Writer(dds::Topic* topic, const dds::DataWriterQos& qos) {
  dds::DataWriter* writer = publisher_->create_datawriter(topic, qos);
  if (writer == nullptr) {
    throw std::runtime_error("could not create a writer on " + topic->get_name());
  }
  return writer;
}

dds::DataReader* Participant::Reader(dds::TopicDescription* topic, const dds::DataReaderQos& qos,
                                     dds::DataReaderListener* listener) {
  dds::DataReader* reader = subscriber_->create_datareader(topic, qos, listener);
  if (reader == nullptr) {
    throw std::runtime_error("could not create a reader on " + topic->get_name());
  }
  return reader;
}

}  // namespace titan::service
