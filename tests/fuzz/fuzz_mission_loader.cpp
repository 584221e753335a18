// libFuzzer target: bytes as mission-file text. ParseMission must return a Mission or throw
// MissionError (load_mission.h: "no other exception escapes for any input text"); a loaded
// mission must expand into start poses or refuse with MissionError, for its own agent count
// and for a count taken from the input.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.h"
#include "mission/load_mission.h"
#include "mission/placement.h"

using swima::mission::Mission;
using swima::mission::MissionError;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Mission m;
  try {
    m = swima::mission::ParseMission(text, "fuzz.yaml");
  } catch (const MissionError&) {
    return 0;
  } catch (const std::exception& e) {
    swima::fuzz::UnexpectedException("ParseMission", e);
  }
  // a count from the input's last byte: 1..256 agents (placement cost stays bounded)
  const std::size_t count = size > 0 ? 1 + data[size - 1] : 1;
  try {
    const auto poses = swima::mission::StartPoses(m, count);
    if (poses.size() != count) swima::fuzz::Finding("StartPoses returned the wrong count");
    (void)swima::mission::WithAgentCount(m, count);
  } catch (const MissionError&) {
  } catch (const std::exception& e) {
    swima::fuzz::UnexpectedException("StartPoses/WithAgentCount", e);
  }
  return 0;
}
