#!/usr/bin/env bash
# make_certs.sh [--out DIR]
# Makes the credentials of LeanGuard's secure deployment (DDS Security, docs/security.md) with
# openssl: a test identity CA and a test permissions CA (ECDSA P-256), one certificate and key
# per process identity, the governance document and one permissions document per identity, both
# signed (S/MIME) by the permissions CA. A process started with --secure DIR (or
# LEANGUARD_SECURITY_DIR=DIR) reads DIR/identity_ca.pem, DIR/permissions_ca.pem,
# DIR/governance.p7s and DIR/<program>/{cert.pem,key.pem,permissions.p7s}.
# DIR defaults to $LEANGUARD_BUILD_DIR/security (build/security): test credentials, never
# committed. Idempotent: what exists and is still valid is kept (CAs, keys, certificates); the
# signed documents are re-signed only when their XML changed. The CA keys stay in DIR/private.
# Exit: 0 done; 2 bad arguments; 1 openssl failed.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die2() { echo "make_certs.sh: $*" >&2; exit 2; }

out="${LEANGUARD_BUILD_DIR:-$repo/build}/security"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) [ $# -ge 2 ] && [ -n "$2" ] || die2 "--out needs a value"; out="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) die2 "unknown argument '$1' (try --help)" ;;
  esac
done
command -v openssl > /dev/null || { echo "make_certs.sh: openssl is not installed" >&2; exit 1; }

# Every identity that joins the bus, with the topics (without their prefix: topic_list) it may
# publish and subscribe to, as the code creates its writers and readers (dds::Writer<T> and
# dds::Reader<T> in each main; every process publishes its health and reads the others', for
# their contracts: components/common/dds/node.cpp, contract.hpp).
# Only the plant may publish vehicle_state. rider_command has no publisher here: an external
# rider needs an identity of its own.
all_topics="vehicle_state road_position road_horizon risk warning health plant_truth rider_command"
declare -A publish=() subscribe=()
identities=()
# identity | publishes | subscribes  (where its writers and readers are created)
while IFS='|' read -r name publishes subscribes; do
  name="${name// /}"
  identities+=("$name")
  publish[$name]="$publishes"
  subscribes="${subscribes//ALL/$all_topics}"
  case " $subscribes " in *" health "*) ;; *) subscribes="$subscribes health" ;; esac
  subscribe[$name]="$subscribes"
done <<'EOF_TABLE'
plant           | vehicle_state plant_truth health | warning rider_command
road_map        | road_position road_horizon health | vehicle_state
risk_estimator  | risk health | vehicle_state road_position road_horizon
warning_arbiter | warning health | risk health
recorder        | health | ALL
leanguard_echo  | health | ALL
health_monitor  | health | health
warning_watch   | health | warning vehicle_state
state_forger    | health | vehicle_state
EOF_TABLE
# Where: harness/plant/plant_node_io.hpp; components/road_map/road_map_main.cpp,
# risk_estimator/risk_estimator_main.cpp, warning_arbiter/warning_arbiter_main.cpp,
# recorder/recorder_main.cpp and echo_main.cpp, tools/health_monitor_main.cpp. The last two are
# test tools (tests/integration/tools): a display, and a forger that is certified but not
# granted vehicle_state, which tests/integration/security.sh uses to check that the grant is
# enforced.

# Wide validity windows: test machines' clocks are not to be trusted either way.
start_asn1=20000101000000Z end_asn1=20991231235959Z
start_xml=2000-01-01T00:00:00 end_xml=2099-12-31T23:59:59
organisation="/C=DE/O=LeanGuard test deployment"

mkdir -p "$out/private"
chmod 700 "$out/private"
log="$out/private/openssl.log"
: > "$log"
ossl() { openssl "$@" >> "$log" 2>&1 || { echo "make_certs.sh: openssl $1 failed:" >&2; tail -n 5 "$log" >&2; exit 1; }; }

# make_ca NAME: a self-signed CA in $out/NAME.pem, its key and `openssl ca` database in
# $out/private/NAME (openssl ca, for the explicit validity window).
make_ca() {
  local name="$1" dir="$out/private/$1"
  if [ -s "$out/$name.pem" ] && [ -s "$dir/key.pem" ] &&
     openssl x509 -in "$out/$name.pem" -noout -checkend 0 > /dev/null 2>&1; then
    return 0
  fi
  rm -rf "$dir"
  mkdir -p "$dir/newcerts"
  : > "$dir/index.txt"
  echo 1000 > "$dir/serial"
  cat > "$dir/openssl.cnf" <<EOF
[ ca ]
default_ca = leanguard_ca
[ leanguard_ca ]
dir = $dir
database = \$dir/index.txt
new_certs_dir = \$dir/newcerts
serial = \$dir/serial
private_key = \$dir/key.pem
default_md = sha256
policy = any_subject
unique_subject = no
email_in_dn = no
copy_extensions = none
[ any_subject ]
countryName = optional
organizationName = optional
commonName = supplied
[ req ]
distinguished_name = req_dn
[ req_dn ]
# digitalSignature: the permissions CA signs the S/MIME documents with its own key.
[ ca_ext ]
basicConstraints = critical, CA:true
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[ node_ext ]
basicConstraints = CA:false
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
EOF
  ossl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
  chmod 600 "$dir/key.pem"
  ossl req -new -config "$dir/openssl.cnf" -key "$dir/key.pem" \
    -subj "$organisation/CN=LeanGuard test $name" -out "$dir/ca.csr"
  ossl ca -batch -config "$dir/openssl.cnf" -selfsign -notext -extensions ca_ext \
    -startdate "$start_asn1" -enddate "$end_asn1" -in "$dir/ca.csr" -out "$out/$name.pem"
}

