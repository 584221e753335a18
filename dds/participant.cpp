#include "dds/participant.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "dds/error.h"
#include "dds/qos.h"

namespace swima::dds {

std::string Guid::ToString() const {
  char text[40];
  std::snprintf(text, sizeof text,
                "%02x%02x%02x%02x:%02x%02x%02x%02x:%02x%02x%02x%02x:%02x%02x%02x%02x", bytes[0],
                bytes[1], bytes[2], bytes[3], bytes[4], bytes[5], bytes[6], bytes[7], bytes[8],
                bytes[9], bytes[10], bytes[11], bytes[12], bytes[13], bytes[14], bytes[15]);
  return text;
}

bool Guid::SameParticipant(const Guid& other) const noexcept {
  return std::equal(bytes.begin(), bytes.begin() + 12, other.bytes.begin());
}

Guid ToGuid(const dds_guid_t& guid) noexcept {
  Guid out;
  std::copy(std::begin(guid.v), std::end(guid.v), out.bytes.begin());
  return out;
}

namespace {

dds_entity_t CreateParticipant(uint32_t domain_id, std::string_view name,
                               const std::optional<SecurityFiles>& security) {
  Qos qos;
  // rmw_cyclonedds' participant USER_DATA: the root enclave, ROS 2's default (no keystore path)
  qos.UserData("enclave=/;");
  if (!name.empty()) qos.EntityName(name);
  if (security) AddSecurityProperties(qos, *security);
  return Check(dds_create_participant(domain_id, qos.get(), nullptr), "dds_create_participant");
}

}  // namespace

Participant::Participant(uint32_t domain_id, std::string_view name,
                         const std::optional<SecurityFiles>& security)
    : Entity(CreateParticipant(domain_id, name, security)), domain_id_(domain_id) {}

Guid Participant::guid() const {
  dds_guid_t guid;
  Check(dds_get_guid(handle(), &guid), "dds_get_guid");
  return ToGuid(guid);
}

}  // namespace swima::dds
