// A recorded run shown at one simulated time, as the live server's web UI showed it then: each
// agent's pose, charge, firmware state and trail, rebuilt from the tracker poses and telemetry
// of the trail's window before that time alone (found through the MCAP summary's chunk indexes
// and the message indexes: a seek, not a read from the start), drawn by the server's renderer.
// The plan's paths and lanes are not drawn: they are not recorded.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "mcap/reader.h"
#include "mission/mission.h"
#include "swima/render/renderer.h"
#include "swima/web/ui_command.h"

namespace swima::cli {

// What a step of the recording shows.
struct ReplayFrame {
  double time_s = 0;          // the step's clock (the end-of-run clock for the last)
  uint64_t step = 0;          // its number (0: before the first)
  std::vector<uint8_t> jpeg;  // the rendered frame
  nlohmann::json agents;      // GET /api/state's "agents" (server/ui_state.h)
  uint32_t agents_alive = 0;
};

// Holds the reader (which must outlive it) and a renderer. Not copyable.
class ReplayView {
 public:
  // Throws std::invalid_argument naming the file when the recording has no clock sample, or
  // no message index to seek by (no summary).
  ReplayView(const mission::Mission& m, const mcap::Reader& reader, const std::string& file);
  ReplayView(const ReplayView&) = delete;
  ReplayView& operator=(const ReplayView&) = delete;

  // The first step's clock to the end-of-run clock (or the last step's).
  web::ReplaySpan span() const { return span_; }
  // The last step at or before t_s (1 us of slack for the rounding of a slider's value), or
  // the first one when t_s is before it.
  ReplayFrame At(double t_s);

  // Slack of At(): a time this close below a step's clock shows that step.
  static constexpr double kSlackS = 1e-6;

 private:
  const mission::Mission& m_;
  const mcap::Reader& reader_;
  render::Renderer renderer_;
  web::ReplaySpan span_;
};

}  // namespace swima::cli
