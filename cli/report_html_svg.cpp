#include "report_html_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace swima::cli {
namespace {

// "Tableau 10", the colours matplotlib cycles through: told apart in print and by most
// colour-blind readers.
constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string Num(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Tick spacing of 1, 2 or 5 times a power of ten, giving about `count` ticks over the span.
double TickStep(double span, int count) {
  if (!(span > 0)) return 1;
  const double raw = span / count;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double f : {1.0, 2.0, 5.0})
    if (raw <= f * mag) return f * mag;
  return 10 * mag;
}

int DecimalsFor(double step) {
  return step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
}

// A polyline's points attribute, in pixels.
template <typename ToPx>
std::string Points(const std::vector<PointXY>& pts, ToPx to_px) {
  std::string out;
  out.reserve(pts.size() * 12);
  char buf[48];
  for (const auto& p : pts) {
    const PointXY q = to_px(p);
    std::snprintf(buf, sizeof buf, "%.1f,%.1f ", q.x, q.y);
    out += buf;
  }
  return out;
}

}  // namespace

const char* SeriesColour(size_t k) {
  return kColours[k % (sizeof kColours / sizeof kColours[0])];
}

std::string HtmlEscape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (const char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '\'')
      o += "&#39;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

// Frame, ticks and labels on both axes, then one polyline per series and a legend at the right.
std::string LinePlotSvg(const LinePlot& p) {
  const double w = 720, h = 260, left = 58, right = 130, top = 26, bottom = 44;
  const double pw = w - left - right, ph = h - top - bottom;
  const double x_span = p.x_hi > p.x_lo ? p.x_hi - p.x_lo : 1;
  const double y_span = p.y_hi > p.y_lo ? p.y_hi - p.y_lo : 1;
  auto to_px = [&](const PointXY& q) {
    const double y = std::clamp(q.y, p.y_lo, p.y_lo + y_span);
    return PointXY{left + pw * (q.x - p.x_lo) / x_span, top + ph * (1 - (y - p.y_lo) / y_span)};
  };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' class='plot' id='" << HtmlEscape(p.id)
    << "' role='img' width='" << w << "' height='" << h << "' viewBox='0 0 " << w << ' ' << h
    << "' data-series='" << p.series.size() << "'><title>" << HtmlEscape(p.title) << "</title>"
    << "<text x='" << left << "' y='16' class='plot-title'>" << HtmlEscape(p.title) << "</text>"
    << "<rect x='" << left << "' y='" << top << "' width='" << pw << "' height='" << ph
    << "' fill='none' stroke='#999'/>";
  const double xs = TickStep(x_span, 6), ys = TickStep(y_span, 4);
  for (double v = std::ceil(p.x_lo / xs) * xs; v <= p.x_lo + x_span + 1e-9 * x_span; v += xs) {
    const double x = to_px({v, p.y_lo}).x;
    o << "<line x1='" << Num(x, 1) << "' y1='" << top << "' x2='" << Num(x, 1) << "' y2='"
      << top + ph << "' stroke='#eee'/><text x='" << Num(x, 1) << "' y='" << top + ph + 14
      << "' text-anchor='middle' class='tick'>" << Num(v, DecimalsFor(xs)) << "</text>";
  }
  for (double v = std::ceil(p.y_lo / ys) * ys; v <= p.y_lo + y_span + 1e-9 * y_span; v += ys) {
    const double y = to_px({p.x_lo, v}).y;
    o << "<line x1='" << left << "' y1='" << Num(y, 1) << "' x2='" << left + pw << "' y2='"
      << Num(y, 1) << "' stroke='#eee'/><text x='" << left - 6 << "' y='" << Num(y + 4, 1)
      << "' text-anchor='end' class='tick'>" << Num(v, DecimalsFor(ys)) << "</text>";
  }
  o << "<text x='" << left + pw / 2 << "' y='" << h - 8 << "' text-anchor='middle' class='axis'>"
    << HtmlEscape(p.x_label) << "</text><text transform='translate(14 " << top + ph / 2
    << ") rotate(-90)' text-anchor='middle' class='axis'>" << HtmlEscape(p.y_label) << "</text>";
  for (size_t k = 0; k < p.series.size(); ++k) {
    const PlotSeries& s = p.series[k];
    o << "<polyline fill='none' stroke='" << SeriesColour(k) << "' stroke-width='1.4' points='"
      << Points(s.points, to_px) << "'/>";
    const double ly = top + 10 + 14.0 * static_cast<double>(k);
    if (ly > h - 8) continue;  // more series than the legend holds: the colours still tell
    o << "<line x1='" << left + pw + 10 << "' y1='" << ly - 4 << "' x2='" << left + pw + 26
      << "' y2='" << ly - 4 << "' stroke='" << SeriesColour(k) << "' stroke-width='2'/><text x='"
      << left + pw + 30 << "' y='" << ly << "' class='legend'>" << HtmlEscape(s.name) << "</text>";
  }
  o << "</svg>";
  return o.str();
}

