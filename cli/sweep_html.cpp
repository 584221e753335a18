// sweep.html: one file, no network. The rows go in as JSON; a short inline script draws the
// plots as SVG (pass rate per axis value, a histogram per numeric figure and the wall time).
#include <string>

#include "sweep_collect.h"

namespace swima::cli {
namespace {

const char* kPage = R"html(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>sweep @NAME@</title>
<style>
body{font:14px system-ui,sans-serif;margin:1.5em;color:#222}
h1{font-size:1.4em} h2{font-size:1.1em;margin-top:1.5em}
.plots{display:flex;flex-wrap:wrap;gap:1em}
figure{margin:0;border:1px solid #ddd;padding:.5em}
figcaption{font-weight:600;margin-bottom:.3em}
table{border-collapse:collapse} td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}
tr.failed td{background:#fee}
</style></head><body>
<h1>Sweep <code>@NAME@</code></h1>
<p id="summary"></p>
<h2>Pass rate per axis value</h2><div class="plots" id="pass-plots"></div>
<table id="pass-rates"><thead><tr><th>axis</th><th>value</th><th>runs</th><th>passed</th>
<th>pass rate</th></tr></thead><tbody></tbody></table>
<h2>Distributions</h2><div class="plots" id="dist-plots"></div>
<h2>Failed runs</h2><table id="failed"><thead><tr><th>run</th><th>values</th><th>state</th>
<th>exit code</th><th>report</th></tr></thead><tbody></tbody></table>
<h2>Runs that did not pass</h2><table id="not-passed"><thead><tr><th>run</th><th>values</th>
<th>why</th></tr></thead><tbody></tbody></table>
<h2>Every run</h2><table id="runs"><thead></thead><tbody></tbody></table>
<script type="application/json" id="sweep-data">@DATA@</script>
<script>
const data = JSON.parse(document.getElementById('sweep-data').textContent);
const rows = data.rows, NS = 'http://www.w3.org/2000/svg';
const el = (tag, attrs, text) => {
  const e = tag === 'svg' || data.svgTags.includes(tag) ? document.createElementNS(NS, tag)
                                                          : document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
};
const fmt = (v) => typeof v === 'number' ? (Math.abs(v) >= 100 ? v.toFixed(0) : v.toPrecision(3)) : String(v);
// bars: [{label, value}], value in [0, max]
function barPlot(parent, title, bars, max, kind, key) {
  const W = 360, H = 200, L = 40, B = 40, bw = (W - L - 10) / Math.max(bars.length, 1);
  const fig = el('figure'); fig.appendChild(el('figcaption', {}, title));
  const svg = el('svg', {width: W, height: H, class: 'plot', 'data-kind': kind, 'data-key': key});
  svg.appendChild(el('line', {x1: L, y1: H - B, x2: W - 5, y2: H - B, stroke: '#444'}));
  svg.appendChild(el('text', {x: 2, y: 12, 'font-size': 10}, fmt(max)));
  bars.forEach((b, i) => {
    const h = max > 0 ? (H - B - 20) * b.value / max : 0;
    const r = el('rect', {x: L + i * bw + 2, y: H - B - h, width: Math.max(bw - 4, 1), height: h,
                          fill: kind === 'pass' ? '#3a7' : '#48c', class: 'bar'});
    r.appendChild(el('title', {}, b.label + ': ' + fmt(b.value)));
    svg.appendChild(r);
    svg.appendChild(el('text', {x: L + i * bw + bw / 2, y: H - B + 14, 'font-size': 10,
                                'text-anchor': 'middle'}, b.label.slice(0, 12)));
  });
  fig.appendChild(svg); parent.appendChild(fig);
}
const done = rows.filter((r) => r.state === 'done').length;
const passed = rows.filter((r) => r.pass).length;
document.getElementById('summary').textContent =
  `${rows.length} runs: ${done} done, ${rows.length - done} not done or failed, ${passed} passed.`;
for (const axis of data.axes) {
  const values = [...new Set(rows.map((r) => r.axes[axis]))];
  const bars = values.map((v) => {
    const of = rows.filter((r) => r.axes[axis] === v);
    return {label: v, value: of.filter((r) => r.pass).length / of.length};
  });
  barPlot(document.getElementById('pass-plots'), 'pass rate by ' + axis, bars, 1, 'pass', axis);
}
for (const r of data.passRates) {
  const tr = el('tr', {'data-axis': r.axis});
  for (const v of [r.axis, r.value, r.runs, r.passed, (100 * r.pass_rate).toFixed(0) + ' %'])
    tr.appendChild(el('td', {}, String(v)));
  document.querySelector('#pass-rates tbody').appendChild(tr);
}
for (const r of rows.filter((r) => !r.pass)) {
  const tr = el('tr', {class: 'failed', 'data-run': r.run});
  tr.appendChild(el('td', {}, r.run));
  tr.appendChild(el('td', {}, Object.entries(r.axes).map(([k, v]) => k + '=' + v).join(', ')));
  tr.appendChild(el('td', {style: 'text-align:left'}, r.fail_reason));
  document.querySelector('#not-passed tbody').appendChild(tr);
}
for (const fig of data.figures.concat(['run_wall_s'])) {
  const get = (r) => fig === 'run_wall_s' ? r.run_wall_s : r.figures[fig];
  const xs = rows.map(get).filter((v) => typeof v === 'number');
  if (xs.length === 0) continue;
  const lo = Math.min(...xs), hi = Math.max(...xs), n = 10, w = (hi - lo) / n || 1;
  const counts = new Array(n).fill(0);
  xs.forEach((x) => counts[Math.min(n - 1, Math.floor((x - lo) / w))]++);
  const bars = counts.map((c, i) => ({label: fmt(lo + i * w), value: c}));
  const sorted = xs.slice().sort((a, b) => a - b);
  barPlot(document.getElementById('dist-plots'),
          `${fig} (${xs.length} runs; min ${fmt(lo)}, median ${fmt(sorted[xs.length >> 1])}, max ${fmt(hi)})`,
          bars, Math.max(...counts), 'hist', fig);
}
const failedBody = document.querySelector('#failed tbody');
for (const r of rows.filter((r) => r.state !== 'done')) {
  const tr = el('tr', {class: 'failed', 'data-run': r.run});
  tr.appendChild(el('td', {}, r.run));
  tr.appendChild(el('td', {}, Object.entries(r.axes).map(([k, v]) => k + '=' + v).join(', ')));
  tr.appendChild(el('td', {}, r.state));
  tr.appendChild(el('td', {}, r.exit_code === null ? '' : String(r.exit_code)));
  const td = el('td');
  const a = el('a', {href: r.report_html || r.stderr_log}, r.report_html ? 'report.html' : 'stderr.log');
  td.appendChild(a); tr.appendChild(td); failedBody.appendChild(tr);
}
const cols = ['run'].concat(data.axes, ['state', 'pass'], data.figures,
                            ['fail_reason', 'run_wall_s']);
const head = el('tr'); cols.forEach((c) => head.appendChild(el('th', {}, c)));
document.querySelector('#runs thead').appendChild(head);
for (const r of rows) {
  const tr = el('tr', r.state === 'done' ? {} : {class: 'failed'});
  for (const c of cols) {
    const v = c in r ? r[c] : (c in r.axes ? r.axes[c] : r.figures[c]);
    tr.appendChild(el('td', {}, v === null || v === undefined ? '' : fmt(v)));
  }
  document.querySelector('#runs tbody').appendChild(tr);
}
</script></body></html>
)html";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

// the name needs no escaping: LoadSweep allows letters, digits, _ . - only
std::string SweepHtml(const Sweep& sweep, const nlohmann::json& rows) {
  nlohmann::json data;
  data["rows"] = rows;
  data["axes"] = nlohmann::json::array();
  for (const auto& a : sweep.axes) data["axes"].push_back(a.key_path);
  data["figures"] = sweep.collect;
  data["passRates"] = PassRates(sweep, rows);
  data["svgTags"] = {"line", "rect", "text", "title"};
  // inside <script>: no "</" may close it early
  std::string json = data.dump();
  for (std::size_t at = 0; (at = json.find("</", at)) != std::string::npos; at += 3)
    json.replace(at, 2, "<\\/");
  std::string page = Replace(kPage, "@NAME@", sweep.name);
  page = Replace(page, "@NAME@", sweep.name);
  return Replace(page, "@DATA@", json);
}

}  // namespace swima::cli
