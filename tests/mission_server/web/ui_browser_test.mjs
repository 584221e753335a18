#!/usr/bin/env node
// Browser test of a RUNNING mission's web UI, in headless Chromium through playwright-core.
//
//   node ui_browser_test.mjs --url http://127.0.0.1:8080/ --agents 8
//        [--chromium /usr/bin/chromium] [--modules web_ui_static/node_modules] [--timeout-s 20]
//
// Checks, in order: the page loads without script errors; the state arrives; no replay time
// slider, the kill control shown; the live frame
// (#frame) changes (two different images, read back through a canvas); the agents table has
// one row per agent (--agents); Pause stops the displayed simulated time (#sim-time's
// data-value the same over 2 s); Resume makes it move again; a speed of 1e-300 is refused by
// the page (no POST sent, #control-status names the range of GET /api/limits) and by the
// server (400). Prints each check; exit code 0
// when all pass, 1 otherwise. If it paused the mission, it resumes it before leaving.
//
// playwright-core is taken from --modules (default: web_ui_static's node_modules next to this
// repository's tests/). Needs Node 20 and a Chromium binary.
import path from 'node:path';
import {fileURLToPath} from 'node:url';

import {check as report, finish, frameHashInPage, launchChromium, sleep, waitFor} from
    '../../lib/browser.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));

function parseArgs(argv) {
  const args = {
    url: null,
    agents: null,
    chromium: process.env.CHROMIUM || '/usr/bin/chromium',
    modules: process.env.SWIMA_WEB_NODE_MODULES ||
             path.resolve(here, '../../../web_ui_static/node_modules'),
    timeoutS: 20,
  };
  for (let i = 2; i < argv.length; ++i) {
    const key = argv[i];
    const value = argv[i + 1];
    if (value === undefined) throw new Error(`${key} needs a value`);
    ++i;
    if (key === '--url') args.url = value;
    else if (key === '--agents') args.agents = Number(value);
    else if (key === '--chromium') args.chromium = value;
    else if (key === '--modules') args.modules = value;
    else if (key === '--timeout-s') args.timeoutS = Number(value);
    else throw new Error(`unknown option ${key}`);
  }
  if (!args.url) throw new Error('--url is required (the UI of a running mission)');
  if (!Number.isInteger(args.agents) || args.agents < 0) {
    throw new Error('--agents must be the expected number of agent rows');
  }
  if (!(args.timeoutS > 0)) throw new Error('--timeout-s must be > 0');
  return args;
}

const simTime = (page) => page.$eval('#sim-time', (el) => el.dataset.value || '');

