#pragma once
// RAII over a Fast DDS domain participant and the entities it creates. The participant is made
// with the factory's default QoS after the XML profiles are loaded, so that the default profile
// of the file named by FASTRTPS_DEFAULT_PROFILES_FILE applies (deploy/dds/loopback.xml keeps all
// traffic on this machine); only the participant's name is set here.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <string>

namespace titan::service {

//! DDS domain id from a command-line value (-1: none given) or $TITAN_DDS_DOMAIN, else 0.
//! Throws std::invalid_argument naming the source when it is outside 0..232.
int ResolveDomain(long from_command_line);

class Participant {
 public:
  explicit Participant(int domain, const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  //! Registers the type (once) and creates the topic (once); returns the topic.
  eprosima::fastdds::dds::Topic* Topic(const std::string& topic_name,
                                       eprosima::fastdds::dds::TypeSupport type);
  eprosima::fastdds::dds::DataWriter* Writer(eprosima::fastdds::dds::Topic* topic,
                                             const eprosima::fastdds::dds::DataWriterQos& qos);
  eprosima::fastdds::dds::DataReader* Reader(
      eprosima::fastdds::dds::TopicDescription* topic,
      const eprosima::fastdds::dds::DataReaderQos& qos,
      eprosima::fastdds::dds::DataReaderListener* listener = nullptr);

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace titan::service
