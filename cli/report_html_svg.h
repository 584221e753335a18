// The inline SVG figures of report.html: line plots over simulated time, the agents' tracks
// over the pond, and the faults on a timeline. Each returns one <svg> element (no scripts, no
// external references) that prints as drawn.
#pragma once

#include <string>
#include <vector>

namespace swima::cli {

struct PointXY {
  double x = 0, y = 0;
};

struct PlotSeries {
  std::string name;
  std::vector<PointXY> points;  // x ascending
};

struct LinePlot {
  std::string id;  // the <svg>'s id
  std::string title;
  std::string x_label, y_label;  // with units: "simulated time (s)"
  double x_lo = 0, x_hi = 1;
  double y_lo = 0, y_hi = 1;
  std::vector<PlotSeries> series;  // series[k] is drawn in SeriesColour(k)
};

// The colour of series k (and of agent k on the track map): ten colours, cycled.
const char* SeriesColour(size_t k);

// Escapes <, >, & and quotes for HTML text and attribute values.
std::string HtmlEscape(const std::string& s);

std::string LinePlotSvg(const LinePlot& p);

struct TrackMap {
  std::vector<std::vector<PointXY>> pond;  // [0]: the wall; then each obstacle
  std::vector<PlotSeries> tracks;          // per agent, "agent <id>"; colour SeriesColour(id)
  std::vector<PointXY> sources_true_m, sources_estimated_m;
};

// The pond in metres (x right, y up), fitted into width_px.
std::string TrackMapSvg(const TrackMap& t, double width_px);

struct TimelineEvent {
  std::string row;    // "agent 3", "every agent", "mission server"
  std::string label;  // "brownout 0.05 s"
  double at_s = 0;
  double duration_s = 0;  // 0: an instant; clipped to the timeline's end
};

// Events over 0..end_s, one row per distinct `row`, in order of first appearance.
std::string TimelineSvg(const std::vector<TimelineEvent>& events, double end_s);

}  // namespace swima::cli
