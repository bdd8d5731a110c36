<?xml version="1.0" encoding="UTF-8"?>
<!-- DDS Security, to add to the network configuration of the hosts, loopback.xml or multi-host.xml,
     by naming both (Cyclone merges the files in order):
       CYCLONEDDS_URI=file://.../loopback.xml,file://.../security.xml
       CYCLONEDDS_URI=file://.../multi-host.xml,file://.../security.xml
     Every participant authenticates with an identity signed by the CA, joins only with permissions
     the CA signed, and showme's topics are access-controlled and encrypted (docs/security.md).
     Cyclone expands ${VAR} in each value when a process joins the domain; each process sets,
     before it starts:
       SHOWME_SECURITY_DIR  the directory of deploy/security/make-test-pki.sh's layout: ca.pem,
                            governance.p7s, and one directory per identity
       SHOWME_IDENTITY      this process's identity, a directory in it (planner, controller, ...)
     and may set SHOWME_DDS_SECURITY_LIBDIR, where Cyclone's security plugins are (Debian's
     package puts them outside the loader's path, so they are named by full path). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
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
