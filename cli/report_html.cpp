#include "report_html.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace swima::cli {
namespace {

std::string Base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += t[v >> 18];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += t[v & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += t[v >> 18];
    out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string Escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

// An SVG line plot of several series over time.
std::string Plot(
    const std::string& title,
    const std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>>& series,
    double y_lo, double y_hi) {
  const double w = 640, h = 220, l = 50, r = 10, top = 24, b = 30;
  double t_hi = 1e-9;
  for (const auto& s : series)
    for (const auto& p : s.second) t_hi = std::max(t_hi, p.first);
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h << "'>"
    << "<text x='" << l << "' y='16' font-size='13'>" << Escape(title) << "</text>"
    << "<rect x='" << l << "' y='" << top << "' width='" << w - l - r << "' height='" << h - top - b
    << "' fill='none' stroke='#888'/>";
  char buf[64];
  for (int k = 0; k <= 4; ++k) {
    const double v = y_lo + (y_hi - y_lo) * k / 4.0;
    const double y = h - b - (h - top - b) * k / 4.0;
    std::snprintf(buf, sizeof buf, "%.2f", v);
    o << "<text x='4' y='" << y + 4 << "' font-size='10'>" << buf << "</text>";
  }
  std::snprintf(buf, sizeof buf, "%.0f s", t_hi);
  o << "<text x='" << w - r - 40 << "' y='" << h - 8 << "' font-size='10'>" << buf << "</text>";
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  int c = 0;
  for (const auto& s : series) {
    o << "<polyline fill='none' stroke='" << colours[c % 4] << "' stroke-width='1.5' points='";
    for (const auto& p : s.second) {
      const double x = l + (w - l - r) * p.first / t_hi;
      const double y =
          h - b - (h - top - b) * (std::clamp(p.second, y_lo, y_hi) - y_lo) / (y_hi - y_lo);
      std::snprintf(buf, sizeof buf, "%.1f,%.1f ", x, y);
      o << buf;
    }
    o << "'/><text x='" << l + 10 + 120 * c << "' y='" << h - 8 << "' font-size='11' fill='"
      << colours[c % 4] << "'>" << Escape(s.first) << "</text>";
    ++c;
  }
  o << "</svg>";
  return o.str();
}

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

void WriteReportHtml(const nlohmann::json& report, const std::string& out_dir) {
  namespace fs = std::filesystem;
  // telemetry: mean and min state of charge, agents running, over time
  std::map<double, std::vector<std::pair<double, std::string>>> by_time;
  {
    std::ifstream f(out_dir + "/telemetry.csv");
    std::string line;
    std::getline(f, line);
    while (std::getline(f, line)) {
      std::vector<std::string> c;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) c.push_back(cell);
      if (c.size() < 11) continue;
      by_time[std::stod(c[2])].push_back({std::stod(c[9]), c[10]});
    }
  }
  std::vector<std::pair<double, double>> soc_mean, soc_min, running;
  size_t k = 0;
  const size_t stride = std::max<size_t>(1, by_time.size() / 400);
  for (const auto& [t, rows] : by_time) {
    if (k++ % stride) continue;
    double sum = 0, lo = 1;
    int run = 0;
    for (const auto& [soc, state] : rows) {
      sum += soc;
      lo = std::min(lo, soc);
      run += state == "running";
    }
    soc_mean.push_back({t, sum / static_cast<double>(rows.size())});
    soc_min.push_back({t, lo});
    running.push_back({t, static_cast<double>(run) / static_cast<double>(rows.size())});
  }

  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset='utf-8'><title>swima-swarm report: "
    << Escape(report.value("mission", "")) << "</title><style>body{font-family:sans-serif;"
    << "margin:24px;max-width:1340px}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
    << "padding:3px "
       "8px;text-align:right}th{background:#eee}img{max-width:100%}</style></head><body>";
  h << "<h1>" << Escape(report.value("mission", "")) << "</h1><p>seed " << report.value("seed", 0)
    << ", " << Escape(report.value("mode", "")) << ", " << report.value("sim_time_s", 0.0)
    << " s simulated, ended: " << Escape(report.value("end_reason", "")) << "</p>";
  h << "<h2>Survey</h2><table>";
  for (const auto& key : {"coverage_fraction", "map_nrmse", "map_rmse", "lanes", "turns", "replans",
                          "agents_recalled", "agents_lost"}) {
    if (!report["survey"].contains(key)) continue;
    h << "<tr><th>" << key << "</th><td>" << report["survey"][key].dump() << "</td></tr>";
  }
  if (report["survey"].contains("source_errors_m"))
    h << "<tr><th>source_errors_m</th><td>" << report["survey"]["source_errors_m"].dump()
      << "</td></tr>";
  h << "</table><h2>Over time</h2>"
    << Plot("state of charge", {{"mean", soc_mean}, {"min", soc_min}}, 0.0, 1.0)
    << Plot("fraction of agents running", {{"running", running}}, 0.0, 1.0);
  h << "<h2>Agents</h2><table><tr><th>id</th><th>distance m</th><th>energy J</th>"
    << "<th>brown-outs</th><th>obstacle contacts</th><th>final state</th></tr>";
  for (const auto& a : report.value("agents", nlohmann::json::array())) {
    char row[256];
    std::snprintf(row, sizeof row,
                  "<tr><td>%d</td><td>%.2f</td><td>%.1f</td><td>%d</td><td>%d</td><td>%s</td></tr>",
                  a.value("id", 0), a.value("distance_m", 0.0), a.value("energy_j", 0.0),
                  a.value("brownouts", 0), a.value("obstacle_contacts", 0),
                  Escape(a.value("final_state", "")).c_str());
    h << row;
  }
  h << "</table><h2>DDS</h2><pre>" << Escape(report.value("dds", nlohmann::json::object()).dump(2))
    << "</pre><h2>Timing (wall clock)</h2><pre>"
    << Escape(report.value("timing", nlohmann::json::object()).dump(2)) << "</pre>";
  std::vector<fs::path> shots;
  if (fs::exists(out_dir + "/screenshots"))
    for (const auto& e : fs::directory_iterator(out_dir + "/screenshots"))
      if (e.path().extension() == ".png") shots.push_back(e.path());
  std::sort(shots.begin(), shots.end());
  if (fs::exists(out_dir + "/final.png")) shots.push_back(out_dir + "/final.png");
  h << "<h2>Screenshots</h2>";
  for (const auto& p : shots)
    h << "<p>" << Escape(p.filename().string()) << "<br><img src='data:image/png;base64,"
      << Base64(ReadFile(p)) << "'></p>";
  h << "</body></html>\n";
  std::ofstream(out_dir + "/report.html") << h.str();
}

}  // namespace swima::cli
