#!/usr/bin/env bash
# DDS Security material for an srlv campaign (issue 14): a CA, one identity per role and the signed
# governance and permissions documents, in DIR, for `--security DIR` of srlv-coordinator,
# srlv-evaluator, srlv-monitor, srlv optimize, srlv study, srlv sweep --reoptimize and srlv
# montecarlo --evaluators (each process takes the identity of its role).
#   DIR/ca.pem, ca_key.pem                 the identity and permissions CA (keep ca_key.pem off the nodes)
#   DIR/<role>.pem, <role>_key.pem        role = coordinator, evaluator, monitor (CN=srlv-<role>,O=srlv)
#   DIR/governance.p7s, permissions.p7s   signed by the CA (the .xml beside them is what was signed)
# Governance: no unauthenticated participant joins (discovery and liveliness encrypted); every srlv
# topic is access-controlled, its data encrypted and signed (ENCRYPT: AES-GCM with a message
# authentication code). Permissions: each role its own topics, so that an identity on a cluster node
# (the evaluator's is on every node) cannot steer a campaign:
#   coordinator  publishes Problem, Assignment, Progress; subscribes Problem, Result, EvaluatorStatus
#   evaluator    publishes Result, EvaluatorStatus;        subscribes Problem, Assignment
#   monitor      publishes nothing;                        subscribes EvaluatorStatus, Progress
# (each process creates only the topics of its role: Cyclone refuses a topic a participant has no
# grant for, "Not Allowed By Security"). Domains 0-230: Cyclone's governance parser refuses a larger id (a document
# granting 0-232 is not parsed at all), so every executable refuses --domain 231 or 232 with
# --security (services/wire/service_arguments.hpp).
# Usage: make-security.sh DIR [DAYS]   (openssl; RSA-2048 keys; valid DAYS days, default 3650)
set -euo pipefail
dir=${1:?usage: make-security.sh DIR [DAYS]}
days=${2:-3650}
mkdir -p "$dir"
cd "$dir"
subject() { echo "/C=NL/O=srlv/CN=$1"; }
# The DDS subject_name form: RFC 4514 order of the certificate, no spaces (Cyclone refuses them).
dds_subject() { echo "CN=$1,O=srlv,C=NL"; }
openssl req -x509 -newkey rsa:2048 -nodes -keyout ca_key.pem -out ca.pem -days "$days" -subj "$(subject srlv-ca)" 2>/dev/null
for role in coordinator evaluator monitor; do
  openssl req -newkey rsa:2048 -nodes -keyout "${role}_key.pem" -out "$role.csr" -subj "$(subject "srlv-$role")" 2>/dev/null
  openssl x509 -req -in "$role.csr" -CA ca.pem -CAkey ca_key.pem -CAcreateserial -out "$role.pem" -days "$days" 2>/dev/null
  rm "$role.csr"
done
chmod 600 ./*_key.pem

cat > governance.xml <<'XML'
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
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

now=$(date -u +%Y-%m-%dT%H:%M:%S)
until=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
grant() {  # grant ROLE PUBLISHED-TOPICS SUBSCRIBED-TOPICS
  local topics_pub="" topics_sub="" t
  for t in $2; do topics_pub+="<topic>$t</topic>"; done
  for t in $3; do topics_sub+="<topic>$t</topic>"; done
  cat <<XML
    <grant name="srlv_$1">
      <subject_name>$(dds_subject "srlv-$1")</subject_name>
      <validity><not_before>$now</not_before><not_after>$until</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
XML
  [ -n "$topics_pub" ] && echo "        <publish><topics>$topics_pub</topics><partitions><partition>*</partition></partitions></publish>"
  [ -n "$topics_sub" ] && echo "        <subscribe><topics>$topics_sub</topics><partitions><partition>*</partition></partitions></subscribe>"
  cat <<XML
      </allow_rule>
      <default>DENY</default>
    </grant>
XML
}
{
  echo '<?xml version="1.0" encoding="utf-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  grant coordinator "srlv_Problem srlv_Assignment srlv_Progress" "srlv_Problem srlv_Result srlv_EvaluatorStatus"
  grant evaluator "srlv_Result srlv_EvaluatorStatus" "srlv_Problem srlv_Assignment"
  grant monitor "" "srlv_EvaluatorStatus srlv_Progress"
  echo '  </permissions>'
  echo '</dds>'
} > permissions.xml
openssl smime -sign -in governance.xml -text -out governance.p7s -signer ca.pem -inkey ca_key.pem
openssl smime -sign -in permissions.xml -text -out permissions.p7s -signer ca.pem -inkey ca_key.pem
echo "DDS Security material in $dir: ca.pem, {coordinator,evaluator,monitor}{.pem,_key.pem}, governance.p7s, permissions.p7s"
