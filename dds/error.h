// Errors of the DDS layer: every negative Cyclone return code becomes a swima::dds::Error.
#pragma once

#include <dds/dds.h>

#include <source_location>
#include <stdexcept>
#include <string>
#include <string_view>

namespace swima::dds {

// Thrown when a Cyclone call fails. what() reads
// "dds_create_participant failed: Bad Parameter (-3) [dds/participant.cpp:41 in Participant]".
class Error : public std::runtime_error {
 public:
  Error(std::string_view call, dds_return_t code,
        std::source_location where = std::source_location::current());

  // The Cyclone call that failed, e.g. "dds_create_writer".
  const std::string& call() const noexcept { return call_; }
  // The negative DDS_RETCODE_* value.
  dds_return_t code() const noexcept { return code_; }

 private:
  std::string call_;
  dds_return_t code_;
};

// Returns `result` when it is not negative, otherwise throws Error naming `call`.
// Use on every Cyclone call that returns an entity or a dds_return_t.
inline int32_t Check(int32_t result, std::string_view call,
                     std::source_location where = std::source_location::current()) {
  if (result < 0) throw Error(call, result, where);
  return result;
}

}  // namespace swima::dds
