#!/usr/bin/env node
// report.html of a real run, opened from disk in headless Chromium (playwright-core).
//
//   node report_html_browser_test.mjs --run OUT --screenshot PNG --chromium /usr/bin/chromium
//        --modules web_ui_static/node_modules
//
// OUT is a finished `swarm run` directory. Checks the page against OUT/report.json: no script
// errors; the target figures rounded, with units, and met or missed as report.json says; no
// figure printed with more than 4 decimals outside the raw JSON; map.png and final.png
// decoded (non-zero natural sizes, the map's three panels); the tracks, charge, distance and
// fault timeline drawn (SVG boxes of non-zero size, one track and line per agent); the raw
// JSON folded away and equal to report.json. Saves a full-page screenshot to PNG. Prints each
// check; exit code 0 when all pass, 1 otherwise.
import fs from 'node:fs';
import path from 'node:path';
import {pathToFileURL} from 'node:url';

import {check, finish, launchChromium, parseOptions} from '../lib/browser.mjs';

// In the page: what the checks need, read from the DOM as the browser laid it out.
function pageFacts() {
  const box = (el) => {
    if (!el) return null;
    const r = el.getBoundingClientRect();
    return {w: Math.round(r.width), h: Math.round(r.height)};
  };
  const img = (id) => {
    const el = document.getElementById(id);
    return el && {complete: el.complete, w: el.naturalWidth, h: el.naturalHeight, box: box(el)};
  };
  const targets = [...document.querySelectorAll('#targets tr[data-target]')].map((tr) => ({
    key: tr.dataset.target,
    met: tr.dataset.met,
    value: tr.querySelector('.value').textContent,
    target: tr.querySelector('.target').textContent,
  }));
  const svg = (id) => {
    const el = document.getElementById(id);
    if (!el) return null;
    const lines = [...el.querySelectorAll('polyline')].map((p) => p.points.numberOfItems);
    return {box: box(el), data: {...el.dataset}, lines};
  };
  const raw = document.getElementById('raw-json');
  // the visible text, without the raw JSON, one text node apart from the next (textContent
  // runs table cells together: "0.62" then "0" then "10.4" read as "0.62010.4")
  const clone = document.body.cloneNode(true);
  clone.querySelectorAll('details').forEach((d) => d.remove());
  const texts = [];
  const walker = document.createTreeWalker(clone, NodeFilter.SHOW_TEXT);
  while (walker.nextNode()) texts.push(walker.currentNode.nodeValue);
  return {
    title: document.title,
    targets,
    map: img('map-png'),
    final: img('final-png'),
    tracks: svg('tracks'),
    soc: svg('plot-soc'),
    distance: svg('plot-distance'),
    timeline: svg('fault-timeline'),
    rawOpen: raw ? raw.open : null,
    rawText: raw ? raw.querySelector('pre').textContent : '',
    visibleText: texts.join(' '),
    agentRows: document.querySelectorAll('#agent-table tr').length - 1,
  };
}

async function main() {
  const args = parseOptions(process.argv,
                            {run: null, screenshot: null, chromium: '/usr/bin/chromium', modules: null});
  const report = JSON.parse(fs.readFileSync(path.join(args.run, 'report.json'), 'utf8'));
  const agents = report.agents.length;
  const browser = await launchChromium(args.chromium, args.modules);
  try {
    const page = await browser.newPage({viewport: {width: 1100, height: 900}});
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const url = pathToFileURL(path.join(path.resolve(args.run), 'report.html')).href;
    await page.goto(url, {waitUntil: 'load'});
    const f = await page.evaluate(pageFacts);
    check(errors.length === 0, 'no script errors', errors.join('; ') || 'none');

    const t = Object.fromEntries(f.targets.filter((r) => r.key !== 'source_error')
                                     .map((r) => [r.key, r]));
    const s = report.survey;
    const coverage = `${(100 * s.coverage_fraction).toFixed(1)} %`;
    check(t.coverage && t.coverage.value === coverage && t.coverage.target === '≥ 95 %' &&
              t.coverage.met === String(s.coverage_fraction >= 0.95),
          'coverage with unit and target', JSON.stringify(t.coverage));
    check(t.map_nrmse && t.map_nrmse.value.startsWith(s.map_nrmse.toFixed(3)) &&
              t.map_nrmse.met === String(s.map_nrmse <= 0.15),
          'map NRMSE rounded, with its target', JSON.stringify(t.map_nrmse));
    const sources = f.targets.filter((r) => r.key === 'source_error');
    check(sources.length === s.source_errors_m.length &&
              sources.every((r, i) => r.value === `${(1000 * s.source_errors_m[i]).toFixed(1)} mm` &&
                                      r.met === String(s.source_errors_m[i] <= 0.15)),
          'source errors in mm, with their target', JSON.stringify(sources));
    const sum = (k) => report.agents.reduce((n, a) => n + a[k], 0);
    for (const k of ['obstacle_contacts', 'brownouts']) {
      check(t[k] && t[k].value === String(sum(k)) && t[k].target === '0' &&
                t[k].met === String(sum(k) === 0),
            `${k} total, target 0`, JSON.stringify(t[k]));
    }
    const long = f.visibleText.match(/\d\.\d{5,}/g);
    check(!long, 'no figure with more than 4 decimals outside the raw JSON',
          long ? long.slice(0, 5).join(', ') : 'none');

    check(f.map && f.map.complete && f.map.w === 3 * 640 && f.map.h > 0 && f.map.box.w > 0,
          'map.png decoded (three 640 px panels) and laid out', JSON.stringify(f.map));
    check(f.final && f.final.complete && f.final.w > 0 && f.final.h > 0 && f.final.box.w > 0,
          'final.png decoded and laid out', JSON.stringify(f.final));
    check(f.tracks && f.tracks.box.w > 0 && f.tracks.box.h > 0 && f.tracks.lines.length === agents &&
              f.tracks.lines.every((n) => n >= 10),
          `tracks: one line of 10+ points per agent (${agents})`,
          f.tracks && `${f.tracks.lines.length} lines, points ${f.tracks.lines.join(' ')}`);
    for (const [name, p] of [['charge', f.soc], ['distance', f.distance]]) {
      check(p && p.box.w > 0 && p.box.h > 0 && p.data.series === String(agents) &&
                p.lines.length === agents && p.lines.every((n) => n >= 10),
            `${name} plot: one line per agent`, p && `${p.lines.length} lines, box ${p.box.w}x${p.box.h}`);
    }
    const applied = report.faults_applied;
    check(f.timeline && f.timeline.box.w > 0 && f.timeline.data.events === String(applied),
          `fault timeline: ${applied} faults applied`, JSON.stringify(f.timeline && f.timeline.data));
    check(f.agentRows === agents, 'agents table', `${f.agentRows} rows`);
    let same = false;
    try {
      same = JSON.stringify(JSON.parse(f.rawText)) === JSON.stringify(report);
    } catch (e) { /* not JSON: same stays false */ }
    check(f.rawOpen === false && same, 'raw report.json folded away, equal to report.json',
          `open ${f.rawOpen}, equal ${same}`);

    await page.screenshot({path: args.screenshot, fullPage: true});
    const bytes = fs.existsSync(args.screenshot) ? fs.statSync(args.screenshot).size : 0;
    check(bytes > 10000, 'screenshot saved', `${args.screenshot} (${bytes} bytes)`);
  } finally {
    await browser.close();
  }
  finish('report_html_browser_test');
}

main().catch((e) => {
  console.error(`report_html_browser_test: ${e.stack || e}`);
  process.exit(1);
});
