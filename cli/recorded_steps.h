// A lockstep recording (swarm run --record) as the steps the mission server took: each clock
// step with the tracker poses, telemetry and pollution samples stamped with its time, in the
// order the file holds them, and the time of the pond's end-of-run clock.
#pragma once

#include <vector>

#include "mcap/reader.h"
#include "missionlog/mission_log.h"

namespace swima::cli {

struct RecordedSteps {
  std::vector<missionlog::LoggedStep> steps;  // commands and end_run left empty
  double end_time_s = 0;  // the paused (end-of-run) clock's, else the last step's
  bool ended = false;     // the paused clock is among the messages
};

// Throws std::invalid_argument naming the message (its record's file offset) whose payload is
// not a sample of its topic's type.
RecordedSteps StepsOf(const mcap::Reader& reader);

// The same for the messages with log times in [from, to] alone, found through the summary's
// chunk indexes and the message indexes (a seek: nothing before `from` is decoded). Inputs
// stamped before the window's first clock go to its first step.
RecordedSteps StepsBetween(const mcap::Reader& reader, mcap::Timestamp from, mcap::Timestamp to);

}  // namespace swima::cli
