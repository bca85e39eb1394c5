<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for a Cyclone peer of a LeanGuard deployment on one host
  (docs/interop.md): CYCLONEDDS_URI=file://<this file>. Like LeanGuard's localhost profiles, every
  packet stays on 127.0.0.1 and nothing goes to a multicast group: the loopback interface only,
  no multicast, and discovery by unicast to 127.0.0.1's participant ports. LeanGuard's side must
  run a profile with UDP on loopback (the default localhost, or localhost_udp): Cyclone DDS
  cannot use Fast DDS's shared memory, and localhost_shm has no other transport.
  ParticipantIndex auto: each participant takes the first free index, and so the same unicast
  ports as Fast DDS participant ids (7410 + 250 domain + 2 index); MaxAutoParticipantIndex 31
  bounds both the indices taken and the ports probed, like maxInitialPeersRange 32 in
  config/dds/leanguard_profiles.xml. Domain id="any": the domain comes from the program
  (cyclone_sub and cyclone_pub: dash-dash-domain or LEANGUARD_DOMAIN).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
