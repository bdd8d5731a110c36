<?xml version="1.0" encoding="UTF-8"?>
<!-- One host, loopback only (as loopback.xml), with DDS Security: every participant authenticates
     with an identity signed by the CA, joins only with permissions the CA signed, and showme's
     topics are access-controlled and encrypted (docs/security.md). Cyclone expands ${VAR} in each
     value when a process joins the domain; each process sets, before it starts:
       SHOWME_SECURITY_DIR  the directory of deploy/security/make-test-pki.sh's layout: ca.pem,
                            governance.p7s, and one directory per identity
       SHOWME_IDENTITY      this process's identity, a directory in it (planner, controller, ...)
     and may set SHOWME_DDS_SECURITY_LIBDIR, where Cyclone's security plugins are (Debian's
     package puts them outside the loader's path, so they are named by full path). -->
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
    <Security>
      <Authentication>
        <Library path="${SHOWME_DDS_SECURITY_LIBDIR:-/usr/lib/x86_64-linux-gnu/libddsc0debian}/libdds_security_auth.so"
                 initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:${SHOWME_SECURITY_DIR:?unset (the PKI directory, docs/security.md); }/ca.pem</IdentityCA>
        <IdentityCertificate>file:${SHOWME_SECURITY_DIR}/${SHOWME_IDENTITY:?unset (this process's identity, docs/security.md); }/cert.pem</IdentityCertificate>
        <PrivateKey>file:${SHOWME_SECURITY_DIR}/${SHOWME_IDENTITY}/key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="${SHOWME_DDS_SECURITY_LIBDIR:-/usr/lib/x86_64-linux-gnu/libddsc0debian}/libdds_security_ac.so"
                 initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:${SHOWME_SECURITY_DIR}/ca.pem</PermissionsCA>
        <Governance>file:${SHOWME_SECURITY_DIR}/governance.p7s</Governance>
        <Permissions>file:${SHOWME_SECURITY_DIR}/${SHOWME_IDENTITY}/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="${SHOWME_DDS_SECURITY_LIBDIR:-/usr/lib/x86_64-linux-gnu/libddsc0debian}/libdds_security_crypto.so"
                 initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