// The pond (wall filled, obstacles grey), each agent's track with a hollow circle at its start
// and a filled one at its end, the true sources (red x) and the estimated ones (black +).
std::string TrackMapSvg(const TrackMap& t, double width_px) {
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const auto& poly : t.pond)
    for (const auto& v : poly) {
      x_lo = std::min(x_lo, v.x);
      x_hi = std::max(x_hi, v.x);
      y_lo = std::min(y_lo, v.y);
      y_hi = std::max(y_hi, v.y);
    }
  if (!(x_hi > x_lo && y_hi > y_lo)) return "";
  const double pad_px = 12, scale = (width_px - 2 * pad_px) / (x_hi - x_lo);
  const double height_px = (y_hi - y_lo) * scale + 2 * pad_px;
  auto to_px = [&](const PointXY& q) {
    return PointXY{pad_px + (q.x - x_lo) * scale, height_px - pad_px - (q.y - y_lo) * scale};
  };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' class='tracks' id='tracks' role='img' width='"
    << Num(width_px, 0) << "' height='" << Num(height_px, 0) << "' viewBox='0 0 "
    << Num(width_px, 0) << ' ' << Num(height_px, 0) << "' data-tracks='" << t.tracks.size()
    << "'><title>the agents' tracks, as the overhead tracker measured them</title>";
  for (size_t i = 0; i < t.pond.size(); ++i)
    o << "<polygon points='" << Points(t.pond[i], to_px) << "' fill='"
      << (i == 0 ? "#e8f1f8" : "#b9b2a8") << "' stroke='" << (i == 0 ? "#4a6a8a" : "#6d665e")
      << "' stroke-width='1.5'/>";
  for (size_t k = 0; k < t.tracks.size(); ++k) {
    const auto& pts = t.tracks[k].points;
    if (pts.empty()) continue;
    const char* c = SeriesColour(k);
    const PointXY a = to_px(pts.front()), b = to_px(pts.back());
    o << "<polyline class='track' fill='none' stroke='" << c
      << "' stroke-width='1.2' stroke-opacity='0.85' points='" << Points(pts, to_px) << "'><title>"
      << HtmlEscape(t.tracks[k].name) << "</title></polyline><circle cx='" << Num(a.x, 1)
      << "' cy='" << Num(a.y, 1) << "' r='3.5' fill='white' stroke='" << c << "'/><circle cx='"
      << Num(b.x, 1) << "' cy='" << Num(b.y, 1) << "' r='3.5' fill='" << c << "'/>";
  }
  auto mark = [&](const PointXY& q, bool estimated) {
    const PointXY p = to_px(q);
    const double d = 6;
    const char* colour = estimated ? "black" : "#d62728";
    if (estimated)
      o << "<path d='M" << Num(p.x - d, 1) << ' ' << Num(p.y, 1) << "h" << 2 * d << "M"
        << Num(p.x, 1) << ' ' << Num(p.y - d, 1) << "v" << 2 * d;
    else
      o << "<path d='M" << Num(p.x - d, 1) << ' ' << Num(p.y - d, 1) << "l" << 2 * d << ' ' << 2 * d
        << "M" << Num(p.x - d, 1) << ' ' << Num(p.y + d, 1) << "l" << 2 * d << ' ' << -2 * d;
    o << "' stroke='" << colour << "' stroke-width='2'/>";
  };
  for (const auto& s : t.sources_true_m) mark(s, false);
  for (const auto& s : t.sources_estimated_m) mark(s, true);
  o << "</svg>";
  return o.str();
}

