#!/usr/bin/env bash
# Makes a test PKI for DDS Security (docs/security.md): one CA, an identity per showme service and
# user tool, the governance document and each identity's permissions document, signed.
#
#   deploy/security/make-test-pki.sh OUT_DIR [DOMAINS]
#
# DOMAINS is a domain id (42) or a range (142-149) that the governance and permissions cover;
# by default 0-232, every id showme accepts. Writes into OUT_DIR:
#
#   ca.key, ca.pem     the test CA's private key and self-signed certificate. It is both the
#                      identity CA (it signs the identity certificates) and the permissions CA
#                      (it signs governance and permissions); a real deployment may use two.
#   governance.xml     the domain rule: only authenticated participants whose permissions let them
#                      join, discovery and liveliness encrypted, every RTPS message signed, and for
#                      the topics showme/v2/* read and write access control and encrypted data.
#   governance.p7s     governance.xml signed by the permissions CA (S/MIME), what Cyclone reads.
#   NAME/key.pem       NAME's private key (EC prime256v1), for: perception, analysis, planner,
#   NAME/cert.pem      controller, executive, observer, rogue_commander; its certificate, signed
#                      by the CA, subject CN=NAME,O=showme test PKI.
#   NAME/permissions.xml  what NAME may publish and subscribe (docs/topics.md), bound to its subject.
#   NAME/permissions.p7s  the same, signed by the permissions CA, what Cyclone reads.
#
# observer is a user's tool that may only read scene graphs and task plans. rogue_commander has
# everything the executive has except publishing trajectory commands (it may read them, so the
# topic exists for it and it is the writer that is refused): the test of a client that must not
# move the arm. Keys, certificates and the CA are kept when they exist (a second run re-signs the
# documents only); delete OUT_DIR for a new PKI. Certificates and permissions are valid from a
# day ago for ten years. A test PKI: the CA key lies beside the rest, unprotected.
set -euo pipefail

