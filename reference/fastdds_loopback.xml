<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profile of reference/ros_dds_peer.py (FASTDDS_DEFAULT_PROFILES_FILE): this
  machine only. One UDPv4 transport restricted to 127.0.0.1 (interface whitelist), the
  builtin transports (UDPv4 on every interface, shared memory) off, so shared memory is
  off; discovery by unicast to the initial peer 127.0.0.1 (which replaces Fast DDS's
  default multicast initial peer 239.255.0.1:7400); metatraffic and user-data unicast
  locators on 127.0.0.1 and no multicast locator lists. With rmw_fastrtps_cpp 9.3 (Kilted)
  and Fast DDS 3.2 this alone still sent SPDP to 239.255.0.1 (strace, inside unshare -n);
  the peer therefore also runs with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST.
  Element names: Fast DDS 3.x XML profiles documentation, "Transport descriptors"
  (interfaceWhiteList), "Participant profiles" (useBuiltinTransports, userTransports,
  builtin/initialPeersList, metatrafficUnicastLocatorList, defaultUnicastLocatorList).
-->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <!-- semcell's PointCloud2 of the sample frame is 6 MB of 64 KB fragments: the
             default socket buffer drops most of a burst; 4 MiB is this machine's rmem_max. -->
        <receiveBufferSize>4194304</receiveBufferSize>
        <sendBufferSize>4194304</sendBufferSize>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="semcell_loopback_only" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
