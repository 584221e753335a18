// Opens the web UI of a live `swarm run --serve` in headless Chromium (playwright-core from
// web_ui_static/node_modules, as the browser tests do) once the run has gone SIM_S simulated
// seconds, and saves a PNG of the page. Driven by scripts/screenshot_web_ui.sh.
//
//   node screenshot_web_ui.mjs URL OUT.png NODE_MODULES CHROMIUM SIM_S
import {createRequire} from 'node:module';
import path from 'node:path';

const [url, out, modules, chromiumPath, simS] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(modules), 'noop.js'));
const {chromium} = require('playwright-core');

const browser = await chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'],
});
try {
  const page = await browser.newPage({viewport: {width: 1000, height: 640}, deviceScaleFactor: 1});
  await page.goto(url, {waitUntil: 'load', timeout: 30000});
  // the page shows the simulated time in #sim-time (data-value in seconds)
  await page.waitForFunction(
      (s) => Number(document.querySelector('#sim-time')?.dataset.value || 0) >= s, Number(simS),
      {timeout: 120000, polling: 250});
  await page.waitForTimeout(1500);  // one more frame and plot update
  await page.screenshot({path: out});
  console.log(`screenshot_web_ui: ${out} at ${await page.$eval('#sim-time', (e) => e.textContent)}`);
} finally {
  await browser.close();
}
