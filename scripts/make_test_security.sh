#!/usr/bin/env bash
# Creates a test PKI for DDS Security (docs/network.md): one CA (identity and permissions), an
# identity for the master and one for the replica, the governance (authentication required,
# discovery, liveliness and data encrypted, read and write access controlled) and each node's
# permissions (the master writes commands and reads feedback, the replica the reverse), all
# signed by the CA; and an `observer` identity, authenticated but permitted none of the two
# topics (for tests of access control). For tests and trials only: the CA's key sits next to what it signed.
#   scripts/make_test_security.sh OUT_DIR [TOPIC_PREFIX] [DOMAIN_ID]
set -euo pipefail
out=${1:?usage: make_test_security.sh OUT_DIR [TOPIC_PREFIX] [DOMAIN_ID]}
prefix=${2:-fictel}
domain=${3:-0}
case "$prefix" in *[!A-Za-z0-9_/]* | "") echo "bad topic prefix: $prefix" >&2; exit 2 ;; esac
case "$domain" in *[!0-9]* | "") echo "bad domain id: $domain" >&2; exit 2 ;; esac
mkdir -p "$out"
cd "$out"

days=3650
openssl req -x509 -newkey rsa:2048 -nodes -days "$days" -sha256 -keyout ca_key.pem -out ca.pem \
  -subj "/C=GB/O=fictel test/CN=fictel test CA" 2>/dev/null

for who in master replica observer; do
  openssl req -newkey rsa:2048 -nodes -keyout "${who}_key.pem" -out "${who}.csr" \
    -subj "/C=GB/O=fictel test/CN=fictel ${who}" 2>/dev/null
  openssl x509 -req -in "${who}.csr" -CA ca.pem -CAkey ca_key.pem -CAcreateserial \
    -days "$days" -sha256 -out "${who}_cert.pem" 2>/dev/null
  rm "${who}.csr"
done

cat > governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id>${domain}</id></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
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
XML

permissions() {  # who, topic it publishes, topic it subscribes
  cat > "permissions_$1.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="fictel_$1">
      <subject_name>CN=fictel $1,O=fictel test,C=GB</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2100-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id>${domain}</id></domains>
        <publish><topics><topic>$2</topic></topics></publish>
        <subscribe><topics><topic>$3</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
}
permissions master "rt/${prefix}/command" "rt/${prefix}/feedback"
permissions replica "rt/${prefix}/feedback" "rt/${prefix}/command"
permissions observer "rt/${prefix}/observer_none" "rt/${prefix}/observer_none"

for doc in governance permissions_master permissions_replica permissions_observer; do
  openssl smime -sign -in "${doc}.xml" -text -out "${doc}.p7s" -signer ca.pem -inkey ca_key.pem
done
echo "test PKI in $out: ca.pem, {master,replica,observer}_{cert,key}.pem, governance.p7s," \
  "permissions_{master,replica,observer}.p7s"
