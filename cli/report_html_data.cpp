#include "report_html_data.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>

#include "missionlog/mission_log.h"

namespace swima::cli {
namespace {

// telemetry.csv's columns (sim/sim_host.cpp writes them in this order)
constexpr size_t kColAgent = 0, kColTime = 2, kColSoc = 9, kColState = 10;

// Splits a CSV line without quoting (telemetry.csv has none) into at most `max` fields.
size_t SplitFields(const std::string& line, std::vector<std::string>& fields, size_t max) {
  size_t n = 0, start = 0;
  while (n < max) {
    const size_t comma = line.find(',', start);
    if (fields.size() <= n) fields.emplace_back();
    fields[n++].assign(line, start, comma == std::string::npos ? std::string::npos : comma - start);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return n;
}

// Every stride-th point, and the last one.
std::vector<PointXY> Thin(const std::vector<PointXY>& pts, size_t max_points) {
  if (pts.size() <= max_points || max_points < 2) return pts;
  const size_t stride = (pts.size() + max_points - 2) / (max_points - 1);
  std::vector<PointXY> out;
  for (size_t i = 0; i < pts.size(); i += stride) out.push_back(pts[i]);
  if (out.back().x != pts.back().x || out.back().y != pts.back().y) out.push_back(pts.back());
  return out;
}

AgentRunSeries& Agent(RunSeries& out, size_t id) {
  if (out.agents.size() <= id) out.agents.resize(id + 1);
  return out.agents[id];
}

}  // namespace

void ReadTelemetrySeries(const std::string& out_dir, double end_s, RunSeries& out) {
  std::ifstream f(out_dir + "/telemetry.csv");
  if (!f) return;
  const double every_s = end_s > 0 ? end_s / kPointsPerSeries : 1.0;
  std::string line;
  std::getline(f, line);  // header
  std::vector<std::string> c;
  std::vector<double> kept_at_s;  // per agent: the time of the last point kept
  std::vector<PointXY> last;      // per agent: the last row, kept at the end
  // the running fraction: counted over the rows of one time, once per every_s
  double row_time_s = -1, next_count_s = 0;
  bool counting = false;
  size_t running = 0, rows = 0;
  auto close_count = [&]() {
    if (counting && rows > 0)
      out.running_fraction.push_back(
          {row_time_s, static_cast<double>(running) / static_cast<double>(rows)});
  };
  while (std::getline(f, line)) {
    if (SplitFields(line, c, kColState + 1) <= kColState) continue;
    const size_t id = std::strtoul(c[kColAgent].c_str(), nullptr, 10);
    const double t_s = std::strtod(c[kColTime].c_str(), nullptr);
    const double soc = std::strtod(c[kColSoc].c_str(), nullptr);
    if (id > 1000000 || !std::isfinite(t_s) || !std::isfinite(soc)) continue;
    if (t_s != row_time_s) {
      close_count();
      row_time_s = t_s;
      counting = t_s >= next_count_s;
      if (counting) next_count_s = t_s + every_s;
      running = rows = 0;
    }
    if (counting) {
      ++rows;
      running += c[kColState] == "running";
    }
    if (kept_at_s.size() <= id) {
      kept_at_s.resize(id + 1, -1e300);
      last.resize(id + 1, {-1, 0});
    }
    last[id] = {t_s, soc};
    if (t_s >= kept_at_s[id] + every_s) {
      Agent(out, id).soc.push_back({t_s, soc});
      kept_at_s[id] = t_s;
    }
  }
  close_count();
  for (size_t id = 0; id < last.size(); ++id)
    if (last[id].x >= 0 && Agent(out, id).soc.back().x != last[id].x)
      Agent(out, id).soc.push_back(last[id]);
}

void ReadTrackSeries(const std::string& out_dir, double dead_band_m, RunSeries& out) {
  namespace fs = std::filesystem;
  const std::string path = missionlog::LogPath(out_dir);
  std::error_code ec;
  const auto bytes = fs::file_size(path, ec);
  if (ec) {
    out.tracks_note = "no mission.log in this run: no tracks";
    return;
  }
  if (bytes > kMaxLogBytesForTracks) {
    out.tracks_note = "mission.log is " + std::to_string(bytes >> 20) +
                      " MiB, more than report.html reads (" +
                      std::to_string(kMaxLogBytesForTracks >> 20) + " MiB): no tracks";
    return;
  }
  missionlog::MissionLog log;
  try {
    log = missionlog::ReadMissionLog(path);
  } catch (const std::exception& e) {
    out.tracks_note = std::string("mission.log unreadable: ") + e.what();
    return;
  }
  std::vector<double> last_stamp_s;
  for (const auto& step : log.steps)
    for (const auto& p : step.poses) {
      if (p.agent_id > 1000000 || !std::isfinite(p.x_m) || !std::isfinite(p.y_m)) continue;
      if (last_stamp_s.size() <= p.agent_id) last_stamp_s.resize(p.agent_id + 1, -1e300);
      if (p.stamp_s <= last_stamp_s[p.agent_id]) continue;  // a repeat, or out of order
      last_stamp_s[p.agent_id] = p.stamp_s;
      AgentRunSeries& a = Agent(out, p.agent_id);
      if (a.track_m.empty()) {
        a.track_m.push_back({p.x_m, p.y_m});
        a.distance_m.push_back({p.stamp_s, 0.0});
        continue;
      }
      const double step_m = std::hypot(p.x_m - a.track_m.back().x, p.y_m - a.track_m.back().y);
      if (step_m < dead_band_m) continue;
      a.track_m.push_back({p.x_m, p.y_m});
      a.distance_m.push_back({p.stamp_s, a.distance_m.back().y + step_m});
    }
  // an agent that rests at the end has swum its distance by then: the line runs on to its last pose
  for (size_t id = 0; id < last_stamp_s.size(); ++id) {
    auto& d = out.agents[id].distance_m;
    if (!d.empty() && last_stamp_s[id] > d.back().x) d.push_back({last_stamp_s[id], d.back().y});
  }
  // a budget of points for the whole map, shared by the agents (at least 20 each)
  const size_t per_agent = std::max<size_t>(20, 200000 / std::max<size_t>(1, out.agents.size()));
  for (auto& a : out.agents) {
    a.track_m = Thin(a.track_m, per_agent);
    a.distance_m = Thin(a.distance_m, kPointsPerSeries);
    out.have_tracks = out.have_tracks || !a.track_m.empty();
  }
  if (!out.have_tracks) out.tracks_note = "mission.log holds no tracker poses: no tracks";
}

}  // namespace swima::cli
