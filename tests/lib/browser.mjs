// What the headless-Chromium tests share (playwright-core from web_ui_static/node_modules,
// Debian's chromium): --key VALUE options, checks that print PASS or FAIL with their detail,
// waiting for a condition, and the browser itself.
import {createRequire} from 'node:module';
import path from 'node:path';

// The values of --key VALUE pairs over `defaults` ({key: default}); a default of null makes
// the option required. Throws on an unknown option, a missing value or a missing option.
export function parseOptions(argv, defaults) {
  const args = {...defaults};
  for (let i = 2; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '');
    if (!(key in args)) throw new Error(`unknown option ${argv[i]}`);
    if (argv[i + 1] === undefined) throw new Error(`${argv[i]} needs a value`);
    args[key] = argv[i + 1];
  }
  for (const [key, value] of Object.entries(args)) {
    if (value === null) throw new Error(`--${key} is required`);
  }
  return args;
}

const results = [];

// Prints "PASS name: detail" or "FAIL name: detail" and counts it; returns ok.
export function check(ok, name, detail) {
  results.push(Boolean(ok));
  console.log(`${ok ? 'PASS' : 'FAIL'} ${name}: ${detail}`);
  return Boolean(ok);
}

// Prints "<label>: N passed, M failed"; exits 0 only when there were checks and all passed.
export function finish(label) {
  const failed = results.filter((ok) => !ok).length;
  console.log(`${label}: ${results.length - failed} passed, ${failed} failed`);
  process.exit(failed === 0 && results.length > 0 ? 0 : 1);
}

export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Polls fn() until it returns a truthy value or timeoutMs passes; returns the last value.
export async function waitFor(fn, timeoutMs, periodMs = 250) {
  const deadline = Date.now() + timeoutMs;
  let value = await fn();
  while (!value && Date.now() < deadline) {
    await sleep(periodMs);
    value = await fn();
  }
  return value;
}

// In the page (page.evaluate(frameHashInPage)): a hash of the pixels #frame shows now, read
// back through a canvas, as "WxH:hash"; null before the first frame.
export function frameHashInPage() {
  const img = document.getElementById('frame');
  if (!img || img.naturalWidth === 0) return null;
  const canvas = document.createElement('canvas');
  canvas.width = img.naturalWidth;
  canvas.height = img.naturalHeight;
  const ctx = canvas.getContext('2d');
  ctx.drawImage(img, 0, 0);
  const data = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
  let hash = 2166136261;
  for (let i = 0; i < data.length; i += 7) {
    hash ^= data[i];
    hash = Math.imul(hash, 16777619) >>> 0;
  }
  return `${canvas.width}x${canvas.height}:${hash.toString(16)}`;
}

// Headless Chromium at `executablePath`, driven by the playwright-core of `modulesDir` (a
// node_modules directory).
export async function launchChromium(executablePath, modulesDir) {
  const require = createRequire(path.join(path.dirname(path.resolve(modulesDir)), 'noop.js'));
  const {chromium} = require('playwright-core');
  return chromium.launch({
    executablePath,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'],
  });
}
