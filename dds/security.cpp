#include "dds/security.h"

#include <filesystem>
#include <stdexcept>

#include "dds/qos.h"

namespace swima::dds {
namespace {

std::string Join(const std::string& dir, const std::string& relative) {
  return (std::filesystem::path(dir) / relative).string();
}

void Require(const std::string& dir, const std::string& relative, const std::string& why) {
  const std::string path = Join(dir, relative);
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("DDS Security: " + path + " is missing (" + why +
                             "; create the directory with scripts/make_security.sh, see "
                             "docs/security.md)");
}

SecurityFiles FilesOf(const std::string& dir, const std::string& identity,
                      const std::string& permissions, const std::string& who) {
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error("DDS Security: " + dir +
                             " is not a directory (create it with scripts/make_security.sh " + dir +
                             ", see docs/security.md)");
  const std::string cert = "identities/" + identity + ".pem";
  const std::string key = "identities/" + identity + ".key";
  const std::string perm = "permissions/" + permissions + ".p7s";
  Require(dir, "identity_ca.pem", "the identity CA");
  Require(dir, "permissions_ca.pem", "the permissions CA");
  Require(dir, "governance.p7s", "the signed governance document");
  Require(dir, cert, "the certificate of " + who);
  Require(dir, key, "the private key of " + who);
  Require(dir, perm, "the signed permissions of " + who);
  SecurityFiles f;
  f.identity_ca = Join(dir, "identity_ca.pem");
  f.identity_cert = Join(dir, cert);
  f.private_key = Join(dir, key);
  f.permissions_ca = Join(dir, "permissions_ca.pem");
  f.governance = Join(dir, "governance.p7s");
  f.permissions = Join(dir, perm);
  return f;
}

// Cyclone reads the documents through URIs; an absolute path keeps them valid whatever the
// process's working directory.
std::string FileUri(const std::string& path) {
  return "file:" + std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace

SecurityFiles SecurityFilesFor(const std::string& dir, SecurityRole role, uint32_t agent_id) {
  switch (role) {
    case SecurityRole::kServer:
      return FilesOf(dir, "server", "server", "the mission server");
    case SecurityRole::kPond:
      return FilesOf(dir, "pond", "pond", "the pond");
    case SecurityRole::kAgent: {
      const std::string name = "agent-" + std::to_string(agent_id);
      return FilesOf(dir, name, "pond", name);
    }
  }
  throw std::invalid_argument("SecurityFilesFor: unknown role");
}

SecurityFiles ToolSecurityFiles(const std::string& dir, const std::string& tool_name) {
  return FilesOf(dir, tool_name, tool_name, "tool '" + tool_name + "'");
}

void CheckSecurityDir(const std::string& dir, size_t agent_count) {
  (void)SecurityFilesFor(dir, SecurityRole::kServer);
  (void)SecurityFilesFor(dir, SecurityRole::kPond);
  for (size_t i = 0; i < agent_count; ++i) {
    const auto id = static_cast<uint32_t>(i);
    // the certificate alone says which agents the pond's permissions were made for
    try {
      (void)SecurityFilesFor(dir, SecurityRole::kAgent, id);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string(e.what()) + "; the run has " +
                               std::to_string(agent_count) +
                               " agents: rerun scripts/make_security.sh " + dir +
                               " --force --agents " + std::to_string(agent_count));
    }
  }
}

std::string AgentPartition(uint32_t agent_id) {
  return "swima/agent/" + std::to_string(agent_id);
}

void AddSecurityProperties(Qos& qos, const SecurityFiles& f) {
  // the built-in plugins of the Debian package (libddsc finds them in its own library dir)
  qos.Property("dds.sec.auth.library.path", "dds_security_auth")
      .Property("dds.sec.auth.library.init", "init_authentication")
      .Property("dds.sec.auth.library.finalize", "finalize_authentication")
      .Property("dds.sec.crypto.library.path", "dds_security_crypto")
      .Property("dds.sec.crypto.library.init", "init_crypto")
      .Property("dds.sec.crypto.library.finalize", "finalize_crypto")
      .Property("dds.sec.access.library.path", "dds_security_ac")
      .Property("dds.sec.access.library.init", "init_access_control")
      .Property("dds.sec.access.library.finalize", "finalize_access_control");
  qos.Property("dds.sec.auth.identity_ca", FileUri(f.identity_ca))
      .Property("dds.sec.auth.identity_certificate", FileUri(f.identity_cert))
      .Property("dds.sec.auth.private_key", FileUri(f.private_key))
      .Property("dds.sec.access.permissions_ca", FileUri(f.permissions_ca))
      .Property("dds.sec.access.governance", FileUri(f.governance))
      .Property("dds.sec.access.permissions", FileUri(f.permissions));
}

}  // namespace swima::dds