// One row per distinct event row; an instant is a diamond, a lasting fault a bar from at_s.
std::string TimelineSvg(const std::vector<TimelineEvent>& events, double end_s) {
  std::vector<std::string> rows;
  for (const auto& e : events)
    if (std::find(rows.begin(), rows.end(), e.row) == rows.end()) rows.push_back(e.row);
  const double w = 720, left = 110, right = 20, top = 14, row_h = 34, bottom = 36;
  const double h = top + row_h * static_cast<double>(rows.size()) + bottom;
  const double pw = w - left - right, span_s = end_s > 0 ? end_s : 1;
  auto x_of = [&](double t_s) { return left + pw * std::clamp(t_s, 0.0, span_s) / span_s; };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' class='timeline' id='fault-timeline' role='img' "
    << "width='" << w << "' height='" << h << "' viewBox='0 0 " << w << ' ' << h
    << "' data-events='" << events.size() << "'><title>faults applied</title>";
  for (size_t r = 0; r < rows.size(); ++r) {
    const double y = top + row_h * (static_cast<double>(r) + 0.5);
    o << "<text x='" << left - 8 << "' y='" << y + 4 << "' text-anchor='end' class='legend'>"
      << HtmlEscape(rows[r]) << "</text><line x1='" << left << "' y1='" << y << "' x2='"
      << left + pw << "' y2='" << y << "' stroke='#ddd'/>";
  }
  const double axis_y = top + row_h * static_cast<double>(rows.size());
  o << "<line x1='" << left << "' y1='" << axis_y << "' x2='" << left + pw << "' y2='" << axis_y
    << "' stroke='#999'/>";
  const double step_s = TickStep(span_s, 6);
  for (double t = 0; t <= span_s + 1e-9 * span_s; t += step_s)
    o << "<text x='" << Num(x_of(t), 1) << "' y='" << axis_y + 14
      << "' text-anchor='middle' class='tick'>" << Num(t, DecimalsFor(step_s)) << "</text>";
  o << "<text x='" << left + pw / 2 << "' y='" << h - 6
    << "' text-anchor='middle' class='axis'>simulated time (s)</text>";
  std::vector<double> label_end_px(rows.size(), -1e9);  // per row: where its last label ends
  for (const auto& e : events) {
    const size_t r = static_cast<size_t>(std::find(rows.begin(), rows.end(), e.row) - rows.begin());
    const double y = top + row_h * (static_cast<double>(r) + 0.5), x = x_of(e.at_s);
    o << "<g class='fault'><title>" << HtmlEscape(e.label) << " at " << Num(e.at_s, 1)
      << " s</title>";
    if (e.duration_s > 0) {
      const double x_end = std::max(x + 2, x_of(e.at_s + e.duration_s));
      o << "<rect x='" << Num(x, 1) << "' y='" << y - 6 << "' width='" << Num(x_end - x, 1)
        << "' height='12' fill='#d62728' fill-opacity='0.35' stroke='#d62728'/>";
    }
    // the label right of the mark, or left of it where it would run off the timeline; below
    // the line when it would overlap the row's previous label (10 px text: ~6 px a letter)
    const double label_px = 6.0 * static_cast<double>(e.label.size());
    const bool left_of = x + 8 + label_px > w;
    const double x0 = left_of ? x - 8 - label_px : x + 8;
    const bool below = x0 < label_end_px[r] + 4;
    if (!below) label_end_px[r] = x0 + label_px;
    o << "<path d='M" << Num(x, 1) << ' ' << y - 7 << "l6 7l-6 7l-6 -7z' fill='#d62728'/><text x='"
      << Num(left_of ? x - 8 : x + 8, 1) << "' y='" << (below ? y + 17 : y - 9) << "' class='tick'"
      << (left_of ? " text-anchor='end'" : "") << ">" << HtmlEscape(e.label) << "</text></g>";
  }
  o << "</svg>";
  return o.str();
}

}  // namespace swima::cli
