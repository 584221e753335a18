#!/usr/bin/env bash
# Creates the DDS Security credentials of a swarm run (`swarm run --secure DIR`) with openssl:
# an identity CA and a permissions CA, one identity (certificate + key) per participant, the
# signed governance document and the signed permissions documents. See docs/security.md.
#
#   scripts/make_security.sh DIR [--agents N] [--tool NAME]... [--force]
#
#   --agents N   identities and grants for agents 0..N-1 (default 64); a run may use up to N
#   --tool NAME  an outside tool identity with read-only permissions (repeatable; default one,
#                "viewer"). On an existing DIR, only the tools are added: the CAs are reused.
#   --force      start over: remove DIR's credentials and create new CAs
#
# Layout of DIR (the CA keys stay in DIR/ca/; nothing else needs them):
#   identity_ca.pem  permissions_ca.pem  governance.xml  governance.p7s
#   identities/<name>.pem  identities/<name>.key    name: server, pond, agent-<id>, <tool>
#   permissions/<file>.xml permissions/<file>.p7s   file: server, pond (pond and its agents), <tool>
#   agents.count                                    how many agents the pond's permissions cover
#
# Why the pond has one permissions document for itself and all its agents: Cyclone's built-in
# access control plugin keeps one permissions document per process and domain (the first
# participant's), so every participant of the pond process presents the same document; it holds
# one grant per identity, and remote peers check each agent against its own grant.
set -euo pipefail

usage() { sed -n 2,20p "$0" | sed 's/^# \{0,1\}//'; exit "${1:-2}"; }

dir=""
agents=64
agents_given=0
tools=()
force=0
while (($#)); do
  case "$1" in
    --agents) agents="${2:?--agents needs a number}"; agents_given=1; shift 2 ;;
    --tool) tools+=("${2:?--tool needs a name}"); shift 2 ;;
    --force) force=1; shift ;;
    -h|--help) usage 0 ;;
    -*) echo "make_security: unknown option $1" >&2; usage ;;
    *) [[ -z "$dir" ]] || { echo "make_security: one DIR only" >&2; usage; }; dir="$1"; shift ;;
  esac
