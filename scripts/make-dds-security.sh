#!/usr/bin/env bash
# Makes test credentials for DDS Security (authentication, access control,
# encryption) in OUT_DIR: one certificate authority that signs the identities
# and the permissions, and for each NAME given an identity (NAME.pem, NAME.key)
# and permissions (NAME_permissions.smime) to publish and subscribe forcedist's
# topics on every domain. governance.smime requires authentication and encrypts
# discovery and data. For tests and trials only: real deployments keep their
# CA's key offline and scope permissions per topic.
#
#   scripts/make-dds-security.sh OUT_DIR node controller
#   forcedist serve STACK --security OUT_DIR/node
#   forcedist_dds_controller --security OUT_DIR/controller
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 OUT_DIR NAME [NAME ...]" >&2
  exit 2
fi
out="$1"; shift
mkdir -p "$out"
cd "$out"
days=3650
openssl ecparam -name prime256v1 -genkey -noout -out ca.key 2>/dev/null
openssl req -x509 -new -key ca.key -days "$days" -subj "/CN=forcedist test CA" -out ca.pem 2>/dev/null

cat > governance.xml <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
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
openssl smime -sign -in governance.xml -text -out governance.smime -signer ca.pem -inkey ca.key

for name in "$@"; do
  openssl ecparam -name prime256v1 -genkey -noout -out "$name.key" 2>/dev/null
  openssl req -new -key "$name.key" -subj "/CN=forcedist $name" -out "$name.csr" 2>/dev/null
  openssl x509 -req -in "$name.csr" -CA ca.pem -CAkey ca.key -CAcreateserial -days "$days" -out "$name.pem" 2>/dev/null
  rm -f "$name.csr"
  cat > "${name}_permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <permissions>
    <grant name="forcedist_$name">
      <subject_name>CN=forcedist $name</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></publish>
        <subscribe><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  openssl smime -sign -in "${name}_permissions.xml" -text -out "${name}_permissions.smime" -signer ca.pem -inkey ca.key
done
echo "DDS Security credentials in $out: ca.pem, governance.smime, and per name NAME.pem, NAME.key, NAME_permissions.smime"
