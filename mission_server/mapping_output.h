// The map the server makes of the pollution from the samples alone: a Gaussian-process
// estimate on a grid over the survey region and source estimates, written to the output
// directory (map_estimate.csv, one row per cell).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "mission/mission.h"
#include "sample_store.h"

namespace swima::server {

// Maps the located samples (SampleLocator: the tracker pose at time_s - response_time_s), in
// (agent_id, seq) order, and writes the files.
// The map's tile solves run on `threads` threads (the map does not depend on it; 0: one per core).
// Returns {"sources_estimated": [...], "samples_mapped": N, "map_cells": M, ...}.
nlohmann::json WriteMapOutputs(const mission::Mission& m, const SampleStore& samples,
                               const std::string& out_dir, unsigned threads = 0);

}  // namespace swima::server
