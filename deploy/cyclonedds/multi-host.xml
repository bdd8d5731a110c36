<?xml version="1.0" encoding="UTF-8"?>
<!-- Several hosts, unicast only: every host lists every host (itself included) as a peer, and no
     multicast is sent. Copy this file to each host, set the peers to your hosts' addresses and
     the interface to the one that reaches them, and point CYCLONEDDS_URI at it (docs/deployment.md).
     The addresses below are placeholders of the TEST-NET-1 documentation range. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="192.0.2.10"/>
        <Peer address="192.0.2.11"/>
        <Peer address="192.0.2.12"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
