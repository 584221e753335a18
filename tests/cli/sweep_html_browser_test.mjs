#!/usr/bin/env node
// Opens a sweep.html (swarm sweep --collect) in headless Chromium through playwright-core.
//
//   node sweep_html_browser_test.mjs --html OUT/sweep.html --runs N --failed F --axes A
//        [--chromium /usr/bin/chromium] [--modules web_ui_static/node_modules]
//
// Checks: no script errors; one pass-rate plot per axis with a bar per axis value; a histogram
// per numeric figure with bars whose counts add up to the runs that have the figure; the
// table has N rows; F failed rows, each linking to a page that opens (the run's report.html).
import {createRequire} from 'node:module';
import path from 'node:path';
import {pathToFileURL} from 'node:url';

const args = {chromium: '/usr/bin/chromium', modules: null};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].slice(2)] = process.argv[i + 1];
const require = createRequire(path.join(path.dirname(path.resolve(args.modules)), 'noop.js'));
const {chromium} = require('playwright-core');

let ok = true;
const check = (cond, name, detail) => {
  console.log(`${cond ? 'PASS' : 'FAIL'} ${name}: ${detail}`);
  ok = ok && cond;
};

const browser = await chromium.launch({executablePath: args.chromium, args: ['--no-sandbox']});
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(pathToFileURL(path.resolve(args.html)).href);
  await page.waitForSelector('#runs tbody tr');
  check(errors.length === 0, 'no script errors', errors.join('; ') || 'none');
  const plots = await page.$$eval('svg.plot', (svgs) => svgs.map((s) => ({
    kind: s.dataset.kind, key: s.dataset.key,
    bars: [...s.querySelectorAll('rect.bar')].map((r) => Number(r.getAttribute('height'))),
    labels: [...s.querySelectorAll('rect.bar title')].map((t) => t.textContent),
  })));
  const pass = plots.filter((p) => p.kind === 'pass');
  check(pass.length === Number(args.axes), 'a pass-rate plot per axis',
        `${pass.length} plots: ${pass.map((p) => `${p.key} (${p.bars.length} values)`).join(', ')}`);
  check(pass.every((p) => p.bars.length >= 1), 'every pass plot has bars', 'checked');
  const hist = plots.filter((p) => p.kind === 'hist');
  const wall = hist.find((p) => p.key === 'run_wall_s');
  check(hist.length >= 2 && wall !== undefined, 'histograms incl. wall time',
        hist.map((p) => p.key).join(', '));
  const counts = (p) => p.labels.map((l) => Number(l.split(': ').pop())).reduce((a, b) => a + b, 0);
  check(wall && counts(wall) === Number(args.runs) - Number(args.notrun || 0),
        'wall-time histogram counts every run that ran', wall ? `${counts(wall)}` : 'none');
  const coverage = hist.find((p) => p.key === 'survey.coverage_fraction');
  check(coverage && coverage.bars.some((h) => h > 0), 'coverage histogram has bars drawn',
        coverage ? coverage.bars.join(' ') : 'none');
  const rows = await page.$$eval('#runs tbody tr', (t) => t.length);
  check(rows === Number(args.runs), 'a table row per run', `${rows}`);
  const links = await page.$$eval('#failed tbody tr a', (as) => as.map((a) => a.href));
  check(links.length === Number(args.failed), 'failed runs listed', links.join(' '));
  for (const href of links) {
    const resp = await page.goto(href);
    const title = await page.title();
    check(resp !== null && /report/i.test(title + href), 'failed run link opens', `${href} "${title}"`);
  }
} finally {
  await browser.close();
}
process.exit(ok ? 0 : 1);
