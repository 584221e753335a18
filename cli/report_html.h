// OUT/report.html: one self-contained page (no server, no network) with the run's metrics,
// plots of battery and state over time drawn as inline SVG, and the screenshots inlined.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace swima::cli {

// Reads OUT/telemetry.csv and OUT/screenshots/*.png, OUT/final.png; writes OUT/report.html.
void WriteReportHtml(const nlohmann::json& report, const std::string& out_dir);

}  // namespace swima::cli
