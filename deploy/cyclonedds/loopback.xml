<?xml version="1.0" encoding="UTF-8"?>
<!-- One host, loopback only: the interface lo, unicast discovery to 127.0.0.1, no multicast.
     Used by every test, CI, the README's commands and deploy/launch.sh unless CYCLONEDDS_URI
     names another file. Room for 64 participants on the host (MaxAutoParticipantIndex). -->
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
      <MaxAutoParticipantIndex>63</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