usage() {
  echo "usage: make-test-pki.sh OUT_DIR [DOMAIN_ID | MIN-MAX]" >&2
  exit 2
}
[ $# -ge 1 ] && [ $# -le 2 ] || usage
out=$1
domains=${2:-0-232}
openssl=${OPENSSL:-/usr/bin/openssl}
command -v "$openssl" >/dev/null || { echo "make-test-pki: no openssl at $openssl" >&2; exit 1; }

if [[ $domains =~ ^([0-9]+)-([0-9]+)$ ]]; then
  domain_xml="<id_range><min>${BASH_REMATCH[1]}</min><max>${BASH_REMATCH[2]}</max></id_range>"
elif [[ $domains =~ ^[0-9]+$ ]]; then
  domain_xml="<id>$domains</id>"
else
  usage
fi

readonly organisation="showme test PKI"
readonly days=3650
not_before=$(date -u -d '1 day ago' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "$days days" +%Y-%m-%dT%H:%M:%S)

# The topics (services/dds/include/showme/dds/topic_names.hpp, docs/topics.md).
readonly element_poses=showme/v2/element_poses
readonly scene_graphs=showme/v2/scene_graphs
readonly segmentations=showme/v2/segmentations
readonly task_plans=showme/v2/task_plans
readonly planner_request=showme/v2/planner/request
readonly planner_reply=showme/v2/planner/reply
readonly trajectory_commands=showme/v2/trajectory_commands
readonly trajectory_results=showme/v2/trajectory_results
readonly joint_states=showme/v2/joint_states
readonly gripper_commands=showme/v2/gripper_commands
readonly node_statuses=showme/v2/node_statuses

# Per identity: what it publishes and what it subscribes. Nothing else: the grant's default is
# DENY. (An explicit <deny_rule> for publishing would do as well for writers, but Cyclone 0.10 then
# refuses the topic itself, for readers too.)
declare -A publishes subscribes
publishes[perception]="$element_poses"
subscribes[perception]=""
publishes[analysis]="$scene_graphs $segmentations $task_plans"
subscribes[analysis]="$element_poses"
publishes[planner]="$planner_reply"
subscribes[planner]="$planner_request"
# The simulated world's poses come from the controller.
publishes[controller]="$trajectory_results $joint_states $element_poses"
subscribes[controller]="$trajectory_commands $gripper_commands"
publishes[executive]="$planner_request $trajectory_commands $gripper_commands $node_statuses"
subscribes[executive]="$planner_reply $trajectory_results $joint_states $task_plans $element_poses"
publishes[observer]=""
subscribes[observer]="$scene_graphs $task_plans"
publishes[rogue_commander]="$planner_request $gripper_commands $node_statuses"
subscribes[rogue_commander]="$planner_reply $trajectory_results $joint_states $task_plans $element_poses $trajectory_commands"
readonly identities="perception analysis planner controller executive observer rogue_commander"

mkdir -p "$out"
umask 077

if [ ! -s "$out/ca.key" ] || [ ! -s "$out/ca.pem" ]; then
  "$openssl" ecparam -name prime256v1 -genkey -noout -out "$out/ca.key"
  # digitalSignature as well as certificate signing: the CA signs the S/MIME documents itself.
  "$openssl" req -x509 -new -key "$out/ca.key" -out "$out/ca.pem" -days "$days" -sha256 \
    -subj "/O=$organisation/CN=showme test CA" \
    -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" 2>/dev/null
fi

sign() {  # sign IN OUT: S/MIME, clear text, the signer's certificate included
  "$openssl" smime -sign -text -in "$1" -out "$2" -signer "$out/ca.pem" -inkey "$out/ca.key"
}

topics_xml() {
  local topic
  for topic in $1; do printf '            <topic>%s</topic>\n' "$topic"; done
}

cat >"$out/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- showme's domain governance (made by deploy/security/make-test-pki.sh, docs/security.md). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>$domain_xml</domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>showme/v2/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign "$out/governance.xml" "$out/governance.p7s"

for name in $identities; do
  dir=$out/$name
  mkdir -p "$dir"
  if [ ! -s "$dir/key.pem" ] || [ ! -s "$dir/cert.pem" ]; then
    "$openssl" ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
    "$openssl" req -new -key "$dir/key.pem" -subj "/O=$organisation/CN=$name" -out "$dir/request.csr"
    printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' >"$dir/extensions.cnf"
    "$openssl" x509 -req -in "$dir/request.csr" -CA "$out/ca.pem" -CAkey "$out/ca.key" -CAcreateserial \
      -CAserial "$out/ca.srl" -days "$days" -sha256 -extfile "$dir/extensions.cnf" -out "$dir/cert.pem" 2>/dev/null
    rm -f "$dir/request.csr" "$dir/extensions.cnf"
  fi
  # The subject as Cyclone compares it with the grant's (RFC 2253, as the Cyclone manual says).
  subject=$("$openssl" x509 -noout -subject -nameopt RFC2253 -in "$dir/cert.pem")
  subject=${subject#subject=}
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- What $name may do on showme's domains (made by deploy/security/make-test-pki.sh). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="showme_$name">
      <subject_name>$subject</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
EOF
    echo "      <allow_rule>"
    echo "        <domains>$domain_xml</domains>"
    if [ -n "${publishes[$name]}" ]; then
      printf '        <publish>\n          <topics>\n%s\n          </topics>\n        </publish>\n' "$(topics_xml "${publishes[$name]}")"
    fi
    if [ -n "${subscribes[$name]}" ]; then
      printf '        <subscribe>\n          <topics>\n%s\n          </topics>\n        </subscribe>\n' "$(topics_xml "${subscribes[$name]}")"
    fi
    cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
done

# Certificates and documents are public; only the keys must stay private.
chmod 0644 "$out/ca.pem" "$out"/governance.* "$out"/*/cert.pem "$out"/*/permissions.*
echo "make-test-pki: wrote $out (CA, governance, identities: $identities; domains $domains)"
