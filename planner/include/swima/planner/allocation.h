// Splitting a survey among agents in proportion to their remaining range.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "swima/planner/pond_snapshot.h"
#include "swima/planner/survey_types.h"

namespace swima::planner {

// Surveyable area (region less obstacles) between across-coordinates lo and hi.
double BandArea(const PondSnapshot& pond, const geom::CcwPolygon& region, const geom::Vec2& across,
                double lo_m, double hi_m);

// Splits the region into bands across the sweep direction (cuts parallel to the lanes, so each
// agent keeps full-length lanes and the fewest turns), with surveyable areas proportional to
// range_m. Agents with range_m <= 0 get no band. Bands follow the agents' start positions across
// the sweep, so each agent starts near its band. Throws std::invalid_argument when no agent has
// range or the region is degenerate.
Allocation AllocateStrips(const PondSnapshot& pond, const SurveyDef& survey,
                          std::span<const AgentSpec> agents);

// Re-split after losing an agent: hands the lanes not yet done to `agents` in contiguous groups of
// lines (ordered across the sweep like the agents' current positions), with lane lengths
// proportional to range_m. Returns the lanes with agent_id set; done lanes are dropped.
std::vector<LaneSegment> SplitRemainingLanes(std::span<const LaneSegment> lanes,
                                             std::span<const std::uint32_t> done_lane_ids,
                                             std::span<const AgentSpec> agents,
                                             const geom::Vec2& across);

}  // namespace swima::planner