# sign_document XML P7S: S/MIME signature by the permissions CA, redone only when the signed
# text (what verification gives back, less the CRs of S/MIME line ends) is not the XML, or the
# CA changed.
sign_document() {
  local xml="$1" p7s="$2"
  if [ -s "$p7s" ] && openssl smime -verify -text -in "$p7s" -CAfile "$out/permissions_ca.pem" \
       2> /dev/null | tr -d '\r' | cmp -s - "$xml"; then
    return 0
  fi
  ossl smime -sign -text -in "$xml" -out "$p7s" -signer "$out/permissions_ca.pem" \
    -inkey "$out/private/permissions_ca/key.pem"
}

# Writes the XML only when its text changed, so that an unchanged document keeps its signature.
write_if_changed() {
  local file="$1" text
  text="$(cat)"
  [ -f "$file" ] && [ "$(cat "$file")" = "$text" ] && return 0
  printf '%s\n' "$text" > "$file"
}

# Every domain LeanGuard may use (0-232, Fast DDS's range), indented by $1.
domains_xml() {
  printf '%s<domains>\n%s  <id_range>\n%s    <min>0</min>\n%s    <max>232</max>\n%s  </id_range>\n%s</domains>\n' \
    "$1" "$1" "$1" "$1" "$1" "$1"
}

# The topics' names (components/common/dds/topics.hpp, cmake/LeanGuardContract.cmake): data
# topics leanguard/v<CONTRACT_VERSION of idl/Common.idl>/<topic>; health, the same in every
# contract version, leanguard/health.
contract_version=$(sed -n 's/^ *const unsigned long CONTRACT_VERSION *= *\([0-9]*\) *;.*/\1/p' \
  "$repo/idl/Common.idl")
[ -n "$contract_version" ] || { echo "make_certs.sh: no CONTRACT_VERSION in $repo/idl/Common.idl" >&2; exit 1; }
topic_list() {
  local topic
  for topic in $1; do
    if [ "$topic" = health ]; then
      printf '            <topic>leanguard/health</topic>\n'
    else
      printf '            <topic>leanguard/v%s/%s</topic>\n' "$contract_version" "$topic"
    fi
  done
}

make_ca identity_ca
make_ca permissions_ca

# Governance: every domain LeanGuard may use (0-232); only authenticated participants join;
# discovery, liveliness and every topic's data are encrypted (AES-GCM), every submessage
# signed; who may read and write each topic is checked against the permissions.
write_if_changed "$out/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
$(domains_xml "      ")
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
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign_document "$out/governance.xml" "$out/governance.p7s"

for name in "${identities[@]}"; do
  dir="$out/$name"
  mkdir -p "$dir"
  if ! { [ -s "$dir/cert.pem" ] && [ -s "$dir/key.pem" ] &&
         openssl verify -CAfile "$out/identity_ca.pem" "$dir/cert.pem" > /dev/null 2>&1; }; then
    ossl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
    chmod 600 "$dir/key.pem"
    ossl req -new -config "$out/private/identity_ca/openssl.cnf" -key "$dir/key.pem" \
      -subj "$organisation/CN=$name" -out "$out/private/identity_ca/$name.csr"
    ossl ca -batch -config "$out/private/identity_ca/openssl.cnf" -notext \
      -cert "$out/identity_ca.pem" -extensions node_ext -startdate "$start_asn1" \
      -enddate "$end_asn1" -in "$out/private/identity_ca/$name.csr" -out "$dir/cert.pem"
  fi
  # The grant names the certificate's subject exactly as Fast DDS compares it (RFC 2253).
  subject="$(openssl x509 -in "$dir/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
  write_if_changed "$dir/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>$subject</subject_name>
      <validity>
        <not_before>$start_xml</not_before>
        <not_after>$end_xml</not_after>
      </validity>
      <allow_rule>
$(domains_xml "        ")
        <publish>
          <topics>
$(topic_list "${publish[$name]}")
          </topics>
        </publish>
        <subscribe>
          <topics>
$(topic_list "${subscribe[$name]}")
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign_document "$dir/permissions.xml" "$dir/permissions.p7s"
done
echo "make_certs.sh: credentials for ${#identities[@]} identities in $out"
