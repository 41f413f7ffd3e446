<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.9 profile for networks without multicast: every titan-server and titan-client
     is a CLIENT of a Discovery Server (deploy/dds/run-discovery-server.sh, i.e.
     `fastdds discovery -i 0 -l ADDRESS -p 11811`), which tells each participant about the
     others; user data then goes directly between them (UDP, shared memory on one machine).
     The same 3 s participant lease as loopback.xml.
     As shipped, everything is on 127.0.0.1 (the discovery server on this machine, and DDS
     kept on this machine): the form the tests use. For a network, change the two places
     marked NETWORK below (docs/deployment.md shows the result). The prefix is the one
     `fastdds discovery -i 0` uses (44.53.<id>.5f.45.50.52.4f.53.49.4d.41). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp</transport_id>
        <type>UDPv4</type>
        <!-- NETWORK: remove this white list (or list this machine's LAN addresses) -->
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="discovery_server_client" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>shm</transport_id>
          <transport_id>udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <!-- NETWORK: the discovery server's address and port -->
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
