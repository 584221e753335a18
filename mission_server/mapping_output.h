// The map the server makes of the pollution from the samples alone: a Gaussian-process
// estimate on a grid over the survey region and source estimates, written to the output
// directory (map_estimate.csv, one row per cell).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "geom/grid_spec.h"
#include "mission/mission.h"
#include "sample_store.h"

namespace swima::server {

// The map's grid over a survey region: 5 cm cells (a fifth of the sensor's 0.24 m footprint
// on the default pond), but at most ~500 cells along the region's longer side (a 120 m pond
// gets 0.24 m cells, not 2,400^2). map_estimate.csv is on this grid; map.png reads it so.
geom::GridSpec MapGridSpec(const geom::Polygon& region);

// Maps the located samples (SampleLocator: the tracker pose at time_s - response_time_s), in
// (agent_id, seq) order, and writes the files.
// The map's tile solves run on `threads` threads (the map does not depend on it; 0: one per core).
// Returns {"sources_estimated": [...], "samples_mapped": N, "map_cells": M, ...}.
nlohmann::json WriteMapOutputs(const mission::Mission& m, const SampleStore& samples,
                               const std::string& out_dir, unsigned threads = 0);

}  // namespace swima::server
