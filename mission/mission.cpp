#include "mission/mission.h"

#include <stdexcept>

namespace swima::mission {

using namespace std::string_literals;

std::string_view ToString(ClockMode mode) {
  switch (mode) {
    case ClockMode::kLockstep:
      return "lockstep";
    case ClockMode::kRealtime:
      return "realtime";
  }
  return "?";
}

std::string_view ToString(PlacementRule rule) {
  switch (rule) {
    case PlacementRule::kGrid:
      return "grid";
    case PlacementRule::kLine:
      return "line";
    case PlacementRule::kExplicit:
      return "explicit";
  }
  return "?";
}

std::string_view ToString(PollutionModel model) {
  switch (model) {
    case PollutionModel::kPlume:
      return "plume";
    case PollutionModel::kAdvectionDiffusion:
      return "advection_diffusion";
  }
  return "?";
}

std::string_view ToString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kKill:
      return "kill";
    case FaultKind::kBrownout:
      return "brownout";
    case FaultKind::kWireBurnout:
      return "wire_burnout";
    case FaultKind::kFirmwareHang:
      return "firmware_hang";
    case FaultKind::kTrackerDropout:
      return "tracker_dropout";
    case FaultKind::kDdsLoss:
      return "dds_loss";
    case FaultKind::kDdsDelay:
      return "dds_delay";
    case FaultKind::kServerCrash:
      return "server_crash";
  }
  return "?";
}

}  // namespace swima::mission
