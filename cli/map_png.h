// OUT/map.png: the server's pollution estimate, its uncertainty and the pond's truth side by
// side, each drawn by the renderer over the pond.
#pragma once

#include <string>

#include "mission/mission.h"

namespace swima::cli {

// Reads OUT/map_estimate.csv; does nothing if it is missing. The truth panel is the field at
// truth_time_s (the run's end, as survey.truth_time_s in report.json). Throws on renderer failure.
void WriteMapPng(const mission::Mission& m, const std::string& out_dir, double truth_time_s);

}  // namespace swima::cli
