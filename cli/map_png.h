// OUT/map.png: the server's pollution estimate, its uncertainty and the pond's truth side by
// side, each drawn by the renderer over the pond.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "mission/mission.h"
#include "swima/render/scene.h"

namespace swima::cli {

// The three panels' grids (estimate, uncertainty, truth) from OUT/map_estimate.csv, on the
// map's own grid (server::MapGridSpec of the survey region, the grid the server wrote).
// The truth panel is the field at truth_time_s (the run's end, as survey.truth_time_s in
// report.json). Nothing when the file is missing or has no cells. Cells outside the region
// stay NaN.
std::optional<std::array<render::FieldGrid, 3>> ReadMapFields(const mission::Mission& m,
                                                              const std::string& out_dir,
                                                              double truth_time_s);

// Reads OUT/map_estimate.csv; does nothing if it is missing. Throws on renderer failure.
void WriteMapPng(const mission::Mission& m, const std::string& out_dir, double truth_time_s);

}  // namespace swima::cli