done
[[ -n "$dir" ]] || usage
[[ "$agents" =~ ^[0-9]+$ ]] && ((agents >= 1)) || { echo "make_security: --agents must be >= 1" >&2; exit 2; }
((${#tools[@]})) || tools=(viewer)
for t in "${tools[@]}"; do
  [[ "$t" =~ ^[A-Za-z0-9_-]+$ ]] || { echo "make_security: tool name '$t': use letters, digits, - and _" >&2; exit 2; }
  case "$t" in server|pond|agent-*) echo "make_security: '$t' is a swarm role, not a tool name" >&2; exit 2 ;; esac
done
command -v openssl >/dev/null || { echo "make_security: openssl not found (apt-get install openssl)" >&2; exit 1; }

org="swima-swarm"
domains="<id_range><min>0</min><max>230</max></id_range>"
days=3650
not_before=$(date -u -d '1 day ago' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "$days days" +%Y-%m-%dT%H:%M:%S)
t="rt/swarm"

if ((force)); then rm -rf "$dir/ca" "$dir/identities" "$dir/permissions" "$dir"/*.pem "$dir"/governance.*; fi
mkdir -p "$dir/ca" "$dir/identities" "$dir/permissions"
chmod 700 "$dir/ca"
cd "$dir"

quiet() { "$@" >/dev/null 2>&1 || { echo "make_security: failed: $*" >&2; "$@"; exit 1; }; }

# --- the two CAs (reused when they exist: adding a tool keeps the swarm's credentials valid)
new_ca() {  # name common-name
  [[ -f "ca/$1.key" && -f "$1.pem" ]] && return 0
  quiet openssl ecparam -name prime256v1 -genkey -noout -out "ca/$1.key"
  quiet openssl req -x509 -new -key "ca/$1.key" -sha256 -days "$days" -subj "/O=$org/CN=$2" \
    -out "$1.pem"
  echo "make_security: created $dir/$1.pem" >&2
}
existing=0
[[ -f ca/identity_ca.key && -f ca/permissions_ca.key ]] && existing=1
new_ca identity_ca "swima identity CA"
new_ca permissions_ca "swima permissions CA"

# --- identities: EC P-256 keys, certificates signed by the identity CA
subject_of() {  # name -> the subject in the certificate and in the grant
  case "$1" in
    server) echo "CN=swima-mission-server,O=$org" ;;
    pond) echo "CN=swima-pond,O=$org" ;;
    agent-*) echo "CN=swima-${1},O=$org" ;;
    *) echo "CN=swima-tool-${1},O=$org" ;;
  esac
}
new_identity() {  # name
  local name="$1" cn
  [[ -f "identities/$name.pem" && -f "identities/$name.key" ]] && return 0
  cn=$(subject_of "$name" | sed 's/^CN=\([^,]*\),.*/\1/')
  quiet openssl ecparam -name prime256v1 -genkey -noout -out "identities/$name.key"
  quiet openssl req -new -key "identities/$name.key" -subj "/O=$org/CN=$cn" -out "identities/$name.csr"
  quiet openssl x509 -req -in "identities/$name.csr" -CA identity_ca.pem -CAkey ca/identity_ca.key \
    -CAcreateserial -CAserial ca/identity_ca.srl -sha256 -days "$days" -out "identities/$name.pem"
  rm -f "identities/$name.csr"
  chmod 600 "identities/$name.key"
}

sign() {  # xml -> p7s (S/MIME, signed by the permissions CA, as Cyclone's plugin reads it)
  quiet openssl smime -sign -text -in "$1" -out "${1%.xml}.p7s" -signer permissions_ca.pem \
    -inkey ca/permissions_ca.key
}

# --- permissions: XML pieces
topics() {  # the swarm's topics are rt/swarm/<name>; ROS 2's ros_discovery_info has no prefix
  local x
  for x in "$@"; do
    if [[ $x == ros_discovery_info ]]; then printf '<topic>%s</topic>' "$x"
    else printf '<topic>%s/%s</topic>' "$t" "$x"; fi
  done
}
rule() {  # publish|subscribe partition topic...  (partition "": the default partition)
  local kind="$1" part="$2"; shift 2
  printf '      <%s><topics>%s</topics><partitions><partition>%s</partition></partitions></%s>\n' \
    "$kind" "$(topics "$@")" "$part" "$kind"
}
grant() {  # name rules...
  local name="$1"; shift
  printf '    <grant name="%s">\n      <subject_name>%s</subject_name>\n' "$name" "$(subject_of "$name")"
  printf '      <validity><not_before>%s</not_before><not_after>%s</not_after></validity>\n' \
    "$not_before" "$not_after"
  printf '      <allow_rule>\n        <domains>%s</domains>\n' "$domains"
  printf '%s\n' "$@"
  printf '      </allow_rule>\n      <default>DENY</default>\n    </grant>\n'
}
document() {  # file grants...
  local file="$1"; shift
  {
    printf '<?xml version="1.0" encoding="UTF-8"?>\n'
    printf '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">\n'
    printf '  <permissions>\n'
    printf '%s\n' "$@"
    printf '  </permissions>\n</dds>\n'
  } >"permissions/$file.xml"
  sign "permissions/$file.xml"
}

# what each role may do (idl/TOPICS.md: "from -> to"); agents publish only in their partition.
# The server and the pond announce themselves as ROS 2 nodes on ros_discovery_info, which tools
# may read. The server also subscribes to what it publishes: its recorder (--record, and the
# Foxglove server's feed) reads every topic in the server's process, with the server's grant.
server_grant() {
  grant server \
    "$(rule publish "" heading_command step_ack mission_status sim_control frame ros_discovery_info)" \
    "$(rule subscribe "" clock tracker_pose heading_command step_ack mission_status sim_control frame)" \
    "$(rule subscribe "swima/agent/*" agent_telemetry pollution_sample)"
}
# The pond's grant is also what Cyclone checks locally for every participant of the pond
# process, so it includes what the pond's agents create (telemetry and samples, partitions
# swima/agent/*). Remote peers check each agent participant against its own grant below.
pond_grant() {
  grant pond \
    "$(rule publish "" tracker_pose clock ros_discovery_info)" \
    "$(rule publish "swima/agent/*" agent_telemetry pollution_sample)" \
    "$(rule subscribe "" heading_command step_ack sim_control)"
}
agent_grant() {  # id
  grant "agent-$1" "$(rule publish "swima/agent/$1" agent_telemetry pollution_sample)"
}
tool_grant() {  # name: read-only
  grant "$1" \
    "$(rule subscribe "" tracker_pose mission_status clock ros_discovery_info)" \
    "$(rule subscribe "swima/agent/*" agent_telemetry pollution_sample)"
}

# --- the swarm (skipped when only tools are added to an existing DIR)
if ((existing && agents_given && !force)) && [[ -f agents.count && "$(cat agents.count)" != "$agents" ]]; then
  echo "make_security: $dir was made for $(cat agents.count) agents; add --force to start over" \
    "with $agents (new CAs: every tool needs new credentials too)" >&2
  exit 1
fi
if ((!existing)) || [[ ! -f permissions/pond.p7s ]] || ((force)); then
  new_identity server
  new_identity pond
  for ((i = 0; i < agents; ++i)); do new_identity "agent-$i"; done
  document server "$(server_grant)"
  pond_grants=("$(pond_grant)")
  for ((i = 0; i < agents; ++i)); do pond_grants+=("$(agent_grant "$i")"); done
  document pond "${pond_grants[@]}"
  echo "$agents" >agents.count

  # governance: only authenticated participants with valid permissions join; discovery,
  # liveliness and whole RTPS messages are encrypted, and so is every topic's data
  cat >governance.xml <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>$domains</domains>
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
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  sign governance.xml
  echo "make_security: swarm credentials for the server, the pond and agents 0..$((agents - 1))" >&2
fi

for tool in "${tools[@]}"; do
  new_identity "$tool"
  document "$tool" "$(tool_grant "$tool")"
  echo "make_security: tool '$tool': identities/$tool.{pem,key}, permissions/$tool.p7s (read-only)" >&2
done
echo "make_security: done: $(pwd)" >&2
