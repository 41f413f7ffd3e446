// The Fast DDS profiles in deploy/dds/ parse and say what docs/deployment.md says they do. The
// profiles are loaded into the participant factory only: no participant is created, so nothing
// is sent (the LAN profile is never used to send from the tests).

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>
#include <string>

namespace titan::server {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::DiscoveryProtocol_t;

const std::string kDds = std::string(TITAN_DATA_DIR) + "/../deploy/dds/";

dds::DomainParticipantQos LoadProfile(const std::string& file, const std::string& profile) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  EXPECT_EQ(factory->load_XML_profiles_file(kDds + file), ReturnCode_t::RETCODE_OK) << file;
  dds::DomainParticipantQos qos;
  EXPECT_EQ(factory->get_participant_qos_from_profile(profile, qos), ReturnCode_t::RETCODE_OK)
      << profile;
  return qos;
}

//! The UDPv4 transport among the profile's user transports (null if none).
const eprosima::fastdds::rtps::UDPv4TransportDescriptor* Udp(const dds::DomainParticipantQos& q) {
  for (const auto& t : q.transport().user_transports) {
    if (const auto* udp =
            dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(t.get())) {
      return udp;
    }
  }
  return nullptr;
}

void ExpectThreeSecondLease(const dds::DomainParticipantQos& qos) {
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(discovery.leaseDuration, eprosima::fastrtps::Duration_t(3, 0));
  EXPECT_EQ(discovery.leaseDuration_announcementperiod, eprosima::fastrtps::Duration_t(1, 0));
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  EXPECT_EQ(qos.transport().user_transports.size(), 2u);  // shared memory and UDP
}

TEST(DeployProfiles, LoopbackKeepsUdpOnTheLoopbackInterface) {
  const auto qos = LoadProfile("loopback.xml", "loopback_participant");
  ExpectThreeSecondLease(qos);
  const auto* udp = Udp(qos);
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->interfaceWhiteList, (std::vector<std::string>{"127.0.0.1"}));
}

TEST(DeployProfiles, LanUsesMulticastDiscoveryOnEveryInterface) {
  const auto qos = LoadProfile("lan.xml", "lan_participant");
  ExpectThreeSecondLease(qos);
  const auto& builtin = qos.wire_protocol().builtin;
  EXPECT_EQ(builtin.discovery_config.discoveryProtocol, DiscoveryProtocol_t::SIMPLE);
  // No peers or metatraffic addresses of its own: SPDP announces to the default multicast
  // group (avoid_builtin_multicast, the default, keeps multicast to participant discovery).
  EXPECT_TRUE(builtin.initialPeersList.empty());
  EXPECT_TRUE(builtin.metatrafficUnicastLocatorList.empty());
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
  const auto* udp = Udp(qos);
  ASSERT_NE(udp, nullptr);
  EXPECT_TRUE(udp->interfaceWhiteList.empty());
}

TEST(DeployProfiles, DiscoveryServerClientPointsAtTheServerOnLoopback) {
  const auto qos = LoadProfile("discovery-server-client.xml", "discovery_server_client");
  ExpectThreeSecondLease(qos);
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(discovery.discoveryProtocol, DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(discovery.m_DiscoveryServers.size(), 1u);
  const auto& server = discovery.m_DiscoveryServers.front();
  // The prefix `fastdds discovery -i 0` uses.
  std::ostringstream prefix;
  prefix << server.guidPrefix;
  EXPECT_EQ(prefix.str(), "44.53.00.5f.45.50.52.4f.53.49.4d.41");
  ASSERT_EQ(server.metatrafficUnicastLocatorList.size(), 1u);
  const auto& locator = *server.metatrafficUnicastLocatorList.begin();
  EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(locator), "127.0.0.1");
  EXPECT_EQ(locator.port, 11811u);
  const auto* udp = Udp(qos);
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->interfaceWhiteList, (std::vector<std::string>{"127.0.0.1"}));
}

}  // namespace
}  // namespace titan::server
