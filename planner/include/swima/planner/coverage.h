// Boustrophedon lanes inside a band, and the order that keeps lane-to-lane turns feasible.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "swima/planner/pond_snapshot.h"
#include "swima/planner/survey_types.h"

namespace swima::planner {

struct LaneParams {
  double turn_room_m = 0.11;        // kept free beyond each lane end (turning radius + a margin)
  double min_lane_length_m = 0.02;  // shorter pieces are dropped
  double extra_margin_m = 0.003;    // lanes keep clearance + this from walls and obstacles
};

// Lanes of one band. Lines run along alloc.along, spaced evenly at most survey.swath_m apart and
// half a spacing inside the band's edges; each line is cut to the region, less the obstacles and
// walls inflated by the clearance, and each piece is shortened so turn_room_m of free water stays
// ahead of both of its ends. Lines are numbered from first_line and segments from first_id.
std::vector<LaneSegment> BuildBandLanes(const PondSnapshot& pond, const SurveyDef& survey,
                                        const Allocation& alloc, const Band& band,
                                        const LaneParams& params, std::uint32_t first_line,
                                        std::uint32_t first_id);

// Order in which to visit lines at the given across-sweep offsets (any order), so that lines
// visited one after the other are at least min_jump_m (2R) apart: a skip pattern. Exhaustive
// (branch and bound) up to 9 lines; beyond that repeated ascending passes that take every line
// at least min_jump_m above the last (0, 2, 4, ..., 1, 3, 5, ... for spacing R). Where no such
// order exists (3 lines, or 2) the remaining close pairs become loop turns. Returns indices into
// offsets.
std::vector<std::size_t> OrderLines(std::span<const double> offsets, double min_jump_m);

// Number of consecutive pairs in `order` closer than min_jump_m (these need loop turns).
std::size_t CountLoopTurns(std::span<const double> offsets, std::span<const std::size_t> order,
                           double min_jump_m);

}  // namespace swima::planner
