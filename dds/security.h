// DDS Security for swarm runs: which files each participant uses, the partitions that keep an
// agent to its own telemetry, and the participant QoS properties Cyclone reads them from.
// The files come from scripts/make_security.sh; docs/security.md explains the whole setup.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace swima::dds {

class Qos;

// The DDS Security files of one participant, as paths (absolute or relative to the cwd).
struct SecurityFiles {
  std::string identity_ca;     // identity CA certificate (PEM)
  std::string identity_cert;   // this participant's certificate, signed by the identity CA
  std::string private_key;     // its private key (PEM, not encrypted)
  std::string permissions_ca;  // permissions CA certificate (PEM)
  std::string governance;      // governance document, S/MIME-signed by the permissions CA
  std::string permissions;     // permissions document, S/MIME-signed by the permissions CA
};

// Who a participant is in a swarm run; each has its own identity in the security directory.
enum class SecurityRole { kServer, kPond, kAgent };

// The files of one participant in `dir` (made by scripts/make_security.sh): identities/<name>
// .pem/.key with name server, pond or agent-<agent_id>; permissions/server.p7s for the server,
// permissions/pond.p7s for the pond and every agent (see below). Throws std::runtime_error
// naming the first missing file.
//
// Cyclone's access control plugin keeps one permissions document per process and domain: the
// one of the first secure participant created. So the pond's process presents pond.p7s (one
// grant per identity of the process) for all its participants, and it must create the pond's
// participant before any agent's; remote peers check each participant against its own grant.
SecurityFiles SecurityFilesFor(const std::string& dir, SecurityRole role, uint32_t agent_id = 0);

// The files of an outside tool made by `make_security.sh DIR --tool <name>` (read-only).
SecurityFiles ToolSecurityFiles(const std::string& dir, const std::string& tool_name);

// Checks that `dir` holds everything a run of `agent_count` agents needs; throws
// std::runtime_error naming the first missing file (e.g. identities/agent-7.pem: rerun the
// script with --agents).
void CheckSecurityDir(const std::string& dir, size_t agent_count);

// Under DDS Security an agent publishes its telemetry and samples only in its own partition
// ("swima/agent/<id>"), which its grant names: permissions cannot restrict keys. Readers of
// every agent subscribe with the wildcard partition. Without security everything stays in the
// default partition.
std::string AgentPartition(uint32_t agent_id);
inline constexpr std::string_view kAllAgentsPartition = "swima/agent/*";

// Adds the dds.sec.* properties (the three built-in plugins and `files` as file: URIs) to a
// participant QoS. dds::Participant does this when given SecurityFiles.
void AddSecurityProperties(Qos& qos, const SecurityFiles& files);

}  // namespace swima::dds
