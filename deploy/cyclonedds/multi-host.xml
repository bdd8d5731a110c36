<?xml version="1.0" encoding="UTF-8"?>
<!-- Several hosts, unicast only, one file for every host. Cyclone expands ${VAR} in each value
     when it reads the file; each host sets, before starting a showme process:
       SHOWME_DDS_INTERFACE  the IPv4 address of this host's interface that reaches the others
       SHOWME_DDS_PEERS      every host's address, this one's included, separated by commas
                             (e.g. 10.0.0.1,10.0.0.2,10.0.0.3)
     Either one unset makes the participant fail with the message below. No multicast is sent;
     room for 32 participants per host (MaxAutoParticipantIndex). See docs/deployment.md. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="${SHOWME_DDS_INTERFACE:?unset (this host's IPv4 address, docs/deployment.md); }"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="${SHOWME_DDS_PEERS:?unset (every host's address, commas between, docs/deployment.md); }"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
