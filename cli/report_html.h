// OUT/report.html: the page a researcher pastes into a lab notebook. One self-contained file
// (no server, no network, no scripts): the survey's figures rounded, with units and the
// targets beside them; map.png and the final frame inline; the agents' tracks, their charge
// and distance over time and the faults on a timeline as inline SVG; report.json and the
// screenshots one click away in <details>.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "mission/mission.h"

namespace swima::cli {

// Reads OUT/telemetry.csv, OUT/mission.log, OUT/map.png, OUT/final.png and
// OUT/screenshots/*.png (each optional); writes OUT/report.html.
void WriteReportHtml(const mission::Mission& m, const nlohmann::json& report,
                     const std::string& out_dir);

}  // namespace swima::cli
