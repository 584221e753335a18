// What report.html plots, read back from the files a run leaves in OUT: each agent's charge
// over time (telemetry.csv) and its track and distance swum (the tracker poses the mission
// server logged in mission.log; telemetry.csv holds no positions).
#pragma once

#include <string>
#include <vector>

#include "report_html_svg.h"

namespace swima::cli {

struct AgentRunSeries {
  std::vector<PointXY> soc;         // (time s, state of charge 0..1)
  std::vector<PointXY> distance_m;  // (time s, metres swum along the tracked track)
  std::vector<PointXY> track_m;     // (x m, y m), tracker poses thinned by a dead band
};

struct RunSeries {
  std::vector<AgentRunSeries> agents;  // index: agent id
  std::vector<PointXY> running_fraction;
  bool have_tracks = false;
  std::string tracks_note;  // without tracks: why; with them: where they come from
};

// At most this many points per plotted series (a page that stays light for long runs).
inline constexpr size_t kPointsPerSeries = 400;

// OUT/telemetry.csv: every agent's charge and the fraction of agents running, over 0..end_s.
void ReadTelemetrySeries(const std::string& out_dir, double end_s, RunSeries& out);

// OUT/mission.log's tracker poses: every agent's track and distance swum. A pose is kept once
// it is dead_band_m from the last one kept, so the tracker's noise on a resting agent is not
// counted as swimming. Leaves have_tracks false (and says why) when there is no log, it cannot
// be read, or it is larger than kMaxLogBytesForTracks (the reader holds it in memory).
void ReadTrackSeries(const std::string& out_dir, double dead_band_m, RunSeries& out);

inline constexpr unsigned long long kMaxLogBytesForTracks = 256ull << 20;

}  // namespace swima::cli
