<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.9 profile for a LAN with multicast: servers and clients on several machines find
     each other by the standard SIMPLE discovery (multicast 239.255.0.1 on the domain's ports),
     user data goes by UDP unicast between machines and by shared memory between processes of
     one machine. The same 3 s participant lease as loopback.xml, so that a dead server (or
     client) is noticed within a few seconds. Load it with
     FASTRTPS_DEFAULT_PROFILES_FILE=<path to this file> (docs/deployment.md); it applies to
     participants created with PARTICIPANT_QOS_DEFAULT or get_default_participant_qos().
     Not for tests: DDS traffic of the test suite stays on the machine (loopback.xml). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- every IPv4 interface; to keep DDS off some networks, list the ones to use in an
           <interfaceWhiteList> (the addresses of this machine's LAN interfaces) -->
      <transport_descriptor>
        <transport_id>udp_lan</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="lan_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>shm</transport_id>
          <transport_id>udp_lan</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <!-- a peer that stops answering is dropped after 3 s (default 20 s) -->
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