async function main() {
  const args = parseArgs(process.argv);
  const timeoutMs = args.timeoutS * 1000;
  console.log(`ui_browser_test: ${args.url}, expecting ${args.agents} agents, chromium ${args.chromium}`);
  const browser = await launchChromium(args.chromium, args.modules);
  let paused = false;
  const page = await browser.newPage();
  try {
    const pageErrors = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    page.on('console', (message) => {
      if (message.type() === 'error') console.log(`  (browser console) ${message.text()}`);
    });

    const response = await page.goto(args.url, {waitUntil: 'load', timeout: timeoutMs});
    report(response !== null && response.status() === 200, 'page loads',
           `GET ${args.url} -> ${response ? response.status() : 'no response'}`);

    const firstTime = await waitFor(() => simTime(page), timeoutMs);
    report(firstTime !== '', 'state arrives', `#sim-time data-value = '${firstTime}'`);

    // a live run: the kill control, no replay time slider (that is swarm replay --serve's)
    const live = await page.evaluate(() => ({
      slider: !document.getElementById('replay-panel').hidden,
      kill: !document.getElementById('kill-row').hidden}));
    report(!live.slider && live.kill, 'a live run has no time slider',
           `replay panel shown: ${live.slider}, kill row shown: ${live.kill}`);

    // the requested real-time factor and the measured one, each as /api/state says it
    const factors = await waitFor(() => page.evaluate(async () => {
      const state = await (await fetch('/api/state')).json();
      const shown = (id) => document.getElementById(id).textContent;
      return typeof state.measured_realtime_factor === 'number' ? {
        requested: shown('realtime-factor'), measured: shown('measured-realtime-factor'),
        state: [state.realtime_factor, state.measured_realtime_factor]} : null;
    }), timeoutMs);
    report(factors !== null && factors.requested === `${factors.state[0].toFixed(2)} x` &&
               /^\d+\.\d\d x$/.test(factors.measured),
           'page shows the requested and the measured real-time factor',
           factors ? `requested '${factors.requested}', measured '${factors.measured}' (state: ` +
                         `${factors.state.join(', ')})` : 'no measured_realtime_factor in /api/state');

    // the live frame changes
    const first = await waitFor(() => page.evaluate(frameHashInPage), timeoutMs);
    let second = null;
    if (first) {
      second = await waitFor(async () => {
        const now = await page.evaluate(frameHashInPage);
        return now && now !== first ? now : null;
      }, timeoutMs);
    }
    const source = await page.$eval('#frame', (img) => img.currentSrc || img.src);
    report(Boolean(first && second), 'frame changes',
           `#frame (${source}) showed ${first || 'nothing'} then ${second || 'the same image'}`);

    // one row per agent
    const rowCount = () => page.$$eval('#agents-table tbody tr', (rows) => rows.length);
    const rows = await waitFor(async () => {
      const n = await rowCount();
      return n === args.agents ? n : null;
    }, timeoutMs) ?? await rowCount();
    report(rows === args.agents, 'one row per agent', `${rows} rows, expected ${args.agents}`);

    // an out-of-range speed: the page refuses it without sending it (the range comes from
    // GET /api/limits), and the server refuses it too when sent past the page
    const controlPosts = [];
    page.on('request', (request) => {
      if (request.method() === 'POST' && request.url().endsWith('/api/control')) {
        controlPosts.push(request.postData());
      }
    });
    const limits = await waitFor(() => page.evaluate(async () => {
      const res = await fetch('/api/limits');
      return res.ok ? res.json() : null;
    }), timeoutMs);
    const range = limits && limits.realtime_factor;
    const inputMin = await waitFor(() => page.$eval('#speed', (el) => el.min), timeoutMs);
    await page.fill('#speed', '1e-300');
    await page.click('#set-speed');
    const refusal = await page.$eval('#control-status', (el) => ({
      text: el.textContent, error: el.classList.contains('error')}));
    report(Boolean(range) && inputMin === String(range.min) && refusal.error &&
               refusal.text.includes(`between ${range.min} and ${range.max}`) &&
               controlPosts.length === 0,
           'page refuses a speed of 1e-300',
           `limits ${JSON.stringify(limits)}, #speed min '${inputMin}', #control-status ` +
               `'${refusal.text}' (error: ${refusal.error}), ${controlPosts.length} POSTs sent`);
    const direct = await page.request.post(new URL('/api/control', args.url).href, {
      data: {command: 'speed', value: 1e-300},
      headers: {'Content-Type': 'application/json'},
    });
    const directBody = await direct.json().catch(() => ({}));
    report(direct.status() === 400 && String(directBody.error).includes('real-time factor'),
           'server refuses a speed of 1e-300',
           `POST /api/control {speed 1e-300} -> ${direct.status()} ${directBody.error || ''}`);
    await page.fill('#speed', '1');

    // pause: the displayed time stops (same value over 2 s)
    await page.click('#pause');
    paused = true;
    let stoppedAt = null;
    const pauseDeadline = Date.now() + timeoutMs;
    while (stoppedAt === null && Date.now() < pauseDeadline) {
      const before = await simTime(page);
      await sleep(2000);
      const after = await simTime(page);
      if (before !== '' && before === after) stoppedAt = after;
    }
    const runState = await page.$eval('#run-state', (el) => el.textContent);
    report(stoppedAt !== null, 'pause stops simulated time',
           stoppedAt !== null ? `#sim-time stayed ${stoppedAt} for 2 s (run: ${runState})`
                              : `#sim-time kept moving (run: ${runState})`);

    // resume: it moves again
    await page.click('#resume');
    const reference = stoppedAt ?? await simTime(page);
    const moved = await waitFor(async () => {
      const now = await simTime(page);
      return now !== '' && now !== reference ? now : null;
    }, timeoutMs);
    if (moved) paused = false;
    report(Boolean(moved), 'resume moves simulated time',
           moved ? `#sim-time went from ${reference} to ${moved}` : `#sim-time stayed ${reference}`);

    report(pageErrors.length === 0, 'no script errors',
           pageErrors.length ? pageErrors.join(' | ') : 'none');
  } finally {
    if (paused) {
      // leave the mission running as we found it
      await page.request.post(new URL('/api/control', args.url).href, {
        data: {command: 'resume'},
        headers: {'Content-Type': 'application/json'},
      }).catch(() => {});
    }
    await browser.close();
  }
}

main().then(() => finish('ui_browser_test'), (error) => {
  console.log(`FAIL ui_browser_test: ${error.stack || error}`);
  process.exit(1);
});
