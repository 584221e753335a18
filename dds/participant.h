// Participant: one DDS domain participant (one per agent in the swarm).
#pragma once

#include <dds/dds.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "dds/entity.h"
#include "dds/security.h"

namespace swima::dds {

// The 16-byte DDSI GUID of an entity, as seen on the wire and in discovery.
struct Guid {
  std::array<uint8_t, 16> bytes{};

  // "0110f3a2:8d2c4e10:00000001:000001c1": prefix words then the entity id.
  std::string ToString() const;
  // True when both belong to the same participant (same 12-byte prefix).
  bool SameParticipant(const Guid& other) const noexcept;
  friend bool operator==(const Guid&, const Guid&) = default;
  friend auto operator<=>(const Guid&, const Guid&) = default;
};

Guid ToGuid(const dds_guid_t& guid) noexcept;

// Creates a participant on `domain_id` (0..232 with the default port mapping). `name`, when
// given, is announced in discovery (`swarm topics` shows it). Call
// UseProjectConfigUnlessSet() before the first participant of the process.
// With `security`, the participant authenticates with those files and its endpoints are
// checked against its permissions (dds/security.h); Cyclone refuses it (Error) when the files
// are not valid.
class Participant : public Entity {
 public:
  explicit Participant(uint32_t domain_id, std::string_view name = {},
                       const std::optional<SecurityFiles>& security = std::nullopt);

  uint32_t domain_id() const noexcept { return domain_id_; }
  Guid guid() const;

 private:
  uint32_t domain_id_;
};

}  // namespace swima::dds
