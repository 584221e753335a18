// The web UI listens on an "[ADDR:]PORT" as the mission file writes one (mission/serve_address.h).
#pragma once

#include "mission/serve_address.h"

namespace swima::web {

using mission::FormatServeAddress;
using mission::ParseServeAddress;
using mission::ServeAddress;

}  // namespace swima::web
