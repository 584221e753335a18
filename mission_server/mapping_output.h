// The map the server makes of the pollution from the samples alone: a Gaussian-process
// estimate on a grid over the survey region and source estimates, written to the output
// directory (map_estimate.csv, one row per cell).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mission/mission.h"

namespace swima::server {

struct TrackPoint {
  double stamp_s, x_m, y_m;
};

struct MapSample {
  uint32_t agent_id;
  double time_s;
  double reading;
};

// Places each sample where its agent was when the sensor's lag says the reading was taken
// (tracker pose interpolated at time_s - response_time_s), maps, and writes the files.
// Returns {"sources_estimated": [...], "samples_mapped": N, "map_cells": M}.
nlohmann::json WriteMapOutputs(const mission::Mission& m, const std::vector<MapSample>& samples,
                               const std::vector<std::vector<TrackPoint>>& tracks,
                               const std::string& out_dir);

}  // namespace swima::server
