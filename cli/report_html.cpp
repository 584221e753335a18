#include "report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <variant>
#include <vector>

#include "mission/load_mission.h"
#include "report_html_data.h"
#include "report_html_svg.h"
#include "util/base64.h"

namespace swima::cli {
namespace {

using nlohmann::json;

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string Fmt(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string Fmt(const char* fmt, ...) {
  char buf[256];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

// 29120 -> "29,120"
std::string Count(long long n) {
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return n < 0 ? "-" + out : out;
}

// 364.5 -> "364.5 s (6 min 4.5 s)"
std::string Duration(double s) {
  std::string out = Fmt("%.1f s", s);
  if (s >= 60) {
    const int h = static_cast<int>(s / 3600), min = static_cast<int>(std::fmod(s, 3600) / 60);
    const double rest_s = std::fmod(s, 60);
    out +=
        h > 0 ? Fmt(" (%d h %d min %.0f s)", h, min, rest_s) : Fmt(" (%d min %.1f s)", min, rest_s);
  }
  return out;
}

double Num(const json& j, const char* key, double fallback = 0) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

long long SumOverAgents(const json& report, const char* key) {
  long long n = 0;
  for (const auto& a : report.value("agents", json::array())) n += a.value(key, 0LL);
  return n;
}

std::string ImgTag(const std::filesystem::path& p, const std::string& id, const std::string& alt) {
  return "<img id='" + id + "' alt='" + HtmlEscape(alt) + "' src='data:image/png;base64," +
         util::Base64(ReadFile(p)) + "'>";
}

// --- sections -----------------------------------------------------------------------------

std::string HeaderHtml(const mission::Mission& m, const json& r) {
  std::string end = r.value("end_reason", std::string("unknown"));
  std::replace(end.begin(), end.end(), '_', ' ');
  std::ostringstream h;
  h << "<header><h1>" << HtmlEscape(r.value("mission", m.name)) << "</h1>";
  if (!m.description.empty()) h << "<p class='lead'>" << HtmlEscape(m.description) << "</p>";
  h << "<p id='run-line'>seed " << r.value("seed", 0ULL) << " &middot; "
    << HtmlEscape(r.value("mode", std::string())) << " &middot; "
    << r.value("agents", json::array()).size() << " agents &middot; "
    << Duration(Num(r, "sim_time_s")) << " simulated &middot; ended: " << HtmlEscape(end)
    << "</p></header>";
  return h.str();
}

// One row: a figure, its value, the target (issue #5's survey targets) and whether it is met.
void TargetRow(std::ostringstream& h, const std::string& key, const std::string& name,
               const std::string& value, const std::string& target, bool measured, bool met) {
  h << "<tr data-target='" << key << "' data-met='" << (measured && met ? "true" : "false")
    << "'><th>" << name << "</th><td class='value'>" << (measured ? value : "not measured")
    << "</td><td class='target'>" << target << "</td><td class='"
    << (measured && met ? "met'>&#10004; met" : "missed'>&#10008; missed") << "</td></tr>";
}

std::string TargetsHtml(const mission::Mission& m, const json& r) {
  const json s = r.value("survey", json::object());
  std::ostringstream h;
  h << "<section id='targets'><h2>Survey against its targets</h2><table class='figures'>"
    << "<tr><th>figure</th><th>this run</th><th>target</th><th></th></tr>";
  const bool cov = s.contains("coverage_fraction");
  const double coverage = Num(s, "coverage_fraction");
  TargetRow(h, "coverage", "coverage of the survey region", Fmt("%.1f %%", 100 * coverage),
            "&ge; 95 %", cov, coverage >= 0.95);
  const bool mapped = s.contains("map_nrmse");
  const double nrmse = Num(s, "map_nrmse");
  TargetRow(h, "map_nrmse", "map error, NRMSE (RMSE / truth range)",
            Fmt("%.3f", nrmse) +
                Fmt(" <span class='note'>(RMSE %.4f conc. units)</span>", Num(s, "map_rmse")),
            "&le; 0.15", mapped, nrmse <= 0.15);
  const json errors = s.value("source_errors_m", json::array());
  for (size_t i = 0; i < m.pollution.sources.size(); ++i) {
    const bool has = i < errors.size() && errors[i].is_number();
    const double e_m = has ? errors[i].get<double>() : 0.0;
    TargetRow(h, "source_error",
              "location error of source '" + HtmlEscape(m.pollution.sources[i].name) + "'",
              std::isfinite(e_m) ? Fmt("%.1f mm", 1000 * e_m) : "no estimate", "&le; 150 mm", has,
              e_m <= 0.15);
  }
  const long long contacts = SumOverAgents(r, "obstacle_contacts");
  TargetRow(h, "obstacle_contacts", "obstacle contacts (all agents)", Count(contacts), "0",
            r.contains("agents"), contacts == 0);
  const long long brownouts = SumOverAgents(r, "brownouts");
  TargetRow(h, "brownouts", "brown-outs in the water (all agents)", Count(brownouts), "0",
            r.contains("agents"), brownouts == 0);
  h << "</table><p class='note'>Targets of the default survey (issue #5). The map is scored "
    << "against the pond's truth at t = "
    << Fmt("%.1f s", Num(s, "truth_time_s", Num(r, "sim_time_s")))
    << ", when the run ended; the source errors are the distances from each true source to the "
    << "nearest estimated one.</p></section>";
  return h.str();
}

std::string SurveyDetailsHtml(const json& r) {
  const json s = r.value("survey", json::object());
  const json dds = r.value("dds", json::object());
  std::ostringstream h;
  h << "<table class='figures' id='survey-details'>";
  auto row = [&](const std::string& name, const std::string& value) {
    h << "<tr><th>" << name << "</th><td class='value'>" << value << "</td></tr>";
  };
  row("lanes / turns / replans",
      Fmt("%.0f / %.0f / %.0f", Num(s, "lanes"), Num(s, "turns"), Num(s, "replans")));
  row("adaptive legs", Count(static_cast<long long>(Num(s, "adaptive_legs"))));
  row("agents recalled / lost",
      Fmt("%.0f / %.0f", Num(s, "agents_recalled"), Num(s, "agents_lost")));
  row("samples mapped / map cells", Count(static_cast<long long>(Num(s, "samples_mapped"))) +
                                        " / " + Count(static_cast<long long>(Num(s, "map_cells"))));
  row("pollution samples sent / received",
      Count(static_cast<long long>(Num(dds, "samples_sent"))) + " / " +
          Count(static_cast<long long>(Num(dds, "samples_received"))));
  row("DDS participants", Count(static_cast<long long>(Num(dds, "participants"))));
  row("faults applied by the pond", Count(static_cast<long long>(Num(r, "faults_applied"))));
  const json t = r.value("timing", json::object());
  row("wall time of the run",
      Fmt("%.1f s", Num(t, "run_wall_s")) +
          Fmt(" <span class='note'>(%.1f&times; real time)</span>", Num(t, "realtime_factor")));
  h << "</table>";
  return h.str();
}

std::string ImagesHtml(const std::string& out_dir, const json& r) {
  namespace fs = std::filesystem;
  std::ostringstream h;
  const double truth_s =
      Num(r.value("survey", json::object()), "truth_time_s", Num(r, "sim_time_s"));
  if (fs::exists(out_dir + "/map.png"))
    h << "<figure>" << ImgTag(out_dir + "/map.png", "map-png", "pollution map")
      << "<figcaption>map.png. Left: the server's estimate (Gaussian-process mean); middle: its "
      << "uncertainty (GP standard deviation); right: the pond's truth at t = "
      << Fmt("%.1f s", truth_s) << ". Estimate and truth share one colour scale.</figcaption>"
      << "</figure>";
  else
    h << "<p class='note'>No map.png in this run (outputs.render false, or no map).</p>";
  if (fs::exists(out_dir + "/final.png"))
    h << "<figure>" << ImgTag(out_dir + "/final.png", "final-png", "final frame")
      << "<figcaption>final.png: the last frame, at t = " << Fmt("%.1f s", Num(r, "sim_time_s"))
      << ", with each agent's recent trail as the mission server drew it.</figcaption></figure>";
  return h.str();
}

std::string TracksHtml(const mission::Mission& m, const json& r, const RunSeries& series) {
  std::ostringstream h;
  h << "<section id='tracks-section'><h2>Tracks</h2>";
  if (series.have_tracks) {
    TrackMap t;
    std::vector<PointXY> wall;
    for (const auto& v : m.pond.boundary) wall.push_back({v.x, v.y});
    t.pond.push_back(wall);
    for (const auto& ob : m.pond.obstacles) {
      std::vector<PointXY> p;
      for (const auto& v : ob.polygon) p.push_back({v.x, v.y});
      t.pond.push_back(p);
    }
    for (size_t id = 0; id < series.agents.size(); ++id)
      t.tracks.push_back({"agent " + std::to_string(id), series.agents[id].track_m});
    for (const auto& s : m.pollution.sources)
      t.sources_true_m.push_back({s.position_m.x, s.position_m.y});
    for (const auto& e :
         r.value("survey", json::object()).value("sources_estimated", json::array()))
      t.sources_estimated_m.push_back({e.value("x_m", 0.0), e.value("y_m", 0.0)});
    h << "<figure>" << TrackMapSvg(t, 720) << "<figcaption>Every agent's track over the whole "
      << "run, from the overhead tracker's poses in mission.log (a pose kept once it is "
      << Fmt("%.0f mm", 5000 * m.pond.tracker.position_noise_m) << " from the last one kept). "
      << "Hollow circle: start; filled: end; colours as in the plots below. Red &times;: the "
      << "true sources; black +: the estimated ones.</figcaption></figure>";
  } else {
    h << "<p class='note' id='no-tracks'>" << HtmlEscape(series.tracks_note) << "</p>";
  }
  h << "</section>";
  return h.str();
}

// Per agent up to kMaxAgentSeries agents; beyond that the mean, minimum and maximum over the
// agents, in bins of end_s / kPointsPerSeries.
constexpr size_t kMaxAgentSeries = 24;

std::vector<PlotSeries> PerAgentSeries(const RunSeries& s, double end_s, double y_scale,
                                       std::vector<PointXY> AgentRunSeries::*member) {
  std::vector<PlotSeries> out;
  if (s.agents.size() <= kMaxAgentSeries) {
    for (size_t id = 0; id < s.agents.size(); ++id) {
      PlotSeries p{"agent " + std::to_string(id), s.agents[id].*member};
      for (auto& q : p.points) q.y *= y_scale;
      out.push_back(std::move(p));
    }
    return out;
  }
  const size_t bins = kPointsPerSeries;
  std::vector<double> sum(bins, 0), lo(bins, std::numeric_limits<double>::infinity()),
      hi(bins, -std::numeric_limits<double>::infinity());
  std::vector<size_t> n(bins, 0);
  for (const auto& a : s.agents)
    for (const auto& q : a.*member) {
      const size_t b = std::min(bins - 1, static_cast<size_t>(q.x / std::max(end_s, 1e-9) * bins));
      sum[b] += q.y * y_scale;
      lo[b] = std::min(lo[b], q.y * y_scale);
      hi[b] = std::max(hi[b], q.y * y_scale);
      ++n[b];
    }
  out = {{"mean", {}}, {"min", {}}, {"max", {}}};
  for (size_t b = 0; b < bins; ++b) {
    if (n[b] == 0) continue;
    const double t_s = (static_cast<double>(b) + 0.5) * end_s / static_cast<double>(bins);
    out[0].points.push_back({t_s, sum[b] / static_cast<double>(n[b])});
    out[1].points.push_back({t_s, lo[b]});
    out[2].points.push_back({t_s, hi[b]});
  }
  return out;
}

std::string PlotsHtml(const RunSeries& s, double end_s) {
  std::ostringstream h;
  h << "<section id='plots'><h2>Charge and distance</h2>";
  const std::string per =
      s.agents.size() <= kMaxAgentSeries
          ? "one line per agent"
          : "mean, minimum and maximum over the " + std::to_string(s.agents.size()) + " agents";
  LinePlot soc{"plot-soc",
               "state of charge (" + per + ", telemetry.csv)",
               "simulated time (s)",
               "charge (%)",
               0,
               end_s,
               0,
               100,
               PerAgentSeries(s, end_s, 100, &AgentRunSeries::soc)};
  h << "<figure>" << LinePlotSvg(soc) << "</figure>";
  if (s.have_tracks) {
    LinePlot dist{"plot-distance",
                  "distance swum (" + per + ", tracker poses)",
                  "simulated time (s)",
                  "distance (m)",
                  0,
                  end_s,
                  0,
                  0,
                  PerAgentSeries(s, end_s, 1, &AgentRunSeries::distance_m)};
    for (const auto& p : dist.series)
      for (const auto& q : p.points) dist.y_hi = std::max(dist.y_hi, q.y * 1.05);
    h << "<figure>" << LinePlotSvg(dist) << "</figure>";
  }
  std::vector<PointXY> running = s.running_fraction;
  for (auto& q : running) q.y *= 100;
  LinePlot run{"plot-running",
               "agents running",
               "simulated time (s)",
               "running (%)",
               0,
               end_s,
               0,
               100,
               {{"running", running}}};
  h << "<figure>" << LinePlotSvg(run) << "</figure></section>";
  return h.str();
}

// "duration_s 2" -> "duration 2 s"; "loss_fraction 0.5" -> "loss fraction 0.5"
std::string FaultArgs(const mission::Fault& f) {
  std::string out;
  for (const auto& [key, value] : mission::FaultArguments(f)) {
    const bool seconds = key.size() > 2 && key.substr(key.size() - 2) == "_s";
    std::string name(seconds ? key.substr(0, key.size() - 2) : key);
    std::replace(name.begin(), name.end(), '_', ' ');
    if (!out.empty()) out += ", ";
    out +=
        name + " " +
        (std::isfinite(value) ? Fmt("%g", value) + (seconds ? " s" : "") : std::string("forever"));
  }
  return out;
}

// The fault's duration_s (0 for a kind without one; the rest of the run for infinity).
double FaultDurationS(const mission::Fault& f, double end_s) {
  for (const auto& [key, value] : mission::FaultArguments(f))
    if (key == "duration_s") return std::isfinite(value) ? value : end_s - f.at_s;
  return 0.0;
}

std::string FaultsHtml(const mission::Mission& m, double end_s) {
  std::ostringstream h;
  h << "<section id='faults'><h2>Faults</h2>";
  if (m.faults.empty()) return h.str() + "<p class='note'>No faults in this run.</p></section>";
  std::vector<TimelineEvent> events;
  std::ostringstream table;
  table << "<table class='figures' id='fault-table'><tr><th>at</th><th>kind</th><th>agent</th>"
        << "<th>arguments</th><th></th></tr>";
  std::vector<const mission::Fault*> sorted;
  for (const auto& f : m.faults) sorted.push_back(&f);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto* a, const auto* b) { return a->at_s < b->at_s; });
  for (const mission::Fault* f : sorted) {
    const std::string kind(mission::ToString(mission::KindOf(*f)));
    const std::string who = f->agent ? "agent " + std::to_string(*f->agent)
                            : std::holds_alternative<mission::ServerCrash>(f->effect)
                                ? "mission server"
                                : "every agent";
    const bool applied = f->at_s <= end_s;
    table << "<tr><td>" << Fmt("%.1f s", f->at_s) << "</td><td class='text'>" << kind
          << "</td><td class='text'>" << who << "</td><td class='text'>"
          << HtmlEscape(FaultArgs(*f)) << "</td><td class='text'>"
          << (applied ? "applied" : "not reached: the run had ended") << "</td></tr>";
    if (!applied) continue;
    events.push_back({who, kind, f->at_s, FaultDurationS(*f, end_s)});
  }
  table << "</table>";
  h << "<figure>" << TimelineSvg(events, end_s) << "<figcaption>When each fault hit "
    << "(diamond) and how long it lasted (bar).</figcaption></figure>" << table.str()
    << "</section>";
  return h.str();
}

std::string AgentsHtml(const json& r, const RunSeries& s) {
  std::ostringstream h;
  h << "<section id='agents'><h2>Agents</h2><table class='figures' id='agent-table'><tr>"
    << "<th>agent</th><th>final state</th><th>firmware</th><th>from retrieval (m)</th>"
    << "<th>stalled (s)</th><th>distance swum (m)</th><th>tracked (m)</th>"
    << "<th>energy (J)</th><th>final charge</th><th>brown-outs</th><th>obstacle contacts</th>"
    << "<th>wall contacts</th><th>samples sent</th></tr>";
  for (const auto& a : r.value("agents", json::array())) {
    const size_t id = a.value("id", 0u);
    const bool tracked = id < s.agents.size() && !s.agents[id].distance_m.empty();
    h << "<tr><td>" << id << "</td><td>" << HtmlEscape(a.value("final_state", std::string()))
      << "</td><td>" << HtmlEscape(a.value("firmware_state", std::string())) << "</td><td>"
      << Fmt("%.2f", Num(a, "distance_to_retrieval_m")) << "</td><td>"
      << Fmt("%.0f", Num(a, "time_stalled_s")) << "</td><td>" << Fmt("%.2f", Num(a, "distance_m"))
      << "</td><td>"
      << (tracked ? Fmt("%.2f", s.agents[id].distance_m.back().y) : std::string("&ndash;"))
      << "</td><td>" << Fmt("%.1f", Num(a, "energy_j")) << "</td><td>"
      << Fmt("%.0f %%", 100 * Num(a, "final_soc")) << "</td><td>" << a.value("brownouts", 0)
      << "</td><td>" << a.value("obstacle_contacts", 0) << "</td><td>"
      << a.value("wall_contacts", 0) << "</td><td>" << Count(a.value("samples_sent", 0LL))
      << "</td></tr>";
  }
  h << "</table><p class='note'>Distance swum: the pond's own odometry; tracked: along the "
    << "tracker's poses, as plotted above.</p></section>";
  return h.str();
}

std::string RawHtml(const json& r, const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> shots;
  if (fs::exists(out_dir + "/screenshots"))
    for (const auto& e : fs::directory_iterator(out_dir + "/screenshots"))
      if (e.path().extension() == ".png") shots.push_back(e.path());
  std::sort(shots.begin(), shots.end());
  std::ostringstream h;
  h << "<section id='raw'><h2>Raw data</h2><details id='raw-json'><summary>report.json "
    << "(every figure, DDS counters, wall-clock timing)</summary><pre>" << HtmlEscape(r.dump(2))
    << "</pre></details>";
  if (!shots.empty()) {
    h << "<details id='screenshots'><summary>Screenshots (" << shots.size() << ")</summary>";
    for (const auto& p : shots)
      h << "<figure>" << ImgTag(p, "shot-" + p.stem().string(), p.filename().string())
        << "<figcaption>" << HtmlEscape(p.filename().string()) << "</figcaption></figure>";
    h << "</details>";
  }
  h << "<p class='note'>Files beside this page: <a href='report.json'>report.json</a>, "
    << "<a href='telemetry.csv'>telemetry.csv</a>, <a href='samples.csv'>samples.csv</a>, "
    << "<a href='map_estimate.csv'>map_estimate.csv</a>.</p></section>";
  return h.str();
}

constexpr const char* kStyle =
    "body{font-family:system-ui,sans-serif;margin:24px auto;max-width:1000px;color:#222;"
    "padding:0 16px}h1{margin-bottom:4px}.lead{color:#555;margin-top:0}"
    "table.figures{border-collapse:collapse;margin:8px 0}.figures td,.figures th{border:1px "
    "solid #ddd;padding:3px 10px;text-align:right}.figures th{background:#f4f4f4;text-align:"
    "left;font-weight:normal}.figures "
    "td.text{text-align:left}.met{color:#1a7f37}.missed{color:#c62828;font-weight:bold}"
    ".note{color:#666;font-size:90%}figure{margin:12px 0}figure img{max-width:100%;border:1px "
    "solid #ccc}figcaption{color:#555;font-size:90%}svg text{font-family:system-ui,sans-serif}"
    ".plot-title{font-size:13px}.tick{font-size:10px;fill:#444}.axis,.legend{font-size:11px}"
    "pre{background:#f7f7f7;padding:8px;overflow:auto;max-height:480px}"
    "summary{cursor:pointer;color:#245}@media print{details{display:none}}";

}  // namespace

void WriteReportHtml(const mission::Mission& m, const json& report, const std::string& out_dir) {
  const double end_s = Num(report, "sim_time_s", m.end.max_time_s);
  RunSeries series;
  ReadTelemetrySeries(out_dir, end_s, series);
  // the dead band: 5 tracker sigmas (the difference of two fixes exceeds it with p < 0.3 %)
  ReadTrackSeries(out_dir, std::max(1e-3, 5 * m.pond.tracker.position_noise_m), series);
  std::ostringstream h;
  h << "<!doctype html><html lang='en'><head><meta charset='utf-8'><title>swima-swarm report: "
    << HtmlEscape(report.value("mission", m.name)) << " seed " << report.value("seed", 0ULL)
    << "</title><style>" << kStyle << "</style></head><body>" << HeaderHtml(m, report)
    << TargetsHtml(m, report) << "<section id='run'><h2>Run</h2>" << SurveyDetailsHtml(report)
    << "</section><section id='images'><h2>Map and final frame</h2>" << ImagesHtml(out_dir, report)
    << "</section>" << TracksHtml(m, report, series) << PlotsHtml(series, end_s)
    << FaultsHtml(m, end_s) << AgentsHtml(report, series) << RawHtml(report, out_dir)
    << "</body></html>\n";
  std::ofstream(out_dir + "/report.html") << h.str();
}

}  // namespace swima::cli
