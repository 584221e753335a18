#!/usr/bin/env node
// The web UI of `swarm replay FILE.mcap --serve` in headless Chromium (playwright-core from
// web_ui_static/node_modules, Debian's chromium), as tests/mission_server/web does for a live run.
//
//   node replay_serve_browser_test.mjs --url http://127.0.0.1:PORT/ --times TIMES.txt
//        --chromium /usr/bin/chromium --modules web_ui_static/node_modules
//
// TIMES.txt: every recorded step's simulated time, one a line (telemetry.csv's time_s). Checks:
// no script errors; the time slider shows, spanning the first to the last recorded time, and
// the kill control does not; after Pause, the slider moved with the mouse to two places sends
// seeks, and each time the page shows (#sim-time) and the frame it shows (#frame, with the
// X-Sim-Time-S of /frame.jpg) are the recorded step at or before the slider's time; the two
// frames differ (pixels read back through a canvas); the slider follows the shown time; a
// seek between two steps shows the earlier; Resume plays from there (the shown time grows),
// Pause stops it. Exit code 0 when all pass.
import fs from 'node:fs';

import {check, finish, frameHashInPage, launchChromium, parseOptions, waitFor} from
    '../lib/browser.mjs';

const near = (a, b) => Math.abs(a - b) < 1e-4;  // telemetry.csv has 6 significant digits

// In the page: the time shown, the time of the frame shown (once it is decoded), the slider's.
function timesInPage() {
  const img = document.getElementById('frame');
  if (!img.complete || img.naturalWidth === 0 || !img.dataset.simTime) return null;
  return {
    simTime: Number(document.getElementById('sim-time').dataset.value),
    frameTime: Number(img.dataset.simTime),
    slider: Number(document.getElementById('time-slider').value),
  };
}

// Waits until the page shows `expected` s (time, frame and slider); then the frame's pixels
// (paused: the frame stays). Null when it does not within 10 s.
async function shownAt(page, expected) {
  const got = await waitFor(async () => {
    const s = await page.evaluate(timesInPage);
    return s && near(s.simTime, expected) && near(s.frameTime, expected) &&
                   near(s.slider, s.simTime) ? s : null;
  }, 10000, 100);
  return got && {...got, hash: await page.evaluate(frameHashInPage)};
}

// The recorded step shown for a slider time: the last at or before it (ReplayView::kSlackS).
function stepAtOrBefore(times, t) {
  let best = times[0];
  for (const s of times) if (s <= t + 1e-6) best = s;
  return best;
}

async function main() {
  const args = parseOptions(process.argv,
                            {url: null, times: null, chromium: '/usr/bin/chromium', modules: null});
  const times = fs.readFileSync(args.times, 'utf8').trim().split('\n').map(Number);
  const browser = await launchChromium(args.chromium, args.modules);
  const page = await browser.newPage({viewport: {width: 1280, height: 900}});
  try {
    const pageErrors = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    const seeks = [];
    page.on('request', (request) => {
      if (request.method() === 'POST' && request.url().endsWith('/api/control')) {
        const body = JSON.parse(request.postData() || '{}');
        if (body.command === 'seek') seeks.push(body.value);
      }
    });
    const response = await page.goto(args.url, {waitUntil: 'load', timeout: 20000});
    check(response && response.status() === 200, 'page loads', `GET ${args.url}`);

    // the slider, spanning the recording; no kill control
    await waitFor(() => page.isVisible('#time-slider'), 10000, 100);
    const ui = await page.evaluate(() => ({
      slider: !document.getElementById('replay-panel').hidden,
      kill: !document.getElementById('kill-row').hidden,
      min: Number(document.getElementById('time-slider').min),
      max: Number(document.getElementById('time-slider').max),
      span: document.getElementById('replay-span').textContent,
      mode: document.getElementById('mode').textContent,
    }));
    const first = times[0], last = times[times.length - 1];
    check(ui.slider && !ui.kill, 'a replay shows the time slider, not the kill control',
          `slider shown: ${ui.slider}, kill row shown: ${ui.kill}`);
    check(near(ui.min, first) && near(ui.max, last), 'the slider spans the recorded run',
          `${ui.min} .. ${ui.max} (recorded steps ${first} .. ${last}; '${ui.span}')`);

    await page.click('#pause');
    const paused = await waitFor(
        () => page.$eval('#run-state', (el) => el.dataset.value === 'paused'), 10000);
    check(paused, 'pause', `#run-state paused: ${paused}`);

    // the slider moved with the mouse, twice
    const box = await page.locator('#time-slider').boundingBox();
    const shown = [];
    for (const fraction of [0.3, 0.8]) {
      const sent = seeks.length;
      await page.mouse.click(box.x + box.width * fraction, box.y + box.height / 2);
      await waitFor(() => seeks.length > sent, 5000);
      const asked = seeks[seeks.length - 1];
      const expected = stepAtOrBefore(times, asked);
      const got = await shownAt(page, expected);
      const now = got || await page.evaluate(timesInPage);
      check(Boolean(got), `the slider at ${fraction * 100} % shows the recorded step`,
            `seek to ${asked} s -> recorded step ${expected} s; page shows ` +
                `${now && now.simTime} s, frame at ${now && now.frameTime} s, slider ` +
                `${now && now.slider}`);
      shown.push(now);
    }
    check(shown.length === 2 && shown[0] && shown[1] && !near(shown[0].simTime, shown[1].simTime) &&
              shown[0].hash !== shown[1].hash,
          'two times, two different frames',
          shown.map((s) => s && `${s.simTime} s: ${s.hash}`).join(' vs '));

    // a time between two recorded steps shows the earlier one
    const between = (times[40] + times[41]) / 2;
    await page.evaluate((value) => fetch('/api/control', {
      method: 'POST', headers: {'Content-Type': 'application/json'},
      body: JSON.stringify({command: 'seek', value})}), between);
    const snapped = await shownAt(page, times[40]);
    check(Boolean(snapped), 'a seek between two steps shows the earlier one',
          `seek to ${between} s -> ${snapped && snapped.simTime} s (recorded ${times[40]}, ` +
              `${times[41]})`);

    // the frame the page shows is the server's frame of that time
    const frame = await page.evaluate(async () => {
      const res = await fetch('/frame.jpg', {cache: 'no-store'});
      return {status: res.status, time: Number(res.headers.get('X-Sim-Time-S')),
              bytes: (await res.arrayBuffer()).byteLength};
    });
    check(frame.status === 200 && near(frame.time, times[40]) && frame.bytes > 1000,
          '/frame.jpg is the frame of the shown time',
          `${frame.bytes} bytes at X-Sim-Time-S ${frame.time}`);

    // play from there, then pause again
    const from = times[40];
    await page.click('#resume');
    const played = await waitFor(async () => {
      const t = Number(await page.$eval('#sim-time', (el) => el.dataset.value));
      return t > from + 0.3 ? t : null;
    }, 10000);
    check(Boolean(played), 'resume plays on from the shown time',
          `#sim-time went from ${from} to ${played}`);
    await page.click('#pause');

    check(pageErrors.length === 0, 'no script errors', pageErrors.join(' | ') || 'none');
  } finally {
    await browser.close();
  }
}

main().then(() => finish('replay_serve_browser_test'), (error) => {
  console.log(`FAIL replay_serve_browser_test: ${error.stack || error}`);
  process.exit(1);
});
